#pragma once
// The real kicklab binary driven by real X input (issue 13): a kicklab process on a fresh copy of
// the demo database, on the tests' Xvfb, its window given the X input focus as a window manager
// gives it (there is none: XSetInputFocus through `xdotool windowfocus`, checked with
// `xdotool getwindowfocus`), keys and clicks sent with xdotool (XTEST), and the effects read
// back as a user or another process sees them: the database (labels, comments, undo) and the
// window title (event, frame, play state, speed, loop).
//
// Where to click comes from a reference MainWindow the tests build once on the same X screen
// (same code, fonts and default window size as a first start of kicklab), so every widget of the
// window can be clicked without a test hook in the binary.

#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QImage>
#include <QPoint>
#include <QProcess>
#include <QRect>
#include <QSize>
#include <QString>
#include <QTemporaryDir>
#include <QTest>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace kicklab::app::test {

/// A widget of the window to click, found on the reference window.
struct ClickTarget {
  QString name;        ///< class, text and place: says which widget a failure is about
  QPoint pos;          ///< window coordinates
  bool popup = false;  ///< the click opens a popup (combo box), which Escape closes
  std::string label;   ///< a label check box: its label key (the click toggles it)
};

/// What the tests know of the window before they start kicklab.
struct ReferenceLayout {
  QSize window;                                          ///< default size of a first start
  std::vector<std::int64_t> eventIds;                    ///< session order: "event N" is N-1
  std::vector<std::pair<QString, std::string>> hotkeys;  ///< xdotool key name, label key
  std::vector<ClickTarget> widgets;      ///< every clickable widget, Field dock raised
  std::vector<ClickTarget> syncWidgets;  ///< the sync panel's, Sync dock raised
  QPoint syncTab, fieldTab, comment, video, settingsMenu;
  QRect timeline;               ///< the timeline view
  QPoint timelineEvent;         ///< on an event block of the timeline right after start
  int timelineEventIndex = -1;  ///< that event (session index)
};

/// Built once per test binary (a reference window on a copy of the demo database).
const ReferenceLayout& referenceLayout();

/// The state the window title shows ("… — event 3/11 · frame 412 · paused · 1× · loop on").
struct TitleState {
  bool parsed = false;
  int event = -1;  ///< 1-based, as shown
  int events = 0;
  qint64 frame = -1;
  bool playing = false;
  double speed = 0.0;
  bool loop = false;
  QString text;
};

/// label keys per event id, for one annotator (events without labels left out).
using StoredLabels = std::map<std::int64_t, std::set<std::string>>;

class RealInput : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  const ReferenceLayout& layout() const { return referenceLayout(); }
  /// Called on the fresh copy of the demo database before kicklab starts on it.
  virtual void prepareDatabase(const std::string& /*path*/) {}

  // Input, as a user gives it.
  /// `xdotool key KEYS…` (space separated key names: "q", "ctrl+z", "bracketright").
  void key(const QString& keys);
  /// Types text into whatever has the keyboard.
  void type(const QString& text);
  /// Moves the pointer to `pos` (window coordinates) and presses and releases `button`.
  void click(QPoint pos, int button = 1);
  /// Gives `window` the X input focus as a window manager does and waits until it has it.
  void focus(const QString& window);

  // State, as a user sees it.
  TitleState title();
  /// Waits (up to `ms`) until `done(title())`; the last title read is in `last`.
  template <typename F>
  bool waitTitle(F done, int ms = 10000);
  StoredLabels labels(const std::string& annotator = "tester");
  template <typename F>
  bool waitLabels(F done, const std::string& annotator = "tester", int ms = 10000);
  std::string comment(std::int64_t eventId, const std::string& annotator = "tester");
  bool waitComment(std::int64_t eventId, const std::string& text, int ms = 10000);
  /// The pixels of `rect` (window coordinates) of the kicklab window, as on the X screen.
  QImage grab(const QRect& rect);
  /// The event id the title shows as current.
  std::int64_t currentEventId();
  /// A visible window of the kicklab process whose name matches `nameRegex`, "" when none.
  QString findWindow(const QString& nameRegex);

  // Checks.
  /// After whatever the user just did: the hotkeys own the keyboard. Speed (] or [), loop (L
  /// twice), two labels and two undos (stored and undone in the database), play/pause (Space
  /// twice). `avoidLabel`: a label the previous step toggled (not used, so undo stays simple);
  /// `after` names that step in failures.
  void expectHotkeysOwnTheKeyboard(const std::string& after, const std::string& avoidLabel = {},
                                   const std::string& annotator = "tester");

  std::string db_;
  std::unique_ptr<QTemporaryDir> config_;
  QProcess app_;
  QString window_;
  TitleState last_;
};

template <typename F>
bool RealInput::waitTitle(F done, int ms) {
  QElapsedTimer t;
  t.start();
  for (;;) {
    last_ = title();
    if (last_.parsed && done(last_)) return true;
    if (t.elapsed() > ms) return false;
    QTest::qWait(15);
  }
}

template <typename F>
bool RealInput::waitLabels(F done, const std::string& annotator, int ms) {
  QElapsedTimer t;
  t.start();
  for (;;) {
    if (done(labels(annotator))) return true;
    if (t.elapsed() > ms) return false;
    QTest::qWait(15);
  }
}

}  // namespace kicklab::app::test
