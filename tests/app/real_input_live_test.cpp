// Issue 17's "done when" on the real kicklab binary with real X input: two kicklab instances —
// annotators alice and bob — on one database of the suite's PostgreSQL server label one game at
// once, each sees the other's label appear, nothing is lost; and a kicklab on a server of its own
// keeps working across a server restart. Each instance runs with --verbose, which prints one
// line per refresh that brought in changes ("kicklab: refreshed event 1/11 (id 5): alice
// [badView]; bob [moved]") and one per lost connection and reconnect: what the instance's models
// hold, read from outside as a user reads the window.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <map>
#include <memory>
#include <set>

#include "demo_fixture.h"
#include "kicklab/db/copy.h"
#include "kicklab/db/database.h"
#include "test_server_database.h"
#include "x_input.h"

namespace kicklab::app::test {
namespace {

template <typename F>
bool waitUntil(F done, int ms) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > ms) return done();
    QTest::qWait(15);
  }
  return true;
}

// One kicklab process: its window, its stderr.
class Instance {
 public:
  Instance(const std::string& db, const QString& annotator) {
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", config_.path());  // a first start: no settings
    process_.setProcessEnvironment(env);
    process_.setProcessChannelMode(QProcess::SeparateChannels);
    process_.setReadChannel(QProcess::StandardError);
    process_.start(KICKLAB_APP_EXE,
                   {QString::fromStdString(db), "--annotator", annotator, "--verbose"});
  }
  ~Instance() {
    if (process_.state() != QProcess::NotRunning) {
      process_.kill();
      process_.waitForFinished(10000);
    }
  }
  /// Waits for the window with its first event; "" when it does not come.
  QString window() {
    if (!window_.isEmpty()) return window_;
    waitUntil(
        [this] {
          bool ok = false;
          const QString out =
              xdotool({"search", "--all", "--onlyvisible", "--pid",
                       QString::number(process_.processId()), "--name", "^KickLab — .* event 1/"},
                      &ok);
          window_ = ok ? out.section('\n', 0, 0) : QString();
          return !window_.isEmpty();
        },
        60000);
    return window_;
  }
  /// Gives the window the X input focus (as a window manager would) and sends `keys`.
  void press(const QString& keys) {
    xdotool({"windowfocus", "--sync", window()});
    EXPECT_TRUE(waitUntil([this] { return xdotool({"getwindowfocus"}) == window_; }, 10000));
    QTest::qWait(100);  // Qt activates the window on the FocusIn event
    xdotool({"key", "--delay", "20", keys});
  }
  /// Everything the process printed on stderr so far.
  const QString& stderrText() {
    stderr_ += QString::fromUtf8(process_.readAllStandardError());
    return stderr_;
  }
  /// Waits until a line of stderr matches `pattern`.
  bool waitLine(const QString& pattern, int ms = 10000) {
    const QRegularExpression re(pattern, QRegularExpression::MultilineOption);
    return waitUntil([&] { return re.match(stderrText()).hasMatch(); }, ms);
  }

 private:
  QTemporaryDir config_;
  QProcess process_;
  QString window_;
  QString stderr_;
};

// Every annotation of `annotator`, as label sets by event id.
std::map<std::int64_t, std::set<std::string>> labelsOf(const std::string& db,
                                                       const std::string& annotator) {
  std::map<std::int64_t, std::set<std::string>> out;
  auto d = db::Database::open(db);
  if (!d) {
    ADD_FAILURE() << d.error();
    return out;
  }
  auto all = d->eventAnnotations();
  if (!all) return out;
  for (const auto& a : *all)
    if (a.annotation.annotator == annotator)
      out[a.event.id] = {a.annotation.labels.begin(), a.annotation.labels.end()};
  return out;
}

TEST(LiveRealInput, TwoAnnotatorsLabelOneGameAtOnceThroughOneServer) {
  kicklab::test::TestServerDatabase server;
  auto copied = db::copyDatabase(freshDemoCopy("x-live-two"), server.uri());
  ASSERT_TRUE(copied.ok()) << copied.error();
  const std::string& db = server.uri();
  Instance alice(db, "alice");
  Instance bob(db, "bob");
  ASSERT_FALSE(alice.window().isEmpty()) << "no window of alice's kicklab";
  ASSERT_FALSE(bob.window().isEmpty()) << "no window of bob's kicklab";

  // Both are on the game's first event. Alice presses Q (badView), bob presses A (moved).
  alice.press("q");
  ASSERT_TRUE(waitUntil([&] { return !labelsOf(db, "alice").empty(); }, 10000))
      << "alice's Q was not stored";
  const std::int64_t id = labelsOf(db, "alice").begin()->first;
  bob.press("a");
  ASSERT_TRUE(waitUntil([&] { return !labelsOf(db, "bob").empty(); }, 10000))
      << "bob's A was not stored";

  // Nothing lost: each annotator's label is stored, on the same event.
  EXPECT_EQ(labelsOf(db, "alice"),
            (std::map<std::int64_t, std::set<std::string>>{{id, {"badView"}}}));
  EXPECT_EQ(labelsOf(db, "bob"), (std::map<std::int64_t, std::set<std::string>>{{id, {"moved"}}}));
  // Each sees the other's label: bob's kicklab read alice's badView in, alice's read bob's moved.
  const QString event = QStringLiteral(R"(^kicklab: refreshed event 1/\d+ \(id %1\): )").arg(id);
  EXPECT_TRUE(bob.waitLine(event + R"(alice \[badView\]$)"))
      << "bob's kicklab did not show alice's label; its stderr:\n"
      << bob.stderrText().toStdString();
  EXPECT_TRUE(alice.waitLine(event + R"(alice \[badView\]; bob \[moved\]$)"))
      << "alice's kicklab did not show bob's label; its stderr:\n"
      << alice.stderrText().toStdString();
}

TEST(LiveRealInput, AServerRestartIsReportedAndTheNextChangeIsStored) {
  const std::string dir = "/tmp/kl-restart-" + std::to_string(QCoreApplication::applicationPid());
  const auto server = [&dir](const char* command) {
    QProcess p;
    p.setProcessChannelMode(QProcess::ForwardedChannels);
    p.start(KICKLAB_PG_TEST_SERVER, {command, QString::fromStdString(dir)});
    return p.waitForFinished(120000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
  };
  ASSERT_TRUE(server("start")) << "cannot start a private PostgreSQL server in " << dir;
  const std::string db = "postgresql:///kicklab?host=" + dir + "&user=kicklab";
  {
    auto copied = db::copyDatabase(freshDemoCopy("x-live-restart"), db);
    ASSERT_TRUE(copied.ok()) << copied.error();
    Instance app(db, "tester");
    ASSERT_FALSE(app.window().isEmpty()) << "no kicklab window";
    EXPECT_TRUE(server("restart"));
    app.press("q");
    EXPECT_TRUE(waitUntil(
        [&] {
          const auto l = labelsOf(db, "tester");
          return l.size() == 1 && l.begin()->second == std::set<std::string>{"badView"};
        },
        10000))
        << "the Q after the restart was not stored; kicklab's stderr:\n"
        << app.stderrText().toStdString();
    EXPECT_TRUE(app.waitLine(R"(^kicklab: Server connection lost)"))
        << app.stderrText().toStdString();
    EXPECT_TRUE(app.waitLine(R"(^kicklab: Reconnected to postgresql:///kicklab\?host=)"))
        << app.stderrText().toStdString();
  }
  server("stop");
}

}  // namespace
}  // namespace kicklab::app::test
