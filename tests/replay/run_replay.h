#pragma once
// Runs the built `replay` binary as a child process and captures what a user would see.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

/// `args` is appended to the binary's path as shell words (quote them yourself). The run is
/// killed after 60 s (exit 128 + 9): a hang fails the test instead of stalling the suite.
inline Run replay(const std::string& args, const std::filesystem::path& scratch) {
  std::filesystem::create_directories(scratch);
  const auto outPath = scratch / "stdout.txt", errPath = scratch / "stderr.txt";
  const std::string cmd = std::string("timeout -s KILL 60 '") + KICKLAB_REPLAY + "' " + args +
                          " > '" + outPath.string() + "' 2> '" + errPath.string() + "' < /dev/null";
  const int status = std::system(cmd.c_str());
  Run r;
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (r.exitCode == 137) r.exitCode = 128 + 9;  // timeout's report of the kill
  if (WIFSIGNALED(status)) r.exitCode = 128 + WTERMSIG(status);
  r.out = slurp(outPath);
  r.err = slurp(errPath);
  return r;
}

}  // namespace kicklab::cli_test
