#pragma once
// Runs the built `replay` binary as a child process and captures what a user would see.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <system_error>

namespace kicklab::cli_test {

struct Run {
  int exitCode = -1;  ///< the process's exit status; 128 + signal when it was killed
  std::string out, err;
};

/// `p` as one shell word for replay()'s arguments (single quotes; paths here have none).
inline std::string q(const std::filesystem::path& p) {
  return "'" + p.string() + "'";
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `args` is appended to the binary's path as shell words (quote them yourself); `env` (shell
/// words VAR=value) is added to its environment. The run is killed after 60 s (exit 128 + 9): a
/// hang fails the test instead of stalling the suite.
inline Run replay(const std::string& args, const std::filesystem::path& scratch,
                  const std::string& env = "") {
  std::filesystem::create_directories(scratch);
  const auto outPath = scratch / "stdout.txt", errPath = scratch / "stderr.txt";
  const std::string cmd = (env.empty() ? std::string() : "env " + env + " ") +
                          "timeout -s KILL 60 '" + KICKLAB_REPLAY + "' " + args + " > '" +
                          outPath.string() + "' 2> '" + errPath.string() + "' < /dev/null";
  const int status = std::system(cmd.c_str());
  Run r;
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (r.exitCode == 137) r.exitCode = 128 + 9;  // timeout's report of the kill
  if (WIFSIGNALED(status)) r.exitCode = 128 + WTERMSIG(status);
  r.out = slurp(outPath);
  r.err = slurp(errPath);
  return r;
}

/// `replay demo ARGS --out OUT` for a test fixture, generated once per build folder: the first
/// call runs it into test-data/replay-demo/<key> (written beside and renamed into place, so a
/// test process running at the same time never sees half a folder) and every call copies that
/// folder to `out` (over what is there). The key is ARGS with the replay binary's size and
/// modification time, so a rebuilt replay writes its games anew; entries of an older binary are
/// removed (not the .tmp<pid> folders being written). Returns the generating run, or exit code 0
/// with no output for a copy.
inline Run demo(const std::string& args, const std::filesystem::path& out,
                const std::filesystem::path& scratch) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto binarySize = fs::file_size(KICKLAB_REPLAY, ec);
  const auto binaryTime = fs::last_write_time(KICKLAB_REPLAY, ec).time_since_epoch().count();
  const std::string stamp = std::to_string(binarySize) + " " + std::to_string(binaryTime);
  const fs::path cache = fs::path(KICKLAB_BINARY_DIR) / "test-data" / "replay-demo";
  fs::create_directories(cache);
  for (const auto& entry : fs::directory_iterator(cache, ec))
    if (entry.path().extension().string().rfind(".tmp", 0) != 0 &&
        slurp(entry.path() / "binary.stamp") != stamp)
      fs::remove_all(entry.path(), ec);
  std::ostringstream key;
  key << std::hex << std::hash<std::string>{}(args + "\n" + stamp);
  const fs::path shared = cache / key.str();
  Run r;
  if (!fs::exists(shared / "binary.stamp")) {
    const fs::path mine = shared.string() + ".tmp" + std::to_string(::getpid());
    fs::remove_all(mine, ec);
    r = replay("demo " + args + " --out " + q(mine / "games"), scratch);
    if (r.exitCode != 0) return r;
    std::ofstream(mine / "binary.stamp") << stamp;
    fs::rename(mine, shared, ec);  // fails harmlessly when another process was first
    if (ec) fs::remove_all(mine, ec);
  } else {
    r.exitCode = 0;
  }
  fs::create_directories(out.parent_path());
  fs::copy(shared / "games", out,
           fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
  if (ec) {
    r.exitCode = 1;
    r.err = "cannot copy the cached demo " + shared.string() + " to " + out.string() + ": " +
            ec.message();
  }
  return r;
}

}  // namespace kicklab::cli_test
