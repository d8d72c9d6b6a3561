// Crash safety and multi-process labeling with real processes, on both backends: a writer child
// is killed with SIGKILL at random moments; every change it reported as committed must be
// present afterwards (and a SQLite file must pass PRAGMA integrity_check). Two writers labeling
// the same annotations at once, and eight writers making 1,000 changes each on one game, lose
// nothing.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "backends.h"
#include "db_fixture.h"

namespace kicklab::db {
namespace {

constexpr int kEvents = 200;
const char* const kKeys[] = {"delocalized", "moved", "oppgoal"};

struct Writer {
  pid_t pid = -1;
  int out = -1;
  std::string text;
};

Writer spawn(const std::string& db, const std::string& annotator, long first, long step, long count,
             bool comments) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  const std::string a = std::to_string(first), s = std::to_string(step), c = std::to_string(count);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execl(KICKLAB_DB_LABEL_WRITER, KICKLAB_DB_LABEL_WRITER, db.c_str(), annotator.c_str(),
            a.c_str(), s.c_str(), c.c_str(), comments ? "1" : "0", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  return Writer{pid, fds[0], {}};
}

// Reads what is available; returns false at end of file.
bool pump(Writer& w, int timeoutMs) {
  pollfd p{w.out, POLLIN, 0};
  if (::poll(&p, 1, timeoutMs) <= 0) return true;
  char buf[4096];
  const ssize_t n = ::read(w.out, buf, sizeof buf);
  if (n <= 0) return false;
  w.text.append(buf, static_cast<std::size_t>(n));
  return true;
}

int finish(Writer& w) {
  while (pump(w, 1000)) {
  }
  ::close(w.out);
  int status = 0;
  ::waitpid(w.pid, &status, 0);
  return status;
}

struct Reported {
  std::vector<long> cells;                 // "L" lines in order
  std::map<long, long> lastCommentOfCell;  // cell -> last reported k
  long lastK = -1;
};

Reported parse(const std::string& text) {
  Reported r;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (in.eof() && !text.empty() && text.back() != '\n') break;  // partial last line
    std::istringstream l(line);
    std::string tag;
    l >> tag;
    if (tag == "L") {
      long cell = 0;
      l >> cell;
      r.cells.push_back(cell);
    } else if (tag == "C") {
      long cell = 0, k = 0;
      l >> cell >> k;
      r.lastCommentOfCell[cell] = k;
      r.lastK = k;
    }
  }
  return r;
}

std::set<std::string> labelsOf(Database& db, std::int64_t event, const std::string& annotator) {
  auto a = db.annotation(event, annotator);
  EXPECT_TRUE(a) << a.error();
  if (!a || !a->has_value()) return {};
  return {(*a)->labels.begin(), (*a)->labels.end()};
}

class CrashSafety : public test::OnBothBackends {};
INSTANTIATE_TEST_SUITE_P(Both, CrashSafety,
                         ::testing::Values(test::Backend::kSqlite, test::Backend::kPostgres),
                         test::backendName);

TEST_P(CrashSafety, KilledWriterLosesNoReportedChange) {
  const std::string file = store_.spec();
  std::vector<std::int64_t> events;
  {
    auto db = Database::open(file);
    ASSERT_TRUE(db) << db.error();
    events = test::seed(*db, kEvents).events;
  }
  std::mt19937 rng(20150722);
  std::uniform_int_distribution<int> delayMs(0, 80);
  int totalReported = 0;
  for (int run = 0; run < 8; ++run) {
    const std::string annotator = "crash" + std::to_string(run);
    Writer w = spawn(file, annotator, 0, 1, 3 * kEvents, true);
    // Wait until the writer has committed its first change, then kill it at a random moment.
    while (w.text.find("L ") == std::string::npos && pump(w, 50)) {
    }
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(delayMs(rng));
    while (std::chrono::steady_clock::now() < deadline && pump(w, 1)) {
    }
    ::kill(w.pid, SIGKILL);
    finish(w);
    const Reported r = parse(w.text);
    totalReported += static_cast<int>(r.cells.size());

    auto db = Database::open(file);
    ASSERT_TRUE(db) << "run " << run << ": " << db.error();
    ASSERT_TRUE(db->integrityCheck()) << "run " << run;
    // Every reported label is present.
    for (long cell : r.cells) {
      const auto labels = labelsOf(*db, events[cell % kEvents], annotator);
      EXPECT_TRUE(labels.count(kKeys[(cell / kEvents) % 3]) == 1)
          << "run " << run << ": reported cell " << cell << " lost";
    }
    // Nothing beyond the one change in flight exists.
    const long next = r.cells.empty() ? 0 : r.cells.back() + 1;
    for (long cell = next + 1; cell < 3 * kEvents; ++cell) {
      const auto labels = labelsOf(*db, events[cell % kEvents], annotator);
      EXPECT_EQ(labels.count(kKeys[(cell / kEvents) % 3]), 0u)
          << "run " << run << ": unreported cell " << cell << " present";
    }
    // The last reported comment of the last touched event is present, or the one in flight.
    if (r.lastK >= 0) {
      const long cell = r.lastK;  // k == cell because FIRST=0, STEP=1
      auto a = db->annotation(events[cell % kEvents], annotator);
      ASSERT_TRUE(a && a->has_value());
      const std::string c = (*a)->comment;
      EXPECT_TRUE(c == "k" + std::to_string(r.lastK) ||
                  c == "k" + std::to_string(r.lastK + kEvents))
          << "run " << run << ": comment " << c;
    }
  }
  EXPECT_GT(totalReported, 0) << "writers were killed before committing anything";
}

TEST_P(CrashSafety, TwoProcessesLabelingAtOnceLoseNothing) {
  const std::string file = store_.spec();
  std::vector<std::int64_t> events;
  {
    auto db = Database::open(file);
    ASSERT_TRUE(db) << db.error();
    events = test::seed(*db, kEvents).events;
  }
  constexpr long kCount = 150;
  // Same annotator, interleaved cells: both processes create and change the same annotations.
  Writer a = spawn(file, "anna", 0, 2, kCount, true);
  Writer b = spawn(file, "anna", 1, 2, kCount, true);
  // Drain both pipes so neither writer blocks on a full pipe.
  bool openA = true, openB = true;
  while (openA || openB) {
    if (openA) openA = pump(a, 5);
    if (openB) openB = pump(b, 5);
  }
  const int statusA = finish(a), statusB = finish(b);
  ASSERT_TRUE(WIFEXITED(statusA) && WEXITSTATUS(statusA) == 0) << a.text;
  ASSERT_TRUE(WIFEXITED(statusB) && WEXITSTATUS(statusB) == 0) << b.text;
  EXPECT_EQ(parse(a.text).cells.size(), static_cast<std::size_t>(kCount));
  EXPECT_EQ(parse(b.text).cells.size(), static_cast<std::size_t>(kCount));

  auto db = Database::open(file);
  ASSERT_TRUE(db) << db.error();
  ASSERT_TRUE(db->integrityCheck());
  for (long cell = 0; cell < 2 * kCount; ++cell) {
    const auto labels = labelsOf(*db, events[cell % kEvents], "anna");
    EXPECT_EQ(labels.count(kKeys[(cell / kEvents) % 3]), 1u) << "cell " << cell << " lost";
  }
  auto audit = db->audit();
  ASSERT_TRUE(audit);
  int labelRows = 0, commentRows = 0;
  for (const auto& row : *audit) {
    labelRows += row.action == "set_label" ? 1 : 0;
    commentRows += row.action == "set_comment" ? 1 : 0;
  }
  EXPECT_EQ(labelRows, 2 * kCount);
  EXPECT_EQ(commentRows, 2 * kCount);
}

// Issue 17: eight annotators (one process each) make 1,000 label changes each on the same game at
// once; every change each reported is stored, with its audit row. The elapsed time is printed
// as the 8-writer throughput figure (no timing assertion).
TEST_P(CrashSafety, EightWritersThousandChangesEachLoseNothing) {
  const std::string file = store_.spec();
  constexpr int kWriters = 8;
  constexpr long kChanges = 1000;
  constexpr int kManyEvents = 400;  // 3 keys x 400 events >= 1,000 cells per annotator
  std::vector<std::int64_t> events;
  {
    auto db = Database::open(file);
    ASSERT_TRUE(db) << db.error();
    events = test::seed(*db, kManyEvents).events;
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<Writer> writers;
  for (int w = 0; w < kWriters; ++w)
    writers.push_back(spawn(file, "writer" + std::to_string(w), 0, 1, kChanges, false));
  std::vector<bool> open(kWriters, true);
  for (bool any = true; any;) {
    any = false;
    for (int w = 0; w < kWriters; ++w) {
      if (open[static_cast<std::size_t>(w)])
        open[static_cast<std::size_t>(w)] = pump(writers[static_cast<std::size_t>(w)], 2);
      any = any || open[static_cast<std::size_t>(w)];
    }
  }
  for (auto& w : writers) {
    const int status = finish(w);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << w.text.substr(0, 400);
    ASSERT_EQ(parse(w.text).cells.size(), static_cast<std::size_t>(kChanges));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("8 writers x %ld label changes (%s): %.2f s, %.0f changes/s\n", kChanges,
              store_.isServer() ? "postgres" : "sqlite", seconds, kWriters * kChanges / seconds);

  auto db = Database::open(file);
  ASSERT_TRUE(db) << db.error();
  ASSERT_TRUE(db->integrityCheck());
  for (int w = 0; w < kWriters; ++w) {
    const std::string annotator = "writer" + std::to_string(w);
    std::size_t stored = 0;
    for (std::int64_t e : events) stored += labelsOf(*db, e, annotator).size();
    EXPECT_EQ(stored, static_cast<std::size_t>(kChanges)) << annotator;
  }
  auto audit = db->audit();
  ASSERT_TRUE(audit);
  long labelRows = 0;
  for (const auto& row : *audit) labelRows += row.action == "set_label" ? 1 : 0;
  EXPECT_EQ(labelRows, kWriters * kChanges);
}

}  // namespace
}  // namespace kicklab::db
