// The menu actions of the real window (issue 8: "menu actions for import, replay, report export
// — the same library calls as the CLI — with progress"), triggered through their QActions with
// their own dialogs answered as a user would, and checked through db/ or the written file.
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenuBar>
#include <QPointer>
#include <QProgressDialog>
#include <QTimer>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app_fixture.h"

namespace kicklab::app::test {
namespace {

namespace fs = std::filesystem;

// Answers the next modal dialog of type D (the one the action opens) with `answer`, from the
// dialog's own event loop. Bounded both ways (issue 23): no such dialog within 30 s (it can take
// seconds to appear on a loaded machine), or the dialog still open 5 s after its answer (the
// answer did not take, as a file dialog that navigates instead of accepting), is a failure
// naming the dialog, and whatever modal widget is open is then closed, so the test goes on.
template <typename D, typename F>
void answerDialog(F answer) {
  struct State {
    QElapsedTimer clock;
    bool hasAnswered = false;
    QPointer<QWidget> answered;  ///< null again once the answered dialog is deleted
  };
  auto* timer = new QTimer;
  auto state = std::make_shared<State>();
  state->clock.start();
  timer->setInterval(10);
  QObject::connect(timer, &QTimer::timeout, [timer, state, answer] {
    const auto finish = [timer] {
      timer->stop();
      timer->deleteLater();
    };
    QWidget* modal = QApplication::activeModalWidget();
    if (state->hasAnswered) {
      if (state->answered == nullptr || modal != state->answered || !state->answered->isVisible())
        return finish();
      if (state->clock.elapsed() < 5000) return;
      ADD_FAILURE() << D::staticMetaObject.className() << " '" << modal->windowTitle().toStdString()
                    << "' still open 5 s after it was answered; rejected";
      if (auto* dialog = qobject_cast<QDialog*>(modal)) dialog->reject();
      return finish();
    }
    auto* d = qobject_cast<D*>(modal);
    if (d == nullptr && state->clock.elapsed() < 30000) return;
    if (d == nullptr) {
      ADD_FAILURE() << "no " << D::staticMetaObject.className() << " within 30 s"
                    << (modal != nullptr
                            ? "; closing " + std::string(modal->metaObject()->className())
                            : std::string());
      if (modal != nullptr) modal->close();
      return finish();
    }
    state->hasAnswered = true;
    state->answered = d;
    state->clock.start();
    answer(d);
  });
  timer->start();
}

// A save dialog answered with the absolute `path`: the dialog is first put in the path's
// folder (or, where that folder does not exist, in the nearest one that does), so what it
// returns does not depend on the folder it happened to open in (the working directory, or the
// last one Qt remembered in another run: issue 23).
void answerFile(const QString& path) {
  answerDialog<QFileDialog>([path](QFileDialog* d) {
    QFileInfo info(path);
    QDir dir = info.absoluteDir();
    QString name = info.fileName();
    while (!dir.exists() && !dir.isRoot()) {
      name = dir.dirName() + "/" + name;
      dir.setPath(QFileInfo(dir.absolutePath()).absolutePath());
    }
    d->setDirectory(dir);
    // Typed into the file name field, as a user does: QFileDialog::selectFile leaves the field
    // as it is while it has the keyboard focus (once the dialog is active), so the dialog then
    // accepted whatever the field held, or navigated instead (issue 23's flaky hang).
    auto* edit = d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
    if (edit != nullptr)
      edit->setText(name);
    else
      d->selectFile(name);
    static_cast<QDialog*>(d)->accept();  // QFileDialog::accept, as the dialog's Save button
  });
}

void answerFolder(const QString& dir) {
  answerDialog<QFileDialog>([dir](QFileDialog* d) {
    d->setDirectory(dir);
    static_cast<QDialog*>(d)->accept();  // QFileDialog::accept, as the dialog's Choose button
  });
}

std::string fileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The database as bytes on disk (main file and write-ahead log).
std::string databaseBytes(const std::string& db) {
  return fileBytes(db) + "|" + fileBytes(db + "-wal");
}

std::size_t kickEventCount(db::Database& db) {
  std::size_t n = 0;
  auto games = db.games();
  EXPECT_TRUE(games.ok());
  if (!games) return 0;
  for (const auto& g : *games) {
    auto logs = db.robotLogs(g.id);
    EXPECT_TRUE(logs.ok());
    if (!logs) continue;
    for (const auto& l : *logs) {
      auto events = db.kickEvents(l.id);
      EXPECT_TRUE(events.ok());
      if (events) n += events->size();
    }
  }
  return n;
}

std::size_t decisionsOf(db::Database& db, const std::string& parameterSet) {
  auto all = db.allReplayedDecisions();
  EXPECT_TRUE(all.ok());
  std::size_t n = 0;
  if (all)
    for (const auto& d : *all) n += d.parameterSet == parameterSet;
  return n;
}

class MenuTest : public WindowTest {
 protected:
  // True once no background job's progress dialog is left (the job's outcome is in).
  bool jobDone(int ms = 180000) {
    return waitFor(
        [this] {
          return window_->findChildren<QProgressDialog*>().isEmpty() && w().session().hasTracks();
        },
        ms);
  }
};

TEST_F(MenuTest, RunAutomaticSyncStoresAResultForEveryRobotLog) {
  for (const auto& l : w().session().logs()) ASSERT_FALSE(l.clock.synced);
  QAction* sync = menuAction(*window_, "Run automatic sync");
  ASSERT_NE(sync, nullptr);
  sync->trigger();
  ASSERT_TRUE(jobDone()) << window_->statusText().toStdString();
  EXPECT_TRUE(window_->lastError().isEmpty()) << window_->lastError().toStdString();
  const auto& logs = w().session().logs();
  EXPECT_EQ(window_->statusText().toStdString(),
            "synchronised " + std::to_string(logs.size()) + " robot logs");
  auto db = readBack();
  auto games = db.games();
  ASSERT_TRUE(games.ok() && games->size() == 1);
  auto stored = db.robotLogs(games->front().id);
  ASSERT_TRUE(stored.ok());
  ASSERT_EQ(stored->size(), logs.size());
  for (const auto& l : *stored) {
    auto s = db.latestSync(l.id);
    ASSERT_TRUE(s.ok() && s->has_value()) << l.path;
    EXPECT_EQ((*s)->method, "auto") << l.path;
  }
  // Every view follows the new clocks: the session maps through them, the cursor is on the
  // current event's first frame.
  for (const auto& l : logs) EXPECT_TRUE(l.clock.synced) << l.log.path;
  ASSERT_TRUE(settle());
  EXPECT_DOUBLE_EQ(w().cursor().time(), w().session().eventVideoBegin(w().events().current()));
}

TEST_F(MenuTest, RunAPresetStoresADecisionForEveryEvent) {
  auto before = readBack();
  const std::size_t rc15 = decisionsOf(before, "rc15");
  ASSERT_GT(rc15, 0u);
  ASSERT_EQ(decisionsOf(before, "legacy"), 0u);
  answerDialog<QInputDialog>([](QInputDialog* d) {
    d->setTextValue(QStringLiteral("legacy"));
    d->accept();
  });
  menuAction(*window_, "Run a preset on all kick events…")->trigger();
  ASSERT_TRUE(jobDone()) << window_->statusText().toStdString();
  EXPECT_TRUE(window_->lastError().isEmpty()) << window_->lastError().toStdString();
  EXPECT_TRUE(window_->statusText().startsWith("parameter set: legacy"))
      << window_->statusText().toStdString();
  auto after = readBack();
  EXPECT_EQ(decisionsOf(after, "legacy"), rc15);
  // Labels after a preset run are stored as before (the run wrote through its own connection).
  QApplication::setActiveWindow(window_.get());
  key(Qt::Key_A);
  EXPECT_TRUE(window_->lastError().isEmpty()) << window_->lastError().toStdString();
  EXPECT_EQ(storedLabels(currentEventId()), (std::vector<std::string>{"moved"}))
      << "event " << currentEventId() << " status " << window_->statusText().toStdString();
}

TEST_F(MenuTest, ExportReportWritesTable41OfTheLabels) {
  // One labeled kick: moved, in the desired direction, closer to the opponent goal.
  key(Qt::Key_A);
  key(Qt::Key_G);
  key(Qt::Key_M);
  ASSERT_EQ(storedLabels(currentEventId()),
            (std::vector<std::string>{"moved", "balldirection", "ballToOppGoal"}));
  const fs::path out = fs::path(dbPath_).parent_path() / "menu-report.md";
  fs::remove(out);
  answerFile(QString::fromStdString(out.string()));
  menuAction(*window_, "Export report…")->trigger();
  EXPECT_TRUE(window_->lastError().isEmpty()) << window_->lastError().toStdString();
  EXPECT_EQ(window_->statusText().toStdString(), "report written to " + out.string());
  ASSERT_TRUE(fs::exists(out));
  const std::string md = fileBytes(out);
  EXPECT_NE(md.find("## Table 4.1"), std::string::npos) << md;
  for (const char* row :
       {"| Total number of kicks | N | 1 |", "| Robot was localized | share of N | 1 (100.00 %)",
        "| Successful execution | share of N | 1 (100.00 %)",
        "| Failed execution | share of N | 0 (0.00 %)",
        "| Successful execution + localized | share of N | 1 (100.00 %)",
        "| +1 (ball towards opponent goal or goal) | share of S | 1 (100.00 %)",
        "| 0 (no improvement) | share of S | 0 (0.00 %)",
        "| -1 (ball towards own goal) | share of S | 0 (0.00 %)",
        "| Out at opponent goal line | share of S | 0 (0.00 %)"})
    EXPECT_NE(md.find(row), std::string::npos) << row << "\nin\n" << md;
}

TEST_F(MenuTest, ExportToAnUnwritablePathSaysSoAndChangesNothing) {
  key(Qt::Key_A);
  // A folder path through a regular file: no one, not even root, can create a file there.
  const fs::path notAFolder = fs::path(dbPath_).parent_path() / "menu-not-a-folder";
  std::ofstream(notAFolder) << "x";
  const fs::path out = notAFolder / "report.html";
  const std::string before = databaseBytes(dbPath_);
  answerFile(QString::fromStdString(out.string()));
  menuAction(*window_, "Export report…")->trigger();
  const std::string error = window_->lastError().toStdString();
  EXPECT_EQ(error.rfind(out.string() + ": cannot write the report: ", 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_EQ(window_->statusText().toStdString(), error);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(databaseBytes(dbPath_), before);
}

// A database without games: File ▸ Import game folder brings the demo game in; a folder with no
// game in it is refused with one line and leaves the database as it was.
TEST(MenuImport, ImportsAGameFolderAndRefusesAnEmptyOne) {
  const fs::path dir = demoDatabase().dir;
  const std::string dbPath = (dir / "menu-import.db").string();
  fs::remove(dbPath);
  WindowOptions o;
  o.annotator = "tester";
  MainWindow window(o);
  window.show();
  ASSERT_TRUE(window.openDatabase(QString::fromStdString(dbPath)))
      << window.lastError().toStdString();
  ASSERT_TRUE(window.workspace()->session().events().empty());
  const auto jobDone = [&window] {
    return waitFor([&window] { return window.findChildren<QProgressDialog*>().isEmpty(); }, 180000);
  };

  const fs::path empty = dir / "menu-empty-folder";
  fs::create_directories(empty);
  {
    auto db = db::Database::open(dbPath);
    ASSERT_TRUE(db.ok());
  }
  const std::string before = databaseBytes(dbPath);
  answerFolder(QString::fromStdString(empty.string()));
  menuAction(window, "Import game folder…")->trigger();
  ASSERT_TRUE(jobDone());
  EXPECT_NE(window.lastError().toStdString().find(empty.string() + ": no game found"),
            std::string::npos)
      << window.lastError().toStdString();
  EXPECT_EQ(databaseBytes(dbPath), before);

  answerFolder(QString::fromStdString(demoGameFolder().string()));
  menuAction(window, "Import game folder…")->trigger();
  ASSERT_TRUE(jobDone());
  EXPECT_TRUE(window.statusText().startsWith("imported 1 games"))
      << window.statusText().toStdString();
  auto imported = db::Database::open(dbPath);
  auto reference = db::Database::open(demoDatabase().db);
  ASSERT_TRUE(imported.ok() && reference.ok());
  const std::size_t events = kickEventCount(*imported);
  EXPECT_GT(events, 3u);
  EXPECT_EQ(events, kickEventCount(*reference));
  EXPECT_EQ(window.workspace()->session().events().size(), events);
}

}  // namespace
}  // namespace kicklab::app::test
