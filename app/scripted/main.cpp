// kicklab-scripted: the real labeling window with scripted runs for tests, benchmarks and
// screenshots (--test-hotkey, --bench-jumps, --bench-playback, --screenshot; see
// scripted_run.h). Built only with KICKLAB_BUILD_TESTS or KICKLAB_BUILD_BENCH, never installed;
// the `kicklab` users run has none of these options.
#include <QApplication>
#include <QCommandLineParser>
#include <cstdio>

#include "main_window.h"
#include "scripted_run.h"
#include "start_command_line.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("KickLab");
  QApplication::setApplicationName("kicklab");
  QCommandLineParser cli;
  cli.setApplicationDescription(
      "KickLab's labeling window with scripted runs (tests, benchmarks).");
  cli.addHelpOption();
  const kicklab::app::StartCommandLine start(cli);
  const QCommandLineOption hotkey("test-hotkey", "Press KEY after loading, print, keep running",
                                  "key");
  const QCommandLineOption jumps("bench-jumps", "N event-to-event jumps, print latency, quit", "n",
                                 "0");
  const QCommandLineOption play("bench-playback", "Play S seconds, print dropped frames, quit", "s",
                                "0");
  const QCommandLineOption shot("screenshot", "Grab the window into FILE (PNG) after loading, quit",
                                "file");
  const QCommandLineOption state("print-state",
                                 "Print a line whenever the title, status bar, Edit menu or label "
                                 "panel header changes; keep running");
  for (const auto& o : {hotkey, jumps, play, shot, state}) cli.addOption(o);
  if (const int stop = kicklab::app::parseStartCommandLine(cli, start, app.arguments()); stop >= 0)
    return stop;

  kicklab::app::MainWindow window(start.windowOptions());
  window.show();
  if (!kicklab::app::openStartDatabase(window, start)) return 1;
  kicklab::app::ScriptedRun run;
  run.hotkey = cli.value(hotkey);
  run.jumps = cli.value(jumps).toInt();
  run.playSeconds = cli.value(play).toDouble();
  run.screenshot = cli.value(shot);
  run.printState = cli.isSet(state);
  kicklab::app::startScriptedRun(window, run);
  return QApplication::exec();
}
