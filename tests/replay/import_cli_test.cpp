// Issue 28 through the real binary: `replay import` reads a folder's files on several threads
// and stores exactly what one thread stores; progress goes to stderr as plain lines when it is
// not a terminal, and nothing with -q.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <sstream>

#include "expect_one_line.h"
#include "run_replay.h"

namespace kicklab {
namespace {

namespace fs = std::filesystem;
using cli_test::expectOneLine;
using cli_test::q;

// `replay db dump` without the audit rows (their times differ from run to run).
std::string dumpWithoutAudit(const fs::path& db, const fs::path& dir) {
  const auto dump = cli_test::replay("db dump --db " + q(db), dir);
  EXPECT_EQ(dump.exitCode, 0) << dump.err;
  std::istringstream in(dump.out);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("{\"table\":\"audit\"") != 0) out += line + "\n";
  return out;
}

TEST(ImportCli, AnyThreadCountStoresTheSameRowsAndProgressIsShown) {
  const fs::path dir =
      fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / ("import-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto demo = cli_test::demo("--minutes 1 --seed 5 --size 160x96", dir / "games", dir);
  ASSERT_EQ(demo.exitCode, 0) << demo.err;
  const auto one = cli_test::replay(
      "import " + q(dir / "games") + " --db " + q(dir / "one.db") + " --threads 1", dir);
  ASSERT_EQ(one.exitCode, 0) << one.err;
  // 2 games: 10 robot logs, 2 videos, 2 GameController logs.
  EXPECT_NE(one.err.find("import: reading: 14 of 14 files, "), std::string::npos) << one.err;
  const auto four = cli_test::replay(
      "import " + q(dir / "games") + " --db " + q(dir / "four.db") + " --threads 4 -q", dir);
  ASSERT_EQ(four.exitCode, 0) << four.err;
  EXPECT_EQ(four.err, "");
  EXPECT_EQ(four.out, one.out);
  const std::string a = dumpWithoutAudit(dir / "one.db", dir);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(dumpWithoutAudit(dir / "four.db", dir), a);
  expectOneLine(
      cli_test::replay("import " + q(dir / "games") + " --db " + q(dir / "x.db") + " --threads -1",
                       dir),
      2, "--threads");
  EXPECT_FALSE(fs::exists(dir / "x.db"));
  std::error_code ec;
  fs::remove_all(dir, ec);
}

// The summary without its timing line ("replayed states: N in T s (R/s)": T and R vary).
std::string withoutTiming(const std::string& summary) {
  std::istringstream in(summary);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find(" in ") == std::string::npos || line.find("replayed states: ") != 0)
      out += line + "\n";
    else
      out += line.substr(0, line.find(" in ")) + "\n";
  return out;
}

// Issue 28: every logged decision streamed (no --out: batches of logs read, decided, counted and
// dropped) gives the same figures as the run that keeps every state for --out, on any thread
// count.
TEST(ImportCli, StreamedDecisionsCountTheSameAsKeptOnes) {
  const fs::path dir =
      fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / ("run-stream-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto demo = cli_test::demo("--minutes 1 --seed 5 --size 160x96", dir / "games", dir);
  ASSERT_EQ(demo.exitCode, 0) << demo.err;
  const std::string db = " --db " + q(dir / "k.db");
  ASSERT_EQ(cli_test::replay("import " + q(dir / "games") + db + " -q", dir).exitCode, 0);
  const auto streamed = cli_test::replay("run" + db + " --events decisions --threads 3", dir);
  ASSERT_EQ(streamed.exitCode, 0) << streamed.err;
  EXPECT_EQ(streamed.err, "");  // off a terminal, a short run prints no progress line
  const auto kept = cli_test::replay(
      "run" + db + " --events decisions --threads 1 --out " + q(dir / "all.csv"), dir);
  ASSERT_EQ(kept.exitCode, 0) << kept.err;
  EXPECT_NE(streamed.out.find("agreement with the logged attack.best_action: "), std::string::npos)
      << streamed.out;
  EXPECT_EQ(withoutTiming(streamed.out), withoutTiming(kept.out));
  // One CSV row per replayed state, and as many as the summary counts.
  const std::string csv = cli_test::slurp(dir / "all.csv");
  const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_NE(kept.out.find("replayed states: " + std::to_string(rows) + " in "), std::string::npos)
      << kept.out;
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace kicklab
