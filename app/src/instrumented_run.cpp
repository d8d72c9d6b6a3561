#include "instrumented_run.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QKeySequence>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "main_window.h"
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

void runJumps(Workspace& w, int jumps) {
  struct State {
    int left = 0;
    QElapsedTimer clock;
    std::vector<double> ms;
    double decodeSum = 0.0, decodeMax = 0.0, guiSum = 0.0;
    QMetaObject::Connection conn;
  };
  auto st = std::make_shared<State>();
  st->left = jumps;
  auto step = std::make_shared<std::function<void()>>();
  *step = [&w, st, step] {
    if (st->left-- <= 0) {
      QObject::disconnect(st->conn);
      auto v = st->ms;
      std::sort(v.begin(), v.end());
      double sum = 0;
      for (double x : v) sum += x;
      const auto pct = [&v](double p) {
        return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
      };
      say(QStringLiteral("jumps %1 mean_ms %2 median_ms %3 p95_ms %4 max_ms %5 "
                         "(worker decode: mean_ms %6 max_ms %7; event change on the GUI thread: "
                         "mean_ms %8)")
              .arg(v.size())
              .arg(v.empty() ? 0 : sum / v.size(), 0, 'f', 2)
              .arg(pct(0.5), 0, 'f', 2)
              .arg(pct(0.95), 0, 'f', 2)
              .arg(v.empty() ? 0 : v.back(), 0, 'f', 2)
              .arg(v.empty() ? 0 : st->decodeSum / v.size(), 0, 'f', 2)
              .arg(st->decodeMax, 0, 'f', 2)
              .arg(v.empty() ? 0 : st->guiSum / v.size(), 0, 'f', 2));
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
  st->conn = QObject::connect(&w.video(), &VideoController::frameShown, &w, [&w, st, step] {
    if (!st->clock.isValid() || !w.video().settled()) return;
    st->ms.push_back(static_cast<double>(st->clock.nsecsElapsed()) / 1e6);
    st->decodeSum += w.video().current().decodeMs;
    st->decodeMax = std::max(st->decodeMax, w.video().current().decodeMs);
    st->clock.invalidate();
    (*step)();
  });
  (*step)();
}

void runPlayback(Workspace& w, double seconds) {
  w.video().setLooping(false);
  w.cursor().setTime(0.0);
  QTimer::singleShot(300, &w, [&w, seconds] {
    w.video().resetStats();
    w.video().play();
    QTimer::singleShot(static_cast<int>(seconds * 1000), &w, [&w, seconds] {
      w.video().pause();
      const auto& s = w.video().stats();
      const auto& src = w.video().source();
      say(QStringLiteral("playback %1x%2 @ %3 fps for %4 s: shown %5 dropped %6 (expected %7) "
                         "mean_latency_ms %8 max_latency_ms %9")
              .arg(src.width)
              .arg(src.height)
              .arg(src.frameRate, 0, 'f', 2)
              .arg(seconds, 0, 'f', 1)
              .arg(s.shown)
              .arg(s.dropped)
              .arg(static_cast<qint64>(seconds * src.frameRate))
              .arg(s.latencies ? s.sumLatencyMs / s.latencies : 0.0, 0, 'f', 2)
              .arg(s.maxLatencyMs, 0, 'f', 2));
      QApplication::quit();
    });
  });
}

}  // namespace

void startScriptedRun(MainWindow& window, const ScriptedRun& run) {
  Workspace* w = window.workspace();
  if (w == nullptr) return;
  if (run.event > 0 && run.event < static_cast<int>(w->session().events().size()))
    w->events().setCurrent(run.event);
  whenSettled(*w, [&window, w, run] {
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
      runJumps(*w, run.jumps);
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
