#include "kicklab/base/beside_executable.h"

#include <system_error>

namespace kicklab::base {
namespace fs = std::filesystem;

fs::path besideExecutable(const fs::path& relative, bool (*found)(const fs::path&)) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return relative;
  fs::path dir = exe.parent_path();
  for (int up = 0; up <= 3 && !dir.empty(); ++up, dir = dir.parent_path()) {
    if (found(dir / relative)) return dir / relative;
    if (dir == dir.root_path()) break;
  }
  return exe.parent_path().parent_path() / relative;
}

}  // namespace kicklab::base
