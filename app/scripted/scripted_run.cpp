#include "scripted_run.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QKeySequence>
#include <QTimer>
#include <QUndoStack>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "label_panel.h"
#include "main_window.h"
#include "video_view.h"
#include "workspace.h"

namespace kicklab::app {

namespace {

void say(const QString& line) {
  std::printf("%s\n", line.toUtf8().constData());
  std::fflush(stdout);
}

// Calls `then` once the log tracks are in and the newest frame request is on screen.
void whenSettled(Workspace& w, std::function<void()> then) {
  auto* timer = new QTimer(&w);
  timer->setInterval(10);
  QObject::connect(timer, &QTimer::timeout, &w, [&w, timer, then] {
    if (!w.session().hasTracks()) return;
    if (w.video().isOpen() && !w.video().settled()) return;
    if (!w.session().videoPath().empty() && !w.video().isOpen()) return;
    timer->stop();
    timer->deleteLater();
    then();
  });
  timer->start();
}

// "mean_ms M median_ms D p95_ms P max_ms X" of a list of latencies.
QString latencySummary(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  const auto pct = [&v](double p) {
    return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
  };
  return QStringLiteral("mean_ms %1 median_ms %2 p95_ms %3 max_ms %4")
      .arg(v.empty() ? 0 : sum / v.size(), 0, 'f', 2)
      .arg(pct(0.5), 0, 'f', 2)
      .arg(pct(0.95), 0, 'f', 2)
      .arg(v.empty() ? 0 : v.back(), 0, 'f', 2);
}

// Each jump is timed from next() to the new frame being ready on the GUI thread and to the end
// of the paint that puts it on screen.
void runJumps(Workspace& w, FrameWidget& screen, int jumps) {
  struct State {
    int left = 0;
    QElapsedTimer clock;
    qint64 waitingFor = -1;  ///< frame number whose paint ends the jump
    std::vector<double> ready, painted;
    double decodeSum = 0.0, decodeMax = 0.0, guiSum = 0.0;
    QMetaObject::Connection shown, paint;
  };
  auto st = std::make_shared<State>();
  st->left = jumps;
  auto step = std::make_shared<std::function<void()>>();
  *step = [&w, st, step] {
    if (st->left-- <= 0) {
      QObject::disconnect(st->shown);
      QObject::disconnect(st->paint);
      const double n = std::max<double>(1, st->ready.size());
      say(QStringLiteral("jumps %1 frame ready: %2; frame painted: %3 (worker decode: mean_ms %4 "
                         "max_ms %5; event change on the GUI thread: mean_ms %6)")
              .arg(st->painted.size())
              .arg(latencySummary(st->ready), latencySummary(st->painted))
              .arg(st->decodeSum / n, 0, 'f', 2)
              .arg(st->decodeMax, 0, 'f', 2)
              .arg(st->guiSum / n, 0, 'f', 2));
      QApplication::quit();
      return;
    }
    // Let the prefetch of the next events run, as it does while a user looks at a frame.
    QTimer::singleShot(400, &w, [&w, st] {
      st->clock.start();
      if (!w.events().next()) w.events().setCurrent(w.events().eventAt(0));
      st->guiSum += static_cast<double>(st->clock.nsecsElapsed()) / 1e6;
    });
  };
  st->shown = QObject::connect(&w.video(), &VideoController::frameShown, &w, [&w, st] {
    if (!st->clock.isValid() || st->waitingFor >= 0 || !w.video().settled()) return;
    st->ready.push_back(static_cast<double>(st->clock.nsecsElapsed()) / 1e6);
    st->decodeSum += w.video().current().decodeMs;
    st->decodeMax = std::max(st->decodeMax, w.video().current().decodeMs);
    st->waitingFor = w.video().current().number;
  });
  st->paint = QObject::connect(&screen, &FrameWidget::painted, &w, [st, step](qint64 number) {
    if (!st->clock.isValid() || st->waitingFor < 0 || number != st->waitingFor) return;
    st->painted.push_back(static_cast<double>(st->clock.nsecsElapsed()) / 1e6);
    st->clock.invalidate();
    st->waitingFor = -1;
    (*step)();
  });
  (*step)();
}

void runPlayback(Workspace& w, double seconds) {
  w.video().setLooping(false);
  w.cursor().setTime(0.0);
  QTimer::singleShot(300, &w, [&w, seconds] {
    w.video().resetStats();
    auto played = std::make_shared<QElapsedTimer>();
    played->start();
    w.video().play();
    QTimer::singleShot(static_cast<int>(seconds * 1000), Qt::PreciseTimer, &w, [&w, played] {
      w.video().pause();
      const double s = static_cast<double>(played->nsecsElapsed()) / 1e9;
      const auto& stats = w.video().stats();
      const auto& src = w.video().source();
      // Expected: the frames whose time the cursor passed, the first one included.
      say(QStringLiteral("playback %1x%2 @ %3 fps for %4 s: shown %5 dropped %6 (expected %7) "
                         "mean_latency_ms %8 max_latency_ms %9")
              .arg(src.width)
              .arg(src.height)
              .arg(src.frameRate, 0, 'f', 2)
              .arg(s, 0, 'f', 2)
              .arg(stats.shown)
              .arg(stats.dropped)
              .arg(static_cast<qint64>(s * src.frameRate) + 1)
              .arg(stats.latencies ? stats.sumLatencyMs / stats.latencies : 0.0, 0, 'f', 2)
              .arg(stats.maxLatencyMs, 0, 'f', 2));
      QApplication::quit();
    });
  });
}

// What the annotator sees, as one line (ScriptedRun::printState).
QString stateLine(MainWindow& window, Workspace& w) {
  const auto field = [](const char* name, QString text) {
    text.replace('\t', ' ').replace('\n', ' ');
    return QStringLiteral("\t%1=%2").arg(QLatin1String(name), text);
  };
  return QStringLiteral("state") + field("title", window.windowTitle()) +
         field("status", window.statusText()) + field("undo", w.undoStack().undoText()) +
         field("redo", w.undoStack().redoText()) +
         field("progress", w.labelPanel()->progressText()) +
         field("annotator", w.labelPanel()->annotatorText()) +
         field("return", w.labelPanel()->returnText());
}

void printStates(MainWindow& window, Workspace& w) {
  auto* timer = new QTimer(&w);
  timer->setInterval(30);
  auto last = std::make_shared<QString>();
  QObject::connect(timer, &QTimer::timeout, &w, [&window, &w, last] {
    const QString now = stateLine(window, w);
    if (now == *last) return;
    *last = now;
    say(now);
  });
  timer->start();
}

}  // namespace

void startScriptedRun(MainWindow& window, const ScriptedRun& run) {
  Workspace* w = window.workspace();
  if (w == nullptr) return;
  whenSettled(*w, [&window, w, run] {
    if (run.printState) printStates(window, *w);
    if (!run.hotkey.isEmpty()) {
      QAction* a = window.actionFor(QKeySequence(run.hotkey));
      if (a == nullptr) {
        say(QStringLiteral("hotkey %1 not bound").arg(run.hotkey));
        return;
      }
      a->trigger();
      say(QStringLiteral("hotkey %1 stored event %2")
              .arg(run.hotkey)
              .arg(w->annotations().eventId()));
    } else if (run.jumps > 0) {
      runJumps(*w, *w->videoView()->frameWidget(), run.jumps);
    } else if (run.playSeconds > 0) {
      runPlayback(*w, run.playSeconds);
    } else if (!run.screenshot.isEmpty()) {
      QTimer::singleShot(800, &window, [&window, run] {
        const bool ok = window.grab().save(run.screenshot, "PNG");
        say(QStringLiteral("screenshot %1 %2").arg(run.screenshot, ok ? "written" : "FAILED"));
        QApplication::exit(ok ? 0 : 1);
      });
    }
  });
}

}  // namespace kicklab::app
