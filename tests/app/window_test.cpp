// The real window on the demo game: events shown, hotkeys written through to the database,
// undo/redo written through, navigation and the video frame it seeks to, frame steps, the
// field view's samples and other robots' beliefs, the timeline's whistle ticks and manual sync
// (issue 8).
#include <QAction>
#include <QCheckBox>
#include <QFile>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QSettings>
#include <QTableView>
#include <map>

#include "app_fixture.h"
#include "field_view.h"
#include "kicklab/config/presets.h"
#include "kicklab/pipeline/sync.h"
#include "kicklab/video/frame_reader.h"
#include "label_panel.h"
#include "sync_panel.h"
#include "timeline_view.h"
#include "video_view.h"

namespace kicklab::app::test {
namespace {

// The frame video/ returns for time t, as an image to compare with what the window shows.
QImage referenceFrame(const std::string& video, double t) {
  auto reader = video::FrameReader::open(video);
  EXPECT_TRUE(reader.ok());
  if (!reader) return {};
  auto f = reader->frameAtTime(t);
  EXPECT_TRUE(f.ok()) << (f ? "" : f.error());
  return f ? toImage(*f).copy() : QImage();
}

std::size_t eventsInDatabase(db::Database& db) {
  std::size_t n = 0;
  auto games = db.games();
  EXPECT_TRUE(games.ok());
  if (!games) return 0;
  for (const auto& g : games.value()) {
    auto logs = db.robotLogs(g.id);
    if (!logs) continue;
    for (const auto& l : logs.value()) {
      auto events = db.kickEvents(l.id);
      if (events) n += events.value().size();
    }
  }
  return n;
}

TEST_F(WindowTest, OpeningTheDatabaseShowsItsEvents) {
  auto db = readBack();
  EXPECT_EQ(w().session().events().size(), eventsInDatabase(db));
  EXPECT_EQ(w().labelPanel()->eventTable()->model()->rowCount(),
            static_cast<int>(eventsInDatabase(db)));
  EXPECT_EQ(w().events().current(), 0);
  // Events are in video time order.
  for (std::size_t i = 1; i < w().session().events().size(); ++i)
    EXPECT_LE(w().session().eventVideoBegin(static_cast<int>(i) - 1),
              w().session().eventVideoBegin(static_cast<int>(i)));
  // Unsynced logs map through "video starts at READY".
  for (const auto& l : w().session().logs()) {
    ASSERT_TRUE(l.track) << l.trackError;
    ASSERT_TRUE(l.track->firstReadyMs.has_value());
    EXPECT_FALSE(l.clock.synced);
    EXPECT_NEAR(l.clock.toVideo(static_cast<double>(*l.track->firstReadyMs)), 0.0, 1e-9);
  }
}

TEST_F(WindowTest, HotkeyWritesTheLabelAndUndoRemovesIt) {
  const std::int64_t id = currentEventId();
  EXPECT_TRUE(storedLabels(id).empty());
  key(Qt::Key_Q);  // badView
  EXPECT_EQ(storedLabels(id), std::vector<std::string>{"badView"});
  EXPECT_TRUE(w().labelPanel()->box("badView")->isChecked());
  EXPECT_TRUE(w().labelPanel()->savedText().contains("saved"))
      << w().labelPanel()->savedText().toStdString();
  key(Qt::Key_G);  // balldirection
  EXPECT_EQ(storedLabels(id), (std::vector<std::string>{"badView", "balldirection"}));
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(storedLabels(id), std::vector<std::string>{"badView"});
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(storedLabels(id).empty());
  EXPECT_FALSE(w().labelPanel()->box("badView")->isChecked());
  key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(storedLabels(id), std::vector<std::string>{"badView"});
  // The event list shows who labeled it.
  EXPECT_TRUE(w().session().events()[0].labeled);
}

TEST_F(WindowTest, RepeatedTogglesMergeAndUndoAfterMovingOnChangesTheRightEvent) {
  const std::int64_t first = currentEventId();
  key(Qt::Key_W);
  key(Qt::Key_W);
  key(Qt::Key_W);  // on, off, on: one command
  EXPECT_EQ(w().undoStack().count(), 1);
  EXPECT_EQ(storedLabels(first), std::vector<std::string>{"nokick"});
  key(Qt::Key_Down);
  const std::int64_t second = currentEventId();
  ASSERT_NE(first, second);
  key(Qt::Key_A);
  EXPECT_EQ(storedLabels(second), std::vector<std::string>{"moved"});
  key(Qt::Key_Z, Qt::ControlModifier);
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(storedLabels(second).empty());
  EXPECT_TRUE(storedLabels(first).empty());
}

TEST_F(WindowTest, CommentIsStoredAndUndone) {
  const std::int64_t id = currentEventId();
  auto* edit = w().labelPanel()->commentEdit();
  edit->setFocus();
  QTest::keyClicks(edit, "late kick");
  // Typed letters go into the comment, not to the label hotkeys.
  EXPECT_TRUE(storedLabels(id).empty());
  QTest::keyClick(edit, Qt::Key_Return);
  EXPECT_FALSE(edit->hasFocus());  // Return hands the keys back to the hotkeys
  auto db = readBack();
  auto stored = db.annotation(id, "tester");
  ASSERT_TRUE(stored.ok() && stored->has_value());
  EXPECT_EQ((*stored)->comment, "late kick");
  EXPECT_EQ(w().undoStack().count(), 1);
  key(Qt::Key_Z, Qt::ControlModifier);
  stored = db.annotation(id, "tester");
  ASSERT_TRUE(stored.ok());
  EXPECT_FALSE(stored->has_value()) << "the comment was the event's first change: undo unlabels it";
}

TEST_F(WindowTest, NavigationSeeksTheVideoToTheEventsSyncedFrame) {
  const auto& s = w().session();
  const int n = static_cast<int>(s.events().size());
  const auto check = [&](int expected) {
    ASSERT_EQ(w().events().current(), expected);
    ASSERT_TRUE(settle());
    const double t = s.eventVideoBegin(expected);
    EXPECT_DOUBLE_EQ(w().cursor().time(), t);
    const QImage want = referenceFrame(s.videoPath(), t);
    const QImage shown = w().videoView()->image();
    ASSERT_FALSE(shown.isNull());
    EXPECT_EQ(shown.convertToFormat(QImage::Format_RGB888), want) << "event " << expected;
  };
  check(0);
  key(Qt::Key_Down);
  check(1);
  key(Qt::Key_Down);
  check(2);
  key(Qt::Key_Up);
  check(1);
  key(Qt::Key_P);
  check(0);
  key(Qt::Key_Up);  // at the first event: stays
  check(0);
  // Label events 0 and 1; next unlabeled from 0 is 2, and from the last one it wraps to 2.
  key(Qt::Key_Q);
  key(Qt::Key_Down);
  key(Qt::Key_Q);
  key(Qt::Key_Up);
  key(Qt::Key_U);
  check(2);
  w().events().setCurrent(n - 1);
  key(Qt::Key_Q);
  key(Qt::Key_U);
  check(2);
  // The labeled filter narrows navigation to labeled events.
  EventFilter f;
  f.labeled = EventFilter::Labeled::kLabeled;
  w().events().setFilter(f);
  EXPECT_EQ(w().events().rowCount(), 3);
  w().events().setCurrent(0);
  EXPECT_TRUE(w().events().next());
  EXPECT_EQ(w().events().current(), 1);
  EXPECT_TRUE(w().events().next());
  EXPECT_EQ(w().events().current(), n - 1);
  EXPECT_FALSE(w().events().next());
  EXPECT_FALSE(w().events().nextUnlabeled());
}

// Issue 8: default15 had ballToOppGoal on N, which took N (next event) away from navigation.
TEST_F(WindowTest, NextEventKeyAndBallToOppGoalHotkeyAreBothThereWithTheDefaultScheme) {
  const auto& s = w().session();
  const std::int64_t first = currentEventId();
  key(Qt::Key_N);
  ASSERT_EQ(w().events().current(), 1);
  ASSERT_TRUE(settle());
  EXPECT_DOUBLE_EQ(w().cursor().time(), s.eventVideoBegin(1));
  const std::int64_t second = currentEventId();
  key(Qt::Key_M);
  EXPECT_EQ(storedLabels(second), std::vector<std::string>{"ballToOppGoal"});
  EXPECT_TRUE(storedLabels(first).empty());
  key(Qt::Key_M);
  EXPECT_TRUE(storedLabels(second).empty());
  key(Qt::Key_P);
  EXPECT_EQ(w().events().current(), 0);
}

// Every shipped scheme leaves the navigation letters to navigation (issue 8).
TEST(ShippedSchemes, LeaveTheNavigationLettersFree) {
  for (const char* scheme : {"default15", "labels2018"}) {
    WindowOptions o;
    o.annotator = "tester";
    o.scheme = scheme;
    MainWindow window(o);
    ASSERT_TRUE(window.openDatabase(QString::fromStdString(freshDemoCopy(scheme))))
        << window.lastError().toStdString();
    const std::pair<const char*, const char*> navigation[] = {{"N", "Next event"},
                                                              {"P", "Previous event"},
                                                              {"U", "Next unlabeled event"},
                                                              {"L", "Loop event on/off"}};
    for (const auto& [letter, action] : navigation) {
      QAction* a = window.actionFor(QKeySequence(QString::fromLatin1(letter)));
      ASSERT_NE(a, nullptr) << scheme << ": " << letter;
      EXPECT_EQ(a->text().toStdString(), action) << scheme << ": " << letter;
    }
    QAction* m = window.actionFor(QKeySequence(QStringLiteral("M")));
    ASSERT_NE(m, nullptr) << scheme;
    EXPECT_EQ(m->text().toStdString(), "Toggle ballToOppGoal") << scheme;
  }
}

TEST_F(WindowTest, FrameStepsAreExact) {
  ASSERT_TRUE(settle());
  const qint64 n = w().video().current().number;
  key(Qt::Key_Right);
  ASSERT_TRUE(settle());
  EXPECT_EQ(w().video().current().number, n + 1);
  auto reader = video::FrameReader::open(w().session().videoPath());
  ASSERT_TRUE(reader.ok());
  auto f = reader->frame(n + 1);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(w().videoView()->image().convertToFormat(QImage::Format_RGB888), toImage(*f).copy());
  key(Qt::Key_Left);
  key(Qt::Key_Left);
  ASSERT_TRUE(settle());
  EXPECT_EQ(w().video().current().number, n - 1);
  const double t = w().cursor().time();
  key(Qt::Key_Right, Qt::ShiftModifier);
  EXPECT_NEAR(w().cursor().time(), t + 1.0, 1e-9);
  ASSERT_TRUE(settle());
  EXPECT_EQ(w().video().current().number, reader->index().frameAt(t + 1.0));
}

TEST_F(WindowTest, FieldViewShowsOneItemPerSimulatedSample) {
  for (int i = 0; i < static_cast<int>(w().session().events().size()); ++i) {
    w().events().setCurrent(i);
    ASSERT_TRUE(w().decision().has_value());
    const auto& d = *w().decision();
    EXPECT_GT(d.sampleCount(), 0u);
    EXPECT_EQ(static_cast<std::size_t>(w().fieldView()->sampleItemCount()), d.sampleCount());
    // Kick events were replayed with rc15 in the set-up: the stored decision is shown, and it is
    // what a live simulation of the same state gives.
    const auto& e = w().session().events()[i].event;
    if (e.action == "turn") continue;
    EXPECT_EQ(d.source, "stored rc15");
    auto params = config::loadPreset("rc15");
    auto field = config::loadField("spl2015");
    const EventDecision live = simulateEvent(e, *params, *field);
    EXPECT_EQ(live.sampleCount(), d.sampleCount());
    EXPECT_EQ(live.chosen, d.chosen);
  }
}

// Issue 8, "whistles as ticks": each lane has one tick per whistle its robot heard (its log's
// WhistlePercepts, on the lane's clock); once synced, the ruler has one per whistle of the video's
// audio, where truth.json puts it.
TEST_F(WindowTest, TimelineHasATickPerWhistle) {
  const auto ticksOf = [this](int lane) {
    std::vector<double> t;
    for (const auto& k : w().timeline()->whistleTicks())
      if (k.lane == lane) t.push_back(k.videoS);
    return t;
  };
  const auto& logs = w().session().logs();
  std::size_t heard = 0;
  for (int li = 0; li < static_cast<int>(logs.size()); ++li) {
    auto moments = pipeline::readLogMoments(logs[li].log.path);
    ASSERT_TRUE(moments.ok()) << moments.error();
    std::vector<double> want;
    for (const auto& m : *moments)
      if (m.kind == "whistle") want.push_back(logs[li].clock.toVideo(m.time * 1000.0));
    const auto got = ticksOf(li);
    ASSERT_EQ(got.size(), want.size()) << logs[li].log.path;
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-6);
    heard += want.size();
  }
  EXPECT_GT(heard, 0u) << "no robot of the demo heard a whistle";
  EXPECT_TRUE(ticksOf(-1).empty()) << "nothing is synced yet";

  {
    auto db = readBack();  // as `replay sync` does it, from its own connection
    auto synced = pipeline::syncGames(db, {});
    ASSERT_TRUE(synced.ok()) << synced.error();
  }
  ASSERT_TRUE(w().session().reloadSync().ok());
  QFile file(
      QString::fromStdString((demoGameFolder() / "RC15-demo-half1" / "truth.json").string()));
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QJsonArray truth = QJsonDocument::fromJson(file.readAll())["whistles_video_s"].toArray();
  ASSERT_FALSE(truth.isEmpty());
  const auto video = ticksOf(-1);
  ASSERT_EQ(video.size(), static_cast<std::size_t>(truth.size()));
  for (std::size_t i = 0; i < video.size(); ++i)
    EXPECT_NEAR(video[i], truth[static_cast<int>(i)].toDouble(), 0.05);
  // On the synced clocks every heard whistle sits just after a true one.
  for (int li = 0; li < static_cast<int>(logs.size()); ++li)
    for (double t : ticksOf(li)) {
      double nearest = 1e9;
      for (const auto& x : truth) nearest = std::min(nearest, std::abs(t - x.toDouble()));
      EXPECT_LT(nearest, 0.3) << logs[li].log.path << " at " << t;
    }
}

// The robots other than the current event's whose log covers video time t.
int otherRobotsCovering(Workspace& w, double t) {
  const auto& logs = w.session().logs();
  const int current = w.session().events()[w.events().current()].log;
  int n = 0;
  for (int li = 0; li < static_cast<int>(logs.size()); ++li) {
    if (li == current || !logs[li].track) continue;
    const auto& samples = logs[li].track->samples;
    const auto ms = static_cast<std::int64_t>(w.session().logTime(li, t));
    n += !samples.empty() && ms >= samples.front().timeMs && ms <= samples.back().timeMs;
  }
  return n;
}

// Issue 8: "other robots' beliefs optionally" — View ▸ Other robots' beliefs draws every other
// robot whose log covers the cursor's moment at its believed pose, with its believed ball.
TEST_F(WindowTest, OtherRobotsBeliefsFollowTheViewToggle) {
  FieldView* field = w().fieldView();
  EXPECT_EQ(field->itemCount(FieldView::kOtherRobotTag), 0) << "off by default";
  EXPECT_EQ(field->itemCount(FieldView::kOtherBallTag), 0);
  QAction* toggle = menuAction(*window_, "Other robots' beliefs");
  ASSERT_NE(toggle, nullptr);
  ASSERT_FALSE(toggle->isChecked());
  toggle->trigger();
  const auto check = [&](double t) {
    const auto& logs = w().session().logs();
    const int current = w().session().events()[w().events().current()].log;
    int robots = 0, balls = 0;
    std::map<int, QPointF> robotAt, ballAt;
    for (int li = 0; li < static_cast<int>(logs.size()); ++li) {
      if (li == current) continue;
      const auto& samples = logs[li].track->samples;
      const auto ms = static_cast<std::int64_t>(w().session().logTime(li, t));
      if (ms < samples.front().timeMs || ms > samples.back().timeMs) continue;
      const TrackSample* s = logs[li].track->at(ms);
      ++robots;
      robotAt[logs[li].log.playerNumber] =
          QPointF(s->robot.translation.x() * 100.0, -s->robot.translation.y() * 100.0);
      if (s->ballKnown) {
        ++balls;
        ballAt[logs[li].log.playerNumber] = QPointF(s->ball.x() * 100.0, -s->ball.y() * 100.0);
      }
    }
    EXPECT_GT(robots, 0) << "at " << t;
    EXPECT_EQ(robots, otherRobotsCovering(w(), t));
    EXPECT_EQ(field->itemCount(FieldView::kOtherRobotTag), robots) << "at " << t;
    EXPECT_EQ(field->itemCount(FieldView::kOtherBallTag), balls) << "at " << t;
    for (const auto* item : field->scene()->items()) {
      const int tag = item->data(0).toInt();
      if (tag != FieldView::kOtherRobotTag && tag != FieldView::kOtherBallTag) continue;
      const auto& where = tag == FieldView::kOtherRobotTag ? robotAt : ballAt;
      const auto it = where.find(item->data(1).toInt());
      ASSERT_NE(it, where.end()) << "player " << item->data(1).toInt();
      EXPECT_NEAR(item->pos().x(), it->second.x(), 1e-6);
      EXPECT_NEAR(item->pos().y(), it->second.y(), 1e-6);
    }
  };
  check(w().cursor().time());
  w().cursor().setTime(w().cursor().time() + 5.0);
  check(w().cursor().time());
  toggle->trigger();
  EXPECT_EQ(field->itemCount(FieldView::kOtherRobotTag), 0);
  EXPECT_EQ(field->itemCount(FieldView::kOtherBallTag), 0);

  // Kept in QSettings: a window opened with it on draws them once the log tracks are in, before
  // anything moves the cursor.
  QSettings().setValue("view/otherRobots", true);
  WindowOptions o;
  o.annotator = "tester";
  MainWindow again(o);
  ASSERT_TRUE(again.openDatabase(QString::fromStdString(freshDemoCopy("other-robots-again"))));
  ASSERT_TRUE(waitFor([&again] { return again.workspace()->session().hasTracks(); }));
  EXPECT_TRUE(menuAction(again, "Other robots' beliefs")->isChecked());
  const double t = again.workspace()->cursor().time();
  const int covering = otherRobotsCovering(*again.workspace(), t);
  EXPECT_GT(covering, 0);
  EXPECT_EQ(again.workspace()->fieldView()->itemCount(FieldView::kOtherRobotTag), covering);
  QSettings().setValue("view/otherRobots", false);
}

TEST_F(WindowTest, ManualSyncPointIsStoredAndMovesTheEvents) {
  const double before = w().session().eventVideoBegin(0);
  const int log = w().session().events()[0].log;
  auto* sync = w().syncPanel();
  sync->selectLog(log);
  EXPECT_FALSE(sync->storeManualSync());  // no points yet
  // The robot's first READY is seen 0.5 s into the video (the READY rule said 0 s).
  const double readyS =
      static_cast<double>(*w().session().logs()[log].track->firstReadyMs) / 1000.0;
  w().cursor().setTime(0.5);
  sync->markPoint(readyS);
  ASSERT_EQ(sync->pointCount(), 1);
  ASSERT_TRUE(sync->storeManualSync());
  auto db = readBack();
  auto stored = db.latestSync(w().session().logs()[log].log.id);
  ASSERT_TRUE(stored.ok() && stored->has_value());
  EXPECT_EQ((*stored)->method, "manual");
  EXPECT_TRUE(w().session().logs()[log].clock.synced);
  // One point fixes the offset only.
  EXPECT_NEAR((*stored)->drift, 0.0, 1e-12);
  EXPECT_NEAR((*stored)->offsetMs, 500.0 - readyS * 1000.0, 1e-6);
  EXPECT_NEAR(w().session().eventVideoBegin(0), before + 0.5, 1e-6);
  // The view follows: the cursor is back on the (moved) event's first frame.
  EXPECT_NEAR(w().cursor().time(), before + 0.5, 1e-6);
}

}  // namespace
}  // namespace kicklab::app::test
