// Issue 14: faults during long work, through the real `replay` binary.
// - SIGKILL at random moments of `import`, `sync` and `run` leaves a database that passes
//   PRAGMA integrity_check, and rerunning the command completes with the same stored result as
//   an uninterrupted run (audit rows and wall-clock columns aside).
// - A file-size limit (what a full disk looks like to SQLite: a write fails) during a label
//   import gives one clear line, exit 1, and every label stored before is still there.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <random>
#include <thread>
#include <vector>

#include "run_replay.h"

namespace kicklab {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const fs::path& root() {
  // One folder per process: ctest runs each test in a process of its own, several at once.
  static const fs::path dir =
      fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / "interrupted" / std::to_string(::getpid());
  return dir;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = root() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The stored result: every table but the audit, without the wall-clock columns, rows sorted;
// of the sync history only each log's latest result.
std::string dump(const fs::path& db) {
  sqlite3* conn = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &conn, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  std::string out;
  const auto each = [&](const std::string& sql, const std::function<void(sqlite3_stmt*)>& row) {
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(conn, sql.c_str(), -1, &s, nullptr), SQLITE_OK) << sql;
    while (s && sqlite3_step(s) == SQLITE_ROW) row(s);
    sqlite3_finalize(s);
  };
  std::vector<std::string> tables;
  each("SELECT name FROM sqlite_master WHERE type='table' AND name<>'audit' ORDER BY name",
       [&](sqlite3_stmt* s) {
         tables.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)));
       });
  for (const auto& t : tables) {
    std::vector<std::string> columns;
    each("SELECT name FROM pragma_table_info('" + t + "')", [&](sqlite3_stmt* s) {
      const std::string c = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
      if (c != "created_ms" && c != "updated_ms") columns.push_back(c);
    });
    std::string list;
    for (const auto& c : columns) list += (list.empty() ? "" : ",") + c;
    // Sync results are a history; what counts is each log's latest one.
    const std::string from =
        t == "sync_results"
            ? "(SELECT * FROM sync_results WHERE id IN (SELECT max(id) FROM sync_results GROUP BY "
              "robot_log_id))"
            : t;
    if (t == "sync_results") list = list.substr(list.find(',') + 1);  // without the id
    std::vector<std::string> rows;
    each("SELECT " + list + " FROM " + from, [&](sqlite3_stmt* s) {
      std::string r;
      for (int i = 0; i < sqlite3_column_count(s); ++i) {
        const auto* v = sqlite3_column_text(s, i);
        r += (v ? reinterpret_cast<const char*>(v) : "NULL") + std::string("|");
      }
      rows.push_back(r);
    });
    std::sort(rows.begin(), rows.end());
    out += "## " + t + "\n";
    for (const auto& r : rows) out += r + "\n";
  }
  sqlite3_close(conn);
  return out;
}

std::string integrity(const fs::path& db) {
  sqlite3* conn = nullptr;
  if (sqlite3_open_v2(db.c_str(), &conn, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    sqlite3_close(conn);
    return "cannot open";
  }
  sqlite3_stmt* s = nullptr;
  std::string result = "no answer";
  if (sqlite3_prepare_v2(conn, "PRAGMA integrity_check", -1, &s, nullptr) == SQLITE_OK &&
      sqlite3_step(s) == SQLITE_ROW) {
    result = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  }
  sqlite3_finalize(s);
  sqlite3_close(conn);
  return result;
}

// Runs `replay args...` and kills it with SIGKILL after `delay`; true when the kill landed
// (the process was still running), false when it had already finished.
bool runAndKill(const std::vector<std::string>& args, std::chrono::microseconds delay) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(KICKLAB_REPLAY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    ::execv(KICKLAB_REPLAY, argv.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(delay);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

// `replay ARGS` with no file allowed to grow past `blocks` × 512 bytes (SIGXFSZ ignored, so a
// write fails with EFBIG as it fails with ENOSPC on a full disk); stderr in the run, stdout
// discarded; killed after 60 s.
cli_test::Run replayWithFileLimit(std::uintmax_t blocks, const std::string& args,
                                  const fs::path& dir) {
  const fs::path errPath = dir / "err.txt";
  const std::string cmd = "trap '' XFSZ; ulimit -f " + std::to_string(blocks) +
                          "; timeout -s KILL 60 '" + KICKLAB_REPLAY + "' " + args +
                          " > /dev/null 2> '" + errPath.string() + "'";
  const int status = std::system(("bash -c \"" + cmd + "\"").c_str());
  cli_test::Run r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.err = cli_test::slurp(errPath);
  return r;
}

std::string shellArgs(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += " '" + a + "'";
  return s;
}

// One synthetic half and the database after each uninterrupted step.
class InterruptedWork : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path dir = scratch("reference");
    game_ = dir / "game";
    const auto demo = cli_test::demo("--minutes 0.5 --size 320x180 --home rc15", game_, dir);
    ASSERT_EQ(demo.exitCode, 0) << demo.err;
    for (const auto& step : steps()) {
      const fs::path db = dir / (step.name + ".db");
      if (step.name != "import") fs::copy_file(dir / (previous(step.name) + ".db"), db);
      const auto t0 = Clock::now();
      const auto r = cli_test::replay(shellArgs(step.args(db)), dir);
      ASSERT_EQ(r.exitCode, 0) << step.name << ": " << r.err;
      duration_[step.name] = Clock::now() - t0;
      reference_[step.name] = dump(db);
    }
  }

  static void TearDownTestSuite() { fs::remove_all(root()); }

  struct Step {
    std::string name;
    std::function<std::vector<std::string>(const fs::path&)> args;
  };
  static std::vector<Step> steps() {
    return {
        {"import",
         [](const fs::path& db) {
           return std::vector<std::string>{"import", game_.string(), "--db", db.string()};
         }},
        {"sync",
         [](const fs::path& db) {
           return std::vector<std::string>{"sync", "--db", db.string()};
         }},
        {"run",
         [](const fs::path& db) {
           return std::vector<std::string>{"run", "--db", db.string(), "--events", "all"};
         }},
    };
  }
  static std::string previous(const std::string& name) { return name == "run" ? "sync" : "import"; }

  // Kills `name` at random moments over its whole run time, then reruns it to completion.
  void killAndRerun(const std::string& name, int trials) {
    Step step;
    for (const auto& s : steps()) {
      if (s.name == name) step = s;
    }
    std::mt19937 random(14);
    const auto span = std::chrono::duration_cast<std::chrono::microseconds>(duration_[name]);
    std::uniform_int_distribution<long> at(0, span.count() * 11 / 10);
    int landed = 0;
    for (int i = 0; i < trials; ++i) {
      const fs::path dir = scratch(name + "-" + std::to_string(i));
      const fs::path db = dir / "k.db";
      if (name != "import") fs::copy_file(root() / "reference" / (previous(name) + ".db"), db);
      if (runAndKill(step.args(db), std::chrono::microseconds(at(random)))) ++landed;
      if (fs::exists(db) && fs::file_size(db) > 0) {
        EXPECT_EQ(integrity(db), "ok") << name << " trial " << i;
      }
      const auto rerun = cli_test::replay(shellArgs(step.args(db)), dir);
      ASSERT_EQ(rerun.exitCode, 0) << name << " trial " << i << ": " << rerun.err;
      EXPECT_EQ(dump(db), reference_[name]) << name << " trial " << i;
    }
    // The figure for the note; at least one kill must have hit running work.
    std::printf("%s: %d of %d kills landed while it ran, every rerun completed\n", name.c_str(),
                landed, trials);
    EXPECT_GT(landed, 0);
  }

  static inline fs::path game_;
  static inline std::map<std::string, Clock::duration> duration_;
  static inline std::map<std::string, std::string> reference_;
};

TEST_F(InterruptedWork, KilledImportLeavesAConsistentDatabaseAndTheRerunCompletes) {
  killAndRerun("import", 12);
}

TEST_F(InterruptedWork, KilledSyncLeavesAConsistentDatabaseAndTheRerunCompletes) {
  killAndRerun("sync", 12);
}

TEST_F(InterruptedWork, KilledRunLeavesAConsistentDatabaseAndTheRerunCompletes) {
  killAndRerun("run", 12);
}

// A label import that outgrows the file-size limit (SIGXFSZ ignored, so writes fail with EFBIG
// as they fail with ENOSPC on a full disk) is refused as a whole; the labels stored before stay.
TEST_F(InterruptedWork, FullDiskDuringALabelImportLosesNothingStoredBefore) {
  const fs::path dir = scratch("full-disk");
  const fs::path db = dir / "k.db";
  fs::copy_file(root() / "reference" / "import.db", db);
  fs::path labels;
  for (const auto& e : fs::recursive_directory_iterator(game_)) {
    if (e.path().filename() == "labels-truth.json" && labels.empty()) labels = e.path();
  }
  ASSERT_FALSE(labels.empty());
  // Import the demo's ground truth as "first", then export it as CSV.
  auto r = cli_test::replay(
      "labels import '" + labels.string() + "' --db '" + db.string() + "' --annotator first", dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = cli_test::replay("labels export --format csv --db '" + db.string() + "'", dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string before = r.out;
  ASSERT_GT(std::count(before.begin(), before.end(), '\n'), 1);

  // A CSV of 200 more annotators with long comments: far more than the limit lets SQLite write.
  const auto header = before.substr(0, before.find('\n') + 1);
  std::string big = header;
  std::istringstream rows(before.substr(header.size()));
  std::vector<std::string> lines;
  for (std::string line; std::getline(rows, line);) lines.push_back(line);
  for (int k = 0; k < 200; ++k) {
    for (auto line : lines) {
      const auto pos = line.find(",first,");
      ASSERT_NE(pos, std::string::npos) << line;
      line.replace(pos, 7, ",bulk" + std::to_string(k) + ",");
      line = line.substr(0, line.rfind(',') + 1) + std::string(1000, 'x');
      big += line + "\n";
    }
  }
  const fs::path bigCsv = dir / "big.csv";
  std::ofstream(bigCsv) << big;

  // Room for the database as it is (a checkpoint writes inside it) and little more.
  const auto limited = replayWithFileLimit(
      fs::file_size(db) / 512 + 64,
      "labels import '" + bigCsv.string() + "' --db '" + db.string() + "'", dir);
  const std::string& err = limited.err;
  EXPECT_EQ(limited.exitCode, 1) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("big.csv"), std::string::npos) << err;
  EXPECT_NE(err.find("File too large"), std::string::npos) << err;
  EXPECT_NE(err.find("nothing imported"), std::string::npos) << err;

  EXPECT_EQ(integrity(db), "ok");
  r = cli_test::replay("labels export --format csv --db '" + db.string() + "'", dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, before);
}

// Issue 26: a `db copy` killed at any moment leaves no destination file or a complete one (it
// could leave a schema-only file that `report` read as an empty game list).
TEST_F(InterruptedWork, KilledCopyLeavesNoDestinationOrAWholeOne) {
  const fs::path source = root() / "reference" / "run.db";
  const fs::path dir = scratch("copy");
  const auto t0 = Clock::now();
  const auto whole = cli_test::replay(
      "db copy '" + source.string() + "' '" + (dir / "whole.db").string() + "'", dir);
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  const auto span = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - t0);
  const std::string expected = dump(dir / "whole.db");
  std::mt19937 random(26);
  std::uniform_int_distribution<long> at(0, span.count() * 11 / 10);
  int landed = 0, absent = 0;
  for (int i = 0; i < 12; ++i) {
    const fs::path copy = dir / ("copy-" + std::to_string(i) + ".db");
    if (runAndKill({"db", "copy", source.string(), copy.string()},
                   std::chrono::microseconds(at(random))))
      ++landed;
    if (fs::exists(copy)) {
      EXPECT_EQ(dump(copy), expected) << "trial " << i;
      continue;
    }
    ++absent;
    const auto rerun =
        cli_test::replay("db copy '" + source.string() + "' '" + copy.string() + "'", dir);
    ASSERT_EQ(rerun.exitCode, 0) << "trial " << i << ": " << rerun.err;
    EXPECT_EQ(dump(copy), expected) << "trial " << i;
  }
  std::printf("db copy: %d of 12 kills landed while it ran, %d left no destination\n", landed,
              absent);
  EXPECT_GT(landed, 0);
}

// Issue 26: a suggest the disk stops half way leaves each game's suggestions all old or all
// new, and its one line says which (it left 15 of 26 events replaced, without a word).
TEST_F(InterruptedWork, FullDiskDuringSuggestReplacesWholeGamesAndSaysWhich) {
  const fs::path dir = scratch("full-disk-suggest");
  const fs::path db = dir / "k.db";
  fs::copy_file(root() / "reference" / "sync.db", db);
  // Files may not grow past 16 KiB: the write-ahead log fills after a few pages.
  const auto limited = replayWithFileLimit(32, "suggest --db '" + db.string() + "'", dir);
  const std::string& err = limited.err;
  EXPECT_EQ(limited.exitCode, 1) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("are unchanged; nothing was replaced"), std::string::npos) << err;
  EXPECT_EQ(integrity(db), "ok");
  EXPECT_EQ(dump(db), reference_["sync"]);
  const auto rerun = cli_test::replay("suggest --db '" + db.string() + "'", dir);
  EXPECT_EQ(rerun.exitCode, 0) << rerun.err;
}

}  // namespace
}  // namespace kicklab
