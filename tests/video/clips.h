#pragma once
// Test clips made with the ffmpeg CLI in a per-process temporary folder, and frame hashes from
// `ffmpeg -f framehash` to compare decoded frames against.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace kicklab::video::testing {

/// True when an `ffmpeg` executable is on PATH.
bool haveFfmpeg();
/// A fresh folder for this test binary's files (removed at exit).
const std::string& scratchDir();
/// Runs `ffmpeg -y -loglevel error <args>`; true on exit code 0.
bool runFfmpeg(const std::string& args);
/// Makes the clip `name` from ffmpeg arguments (once per build: kept in the build folder under
/// tests/video/clips, named after the arguments); returns its path, or "" when ffmpeg failed.
/// Tests must not modify clips; they copy them into scratchDir() first.
std::string makeClip(const std::string& name, const std::string& ffmpegArgs);
/// The CRC-32 (hex) of every frame of the best video stream as rgb24 at full size, from
/// `ffmpeg -f framehash -hash CRC32 -fps_mode passthrough`, in presentation order.
std::vector<std::string> ffmpegFrameHashes(const std::string& path);
/// CRC-32 (zlib polynomial) of a byte buffer as 8 hex digits, as ffmpeg framehash prints it.
std::string crc32Hex(const std::uint8_t* data, std::size_t size);

}  // namespace kicklab::video::testing

#define KICKLAB_REQUIRE_FFMPEG()                                \
  do {                                                          \
    if (!::kicklab::video::testing::haveFfmpeg()) {             \
      GTEST_SKIP() << "ffmpeg CLI not found on PATH; skipping"; \
    }                                                           \
  } while (0)
