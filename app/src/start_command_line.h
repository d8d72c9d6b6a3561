#pragma once
// The command line of `kicklab` (shared with its scripted twin `kicklab-scripted`, which adds
// the test and benchmark options): `kicklab [DB] [--annotator NAME] [--scheme NAME]
// [--preset NAME] [--event N] [--verbose] [--media DIR]`.
// DB is a database file or a PostgreSQL connection URI (postgresql://…, no password in it).

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QString>

#include "main_window.h"

namespace kicklab::app {

class StartCommandLine {
 public:
  /// Adds the options and the DB argument to `cli`; read them after cli.process().
  explicit StartCommandLine(QCommandLineParser& cli);

  WindowOptions windowOptions() const;
  /// The database to open; empty when none was given.
  QString database() const;
  /// The event to start at, 1-based as the label panel counts ("Event 17/40"); 0 when not
  /// given (the event last shown in that game, or its first).
  int event() const;
  /// `--event` that is not a whole number of at least 1: one line to print and exit 2 with
  /// before any window opens; "" when fine or not given.
  QString eventProblem() const;
  /// `--media DIR` when it is not a folder: one line ("--media DIR: not a folder"), to print
  /// and exit 2 with before any window opens; "" when it is fine or not given.
  QString mediaProblem() const;
  /// More than one database, or a --preset that does not load: one line; "" when fine.
  QString usageProblem() const;

 private:
  QCommandLineParser& cli_;
  QCommandLineOption annotator_, scheme_, preset_, event_, verbose_, media_;
};

/// Parses `arguments` into `cli` the way the `replay` CLI treats its own (docs/cli.md): --help
/// prints the help and exits 0; a usage error (an unknown option, a missing value, a second
/// database, --event not 1 or more, --media not a folder, a --preset that does not load) is one
/// line on stderr and exit 2; a database file that does not exist is one line and exit 1, and
/// nothing is created. Returns the exit code to stop with, or -1 to go on.
int parseStartCommandLine(QCommandLineParser& cli, const StartCommandLine& start,
                          const QStringList& arguments);

/// Opens the command line's database in `window` (when one was given) and goes to its start
/// event. False when it could not be opened: the reason is on stderr, the window stays empty.
/// An `--event` past the game's last event: one line on stderr and in the status bar, and the
/// window starts where it would without the option.
bool openStartDatabase(MainWindow& window, const StartCommandLine& start);

}  // namespace kicklab::app
