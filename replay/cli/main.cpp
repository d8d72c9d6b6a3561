// `replay`: the headless front end. Parses arguments and calls the kicklab_replay library.

#include <CLI/CLI.hpp>

#include "commands.h"
#include "kicklab/video/libav_log.h"

int main(int argc, char** argv) {
  CLI::App app{"KickLab headless tools: import, sync, replay and report SPL kick decisions"};
  app.require_subcommand(1);
  int exitCode = 0;
  // libav reports through our own error values; its own chatter stays off the terminal.
  kicklab::video::setLibavLog(kicklab::video::LibavLog::kErrors);
  kicklab::replay::cli::addDecideCommand(app, exitCode);
  kicklab::replay::cli::addDemoCommand(app, exitCode);
  kicklab::replay::cli::addImportCommand(app, exitCode);
  kicklab::replay::cli::addRunCommand(app, exitCode);
  kicklab::replay::cli::addSyncCommand(app, exitCode);
  kicklab::replay::cli::addFrameCommand(app, exitCode);
  kicklab::replay::cli::addLabelsCommand(app, exitCode);
  kicklab::replay::cli::addReportCommand(app, exitCode);
  kicklab::replay::cli::addExperimentCommand(app, exitCode);
  kicklab::replay::cli::addInspectCommand(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return exitCode;
}
