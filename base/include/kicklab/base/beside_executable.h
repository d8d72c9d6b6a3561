#pragma once
// Where an installed or built KickLab keeps what it reads at run time (the data folder, the media
// module): relative to the running executable, so that a copy keeps working when it is moved.

#include <filesystem>

namespace kicklab::base {

/// The first `<dir>/<relative>` for which `found` holds, `dir` being the running executable's
/// folder or one of up to three folders above it (an installed `<prefix>/bin/replay` finds
/// `<prefix>/<relative>`, a build tree's `build/replay/replay` finds `build/<relative>`). When
/// none holds: the installed location `<executable's folder>/../<relative>`, for an error line
/// to name; `relative` itself when the executable cannot be found.
std::filesystem::path besideExecutable(const std::filesystem::path& relative,
                                       bool (*found)(const std::filesystem::path&));

}  // namespace kicklab::base
