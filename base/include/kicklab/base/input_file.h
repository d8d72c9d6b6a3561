#pragma once
// One way of opening an input file (issue 26). Only a regular file is read: a named pipe, a
// device, a socket or a folder is refused at once (the open never waits for a writer, and a
// device is never read without end), and a file larger than the limit of its kind is refused
// before anything is read.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "kicklab/base/result.h"

namespace kicklab::base {

/// Presets, parameter sets, fields, grids, kick and suggestion rules, label schemes.
inline constexpr std::uint64_t kConfigFileLimit = std::uint64_t{64} << 20;
/// Label files (the labeling tool's JSON, merged archives, CSV) and GameController logs.
inline constexpr std::uint64_t kRecordFileLimit = std::uint64_t{1} << 30;

/// The whole of `path`, a `what` ("preset", "label file", ...) of at most `limit` bytes. Errors,
/// one line each: "<path>: cannot open file" (with the system's reason unless it does not
/// exist), "<path>: not a regular file (a named pipe)" (or a device, a socket, a directory),
/// "<path>: N bytes, more than a <what> may have (M)", "<path>: read failed (<reason>)".
Result<std::string> readInputFile(const std::filesystem::path& path, std::uint64_t limit,
                                  std::string_view what);

}  // namespace kicklab::base
