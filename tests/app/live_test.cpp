// Live collaboration in the app (issue 17): two sessions — two MainWindows, as two kicklab
// instances would be — on one database, a PostgreSQL database of the suite's server
// (TestServerDatabase) or one SQLite file. What one stores appears in the other's models within
// a second of event-loop time, in place (selection kept, a comment being typed kept), and a
// refresh never writes. A private server (tests/pg/pg_test_server.sh) is halted and resumed for
// the lost-connection path.
#include <QCheckBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QScrollBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "app_fixture.h"
#include "demo_fixture.h"
#include "kicklab/db/copy.h"
#include "kicklab/db/database.h"
#include "label_panel.h"
#include "main_window.h"
#include "test_server_database.h"
#include "workspace.h"

namespace kicklab::app::test {
namespace {

constexpr int kWithinMs = 1000;  // issue 17: "follow within a second"

// `shown`: on screen (the one the test types into); the other session's window stays hidden so
// it never takes the activation.
std::unique_ptr<MainWindow> openWindow(const std::string& db, const std::string& annotator,
                                       bool shown = true) {
  WindowOptions o;
  o.annotator = QString::fromStdString(annotator);
  auto w = std::make_unique<MainWindow>(o);
  if (shown) w->show();
  EXPECT_TRUE(w->openDatabase(QString::fromStdString(db))) << w->lastError().toStdString();
  return w;
}

// The label panel's header (the rich-text line naming who labeled the current event).
QString header(LabelPanel* panel) {
  for (auto* l : panel->findChildren<QLabel*>())
    if (l->textFormat() == Qt::RichText) return l->text();
  return {};
}

std::vector<db::AuditEntry> auditOf(const std::string& spec, const std::string& actor) {
  db::OpenOptions readOnly;
  readOnly.mode = db::OpenMode::kReadOnly;
  auto db = db::Database::open(spec, readOnly);
  EXPECT_TRUE(db.ok()) << (db ? "" : db.error());
  if (!db) return {};
  auto all = db->audit();
  EXPECT_TRUE(all.ok());
  std::vector<db::AuditEntry> out;
  for (auto& a : all ? *all : std::vector<db::AuditEntry>{})
    if (a.actor == actor) out.push_back(a);
  return out;
}

std::optional<db::Annotation> stored(const std::string& spec, std::int64_t eventId,
                                     const std::string& annotator) {
  db::OpenOptions readOnly;
  readOnly.mode = db::OpenMode::kReadOnly;
  auto db = db::Database::open(spec, readOnly);
  EXPECT_TRUE(db.ok());
  if (!db) return std::nullopt;
  auto a = db->annotation(eventId, annotator);
  EXPECT_TRUE(a.ok());
  return a ? *a : std::nullopt;
}

// The demo database on the suite's server or in a file of its own.
class LiveTest : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const std::string file =
        freshDemoCopy("live-" + std::to_string(GetParam()) + "-" + name.substr(0, name.find('/')));
    if (GetParam()) {
      server_ = std::make_unique<kicklab::test::TestServerDatabase>();
      auto copied = db::copyDatabase(file, server_->uri());
      ASSERT_TRUE(copied.ok()) << copied.error();
      db_ = server_->uri();
    } else {
      db_ = file;
    }
  }
  void TearDown() override {
    a_.reset();
    b_.reset();
  }
  void openBoth(const std::string& annotatorA, const std::string& annotatorB) {
    a_ = openWindow(db_, annotatorA);
    b_ = openWindow(db_, annotatorB, false);
    ASSERT_TRUE(a_->workspace() && b_->workspace());
    ASSERT_GT(A().session().events().size(), 3u);
  }
  Workspace& A() { return *a_->workspace(); }
  Workspace& B() { return *b_->workspace(); }
  /// Waits at most kWithinMs of event-loop time for `done()`; the time it took in `ms`.
  template <typename F>
  bool within(F done, qint64& ms) {
    QElapsedTimer t;
    t.start();
    const bool ok = waitFor(done, kWithinMs);
    ms = t.elapsed();
    return ok;
  }

  std::unique_ptr<kicklab::test::TestServerDatabase> server_;
  std::string db_;
  std::unique_ptr<MainWindow> a_, b_;
};

TEST_P(LiveTest, AnotherAnnotatorsLabelAppearsInTheEventListAndPanelWithinASecond) {
  openBoth("alice", "bob");
  if (server_) {  // the title names a server database "NAME on HOST"
    EXPECT_TRUE(a_->windowTitle().contains(
        QString::fromStdString(server_->name() + " on " + kicklab::test::testServerDir())))
        << a_->windowTitle().toStdString();
  }
  // Alice is on the last event of the list (the table scrolled down to it); bob labels it and the
  // one before.
  ASSERT_TRUE(waitFor([this] { return A().session().hasTracks(); }));
  QTest::qWait(300);  // the docks' sizes settle after the first show
  QTableView* table = A().labelPanel()->eventTable();
  table->setFixedHeight(100);  // a few rows in view: the list scrolls
  QTest::qWait(100);
  const int last = static_cast<int>(A().session().events().size()) - 1;
  A().events().setCurrent(last);
  QTest::qWait(100);
  const int selectedRow = table->currentIndex().row();
  const int scroll = table->verticalScrollBar()->value();
  EXPECT_GT(scroll, 0) << "the event list did not scroll to the last event";
  const std::int64_t id = A().session().events()[last].event.id;
  ASSERT_EQ(B().session().events()[last].event.id, id);
  const std::size_t aliceAudit = auditOf(db_, "alice").size();

  B().events().setCurrent(last);
  B().labelPanel()->toggleLabel("badView");
  B().events().setCurrent(last - 1);
  B().labelPanel()->toggleLabel("moved");
  ASSERT_TRUE(stored(db_, id, "bob").has_value()) << b_->lastError().toStdString();

  qint64 ms = 0;
  const auto labeledBy = [this](int event) {
    const int row = A().events().rowOf(event);
    return A()
        .events()
        .data(A().events().index(row, EventListModel::kLabeled), Qt::DisplayRole)
        .toString();
  };
  EXPECT_TRUE(within([&] { return labeledBy(last) == "bob" && labeledBy(last - 1) == "bob"; }, ms))
      << "alice's event list: '" << labeledBy(last).toStdString() << "'";
  EXPECT_LT(ms, kWithinMs);
  EXPECT_TRUE(header(A().labelPanel()).contains("by bob"))
      << header(A().labelPanel()).toStdString();
  const auto& annotations = A().session().events()[last].annotations;
  ASSERT_EQ(annotations.size(), 1u);
  EXPECT_EQ(annotations[0].labels, std::vector<std::string>{"badView"});
  // In place: alice's current event, selection and scroll position are as they were; her own
  // labels of the event are still none, and the refresh wrote nothing.
  EXPECT_EQ(A().events().current(), last);
  EXPECT_EQ(table->currentIndex().row(), selectedRow);
  EXPECT_EQ(table->selectionModel()->selectedRows().value(0).row(), A().events().rowOf(last));
  EXPECT_EQ(table->verticalScrollBar()->value(), scroll);
  EXPECT_FALSE(A().annotations().confirmed());
  EXPECT_EQ(auditOf(db_, "alice").size(), aliceAudit);
  EXPECT_FALSE(stored(db_, id, "alice").has_value());
}

TEST_P(LiveTest, OneAnnotatorInTwoPlacesTheLaterChangeWinsAndBothAreAudited) {
  openBoth("tester", "tester");
  const std::int64_t id = A().annotations().eventId();
  ASSERT_EQ(B().annotations().eventId(), id);
  A().labelPanel()->toggleLabel("badView");
  qint64 ms = 0;
  ASSERT_TRUE(within([&] { return B().annotations().isSet("badView"); }, ms));
  EXPECT_TRUE(B().labelPanel()->box("badView")->isChecked());
  B().labelPanel()->toggleLabel("badView");  // the later change: off
  EXPECT_TRUE(within([&] { return !A().annotations().isSet("badView"); }, ms))
      << "A still shows badView";
  EXPECT_FALSE(A().labelPanel()->box("badView")->isChecked());
  auto a = stored(db_, id, "tester");
  ASSERT_TRUE(a.has_value());
  EXPECT_TRUE(a->labels.empty());
  int set = 0, cleared = 0;
  for (const auto& e : auditOf(db_, "tester")) {
    set += e.action == "set_label" && e.detail.find("badView") != std::string::npos;
    cleared += e.action == "clear_label" && e.detail.find("badView") != std::string::npos;
  }
  EXPECT_EQ(set, 1);
  EXPECT_EQ(cleared, 1);
}

TEST_P(LiveTest, ACommentBeingTypedIsKeptAcrossARefresh) {
  openBoth("tester", "tester");
  QApplication::setActiveWindow(a_.get());
  ASSERT_TRUE(QTest::qWaitForWindowActive(a_.get()));
  const std::int64_t id = A().annotations().eventId();
  QLineEdit* comment = A().labelPanel()->commentEdit();
  comment->setFocus();
  ASSERT_TRUE(waitFor([comment] { return comment->hasFocus(); }));
  QTest::keyClicks(comment, "ball hidden by");
  B().labelPanel()->toggleLabel("badView");
  qint64 ms = 0;
  ASSERT_TRUE(within([&] { return A().labelPanel()->box("badView")->isChecked(); }, ms))
      << "the other session's label did not come in";
  EXPECT_TRUE(comment->hasFocus());
  EXPECT_EQ(comment->text(), "ball hidden by");
  auto before = stored(db_, id, "tester");
  ASSERT_TRUE(before.has_value());
  EXPECT_EQ(before->comment, "") << "a refresh stored the comment being typed";
  QTest::keyClicks(comment, " robot 3");
  QTest::keyClick(comment, Qt::Key_Return);
  auto after = stored(db_, id, "tester");
  ASSERT_TRUE(after.has_value());
  EXPECT_EQ(after->comment, "ball hidden by robot 3");
  EXPECT_EQ(after->labels, std::vector<std::string>{"badView"});
}

INSTANTIATE_TEST_SUITE_P(Backends, LiveTest, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& p) {
                           return std::string(p.param ? "PostgreSQL" : "SQLite");
                         });

// A server of this test's own (never the suite's: other tests use it), halted while the app is
// open and resumed.
class ServerOutage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = "/tmp/kl-outage-" + std::to_string(QCoreApplication::applicationPid());
    ASSERT_TRUE(server("start")) << "cannot start a private PostgreSQL server in " << dir_;
    uri_ = "postgresql:///kicklab?host=" + dir_ + "&user=kicklab";
    auto copied = db::copyDatabase(freshDemoCopy("live-outage"), uri_);
    ASSERT_TRUE(copied.ok()) << copied.error();
  }
  void TearDown() override {
    window_.reset();
    server("stop");
  }
  bool server(const char* command) {
    QProcess p;
    p.setProcessChannelMode(QProcess::ForwardedChannels);
    p.start(KICKLAB_PG_TEST_SERVER, {command, QString::fromStdString(dir_)});
    return p.waitForFinished(120000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
  }
  std::string dir_, uri_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(ServerOutage, AChangeDuringTheOutageIsNotSavedAndSaysSoAndTheNextOneIsAfterReconnect) {
  window_ = openWindow(uri_, "tester");
  Workspace& w = *window_->workspace();
  const std::int64_t id = w.annotations().eventId();
  ASSERT_TRUE(server("halt"));
  // The watch sees the closed connection (socket or timer) and says so.
  EXPECT_TRUE(waitFor([&] { return w.watch().isLost(); }, 5000));
  w.labelPanel()->toggleLabel("badView");
  EXPECT_TRUE(window_->statusText().startsWith(
      "Server connection lost — the change to badView on of event 1 was NOT saved; reconnecting"))
      << window_->statusText().toStdString();
  EXPECT_TRUE(w.labelPanel()->savedText().contains("NOT saved"));
  EXPECT_FALSE(w.labelPanel()->box("badView")->isChecked()) << "the panel shows what is stored";
  EXPECT_FALSE(w.undoStack().canUndo());
  ASSERT_TRUE(server("resume"));
  EXPECT_TRUE(waitFor([&] { return window_->statusText().startsWith("Reconnected to "); }, 10000))
      << window_->statusText().toStdString();
  EXPECT_FALSE(w.watch().isLost());
  w.labelPanel()->toggleLabel("badView");
  auto a = stored(uri_, id, "tester");
  ASSERT_TRUE(a.has_value()) << window_->statusText().toStdString();
  EXPECT_EQ(a->labels, std::vector<std::string>{"badView"});
  EXPECT_TRUE(w.labelPanel()->box("badView")->isChecked());
}

}  // namespace
}  // namespace kicklab::app::test
