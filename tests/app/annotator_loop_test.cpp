// The annotator's orientation in the app (issue 24), offscreen: the kick work list (turns only on
// request, previous unlabeled), the progress count and the annotator's name on screen, messages
// that belong to an event cleared when it changes, the position per game remembered, F1's keys,
// `--event N`, and the video and field zoom. The real binary under real keys: laptop_test.cpp.
#include <QCheckBox>
#include <QComboBox>
#include <QCommandLineParser>
#include <QGraphicsView>
#include <QLabel>
#include <QMessageBox>
#include <QProcess>
#include <QWheelEvent>

#include "app_fixture.h"
#include "event_list_model.h"
#include "field_view.h"
#include "label_panel.h"
#include "start_command_line.h"
#include "video_view.h"

namespace kicklab::app::test {
namespace {

class AnnotatorLoopTest : public WindowTest {
 protected:
  int turns() {
    int n = 0;
    for (const auto& e : w().session().events()) n += e.event.action == "turn";
    return n;
  }
};

TEST_F(AnnotatorLoopTest, TheWorkListHasKicksOnlyUntilTurnsAreAskedFor) {
  const int all = static_cast<int>(w().session().events().size());
  EXPECT_EQ(w().events().rowCount(), all - turns());
  for (int r = 0; r < w().events().rowCount(); ++r)
    EXPECT_NE(w().session().events()[w().events().eventAt(r)].event.action, "turn");
  EventFilter f = w().events().filter();
  f.turns = true;
  w().events().setFilter(f);
  EXPECT_EQ(w().events().rowCount(), all);
  f.turns = false;
  f.action = "turn";
  w().events().setFilter(f);
  EXPECT_EQ(w().events().rowCount(), turns()) << "the action filter 'turn' shows the turns";
}

TEST_F(AnnotatorLoopTest, PreviousUnlabeledGoesBackAndWraps) {
  ASSERT_GE(w().events().rowCount(), 3);
  const int first = w().events().eventAt(0), second = w().events().eventAt(1);
  w().events().setCurrent(second);
  key(Qt::Key_U, Qt::ShiftModifier);
  EXPECT_EQ(w().events().current(), first);
  key(Qt::Key_U, Qt::ShiftModifier);
  EXPECT_EQ(w().events().current(), w().events().eventAt(w().events().rowCount() - 1))
      << "wraps to the last row";
}

TEST_F(AnnotatorLoopTest, TheProgressCountsKicksLabeledByThisAnnotator) {
  const int kicks = w().events().rowCount();
  EXPECT_TRUE(w().labelPanel()->progressText().contains(
      QStringLiteral("0 of %1 kicks labeled by you").arg(kicks)))
      << w().labelPanel()->progressText().toStdString();
  EXPECT_TRUE(w().labelPanel()->progressText().contains("tester"));
  key(Qt::Key_Return);
  EXPECT_TRUE(w().labelPanel()->progressText().contains(
      QStringLiteral("1 of %1 kicks labeled by you").arg(kicks)))
      << w().labelPanel()->progressText().toStdString();
}

TEST_F(AnnotatorLoopTest, AMessageAboutAnEventIsClearedOnTheNext) {
  key(Qt::Key_Q);
  EXPECT_TRUE(w().labelPanel()->savedText().contains("saved: badView on"))
      << w().labelPanel()->savedText().toStdString();
  key(Qt::Key_Down);
  EXPECT_FALSE(w().labelPanel()->savedText().contains("badView"))
      << "the message of the last event stayed: " << w().labelPanel()->savedText().toStdString();
}

TEST_F(AnnotatorLoopTest, ComingBackToAGameStartsWhereTheAnnotatorLeftIt) {
  ASSERT_GE(w().events().rowCount(), 3);
  const int third = w().events().eventAt(2);
  w().events().setCurrent(third);
  window_->close();
  window_.reset();
  WindowOptions o;
  o.annotator = "tester";
  window_ = std::make_unique<MainWindow>(o);
  window_->show();
  ASSERT_TRUE(window_->openDatabase(QString::fromStdString(dbPath_)));
  EXPECT_EQ(w().events().current(), third);
}

TEST_F(AnnotatorLoopTest, F1ListsEveryShortcut) {
  const QString keys = window_->keysText();
  for (const char* what :
       {"Store what is shown and go on", "Toggle badView", "Next event", "Previous unlabeled event",
        "Zoom in (video)", "Help ▸ Keys…", "Undo", "Play/pause"})
    EXPECT_TRUE(keys.contains(QString::fromUtf8(what)))
        << what << " missing in " << keys.toStdString();
  EXPECT_TRUE(keys.contains("Shift+U"));
  window_->showKeys();
  QMessageBox* box = nullptr;
  ASSERT_TRUE(waitFor(
      [&] { return (box = window_->findChild<QMessageBox*>()) != nullptr && box->isVisible(); }));
  EXPECT_EQ(box->windowTitle(), "Keys");
  box->close();
}

TEST_F(AnnotatorLoopTest, WheelAndKeysZoomTheVideoAroundThePointer) {
  FrameWidget* frame = w().videoView()->frameWidget();
  ASSERT_FALSE(frame->image().isNull());
  // Near the middle, zoomed far enough that the frame covers the widget both ways: no edge
  // stops the zoom from keeping the point under the pointer.
  const QPointF at(frame->width() * 0.45, frame->height() * 0.52);
  const QRectF before = frame->target();
  const QPointF imagePoint = (at - before.topLeft()) / (before.width() / frame->image().width());
  QWheelEvent wheel(at, frame->mapToGlobal(at.toPoint()), QPoint(), QPoint(0, 120 * 8),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(frame, &wheel);
  EXPECT_NEAR(frame->zoom(), std::pow(1.25, 8), 1e-9);
  const QRectF after = frame->target();
  const double scale = after.width() / frame->image().width();
  const QPointF still = after.topLeft() + imagePoint * scale;
  // The frame's point under the pointer stays there unless the frame's edge stops it.
  EXPECT_NEAR(still.x(), at.x(), 1.0);
  EXPECT_NEAR(still.y(), at.y(), 1.0);
  key(Qt::Key_0);
  EXPECT_EQ(frame->zoom(), 1.0);
  key(Qt::Key_Plus);
  key(Qt::Key_Plus);
  key(Qt::Key_Plus);
  key(Qt::Key_Plus);
  EXPECT_GT(frame->zoom(), 2.0) << "four + keys: at 2× and more the robots are clearly visible";
  key(Qt::Key_Minus);
  EXPECT_NEAR(frame->zoom(), std::pow(1.25, 4) * 0.8, 1e-9);
  for (int i = 0; i < 20; ++i) key(Qt::Key_Plus);
  EXPECT_EQ(frame->zoom(), FrameWidget::kMaxZoom);
}

TEST_F(AnnotatorLoopTest, TheWheelZoomsTheFieldView) {
  FieldView* field = w().fieldView();
  auto* view = field->findChild<QGraphicsView*>();
  ASSERT_NE(view, nullptr);
  const QPoint at = view->viewport()->rect().center() + QPoint(30, 10);
  QWheelEvent wheel(at, view->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view->viewport(), &wheel);
  EXPECT_NEAR(field->zoom(), 1.5625, 1e-9);
  field->zoomFit();
  EXPECT_EQ(field->zoom(), 1.0);
}

TEST(AnnotatorName, ADefaultNameIsSaidOnScreen) {
  const std::string db = freshDemoCopy("annotator-default");
  const QString user = qEnvironmentVariable("USER");
  qunsetenv("USER");
  {
    MainWindow win(WindowOptions{});
    win.show();
    ASSERT_TRUE(win.openDatabase(QString::fromStdString(db)));
    EXPECT_EQ(win.annotator(), "annotator");
    EXPECT_TRUE(win.workspace()->labelPanel()->progressText().contains("$USER is not set"))
        << win.workspace()->labelPanel()->progressText().toStdString();
  }
  if (!user.isNull()) qputenv("USER", user.toUtf8());
}

TEST(StartEvent, EventNOpensEventNAndANonsensicalNumberIsRefused) {
  const std::string db = freshDemoCopy("start-event");
  for (const auto& [n, want] : std::vector<std::pair<QString, int>>{{"3", 2}, {"999", -1}}) {
    QCommandLineParser cli;
    const StartCommandLine start(cli);
    cli.process(
        QStringList{"kicklab", QString::fromStdString(db), "--annotator", "tester", "--event", n});
    MainWindow win(start.windowOptions());
    win.show();
    ASSERT_TRUE(openStartDatabase(win, start));
    if (want >= 0) {
      EXPECT_EQ(win.workspace()->events().current(), want) << "--event " << n.toStdString();
    } else {
      EXPECT_TRUE(win.lastError().contains("--event 999: the game has"))
          << win.lastError().toStdString();
    }
  }
  for (const char* bad : {"0", "-3", "x"}) {
    QProcess p;
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    p.setProcessEnvironment(env);
    p.start(KICKLAB_APP_EXE, {"--event", bad});
    ASSERT_TRUE(p.waitForFinished(30000));
    EXPECT_EQ(p.exitCode(), 2) << bad;
    // The line (a sanitizer build may add its summary after it).
    const QString err = QString::fromUtf8(p.readAllStandardError());
    EXPECT_TRUE(err.contains(
        QStringLiteral("kicklab: --event %1: expected an event number, 1 or more\n").arg(bad)))
        << err.toStdString();
  }
}

}  // namespace
}  // namespace kicklab::app::test
