// kicklab: the labeling app. `kicklab [DB]` opens a database; see docs/labeling-app.md.
// Test and benchmark hooks live in the separate `kicklab-scripted` (app/scripted/), not here.
#include <QApplication>
#include <QCommandLineParser>
#include <cstdio>

#include "main_window.h"
#include "start_command_line.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("KickLab");
  QApplication::setApplicationName("kicklab");
  QCommandLineParser cli;
  cli.setApplicationDescription("KickLab: label kick decisions on synchronized video.");
  cli.addHelpOption();
  const kicklab::app::StartCommandLine start(cli);
  if (const int stop = kicklab::app::parseStartCommandLine(cli, start, app.arguments()); stop >= 0)
    return stop;

  kicklab::app::MainWindow window(start.windowOptions());
  window.show();
  kicklab::app::openStartDatabase(window, start);
  return QApplication::exec();
}
