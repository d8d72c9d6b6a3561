#include "isolation.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace kicklab::test {

namespace fs = std::filesystem;

namespace {

fs::path& isolatedRoot() {
  static fs::path root;
  return root;
}

}  // namespace

void removeIsolatedFolder() {
  if (isolatedRoot().empty() || std::getenv("KICKLAB_KEEP_TEST_DIRS") != nullptr) return;
  std::error_code ec;
  // Tests chmod folders read-only (root ignores it, others do not): give write back first.
  for (auto it = fs::recursive_directory_iterator(isolatedRoot(), ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    std::error_code ignored;
    if (it->is_directory(ignored) && !it->is_symlink(ignored))
      fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ignored);
  }
  fs::remove_all(isolatedRoot(), ec);
}

fs::path isolateTestProcess() {
  const char* parent = std::getenv("TMPDIR");
  std::string pattern =
      (fs::path(parent != nullptr && *parent != '\0' ? parent : "/tmp") / "kicklab-test-XXXXXX")
          .string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    std::fprintf(stderr, "test isolation: cannot make a folder like %s\n", pattern.c_str());
    std::exit(1);
  }
  const fs::path root = pattern;
  std::error_code ec;
  for (const char* sub : {"home", "config", "data", "cache", "runtime", "tmp", "work"})
    fs::create_directory(root / sub, ec);
  fs::permissions(root / "runtime", fs::perms::owner_all, ec);
  const auto set = [&root](const char* name, const char* sub) {
    ::setenv(name, (root / sub).c_str(), 1);
  };
  set("HOME", "home");
  set("XDG_CONFIG_HOME", "config");
  set("XDG_DATA_HOME", "data");
  set("XDG_CACHE_HOME", "cache");
  set("XDG_RUNTIME_DIR", "runtime");
  set("TMPDIR", "tmp");
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "XAUTHORITY", "SESSION_MANAGER"})
    ::unsetenv(name);
  if (ec || ::chdir((root / "work").c_str()) != 0) {
    std::fprintf(stderr, "test isolation: cannot set up %s\n", root.c_str());
    std::exit(1);
  }
  isolatedRoot() = root;
  std::atexit(removeIsolatedFolder);
  return root;
}

}  // namespace kicklab::test
