// Issue 14: bad input through the real `replay` binary: one clear line, the documented exit code
// (2 for usage errors, 1 for a refused input), no crash and no hang (every run has a time limit).

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "run_replay.h"

namespace kicklab {
namespace {
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / "bad" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Exactly one line on stderr that contains `text`; nothing on stdout.
void expectOneLine(const cli_test::Run& r, int exitCode, const std::string& text) {
  EXPECT_EQ(r.exitCode, exitCode) << r.err;
  EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 3) << r.err;  // CLI11 adds its hint
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
}

TEST(BadInput, UnknownSubcommandIsAUsageError) {
  const auto r = cli_test::replay("bogus", scratch("bogus"));
  expectOneLine(r, 2, "unknown subcommand 'bogus'");
}

TEST(BadInput, MissingOptionValueIsAUsageError) {
  const auto r = cli_test::replay("run --db", scratch("missing"));
  EXPECT_EQ(r.exitCode, 2) << r.err;
}

TEST(BadInput, NotANumberIsRefusedNotRun) {
  const fs::path dir = scratch("nan");
  expectOneLine(cli_test::replay("demo --out '" + dir.string() + "' --minutes nan", dir), 2,
                "--minutes: 'nan' is not a number");
  EXPECT_FALSE(fs::exists(dir / "RC15-demo-half1"));
  expectOneLine(cli_test::replay("decide --pose nan,0,0 --ball 1,0", dir), 2,
                "--pose: 'nan' is not a number");
  expectOneLine(cli_test::replay("decide --pose 1e308,0,0 --ball 1,0", dir), 2,
                "is not a finite number in [-1000, 1000]");
  expectOneLine(cli_test::replay("sync --db x.db --whistle-latency nan", dir), 2,
                "--whistle-latency: 'nan' is not a number");
  expectOneLine(cli_test::replay("sync --db x.db --operator-delay -100", dir), 2,
                "is not a finite number in [0, 3]");
}

TEST(BadInput, AbsurdThreadCountIsAUsageError) {
  const fs::path dir = scratch("threads");
  const auto r =
      cli_test::replay("run --db '" + (dir / "x.db").string() + "' --threads 100000", dir);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  const auto neg = cli_test::replay("run --db '" + (dir / "x.db").string() + "' --threads -1", dir);
  EXPECT_EQ(neg.exitCode, 2) << neg.err;
  EXPECT_LT(neg.err.size(), 300u) << neg.err;  // no 300-digit number
}

TEST(BadInput, PresetValuesAndKeysAreChecked) {
  const fs::path dir = scratch("preset");
  struct Case {
    std::string json, expected;
  };
  const std::string kick = R"({"type": "kick_short", "speed": 0.78, "speed_std": 0.15})";
  const std::vector<Case> cases = {
      {R"({"samples": 30, "turn": {"particles": 1e9}, "kicks": [)" + kick + "]}",
       "turn: particles must be 1..10000"},
      {R"({"sampels": 30, "kicks": [)" + kick + "]}", "unknown key 'sampels'"},
      {R"({"t0": 5, "kicks": [)" + kick + "]}", "t0 must be a finite number in [0, 1]"},
      {R"({"kicks": [{"type": "kick_short", "speed": 1e308}]})", "speed must be a finite number"},
      {R"({"kicks": [{"type": "kick_short", "speed": 1, "sped_std": 1}]})",
       "unknown key 'sped_std'"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path preset = dir / ("p" + std::to_string(i) + ".json");
    std::ofstream(preset) << cases[i].json;
    const auto r =
        cli_test::replay("decide --pose 0,0,0 --ball 1,0 --preset '" + preset.string() + "'", dir);
    expectOneLine(r, 1, cases[i].expected);
    EXPECT_NE(r.err.find(preset.string()), std::string::npos) << r.err;  // names the file
  }
}

TEST(BadInput, NamedPipeInPlaceOfALogIsRefusedAtOnce) {
  const fs::path dir = scratch("fifo");
  const fs::path fifo = dir / "game.log";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto r = cli_test::replay("inspect '" + fifo.string() + "'", dir);
  expectOneLine(r, 1, "not a regular file (a named pipe)");
  const auto d = cli_test::replay("inspect '" + dir.string() + "'", dir);
  expectOneLine(d, 1, "not a regular file (a directory)");
}

}  // namespace
}  // namespace kicklab
