#include "kicklab/config/data_dir.h"

#include <cstdlib>
#include <system_error>

namespace kicklab::config {
namespace fs = std::filesystem;

fs::path dataDir() {
  if (const char* env = std::getenv("KICKLAB_DATA_DIR"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return fs::path("share") / "kicklab";
  fs::path dir = exe.parent_path();
  for (int up = 0; up <= 3 && !dir.empty(); ++up, dir = dir.parent_path()) {
    const fs::path candidate = dir / "share" / "kicklab";
    if (fs::is_directory(candidate, ec)) return candidate;
    if (dir == dir.root_path()) break;
  }
  return exe.parent_path().parent_path() / "share" / "kicklab";
}

}  // namespace kicklab::config
