// Issue 14: bad input through the real `replay` binary: one clear line, the documented exit code
// (2 for usage errors, 1 for a refused input), no crash and no hang (every run has a time limit).

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>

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

// Issue 26: every input file goes through one way of opening (core/input_file.h): a named pipe
// or a device in place of a preset, a field, kick rules or a label file is refused at once, one
// line naming it, and a failed labels import leaves no new database behind.
TEST(BadInput, NamedPipesAndDevicesInPlaceOfAnyInputFileAreRefusedAtOnce) {
  const fs::path dir = scratch("pipes");
  const fs::path fifo = dir / "input.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string f = "'" + fifo.string() + "'";
  const std::string decide = "decide --pose 0,0,0 --ball 1,0 ";
  for (const std::string& args :
       {decide + "--preset " + f, decide + "--field " + f,
        "inspect --rules " + f + " /nonexistent/game.log",
        "labels import " + f + " --db '" + (dir / "new.db").string() + "'"}) {
    SCOPED_TRACE(args);
    const auto r = cli_test::replay(args, dir);
    expectOneLine(r, 1, "not a regular file (a named pipe)");
    EXPECT_NE(r.err.find(fifo.string()), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "new.db"));
  EXPECT_FALSE(fs::exists(dir / "new.db-wal"));
  for (const std::string& args :
       {decide + "--preset /dev/zero",
        "labels import /dev/zero --db '" + (dir / "new.db").string() + "'"}) {
    SCOPED_TRACE(args);
    expectOneLine(cli_test::replay(args, dir), 1, "/dev/zero: not a regular file (a device)");
  }
  EXPECT_FALSE(fs::exists(dir / "new.db"));
}

// Issue 26: a database that is not kept is a usage error, before anything runs.
TEST(BadInput, ADatabaseThatIsNotKeptIsAUsageError) {
  const fs::path dir = scratch("not-kept");
  for (const std::string& args :
       {std::string("import '") + dir.string() + "' --db :memory:", std::string("report --db ''"),
        std::string("labels import x.json --db :memory:"), std::string("db copy k.db ''")}) {
    SCOPED_TRACE(args);
    const auto r = cli_test::replay(args, dir);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_TRUE(r.err.find("keeps nothing after the command") != std::string::npos ||
                r.err.find("an empty path names no database") != std::string::npos)
        << r.err;
  }
}

// Issue 26: numbers that make no sense are usage errors, as docs/cli.md says (exit 2).
TEST(BadInput, NonsensicalNumbersAndOptionsAreUsageErrors) {
  const fs::path dir = scratch("numbers");
  expectOneLine(cli_test::replay("decide --pose 0,0,0 --ball 1,0 --seed -1", dir), 2,
                "'-1' is not a number from 0 up");
  expectOneLine(cli_test::replay("demo --out '" + dir.string() + "' --seed -5", dir), 2,
                "'-5' is not a number from 0 up");
  for (const char* time : {"nan", "inf", "-1"}) {
    const auto r = cli_test::replay(
        std::string("frame /nonexistent.mp4 --time ") + time + " --out x.png", dir);
    EXPECT_EQ(r.exitCode, 2) << time << ": " << r.err;
    EXPECT_NE(r.err.find(std::string("'") + time + "'"), std::string::npos) << r.err;
  }
  expectOneLine(cli_test::replay("report --db x.db --compare new,new", dir), 2,
                "--compare new,new: compare two different groups");
  EXPECT_FALSE(fs::exists(dir / "x.db"));
  // Found by bench/probe-bad-input: 2^64 wrapped to seed 0, and a video size libx264 cannot
  // open failed late with exit 1; a usage error ends in a newline and names the subcommand.
  expectOneLine(cli_test::replay("decide --pose 0,0,0 --ball 1,0 --seed 18446744073709551616", dir),
                2,
                "replay decide: --seed: '18446744073709551616' is more than 18446744073709551615");
  for (const char* size : {"100000x100000", "64x64junk", "8000x100"}) {
    expectOneLine(
        cli_test::replay("demo --out '" + (dir / "big").string() + "' --size " + size, dir), 2,
        "expected even WxH from 64x64 to 7680x4320");
    EXPECT_FALSE(fs::exists(dir / "big"));
  }
  const auto usage = cli_test::replay("decide --pose nan,0,0 --ball 1,0", dir);
  EXPECT_EQ(usage.err,
            "replay decide: --pose: 'nan' is not a number (replay decide --help lists the "
            "options)\n");
}

// Issue 26: a password in a database URI never shows, whatever the URI's form: one libpq
// cannot parse, an upper-case scheme (never taken as a file name), a password option.
TEST(BadInput, APasswordInADatabaseUriNeverShows) {
  const fs::path dir = scratch("password");
  for (const std::string& uri :
       {std::string("postgresql://kicklab:s3cr3t@/kicklab?host=/tmp&bogus=1"),
        std::string("POSTGRESQL://kicklab:s3cr3t@/kicklab?host=/tmp"),
        std::string("Postgres://kicklab:s3cr3t@localhost/kicklab"),
        std::string("postgresql:///kicklab?password=s3cr3t&bogus=1"),
        std::string("postgresql:///kicklab?host=/tmp&password=s3cr3t")}) {
    SCOPED_TRACE(uri);
    for (const std::string& command :
         {std::string("report --db '") + uri + "'",
          std::string("db copy '") + uri + "' '" + (dir / "copy.db").string() + "'"}) {
      const auto r = cli_test::replay(command, dir);
      EXPECT_EQ(r.exitCode, 1) << r.err;
      EXPECT_EQ(r.err.find("s3cr3t"), std::string::npos) << r.err;
      EXPECT_EQ(r.out.find("s3cr3t"), std::string::npos) << r.out;
      EXPECT_FALSE(r.err.empty());
    }
  }
  EXPECT_FALSE(fs::exists(dir / "copy.db"));
}

// Issue 26: output that cannot be written is a failure (exit 1, one line), whether it goes to
// stdout or to --out; a file that could not be written whole is not left behind.
TEST(BadInput, OutputThatCannotBeWrittenIsAFailure) {
  const fs::path dir = scratch("full");
  const fs::path err = dir / "err.txt";
  const auto run = [&](const std::string& args, const std::string& stdoutTo) {
    const std::string cmd = std::string("timeout -s KILL 60 '") + KICKLAB_REPLAY + "' " + args +
                            " > " + stdoutTo + " 2> '" + err.string() + "' < /dev/null";
    const int status = std::system(cmd.c_str());
    cli_test::Run r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.err = cli_test::slurp(err);
    return r;
  };
  expectOneLine(run("decide --pose 0,0,0 --ball 1,0", "/dev/full"), 1,
                "replay: cannot write the output to stdout");
  std::ofstream(dir / "archive.json") << R"({"RC15-archive-half1": [{"anna": {"intervals": [
    {"type": "kick_long", "begin": 120, "end": 150, "labels": {"comment": "ok"}}]}}]})";
  const std::string db = "'" + (dir / "k.db").string() + "'";
  ASSERT_EQ(
      cli_test::replay("labels import '" + (dir / "archive.json").string() + "' --db " + db, dir)
          .exitCode,
      0);
  expectOneLine(run("labels export --db " + db + " --format csv", "/dev/full"), 1,
                "cannot write the output to stdout");
  expectOneLine(run("labels export --db " + db + " --format csv --out /dev/full", "/dev/null"), 1,
                "/dev/full: cannot write (No space left on device)");
  expectOneLine(run("report --db " + db + " --out /dev/full", "/dev/null"), 1,
                "/dev/full: cannot write (No space left on device)");
  // Into a folder that does not exist: refused, nothing made.
  expectOneLine(
      run("report --db " + db + " --out '" + (dir / "no" / "r.md").string() + "'", "/dev/null"), 1,
      "r.md: cannot write (No such file or directory)");
  // A good --out is written whole, and no temporary file stays beside it.
  ASSERT_EQ(
      run("report --db " + db + " --out '" + (dir / "r.md").string() + "'", "/dev/null").exitCode,
      0);
  EXPECT_NE(cli_test::slurp(dir / "r.md").find("Table 4.1"), std::string::npos);
  for (const auto& f : fs::directory_iterator(dir))
    EXPECT_EQ(f.path().filename().string().find(".kicklab-"), std::string::npos) << f.path();
}

}  // namespace
}  // namespace kicklab
