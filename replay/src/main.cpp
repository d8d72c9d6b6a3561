// `replay`: the headless front end. Parses arguments and calls the kicklab_replay library.

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include "commands.h"
#include "kicklab/base/batch_allocator.h"

int main(int argc, char** argv) {
  // Import and run build one index after another of the same size (issue 28).
  kicklab::base::keepFreedMemoryForReuse();
  CLI::App app{"KickLab headless tools: import, sync, replay and report SPL kick decisions"};
  app.require_subcommand(1);
  int exitCode = 0;
  kicklab::cli::addDecideCommand(app, exitCode);
  kicklab::cli::addDemoCommand(app, exitCode);
  kicklab::cli::addImportCommand(app, exitCode);
  kicklab::cli::addRunCommand(app, exitCode);
  kicklab::cli::addSyncCommand(app, exitCode);
  kicklab::cli::addFrameCommand(app, exitCode);
  kicklab::cli::addLabelsCommand(app, exitCode);
  kicklab::cli::addReportCommand(app, exitCode);
  kicklab::cli::addExperimentCommand(app, exitCode);
  kicklab::cli::addInspectCommand(app, exitCode);
  kicklab::cli::addSuggestCommand(app, exitCode);
  kicklab::cli::addCalibrateCommand(app, exitCode);
  kicklab::cli::addDbCommand(app, exitCode);
  if (argc > 1 && argv[1][0] != '-' &&
      app.get_subcommands([&](const CLI::App* sub) { return sub->get_name() == argv[1]; })
          .empty()) {
    std::cerr << "replay: unknown subcommand '" << argv[1] << "' (replay --help lists them)\n";
    return kicklab::cli::kUsageExit;
  }
  // A usage error is one line, ending in a newline, naming the subcommand (CLI11's own message
  // adds a second line without one).
  const std::string command =
      std::string("replay") + (argc > 1 && argv[1][0] != '-' ? std::string(" ") + argv[1] : "");
  app.failure_message([command](const CLI::App*, const CLI::Error& e) {
    return command + ": " + e.what() + " (" + command + " --help lists the options)\n";
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every other parse error is a usage error.
    return app.exit(e) == 0 ? 0 : kicklab::cli::kUsageExit;
  } catch (const std::exception& e) {
    // Library code reports expected failures as values; this is the last line of defence.
    std::cerr << "replay: internal error: " << e.what() << "\n";
    return 1;
  }
  // What went to stdout (a report, a table, inspect --json) must have arrived: a full disk or a
  // closed pipe is a failure, not a success with a partial or empty output (issue 26).
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "replay: cannot write the output to stdout"
              << (errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : std::string())
              << "\n";
    return 1;
  }
  return exitCode;
}
