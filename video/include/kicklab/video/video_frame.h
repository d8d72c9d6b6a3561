#pragma once
// One decoded video frame as packed RGB24.

#include <cstdint>
#include <memory>
#include <vector>

namespace kicklab::video {

struct VideoFrame {
  std::int64_t number = -1;   ///< frame number (presentation order from 0), see frame_index.h
  double time = 0.0;          ///< video time of the frame, s from frame 0
  int width = 0, height = 0;  ///< pixels
  /// width*height*3 bytes, rows top to bottom, no padding (stride = width*3). Immutable and
  /// shared: copies of a VideoFrame share the pixels, and they outlive the reader.
  std::shared_ptr<const std::vector<std::uint8_t>> rgb;

  const std::uint8_t* data() const { return rgb ? rgb->data() : nullptr; }
  int stride() const { return width * 3; }
};

}  // namespace kicklab::video
