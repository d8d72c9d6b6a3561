// Every shortcut of README's table on the real kicklab binary with real X input, from every state
// a user reaches: right after start, after a click on any widget of the window, after event
// changes, after a dialog closes, during and after playback, in the sync panel (issue 13: the
// speed spin box took the keyboard focus on activation and swallowed the letters and Ctrl+Z,
// while the tests sent their key events to the window object, past the focus widget).
#include <QRegularExpression>
#include <algorithm>

#include "real_input_fixture.h"
#include "suggestion_fixture.h"
#include "x_input.h"

namespace kicklab::app::test {
namespace {

// Label keys toggled so far on one event.
std::set<std::string> on(const StoredLabels& l, std::int64_t id) {
  auto it = l.find(id);
  return it == l.end() ? std::set<std::string>{} : it->second;
}

TEST_F(RealInput, TheWindowHasTheFocusAndNoWidgetTakesTheKeysAtStart) {
  EXPECT_EQ(xdotool({"getwindowfocus"}), window_);
  expectHotkeysOwnTheKeyboard("start");
}

TEST_F(RealInput, EveryLabelHotkeyUndoAndRedoAreStoredAtOnce) {
  const std::int64_t id = currentEventId();
  std::set<std::string> want;
  for (const auto& [k, label] : layout().hotkeys) {
    key(k);
    want.insert(label);
    EXPECT_TRUE(waitLabels([&](const StoredLabels& l) { return on(l, id) == want; }))
        << k.toStdString() << " did not set " << label;
  }
  ASSERT_GE(want.size(), 15u);
  const std::string lastLabel = layout().hotkeys.back().second;
  const std::string lastButOne = layout().hotkeys[layout().hotkeys.size() - 2].second;
  key("ctrl+z");
  want.erase(lastLabel);
  EXPECT_TRUE(waitLabels([&](const StoredLabels& l) { return on(l, id) == want; }));
  key("ctrl+z");
  want.erase(lastButOne);
  EXPECT_TRUE(waitLabels([&](const StoredLabels& l) { return on(l, id) == want; }));
  key("ctrl+shift+z");
  want.insert(lastButOne);
  EXPECT_TRUE(waitLabels([&](const StoredLabels& l) { return on(l, id) == want; }))
      << "Ctrl+Shift+Z did not redo";
  key("ctrl+y");
  want.insert(lastLabel);
  EXPECT_TRUE(waitLabels([&](const StoredLabels& l) { return on(l, id) == want; }))
      << "Ctrl+Y did not redo";
  // Pressing the same letter again clears the label.
  key(layout().hotkeys.front().first);
  want.erase(layout().hotkeys.front().second);
  EXPECT_TRUE(waitLabels([&](const StoredLabels& l) { return on(l, id) == want; }));
}

TEST_F(RealInput, NavigationKeysMoveBetweenEvents) {
  const auto goes = [this](const QString& k, int event) {
    key(k);
    EXPECT_TRUE(waitTitle([event](const TitleState& t) { return t.event == event; }))
        << k.toStdString() << ": expected event " << event << ", " << last_.text.toStdString();
  };
  ASSERT_EQ(title().event, 1);
  goes("Down", 2);
  goes("n", 3);
  goes("Up", 2);
  goes("p", 1);
  // U and Page Down: the next event this annotator has not labeled.
  key("w");
  const std::int64_t first = currentEventId();
  ASSERT_TRUE(waitLabels([&](const StoredLabels& l) { return on(l, first).count("nokick"); }));
  goes("u", 2);
  key("w");
  const std::int64_t second = currentEventId();
  ASSERT_TRUE(waitLabels([&](const StoredLabels& l) { return on(l, second).count("nokick"); }));
  goes("Up", 1);
  goes("Next", 3);  // Page Down skips the labeled event 2
  goes("Up", 2);
  goes("u", 3);
}

TEST_F(RealInput, FrameStepsSecondStepsAndHome) {
  const qint64 start = title().frame;
  ASSERT_GE(start, 0);
  const auto frameIs = [this](const QString& k, qint64 frame, qint64 tolerance = 0) {
    key(k);
    EXPECT_TRUE(waitTitle([&](const TitleState& t) {
      return t.frame >= frame - tolerance && t.frame <= frame + tolerance;
    })) << k.toStdString()
        << ": expected frame " << frame << ", " << last_.text.toStdString();
  };
  frameIs("Right", start + 1);
  frameIs("Right", start + 2);
  frameIs("Left", start + 1);
  frameIs("shift+Right", start + 31, 1);  // 1 s of the 30 fps demo video
  frameIs("shift+Left", start + 1, 1);
  frameIs("Home", start);
}

TEST_F(RealInput, SpeedLoopAndPlayPause) {
  ASSERT_DOUBLE_EQ(title().speed, 1.0);
  const auto speedIs = [this](const QString& k, double speed) {
    key(k);
    EXPECT_TRUE(waitTitle([speed](const TitleState& t) { return t.speed == speed; }))
        << k.toStdString() << ": expected " << speed << "×, " << last_.text.toStdString();
  };
  for (double s : {1.5, 2.0, 3.0, 4.0, 4.0}) speedIs("bracketright", s);
  for (double s : {3.0, 2.0, 1.5, 1.0, 0.5, 0.25, 0.1, 0.1}) speedIs("bracketleft", s);
  for (double s : {0.25, 0.5, 1.0}) speedIs("bracketright", s);

  ASSERT_TRUE(title().loop);
  key("l");
  EXPECT_TRUE(waitTitle([](const TitleState& t) { return !t.loop; }));
  key("l");
  EXPECT_TRUE(waitTitle([](const TitleState& t) { return t.loop; }));

  const qint64 frame = title().frame;
  key("space");
  EXPECT_TRUE(waitTitle([frame](const TitleState& t) { return t.playing && t.frame > frame + 5; }))
      << "Space did not play: " << last_.text.toStdString();
  expectHotkeysOwnTheKeyboard("Space (playing)");
  key("space");
  EXPECT_TRUE(waitTitle([](const TitleState& t) { return !t.playing; }));
  const qint64 stopped = title().frame;
  QTest::qWait(300);
  EXPECT_EQ(title().frame, stopped) << "still playing after the second Space";
  expectHotkeysOwnTheKeyboard("playback");
}

TEST_F(RealInput, CommentEditTakesTheKeysAndReturnOrEscapeGiveThemBack) {
  const std::int64_t id = currentEventId();
  const StoredLabels before = labels();
  key("ctrl+Return");
  QTest::qWait(100);
  type("late kick");  // a, e, c: label letters while the comment is not being edited
  key("Return");
  EXPECT_TRUE(waitComment(id, "late kick")) << comment(id);
  EXPECT_EQ(labels(), before) << "letters typed into the comment toggled labels";
  expectHotkeysOwnTheKeyboard("Return in the comment");

  key("ctrl+Return");
  QTest::qWait(100);
  type(" 2");
  key("Escape");
  EXPECT_TRUE(waitComment(id, "late kick 2")) << comment(id);
  expectHotkeysOwnTheKeyboard("Escape in the comment");

  // A click into the comment edits it; a click anywhere else gives the keys back.
  click(layout().comment);
  QTest::qWait(100);
  type(" q");
  click(layout().video);
  EXPECT_TRUE(waitComment(id, "late kick 2 q")) << comment(id);
  expectHotkeysOwnTheKeyboard("a click into the comment, then on the video");

  // Ctrl+Z while not editing undoes the comment too; one event's comment edits in a row merge
  // into one undo step (the label toggles in between were undone).
  const StoredLabels now = labels();
  key("ctrl+z");
  EXPECT_TRUE(waitComment(id, "")) << comment(id);
  EXPECT_EQ(labels(), now);
}

TEST_F(RealInput, TabGivesNoWidgetTheKeys) {
  key("Tab");
  key("Tab");
  key("shift+Tab");
  expectHotkeysOwnTheKeyboard("Tab");
}

TEST_F(RealInput, AClickOnAnyWidgetLeavesTheKeysToTheHotkeys) {
  ASSERT_GT(layout().widgets.size(), 20u);
  for (const ClickTarget& t : layout().widgets) {
    click(t.pos);
    if (t.popup) {
      QTest::qWait(200);
      key("Escape");
    }
    expectHotkeysOwnTheKeyboard("a click on " + t.name.toStdString(), t.label);
    if (HasFatalFailure()) return;
  }
}

TEST_F(RealInput, TheSyncPanelLeavesTheKeysToTheHotkeys) {
  ASSERT_GE(layout().syncWidgets.size(), 4u);
  click(layout().syncTab);
  expectHotkeysOwnTheKeyboard("a click on the Sync tab");
  for (const ClickTarget& t : layout().syncWidgets) {
    click(t.pos);
    if (t.popup) {
      QTest::qWait(200);
      key("Escape");
    }
    expectHotkeysOwnTheKeyboard("a click in the sync panel on " + t.name.toStdString(), t.label);
    if (HasFatalFailure()) return;
  }
  click(layout().fieldTab);
  expectHotkeysOwnTheKeyboard("a click on the Field tab");
}

TEST_F(RealInput, EventChangesLeaveTheKeysToTheHotkeys) {
  ASSERT_GE(layout().timelineEventIndex, 0);
  click(layout().timelineEvent);
  const int event = layout().timelineEventIndex + 1;
  EXPECT_TRUE(waitTitle([event](const TitleState& t) { return t.event == event; }))
      << "a click on the timeline's event " << event << ": " << last_.text.toStdString();
  expectHotkeysOwnTheKeyboard("a click on an event of the timeline");
  key("Down");
  EXPECT_TRUE(waitTitle([event](const TitleState& t) { return t.event == event + 1; }));
  expectHotkeysOwnTheKeyboard("Down");
  key("u");
  EXPECT_TRUE(waitTitle([event](const TitleState& t) { return t.event != event + 1; }));
  expectHotkeysOwnTheKeyboard("U");
}

TEST_F(RealInput, TimelineWheelZoomsShiftWheelAndRightDragScroll) {
  const QRect r = layout().timeline;
  ASSERT_FALSE(r.isEmpty());
  const int event = title().event;
  const QString x = QString::number(r.center().x()), y = QString::number(r.center().y());
  xdotool({"mousemove", "--window", window_, "--sync", x, y});
  QTest::qWait(200);
  const auto changes = [this, &r](const QImage& before) {
    QElapsedTimer t;
    t.start();
    while (grab(r) == before && t.elapsed() < 5000) QTest::qWait(20);
    return grab(r) != before;
  };
  const QImage start = grab(r);
  ASSERT_FALSE(start.isNull());
  QTest::qWait(300);
  ASSERT_EQ(grab(r), start) << "the timeline changes by itself: nothing to compare with";
  xdotool({"click", "4"});  // wheel up: zoom in around the pointer
  EXPECT_TRUE(changes(start)) << "the wheel did not zoom the timeline";
  const QImage zoomed = grab(r);
  xdotool({"keydown", "shift", "click", "5", "keyup", "shift"});
  EXPECT_TRUE(changes(zoomed)) << "Shift+wheel did not scroll the timeline";
  const QImage scrolled = grab(r);
  xdotool({"mousedown", "3", "mousemove_relative", "--sync", "150", "0", "mouseup", "3"});
  EXPECT_TRUE(changes(scrolled)) << "a right-drag did not scroll the timeline";
  EXPECT_EQ(title().event, event) << "the wheel or a drag changed the event";
  expectHotkeysOwnTheKeyboard("the timeline's wheel and right-drag");
}

TEST_F(RealInput, DialogsLeaveTheKeysToTheHotkeysWhenTheyClose) {
  // Ctrl+O: the open dialog; Escape closes it.
  key("ctrl+o");
  QString dialog;
  ASSERT_TRUE(waitTitle([&](const TitleState&) {
    return !(dialog = findWindow("Open KickLab database")).isEmpty();
  })) << "Ctrl+O opened no dialog";
  focus(dialog);  // as a window manager focuses a new dialog
  key("Escape");
  ASSERT_TRUE(waitTitle([&](const TitleState&) {
    return findWindow("Open KickLab database").isEmpty();
  })) << "Escape did not close the open dialog";
  // There is no window manager to give the main window the input focus back: do what it does.
  focus(window_);
  expectHotkeysOwnTheKeyboard("the open dialog (Ctrl+O, Escape)");

  // Settings ▸ Annotator name, from the menu bar with the mouse; labels go to the new name.
  click(layout().settingsMenu);
  QTest::qWait(300);
  key("Down Return");
  ASSERT_TRUE(waitTitle([&](const TitleState&) {
    return !(dialog = findWindow("^Annotator$")).isEmpty();
  })) << "the menu opened no annotator dialog";
  focus(dialog);
  key("ctrl+a");
  type("second");
  key("Return");
  ASSERT_TRUE(waitTitle([&](const TitleState&) { return findWindow("^Annotator$").isEmpty(); }));
  focus(window_);
  expectHotkeysOwnTheKeyboard("the annotator dialog", {}, "second");
}

// Issue 16: Return accepts the event's stored suggestions (one undo step), and still stores the
// comment while it is being edited.
class RealInputWithSuggestions : public RealInput {
 protected:
  void prepareDatabase(const std::string& path) override { stored_ = storeSuggestions(path); }
  /// Down until the title shows event `id`.
  void goTo(std::int64_t id) {
    const auto& ids = layout().eventIds;
    const int want = static_cast<int>(std::find(ids.begin(), ids.end(), id) - ids.begin()) + 1;
    ASSERT_LE(want, static_cast<int>(ids.size())) << "event " << id << " not in the layout";
    for (int from = title().event; from != want; from = last_.event) {
      key(from < want ? "Down" : "Up");
      ASSERT_TRUE(waitTitle([from](const TitleState& t) { return t.event != from; }))
          << "stuck at event " << from << ": " << last_.text.toStdString();
    }
  }
  StoredSuggestions stored_;
};

TEST_F(RealInputWithSuggestions, ReturnStoresWhatIsShownAndUndoGoesBackToTheEvent) {
  ASSERT_GT(stored_.certain, 0);
  goTo(stored_.certain);
  const int at = title().event;
  key("Return");
  const std::set<std::string> accepted{"moved", "balldirection"};
  EXPECT_TRUE(waitLabels([&](const StoredLabels& l) { return on(l, stored_.certain) == accepted; }))
      << "Return did not store the suggestions of event " << stored_.certain;
  EXPECT_TRUE(waitTitle([at](const TitleState& t) { return t.event > at; }))
      << "Return did not move on: " << last_.text.toStdString();
  key("ctrl+z");
  EXPECT_TRUE(waitLabels([&](const StoredLabels& l) { return on(l, stored_.certain).empty(); }))
      << "one Ctrl+Z did not undo the stored suggestions";
  EXPECT_TRUE(waitTitle([at](const TitleState& t) { return t.event == at; }))
      << "undo did not show the event it changed: " << last_.text.toStdString();

  // Labels toggled before Return keep their state (issue 24); the rest is taken as suggested.
  goTo(stored_.uncertain);
  const int uncertainAt = title().event;
  key("z q");  // oppgoal (suggested unknown) on, badView (suggested no) on
  const std::set<std::string> shown{"oppgoal", "badView", "fall"};
  ASSERT_TRUE(waitLabels([&](const StoredLabels& l) { return on(l, stored_.uncertain) == shown; }));
  key("KP_Enter");
  EXPECT_TRUE(waitTitle([uncertainAt](const TitleState& t) { return t.event > uncertainAt; }))
      << "the keypad's Enter did not move on: " << last_.text.toStdString();
  EXPECT_EQ(on(labels(), stored_.uncertain), shown) << "the keypad's Enter changed the labels";
  expectHotkeysOwnTheKeyboard("storing what is shown");
}

TEST_F(RealInputWithSuggestions, ReturnInTheCommentStoresItAndConfirmsNothing) {
  goTo(stored_.certain);
  const int at = title().event;
  key("ctrl+Return");
  QTest::qWait(100);
  type("look again");
  key("Return");
  EXPECT_TRUE(waitComment(stored_.certain, "look again")) << comment(stored_.certain);
  QTest::qWait(200);
  const std::set<std::string> shown{"moved", "balldirection"};
  EXPECT_EQ(on(labels(), stored_.certain), shown) << "the comment is stored with what is shown";
  EXPECT_EQ(title().event, at) << "Return in the comment moved on";
  key("Return");
  EXPECT_TRUE(waitTitle([at](const TitleState& t) { return t.event > at; }))
      << "Return after the comment edit did not move on";
  EXPECT_EQ(on(labels(), stored_.certain), shown);
  EXPECT_EQ(comment(stored_.certain), "look again");
}

TEST_F(RealInput, CtrlQQuits) {
  key("ctrl+q");
  EXPECT_TRUE(app_.waitForFinished(20000)) << "Ctrl+Q did not quit";
  EXPECT_EQ(app_.exitStatus(), QProcess::NormalExit);
}

}  // namespace
}  // namespace kicklab::app::test
