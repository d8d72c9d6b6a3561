#include "kicklab/config/data_dir.h"

#include <cstdlib>
#include <system_error>

#include "kicklab/base/beside_executable.h"

namespace kicklab::config {
namespace fs = std::filesystem;

fs::path dataDir() {
  if (const char* env = std::getenv("KICKLAB_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return base::besideExecutable(fs::path("share") / "kicklab", [](const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p, ec);
  });
}

}  // namespace kicklab::config
