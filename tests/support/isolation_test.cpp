// Issue 23: a test binary sees none of the machine's state. This binary runs under the same
// main as every other (gtest_main.cpp), so what holds here holds for each of them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace kicklab::test {
namespace {

namespace fs = std::filesystem;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

TEST(Isolation, HomeXdgTmpAndWorkingFolderAreFreshAndPrivate) {
  const fs::path work = fs::current_path();
  ASSERT_EQ(work.filename(), "work");
  const fs::path root = work.parent_path();
  EXPECT_EQ(root.filename().string().rfind("kicklab-test-", 0), 0u) << root;
  EXPECT_EQ(fs::status(root).permissions() & fs::perms::all, fs::perms::owner_all);
  for (const auto& [name, sub] :
       std::initializer_list<std::pair<const char*, const char*>>{{"HOME", "home"},
                                                                  {"XDG_CONFIG_HOME", "config"},
                                                                  {"XDG_DATA_HOME", "data"},
                                                                  {"XDG_CACHE_HOME", "cache"},
                                                                  {"XDG_RUNTIME_DIR", "runtime"},
                                                                  {"TMPDIR", "tmp"}}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(env(name), (root / sub).string());
    EXPECT_TRUE(fs::is_directory(root / sub));
  }
  EXPECT_EQ(fs::status(root / "runtime").permissions() & fs::perms::all, fs::perms::owner_all);
  for (const char* sub : {"home", "config", "data", "cache"})
    EXPECT_TRUE(fs::is_empty(root / sub)) << sub << " holds what an earlier run left";
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "XAUTHORITY", "SESSION_MANAGER"})
    EXPECT_EQ(std::getenv(name), nullptr) << name;
}

// Run as a child by the next test: reports its folder and leaves a file in every one of them.
TEST(Isolation, ChildReportsItsFolder) {
  const std::string report = env("KICKLAB_ISOLATION_REPORT");
  if (report.empty()) GTEST_SKIP() << "run by Isolation.TheFolderGoesAwayAtExit";
  const fs::path root = fs::current_path().parent_path();
  for (const char* sub : {"home", "config", "data", "cache", "runtime", "tmp", "work"})
    std::ofstream(root / sub / "left-behind") << "x";
  std::ofstream(report) << root.string();
}

TEST(Isolation, TheFolderGoesAwayAtExit) {
  if (!env("KICKLAB_ISOLATION_REPORT").empty()) GTEST_SKIP() << "the child run";
  const fs::path report = fs::current_path() / "child-folder.txt";
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const std::string cmd = "KICKLAB_ISOLATION_REPORT='" + report.string() + "' '" + self +
                          "' --gtest_filter=Isolation.ChildReportsItsFolder > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(report);
  std::string child;
  std::getline(in, child);
  ASSERT_FALSE(child.empty());
  EXPECT_NE(fs::path(child), fs::current_path().parent_path());
  EXPECT_FALSE(fs::exists(child)) << child << " outlived its test binary";
}

}  // namespace
}  // namespace kicklab::test
