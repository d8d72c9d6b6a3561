#pragma once
// Scripted runs of the real window for tests, benchmarks and screenshots (kicklab-scripted's
// options --test-hotkey, --bench-jumps, --bench-playback, --screenshot). Each starts once the
// database is open, the log tracks are loaded and the first frame is on screen, prints one result
// line to stdout (flushed) and, except --test-hotkey, quits the application.

#include <QString>

namespace kicklab::app {

class MainWindow;

struct ScriptedRun {
  QString hotkey;          ///< press this hotkey, print "hotkey KEY stored event ID", keep running
  int jumps = 0;           ///< jump event to event this many times; print latency figures
  double playSeconds = 0;  ///< play from the first event at 1× this long; print shown/dropped
  QString screenshot;      ///< grab the window into this PNG after a short settle, then quit
  /// Keep running and print one line whenever what the annotator sees changes: "state" then
  /// tab-separated `title=…`, `status=…` (the status bar), `undo=…` / `redo=…` (the Edit
  /// menu's texts), `progress=…`, `annotator=…` (the label panel's header) and `return=…`
  /// (what the panel says Return will do), for tests that
  /// drive the window with real input and read what the screen says.
  bool printState = false;
};

/// Arms the run on `window` (which must have a database open).
void startScriptedRun(MainWindow& window, const ScriptedRun& run);

}  // namespace kicklab::app
