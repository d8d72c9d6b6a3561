// The annotator's loop on a laptop screen (issue 24), on Xvfb at 1366x768 or 1280x720 with a
// window manager (laptop_main.cpp):
// - geometry, without screenshots: every label box, the navigation buttons and the timeline lane
//   of the current event lie inside the screen and are not cut by their parents, at start,
//   after the window is made smaller and larger again, and after a restart; the panel keeps its
//   place whatever the event's state;
// - the real kicklab binary under real keys (xdotool): `f s Return` stores fall and touch as
//   toggled and the rest as suggested, Return on a confirmed event changes nothing, undo shows
//   the event it changes, navigation visits kicks only, Shift+U goes back to an unlabeled kick,
//   the game's position comes back after a restart, + / the wheel zoom the video and 0 fits it,
//   the wheel zooms the field view and a double click fits it, playback never widens the
//   window, F1 shows the keys;
// - what the screen says (kicklab-scripted --print-state) under real keys: progress, undo and
//   redo texts, messages that go with their event, what Return will do, the annotator's name.
#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QImage>
#include <QPixmap>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QTest>
#include <algorithm>
#include <map>

#include "app_fixture.h"
#include "demo_fixture.h"
#include "kicklab/db/database.h"
#include "label_panel.h"
#include "laptop_screen.h"
#include "main_window.h"
#include "session.h"
#include "suggestion_fixture.h"
#include "timeline_view.h"
#include "workspace.h"
#include "x_input.h"

namespace kicklab::app::test {
namespace {

QRect globalRect(const QWidget* w) {
  return {w->mapToGlobal(QPoint(0, 0)), w->size()};
}

// Why `w` cannot be reached on the screen ("" when it can): hidden, outside the screen, or cut
// by a parent (a dock too small, a scroll area).
std::string unreachable(const QWidget* w, const QRect& part, const QString& name) {
  const QRect screen = QGuiApplication::primaryScreen()->geometry();
  const QRect global(w->mapToGlobal(part.topLeft()), part.size());
  if (!w->isVisible()) return name.toStdString() + " is hidden";
  if (!screen.contains(global))
    return name.toStdString() + " at " + std::to_string(global.x()) + "," +
           std::to_string(global.y()) + " " + std::to_string(global.width()) + "x" +
           std::to_string(global.height()) + " is outside the screen";
  if (!w->visibleRegion().contains(part))
    return name.toStdString() + " is cut by its parent (visible " +
           std::to_string(w->visibleRegion().boundingRect().width()) + "x" +
           std::to_string(w->visibleRegion().boundingRect().height()) + " of " +
           std::to_string(part.width()) + "x" + std::to_string(part.height()) + ")";
  return {};
}

void expectEverythingReachable(MainWindow& win, const std::string& when) {
  SCOPED_TRACE(when);
  QTest::qWait(200);  // layouts settle after a resize
  const QRect screen = QGuiApplication::primaryScreen()->geometry();
  EXPECT_TRUE(screen.contains(win.frameGeometry()))
      << "the window (" << win.frameGeometry().width() << "x" << win.frameGeometry().height()
      << ") does not fit the screen";
  Workspace& w = *win.workspace();
  for (const auto& l : w.session().scheme().labels) {
    QCheckBox* box = w.labelPanel()->box(l.key);
    ASSERT_NE(box, nullptr) << l.key;
    const std::string why = unreachable(box, box->rect(), QString::fromStdString(l.key));
    EXPECT_TRUE(why.empty()) << why;
  }
  for (QPushButton* b : w.labelPanel()->findChildren<QPushButton*>()) {
    const std::string why = unreachable(b, b->rect(), b->text());
    EXPECT_TRUE(why.empty()) << why;
  }
  const int event = w.events().current();
  ASSERT_GE(event, 0);
  const int lane = w.session().events()[event].log;
  const std::string why = unreachable(w.timeline(), w.timeline()->laneRect(lane),
                                      QStringLiteral("timeline lane %1").arg(lane + 1));
  EXPECT_TRUE(why.empty()) << why;
}

class Laptop : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = freshDemoCopy(std::string("laptop-") +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    stored_ = storeSuggestions(db_);
    ASSERT_FALSE(HasFatalFailure());
  }
  std::unique_ptr<MainWindow> openWindow() {
    WindowOptions o;
    o.annotator = "tester";
    auto win = std::make_unique<MainWindow>(o);
    win->show();
    EXPECT_TRUE(win->openDatabase(QString::fromStdString(db_))) << win->lastError().toStdString();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(win.get()));
    EXPECT_TRUE(waitFor([&] { return win->workspace() && win->workspace()->session().hasTracks(); },
                        20000));
    QTest::qWait(300);
    return win;
  }
  std::string db_;
  StoredSuggestions stored_;
};

TEST_F(Laptop, EveryControlIsOnTheScreenAtStartAfterAResizeAndAfterARestart) {
  const QRect avail = QGuiApplication::primaryScreen()->availableGeometry();
  std::printf("screen %s, available %dx%d\n", laptopScreenSize().c_str(), avail.width(),
              avail.height());
  auto win = openWindow();
  ASSERT_TRUE(win->workspace());
  EXPECT_LE(win->minimumSizeHint().width(), avail.width());
  EXPECT_LE(win->minimumSizeHint().height(), avail.height());
  for (QDockWidget* d : win->findChildren<QDockWidget*>())
    std::printf("dock %s: min %dx%d, now %dx%d\n", d->objectName().toUtf8().constData(),
                d->minimumSizeHint().width(), d->minimumSizeHint().height(), d->width(),
                d->height());
  std::printf("central min %dx%d\n", win->centralWidget()->minimumSizeHint().width(),
              win->centralWidget()->minimumSizeHint().height());
  expectEverythingReachable(*win, "at start");

  // Every robot's lane is reachable: the current event's lane is scrolled into view.
  Workspace& w = *win->workspace();
  for (int e = 0; e < static_cast<int>(w.session().events().size()); ++e) {
    w.events().setCurrent(e);
    QTest::qWait(20);
    const int lane = w.session().events()[e].log;
    const std::string why =
        unreachable(w.timeline(), w.timeline()->laneRect(lane),
                    QStringLiteral("lane %1 of event %2").arg(lane + 1).arg(e + 1));
    EXPECT_TRUE(why.empty()) << why;
  }

  // The panel keeps its place whatever the event's state (suggested, confirmed).
  w.events().setCurrent(w.session().eventIndex(stored_.certain));
  QTest::qWait(100);
  const QRect suggested = globalRect(w.labelPanel()->confirmButton());
  w.labelPanel()->confirmShown();
  w.events().setCurrent(w.session().eventIndex(stored_.certain));
  QTest::qWait(100);
  EXPECT_EQ(globalRect(w.labelPanel()->confirmButton()), suggested)
      << "the label panel changed its height between a suggested and a confirmed event";

  win->resize(900, 560);
  QTest::qWait(300);
  win->resize(avail.size());
  expectEverythingReachable(*win, "after a resize down and up");
  win->close();
  win.reset();
  win = openWindow();
  expectEverythingReachable(*win, "after a restart");
}

TEST_F(Laptop, ALayoutSavedOnAnotherScreenSizeDoesNotComeBack) {
  auto win = openWindow();
  // A squeezed layout of some other screen.
  QSettings().setValue("window/state/640x480", win->saveState());
  win->close();
  win.reset();
  QSettings s;
  EXPECT_TRUE(s.contains(QStringLiteral("window/state/%1x%2")
                             .arg(QGuiApplication::primaryScreen()->availableGeometry().width())
                             .arg(QGuiApplication::primaryScreen()->availableGeometry().height())))
      << "the layout is not saved under this screen's size";
}

// The real binary under real keys.
class LaptopRealInput : public Laptop {
 protected:
  void SetUp() override {
    Laptop::SetUp();
    ASSERT_FALSE(HasFatalFailure());
    readEvents();
    ASSERT_FALSE(HasFatalFailure());
    certainAt_ =
        static_cast<int>(std::find(ids_.begin(), ids_.end(), stored_.certain) - ids_.begin()) + 1;
    ASSERT_LE(certainAt_, static_cast<int>(ids_.size())) << "the suggested event is not listed";
    ASSERT_FALSE(turn_[certainAt_ - 1]) << "the suggested event is a turn";
    config_ = std::make_unique<QTemporaryDir>();
    startApp({"--event", QString::number(certainAt_)});
    ASSERT_FALSE(HasFatalFailure());
    ASSERT_TRUE(waitFor([this] { return event() == certainAt_; }, 60000))
        << "--event " << certainAt_ << " did not open event " << certainAt_ << ": "
        << titleText().toStdString();
  }
  /// The game's events in the app's order: ids_ and turn_.
  void readEvents() {
    auto session = Session::open(db_, "tester", "default15");
    ASSERT_TRUE(session) << session.error();
    for (const auto& e : (*session)->events()) {
      ids_.push_back(e.event.id);
      turn_.push_back(e.event.action == "turn");
    }
  }
  /// Starts the real binary on the test's database as annotator "tester" with `extra`
  /// arguments, its settings in the test's own folder; waits for its window and activates it.
  /// `scripted`: kicklab-scripted --print-state (the same window; what the screen says is read
  /// from its stdout, state()); `annotator` "" starts without --annotator.
  void startApp(const QStringList& extra, bool scripted = false,
                const QString& annotator = QStringLiteral("tester"),
                const QProcessEnvironment& environment = QProcessEnvironment::systemEnvironment()) {
    auto env = environment;
    env.insert("XDG_CONFIG_HOME", config_->path());
    app_.setProcessEnvironment(env);
    app_.setProcessChannelMode(scripted ? QProcess::ForwardedErrorChannel
                                        : QProcess::ForwardedChannels);
    QStringList args{QString::fromStdString(db_)};
    if (!annotator.isEmpty()) args << "--annotator" << annotator;
    if (scripted) args << "--print-state";
    output_.clear();
    app_.start(scripted ? KICKLAB_SCRIPTED_EXE : KICKLAB_APP_EXE, args + extra);
    ASSERT_TRUE(app_.waitForStarted(10000));
    ASSERT_TRUE(waitFor([this] { return !(window_ = findWindow("^KickLab — ")).isEmpty(); }, 60000))
        << "no kicklab window";
    ASSERT_TRUE(waitFor([this] { return event() >= 1; }, 60000)) << titleText().toStdString();
    xdotool({"windowactivate", "--sync", window_});
    QTest::qWait(300);
  }
  /// The window's place on the screen (xwininfo's absolute position: xdotool's counts a
  /// reparenting window manager's frame twice), and xwininfo's text.
  QRect windowRect(QString* info = nullptr) {
    QProcess p;
    p.start("xwininfo", {"-id", window_});
    EXPECT_TRUE(p.waitForFinished(10000));
    const QString text = QString::fromUtf8(p.readAllStandardOutput());
    if (info != nullptr) *info = text;
    const auto number = [&text](const char* field) {
      const QRegularExpression re(QStringLiteral("%1:\\s*(-?\\d+)").arg(QLatin1String(field)));
      const auto m = re.match(text);
      return m.hasMatch() ? m.captured(1).toInt() : -100000;
    };
    return {number("Absolute upper-left X"), number("Absolute upper-left Y"), number("Width"),
            number("Height")};
  }
  void TearDown() override {
    if (app_.state() != QProcess::NotRunning) {
      app_.kill();
      app_.waitForFinished(10000);
    }
  }
  QString findWindow(const QString& nameRegex) {
    bool ok = false;
    const QString out = xdotool({"search", "--all", "--onlyvisible", "--pid",
                                 QString::number(app_.processId()), "--name", nameRegex},
                                &ok);
    return ok ? out.section('\n', 0, 0) : QString();
  }
  QString titleText() {
    bool ok = false;
    return xdotool({"getwindowname", window_}, &ok);
  }
  /// The 1-based event the title shows, -1 when none.
  int event() {
    static const QRegularExpression re(QStringLiteral(R"(event (\d+)/\d+)"));
    const auto m = re.match(titleText());
    return m.hasMatch() ? m.captured(1).toInt() : -1;
  }
  void key(const QString& keys) {
    xdotool(QStringList{"key", "--delay", "30"} + keys.split(' ', Qt::SkipEmptyParts));
  }
  std::optional<std::set<std::string>> stored(std::int64_t id) {
    auto db = db::Database::open(db_);
    EXPECT_TRUE(db) << db.error();
    if (!db) return std::nullopt;
    auto a = db->annotation(id, "tester");
    if (!a || !a->has_value()) return std::nullopt;
    return std::set<std::string>((*a)->labels.begin(), (*a)->labels.end());
  }
  std::size_t auditRows() {
    auto db = db::Database::open(db_);
    auto a = db ? db->audit() : core::Result<std::vector<db::AuditEntry>>(core::Error{"no db"});
    return a ? a->size() : 0;
  }

  /// The newest state line of kicklab-scripted --print-state, by field (title, status, undo,
  /// redo, progress, annotator); empty before the first.
  std::map<QString, QString> state() {
    output_ += QString::fromUtf8(app_.readAllStandardOutput());
    const QStringList lines = output_.split('\n', Qt::SkipEmptyParts);
    std::map<QString, QString> fields;
    for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
      if (!it->startsWith(QStringLiteral("state\t"))) continue;
      for (const QString& f : it->split('\t').mid(1))
        fields[f.section('=', 0, 0)] = f.section('=', 1);
      break;
    }
    return fields;
  }
  /// Waits until the state's `field` contains `text`.
  bool stateHas(const QString& field, const QString& text, int ms = 10000) {
    return waitFor([&] { return state()[field].contains(text); }, ms);
  }

  QString output_;
  std::vector<std::int64_t> ids_;
  std::vector<bool> turn_;
  int certainAt_ = -1;
  std::unique_ptr<QTemporaryDir> config_;
  QProcess app_;
  QString window_;
};

TEST_F(LaptopRealInput, TheWindowFitsTheScreen) {
  QString info;
  const QRect window = windowRect(&info);
  EXPECT_TRUE(QGuiApplication::primaryScreen()->geometry().contains(window))
      << "the kicklab window is not inside the " << laptopScreenSize()
      << " screen: " << info.toStdString();
}

TEST_F(LaptopRealInput, FSReturnStoresTheTogglesAndTheRestAsSuggestedAndReturnNeverOverwrites) {
  key("f s Return");
  const std::set<std::string> want{"moved", "touch", "fall", "balldirection"};
  EXPECT_TRUE(waitFor([&] { return event() > certainAt_; }, 10000))
      << "Return did not move on: " << titleText().toStdString();
  EXPECT_EQ(stored(stored_.certain), want)
      << "stored is not what the screen showed: fall and touch toggled, the rest as suggested";

  // Back to it: Return on a confirmed event changes nothing and moves on.
  key("Up");
  ASSERT_TRUE(waitFor([&] { return event() == certainAt_; }, 10000)) << titleText().toStdString();
  key("a");  // moved off: the person's correction
  const std::set<std::string> corrected{"touch", "fall", "balldirection"};
  ASSERT_TRUE(waitFor([&] { return stored(stored_.certain) == corrected; }, 10000));
  const std::size_t audit = auditRows();
  key("Return");
  EXPECT_TRUE(waitFor([&] { return event() > certainAt_; }, 10000));
  QTest::qWait(300);
  EXPECT_EQ(stored(stored_.certain), corrected) << "Return reverted a corrected event";
  EXPECT_EQ(auditRows(), audit) << "Return on a confirmed event wrote something";

  // Undo goes to the event it changes.
  key("ctrl+z");
  EXPECT_TRUE(waitFor([&] { return event() == certainAt_; }, 10000))
      << "undo did not show the event it changed: " << titleText().toStdString();
  EXPECT_TRUE(waitFor([&] { return stored(stored_.certain) == want; }, 10000));
}

TEST_F(LaptopRealInput, NavigationAndReturnVisitKicksOnly) {
  ASSERT_TRUE(std::count(turn_.begin(), turn_.end(), true) > 0) << "the demo game has no turn";
  int last = event();
  for (const char* k : {"Up", "Down"})
    for (int i = 0; i < static_cast<int>(ids_.size()); ++i) {
      key(k);
      if (!waitFor([&] { return event() != last; }, 1500)) break;  // an end of the list
      last = event();
      ASSERT_GE(last, 1);
      EXPECT_FALSE(turn_[last - 1]) << k << " landed on event " << last << ", a turn";
    }
  for (int i = 0; i < 3; ++i) {
    key("Up");
    waitFor([&] { return event() != last; }, 1500);
    last = event();
    EXPECT_FALSE(turn_[last - 1]) << "Up landed on event " << last << ", a turn";
    key("Return");
    waitFor([&] { return event() != last; }, 1500);
    last = event();
    EXPECT_FALSE(turn_[last - 1]) << "Return's advance landed on event " << last << ", a turn";
  }
}

// Shift+U goes back to the nearest kick not labeled yet; the game's position is remembered: the
// app quit with Ctrl+Q and opened again (no --event) comes back to the same event.
TEST_F(LaptopRealInput, ShiftUGoesBackToAnUnlabeledKickAndThePositionComesBackAfterARestart) {
  key("Return");  // the suggested event stored; on to the next kick
  ASSERT_TRUE(waitFor([&] { return event() > certainAt_; }, 10000)) << titleText().toStdString();
  int from = event();
  key("Down");
  if (waitFor([&] { return event() != from; }, 3000)) from = event();
  int expected = -1;
  for (int i = from - 1; i >= 1 && expected < 0; --i)
    if (!turn_[i - 1] && !stored(ids_[i - 1])) expected = i;
  ASSERT_GT(expected, 0) << "no unlabeled kick before event " << from;
  key("shift+u");
  EXPECT_TRUE(waitFor([&] { return event() == expected; }, 10000))
      << "Shift+U from event " << from << " did not go to event " << expected
      << ", the nearest kick before it not labeled yet: " << titleText().toStdString();

  const int at = event();
  key("ctrl+q");
  ASSERT_TRUE(app_.waitForFinished(20000)) << "Ctrl+Q did not quit";
  startApp({});
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_TRUE(waitFor([&] { return event() == at; }, 20000))
      << "opened again, the app is not at event " << at << ": " << titleText().toStdString();
}

// The video zooms through real keys (+) and the wheel over it, and 0 fits it again: the pixels
// in the middle of the video change, and come back.
TEST_F(LaptopRealInput, KeysAndTheWheelZoomTheVideoAndZeroFitsItAgain) {
  const QRect window = windowRect();
  // The video is the window's middle column (the Field and Labels docks left and right of it).
  const QPoint middle(window.x() + window.width() / 2, window.y() + window.height() * 3 / 10);
  const auto grab = [&] {
    QTest::qWait(500);
    return QGuiApplication::primaryScreen()
        ->grabWindow(0, middle.x() - 90, middle.y() - 50, 180, 100)
        .toImage();
  };
  const QImage fit = grab();
  key("plus");
  EXPECT_NE(grab(), fit) << "+ did not zoom the video";
  key("0");
  EXPECT_EQ(grab(), fit) << "0 did not fit the video again";
  xdotool({"mousemove", QString::number(middle.x()), QString::number(middle.y())});
  xdotool({"click", "4"});  // wheel up
  xdotool({"mousemove", QString::number(window.x() + 2), QString::number(window.bottom() - 2)});
  EXPECT_NE(grab(), fit) << "the wheel did not zoom the video";
  key("0");
  EXPECT_EQ(grab(), fit) << "0 did not fit the video again after the wheel";

  // The field view (the Field dock, left): the wheel zooms it, a double click fits it again.
  const QPoint field(window.x() + window.width() * 15 / 100, window.y() + window.height() * 3 / 10);
  const auto grabField = [&] {
    QTest::qWait(500);
    return QGuiApplication::primaryScreen()
        ->grabWindow(0, field.x() - 60, field.y() - 40, 120, 80)
        .toImage();
  };
  const QImage fieldFit = grabField();
  xdotool({"mousemove", QString::number(field.x()), QString::number(field.y())});
  xdotool({"click", "4"});
  xdotool({"mousemove", QString::number(window.x() + 2), QString::number(window.bottom() - 2)});
  EXPECT_NE(grabField(), fieldFit) << "the wheel did not zoom the field view";
  xdotool({"mousemove", QString::number(field.x()), QString::number(field.y())});
  xdotool({"click", "--repeat", "2", "--delay", "80", "1"});
  xdotool({"mousemove", QString::number(window.x() + 2), QString::number(window.bottom() - 2)});
  EXPECT_EQ(grabField(), fieldFit) << "a double click did not fit the field view again";
}

// Playing the video for a few seconds never widens the window (issue 24: it once did).
TEST_F(LaptopRealInput, PlaybackNeverWidensTheWindow) {
  const QRect before = windowRect();
  key("space");
  EXPECT_TRUE(waitFor([&] { return titleText().contains(" · playing · "); }, 10000))
      << titleText().toStdString();
  for (int i = 0; i < 6; ++i) {
    QTest::qWait(500);
    EXPECT_EQ(windowRect().width(), before.width())
        << "after " << (i + 1) * 0.5 << " s of playback";
  }
  key("space");
  EXPECT_TRUE(waitFor([&] { return titleText().contains(" · paused · "); }, 10000))
      << titleText().toStdString();
  EXPECT_EQ(windowRect(), before);
}

// What the screen says, read from the same window (kicklab-scripted --print-state) under real
// keys: the progress counts what was labeled, the Edit menu and the status line name the event
// an undo changes, a message about an event is gone once another event is shown, and the
// annotator's name always shows, with a warning when it is only the login name.
class LaptopScreenText : public LaptopRealInput {
 protected:
  void SetUp() override {
    Laptop::SetUp();
    ASSERT_FALSE(HasFatalFailure());
    readEvents();
    ASSERT_FALSE(HasFatalFailure());
    kicks_ = static_cast<int>(std::count(turn_.begin(), turn_.end(), false));
    config_ = std::make_unique<QTemporaryDir>();
  }
  int kicks_ = 0;
};

TEST_F(LaptopScreenText, ProgressUndoTextAndMessagesFollowTheKeys) {
  startApp({"--event", "1"}, true);
  ASSERT_FALSE(HasFatalFailure());
  const QString none = QStringLiteral("0 of %1 kicks labeled by you").arg(kicks_);
  ASSERT_TRUE(stateHas("progress", none)) << state()["progress"].toStdString();
  EXPECT_EQ(state()["annotator"], "tester") << "a name given: no warning";
  const int at = event();
  EXPECT_TRUE(stateHas("return", "Return stores what is shown")) << state()["return"].toStdString();
  key("f");  // fall toggled: stored as a draft of this event
  ASSERT_TRUE(stateHas("undo", QStringLiteral("event %1").arg(at)))
      << "the Edit menu's undo does not name event " << at << ": " << state()["undo"].toStdString();
  // It names the label, the robot and the time too: "fall on · event 1 (#5, 0:13.8)".
  EXPECT_TRUE(stateHas("undo", "fall on")) << state()["undo"].toStdString();
  EXPECT_TRUE(stateHas("undo", " (#")) << state()["undo"].toStdString();
  EXPECT_TRUE(stateHas("progress", QStringLiteral("1 of %1 kicks labeled by you").arg(kicks_)))
      << state()["progress"].toStdString();
  key("Down");
  ASSERT_TRUE(waitFor([&] { return event() != at; }, 10000));
  key("ctrl+z");  // undo goes back to the event and says so
  EXPECT_TRUE(waitFor([&] { return event() == at; }, 10000)) << titleText().toStdString();
  EXPECT_TRUE(stateHas("status", QStringLiteral("undone:"))) << state()["status"].toStdString();
  EXPECT_TRUE(stateHas("status", QStringLiteral("event %1").arg(at)))
      << state()["status"].toStdString();
  EXPECT_TRUE(stateHas("progress", none)) << state()["progress"].toStdString();
  EXPECT_TRUE(stateHas("redo", QStringLiteral("event %1").arg(at)))
      << state()["redo"].toStdString();
  // The undo message belongs to that event: gone once another one is shown.
  key("Down");
  ASSERT_TRUE(waitFor([&] { return event() != at; }, 10000));
  EXPECT_TRUE(waitFor([&] { return !state()["status"].contains("undone:"); }, 10000))
      << "the message about event " << at << " stayed: " << state()["status"].toStdString();

  // Confirmed with Return, the panel says Return changes nothing there any more.
  key("Up");
  ASSERT_TRUE(waitFor([&] { return event() == at; }, 10000)) << titleText().toStdString();
  key("Return");
  ASSERT_TRUE(waitFor([&] { return event() != at; }, 10000));
  key("Up");
  ASSERT_TRUE(waitFor([&] { return event() == at; }, 10000)) << titleText().toStdString();
  EXPECT_TRUE(stateHas("return", "confirmed: Return moves on and changes nothing"))
      << state()["return"].toStdString();
}

TEST_F(LaptopScreenText, TheLoginNameShowsWithAWarning) {
  auto env = QProcessEnvironment::systemEnvironment();
  env.insert("USER", "labeler");
  env.insert("LOGNAME", "labeler");
  startApp({"--event", "1"}, true, QString(), env);
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_TRUE(waitFor([&] { return state()["annotator"].startsWith("labeler · "); }, 10000))
      << "no warning after a login name: " << state()["annotator"].toStdString();
}

TEST_F(LaptopRealInput, F1ShowsTheKeys) {
  key("F1");
  QString keys;
  ASSERT_TRUE(waitFor([&] { return !(keys = findWindow("^Keys$")).isEmpty(); }, 10000))
      << "F1 opened no Keys window";
  xdotool({"windowactivate", "--sync", keys});
  key("Escape");
  EXPECT_TRUE(waitFor([&] { return findWindow("^Keys$").isEmpty(); }, 10000))
      << "Escape did not close the Keys window";
}

}  // namespace
}  // namespace kicklab::app::test
