#pragma once
// Where KickLab's data files (presets, field geometries, kick rules, label schemes) are.

#include <filesystem>

namespace kicklab::config {

/// The data folder: $KICKLAB_DATA_DIR when set and not empty; else the first `share/kicklab`
/// found beside the running executable or up to three folders above it — an installed
/// `<prefix>/bin/replay` finds `<prefix>/share/kicklab`, a build tree's `build/replay/replay`
/// finds `build/share/kicklab` (a link to the source tree's data/ that CMake makes). Nothing
/// is compiled in, so an installed copy keeps working when it is moved or the checkout is gone.
/// When none exists, the installed location `<executable's folder>/../share/kicklab` is
/// returned, so an error names where the files were expected.
std::filesystem::path dataDir();

}  // namespace kicklab::config
