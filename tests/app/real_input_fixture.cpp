#include "real_input_fixture.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QRegularExpression>
#include <QScreen>
#include <QTabBar>

#include "demo_fixture.h"
#include "kicklab/db/database.h"
#include "label_panel.h"
#include "main_window.h"
#include "sync_panel.h"
#include "timeline_view.h"
#include "video_view.h"
#include "workspace.h"
#include "x_input.h"

namespace kicklab::app::test {

namespace {

template <typename F>
bool waitUntil(F done, int ms = 20000) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > ms) return done();
    QTest::qWait(10);
  }
  return true;
}

QString describe(QWidget* w) {
  QString text;
  if (auto* b = qobject_cast<QAbstractButton*>(w))
    text = b->text();
  else if (auto* l = qobject_cast<QLabel*>(w))
    text = l->text().left(24);
  QString where;
  for (QWidget* p = w->parentWidget(); p != nullptr && !p->isWindow(); p = p->parentWidget())
    if (auto* d = qobject_cast<QDockWidget*>(p))
      where = QStringLiteral(" in dock ") + d->objectName();
  return QStringLiteral("%1%2 '%3' (child of %4)%5")
      .arg(QString::fromLatin1(w->metaObject()->className()),
           w->objectName().isEmpty() ? QString() : QStringLiteral(" ") + w->objectName(), text,
           w->parentWidget() ? QString::fromLatin1(w->parentWidget()->metaObject()->className())
                             : QStringLiteral("-"),
           where);
}

bool under(const QWidget* w, const std::vector<QWidget*>& roots) {
  for (const QWidget* r : roots)
    if (r == w || r->isAncestorOf(w)) return true;
  return false;
}

// One click point on every visible widget of `win` that is the topmost widget there, except
// those under `skip`, the docks' close and float buttons and the dock tab bar.
std::vector<ClickTarget> clickTargets(MainWindow& win, const std::vector<QWidget*>& skip) {
  std::vector<ClickTarget> out;
  LabelPanel* panel = win.workspace()->labelPanel();
  for (QWidget* w : win.findChildren<QWidget*>()) {
    if (!w->isVisible() || w->window() != &win || under(w, skip)) continue;
    if (QLatin1String(w->metaObject()->className()) == QLatin1String("QDockWidgetTitleButton"))
      continue;
    if (qobject_cast<QTabBar*>(w) != nullptr) continue;
    const QRect r = w->rect();
    if (r.width() < 4 || r.height() < 4) continue;
    const QPoint candidates[] = {r.center(),
                                 {r.width() / 4, r.height() / 2},
                                 {3 * r.width() / 4, r.height() / 2},
                                 {r.width() / 2, r.height() / 4},
                                 {r.width() / 2, 3 * r.height() / 4},
                                 {r.width() / 2, 6}};
    for (const QPoint& p : candidates) {
      const QPoint at = w->mapTo(&win, p);
      if (win.childAt(at) != w) continue;
      ClickTarget t;
      t.name = describe(w);
      t.pos = at;
      t.popup = qobject_cast<QComboBox*>(w) != nullptr;
      if (qobject_cast<QCheckBox*>(w) != nullptr)
        for (const auto& l : win.workspace()->session().scheme().labels)
          if (panel->box(l.key) == w) t.label = l.key;
      out.push_back(t);
      break;
    }
  }
  return out;
}

ReferenceLayout buildLayout() {
  ReferenceLayout L;
  const std::string db = freshDemoCopy("x-reference");
  WindowOptions o;
  o.annotator = "tester";
  MainWindow win(o);
  win.show();
  if (!win.openDatabase(QString::fromStdString(db))) {
    ADD_FAILURE() << "reference window: " << win.lastError().toStdString();
    return L;
  }
  Workspace& w = *win.workspace();
  if (!QTest::qWaitForWindowExposed(&win) || !waitUntil([&w] {
        return w.session().hasTracks() && w.video().isOpen() && w.video().settled();
      })) {
    ADD_FAILURE() << "reference window: not ready";
    return L;
  }
  QTest::qWait(300);  // the docks' sizes settle after the first show
  L.window = win.size();
  for (const auto& e : w.session().events()) L.eventIds.push_back(e.event.id);
  for (const auto& l : w.session().scheme().labels)
    if (!l.hotkey.empty())
      L.hotkeys.emplace_back(QString::fromStdString(l.hotkey).toLower(), l.key);
  LabelPanel* panel = w.labelPanel();
  L.comment = panel->commentEdit()->mapTo(&win, panel->commentEdit()->rect().center());
  L.video =
      w.videoView()->frameWidget()->mapTo(&win, w.videoView()->frameWidget()->rect().center());
  for (QAction* a : win.menuBar()->actions()) {
    const QPoint at = win.menuBar()->mapTo(&win, win.menuBar()->actionGeometry(a).center());
    if (a->text().remove(QLatin1Char('&')) == QLatin1String("Settings")) L.settingsMenu = at;
  }

  TimelineView* timeline = w.timeline();
  L.timeline = QRect(timeline->mapTo(&win, QPoint(0, 0)), timeline->size());
  for (int y = 0; y < timeline->height() && L.timelineEventIndex < 0; y += 2)
    for (int x = 0; x < timeline->width(); x += 2) {
      const int e = timeline->eventAt({x, y});
      if (e >= 2 && win.childAt(timeline->mapTo(&win, QPoint(x + 1, y))) == timeline) {
        L.timelineEventIndex = e;
        L.timelineEvent = timeline->mapTo(&win, QPoint(x + 1, y));
        break;
      }
    }

  const std::vector<QWidget*> skip{win.menuBar(), panel->commentEdit()};
  L.widgets = clickTargets(win, skip);

  QTabBar* tabs = nullptr;
  int syncIndex = -1;
  for (QTabBar* t : win.findChildren<QTabBar*>())
    for (int i = 0; t->isVisible() && i < t->count(); ++i)
      if (t->tabText(i) == QLatin1String("Sync")) {
        tabs = t;
        syncIndex = i;
      }
  if (tabs == nullptr) {
    ADD_FAILURE() << "reference window: no Sync tab";
    return L;
  }
  L.syncTab = tabs->mapTo(&win, tabs->tabRect(syncIndex).center());
  L.fieldTab = tabs->mapTo(&win, tabs->tabRect(syncIndex == 0 ? 1 : 0).center());
  tabs->setCurrentIndex(syncIndex);
  QTest::qWait(200);
  for (const ClickTarget& t : clickTargets(win, skip)) {
    QWidget* at = win.childAt(t.pos);
    if (at != nullptr && under(at, {w.syncPanel()})) L.syncWidgets.push_back(t);
  }
  return L;
}

}  // namespace

const ReferenceLayout& referenceLayout() {
  static const ReferenceLayout layout = buildLayout();
  return layout;
}

void RealInput::SetUp() {
  ASSERT_FALSE(layout().eventIds.empty()) << "no reference layout";
  db_ = freshDemoCopy(std::string("x-") +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
  prepareDatabase(db_);
  ASSERT_FALSE(HasFatalFailure());
  config_ = std::make_unique<QTemporaryDir>();
  auto env = QProcessEnvironment::systemEnvironment();
  env.insert("XDG_CONFIG_HOME", config_->path());  // a first start: no settings
  // Under ASan the real binary's exit-time leak check reports 128 bytes allocated from
  // generated code (an anonymous executable mapping: no module, so lsan.supp cannot name it)
  // when it quits normally (Ctrl+Q); the app's own objects are leak-checked in app_tests'
  // process. Leak detection is off for this child only.
  if (env.contains("ASAN_OPTIONS"))
    env.insert("ASAN_OPTIONS", env.value("ASAN_OPTIONS") + ":detect_leaks=0");
  app_.setProcessEnvironment(env);
  app_.setProcessChannelMode(QProcess::ForwardedChannels);
  app_.start(KICKLAB_APP_EXE, {QString::fromStdString(db_), "--annotator", "tester"});
  ASSERT_TRUE(app_.waitForStarted(10000));
  ASSERT_TRUE(waitUntil([this] { return !(window_ = findWindow("^KickLab — ")).isEmpty(); }, 60000))
      << "no kicklab window";
  ASSERT_TRUE(waitTitle([](const TitleState& t) { return t.frame >= 0; }, 60000))
      << "no frame on screen: " << last_.text.toStdString();
  const QString geometry = xdotool({"getwindowgeometry", window_});
  ASSERT_TRUE(geometry.contains(
      QStringLiteral("Geometry: %1x%2").arg(layout().window.width()).arg(layout().window.height())))
      << "the window is not laid out like the reference window: " << geometry.toStdString();
  focus(window_);
}

void RealInput::TearDown() {
  if (app_.state() != QProcess::NotRunning) {
    app_.kill();
    app_.waitForFinished(10000);
  }
}

void RealInput::key(const QString& keys) {
  xdotool(QStringList{"key", "--delay", "20"} + keys.split(' ', Qt::SkipEmptyParts));
}

void RealInput::type(const QString& text) {
  xdotool({"type", "--delay", "20", text});
}

void RealInput::click(QPoint pos, int button) {
  xdotool({"mousemove", "--window", window_, "--sync", QString::number(pos.x()),
           QString::number(pos.y())});
  xdotool({"click", QString::number(button)});
}

void RealInput::focus(const QString& window) {
  xdotool({"windowfocus", "--sync", window});
  EXPECT_TRUE(waitUntil([&window] { return xdotool({"getwindowfocus"}) == window; }, 10000))
      << "window " << window.toStdString() << " did not get the input focus";
  QTest::qWait(100);  // Qt activates the window on the FocusIn event
}

TitleState RealInput::title() {
  static const QRegularExpression re(QStringLiteral(
      R"(event (\d+)/(\d+)(?: · frame (\d+))? · (playing|paused) · ([0-9.]+)× · loop (on|off)$)"));
  TitleState t;
  bool ok = false;
  t.text = xdotool({"getwindowname", window_}, &ok);
  const auto m = re.match(t.text);
  if (!ok || !m.hasMatch()) return t;
  t.parsed = true;
  t.event = m.captured(1).toInt();
  t.events = m.captured(2).toInt();
  t.frame = m.captured(3).isEmpty() ? -1 : m.captured(3).toLongLong();
  t.playing = m.captured(4) == QLatin1String("playing");
  t.speed = m.captured(5).toDouble();
  t.loop = m.captured(6) == QLatin1String("on");
  return t;
}

StoredLabels RealInput::labels(const std::string& annotator) {
  StoredLabels out;
  auto db = db::Database::open(db_);
  if (!db) {
    ADD_FAILURE() << db.error();
    return out;
  }
  auto all = db->eventAnnotations();
  if (!all) {
    ADD_FAILURE() << all.error();
    return out;
  }
  for (const auto& a : *all)
    if (a.annotation.annotator == annotator && !a.annotation.labels.empty())
      out[a.event.id] = {a.annotation.labels.begin(), a.annotation.labels.end()};
  return out;
}

std::string RealInput::comment(std::int64_t eventId, const std::string& annotator) {
  auto db = db::Database::open(db_);
  if (!db) return "<" + db.error() + ">";
  auto a = db->annotation(eventId, annotator);
  if (!a) return "<" + a.error() + ">";
  return a->has_value() ? (*a)->comment : std::string();
}

bool RealInput::waitComment(std::int64_t eventId, const std::string& text, int ms) {
  return waitUntil([&] { return comment(eventId) == text; }, ms);
}

QImage RealInput::grab(const QRect& rect) {
  return QGuiApplication::primaryScreen()
      ->grabWindow(static_cast<WId>(window_.toULongLong()), rect.x(), rect.y(), rect.width(),
                   rect.height())
      .toImage();
}

std::int64_t RealInput::currentEventId() {
  const TitleState t = title();
  const auto& ids = layout().eventIds;
  return t.event >= 1 && t.event <= static_cast<int>(ids.size()) ? ids[t.event - 1] : -1;
}

QString RealInput::findWindow(const QString& nameRegex) {
  bool ok = false;
  const QString out = xdotool({"search", "--all", "--onlyvisible", "--pid",
                               QString::number(app_.processId()), "--name", nameRegex},
                              &ok);
  return ok ? out.section('\n', 0, 0) : QString();
}

void RealInput::expectHotkeysOwnTheKeyboard(const std::string& after, const std::string& avoidLabel,
                                            const std::string& annotator) {
  SCOPED_TRACE("after " + after);
  const TitleState before = title();
  ASSERT_TRUE(before.parsed) << before.text.toStdString();
  // ] or [
  const bool up = before.speed < 4.0;
  key(up ? "bracketright" : "bracketleft");
  EXPECT_TRUE(waitTitle([&](const TitleState& t) {
    return up ? t.speed > before.speed : t.speed < before.speed;
  })) << (up ? "] " : "[ ")
      << "did not change the speed: " << last_.text.toStdString();
  // L, twice
  key("l");
  EXPECT_TRUE(waitTitle([&](const TitleState& t) { return t.loop != before.loop; }))
      << "L did not toggle the loop: " << last_.text.toStdString();
  key("l");
  EXPECT_TRUE(waitTitle([&](const TitleState& t) { return t.loop == before.loop; }))
      << "L did not toggle the loop back: " << last_.text.toStdString();
  // Two labels on the current event, then Ctrl+Z twice.
  std::vector<std::pair<QString, std::string>> probes;
  for (const auto& [k, label] : std::vector<std::pair<QString, std::string>>{
           {"q", "badView"}, {"g", "balldirection"}, {"a", "moved"}})
    if (label != avoidLabel && probes.size() < 2) probes.emplace_back(k, label);
  const std::int64_t id = currentEventId();
  ASSERT_GT(id, 0) << title().text.toStdString();
  // A toggle flips what the box shows (on an event not yet confirmed it stores the whole sheet,
  // label_sheet.h): each key changes the stored labels of the event, each Ctrl+Z restores
  // exactly the state before.
  std::vector<StoredLabels> states{labels(annotator)};
  for (const auto& [k, probe] : probes) {
    key(k);
    const StoredLabels was = states.back();
    const std::string label = probe;  // a lambda cannot capture a structured binding (clang 14)
    EXPECT_TRUE(waitLabels(
        [&](const StoredLabels& l) {
          const auto a = l.find(id), b = was.find(id);
          const bool inA = a != l.end() && a->second.count(label);
          const bool inB = b != was.end() && b->second.count(label);
          return inA != inB;
        },
        annotator))
        << k.toStdString() << " did not toggle " << label << " of event " << id;
    states.push_back(labels(annotator));
  }
  for (auto it = probes.rbegin(); it != probes.rend(); ++it) {
    key("ctrl+z");
    states.pop_back();
    EXPECT_TRUE(waitLabels([&](const StoredLabels& l) { return l == states.back(); }, annotator))
        << "Ctrl+Z did not undo " << it->second << " of event " << id;
  }
  // Space, twice
  key("space");
  EXPECT_TRUE(waitTitle([&](const TitleState& t) { return t.playing != before.playing; }))
      << "Space did not toggle playback: " << last_.text.toStdString();
  key("space");
  EXPECT_TRUE(waitTitle([&](const TitleState& t) { return t.playing == before.playing; }))
      << "Space did not toggle playback back: " << last_.text.toStdString();
}

}  // namespace kicklab::app::test
