#pragma once
// The check of a refused command: exit code, a stderr of exactly one line that says `text`, and
// no crash message.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "run_replay.h"

namespace kicklab::cli_test {

inline void expectOneLine(const Run& r, int exitCode, const std::string& text) {
  EXPECT_EQ(r.exitCode, exitCode) << r.err;
  EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
}

}  // namespace kicklab::cli_test
