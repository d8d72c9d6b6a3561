// kicklab: the labeling app. `kicklab [DB]` opens a database; see README.md, "The labeling app".
#include <QApplication>
#include <QCommandLineParser>
#include <cstdio>

#include "instrumented_run.h"
#include "main_window.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("KickLab");
  QApplication::setApplicationName("kicklab");
  QCommandLineParser cli;
  cli.setApplicationDescription("KickLab: label kick decisions on synchronized video.");
  cli.addHelpOption();
  cli.addPositionalArgument("db", "KickLab database to open");
  const QCommandLineOption annotator("annotator", "Annotator name (default: from settings)",
                                     "name");
  const QCommandLineOption scheme("scheme", "Label scheme (default: default15)", "name",
                                  "default15");
  const QCommandLineOption preset("preset", "Decision preset the field view shows (default: rc15)",
                                  "name", "rc15");
  const QCommandLineOption event("event", "Start at this event (index in time order)", "n", "0");
  const QCommandLineOption hotkey("test-hotkey",
                                  "Test hook: press KEY after loading, print, keep running", "key");
  const QCommandLineOption jumps(
      "bench-jumps", "Benchmark: N event-to-event jumps, print latency, quit", "n", "0");
  const QCommandLineOption play("bench-playback",
                                "Benchmark: play S seconds, print dropped frames, quit", "s", "0");
  const QCommandLineOption shot("screenshot", "Grab the window into FILE (PNG) after loading, quit",
                                "file");
  for (const auto& o : {annotator, scheme, preset, event, hotkey, jumps, play, shot})
    cli.addOption(o);
  cli.process(app);

  kicklab::app::WindowOptions options;
  options.annotator = cli.value(annotator);
  options.scheme = cli.value(scheme);
  options.preset = cli.value(preset);
  kicklab::app::MainWindow window(options);
  window.show();
  if (!cli.positionalArguments().isEmpty()) {
    if (!window.openDatabase(cli.positionalArguments().front())) {
      std::fprintf(stderr, "kicklab: %s\n", window.lastError().toUtf8().constData());
      if (cli.isSet(hotkey) || cli.isSet(shot) || cli.isSet(jumps) || cli.isSet(play)) return 1;
    }
  }
  kicklab::app::ScriptedRun run;
  run.hotkey = cli.value(hotkey);
  run.jumps = cli.value(jumps).toInt();
  run.playSeconds = cli.value(play).toDouble();
  run.screenshot = cli.value(shot);
  run.event = cli.value(event).toInt();
  kicklab::app::startScriptedRun(window, run);
  return QApplication::exec();
}
