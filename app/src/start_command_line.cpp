#include "start_command_line.h"

#include <QFileInfo>
#include <cstdio>

#include "kicklab/config/defaults.h"
#include "kicklab/config/presets.h"
#include "kicklab/db/database.h"
#include "kicklab/pipeline/media.h"
#include "workspace.h"

namespace kicklab::app {

StartCommandLine::StartCommandLine(QCommandLineParser& cli)
    : cli_(cli),
      annotator_("annotator", "Annotator name (default: from settings)", "name"),
      scheme_("scheme",
              QStringLiteral("Label scheme (default: %1)").arg(config::kDefaultLabelScheme), "name",
              config::kDefaultLabelScheme),
      preset_("preset",
              QStringLiteral("Decision preset the field view shows (default: %1)")
                  .arg(config::kDefaultPreset),
              "name", config::kDefaultPreset),
      event_("event",
             "Start at event N of the first game (1 = its first, as the label panel counts)", "n",
             "0"),
      verbose_("verbose",
               "One line on stderr per refresh that brought in other annotators' changes, per "
               "lost connection and per reconnect"),
      media_("media",
             "Folder holding this machine's copy of the game folders: videos and logs not at "
             "their stored paths are found below it by size and content hash (default: the "
             "media folder setting)",
             "dir") {
  cli.addPositionalArgument(
      "db", "KickLab database to open: a file, or a PostgreSQL URI (postgresql://host/NAME)");
  for (const auto& o : {annotator_, scheme_, preset_, event_, verbose_, media_}) cli.addOption(o);
}

WindowOptions StartCommandLine::windowOptions() const {
  WindowOptions options;
  options.annotator = cli_.value(annotator_);
  options.scheme = cli_.value(scheme_);
  options.preset = cli_.value(preset_);
  options.verbose = cli_.isSet(verbose_);
  options.mediaDir = cli_.value(media_);
  return options;
}

QString StartCommandLine::database() const {
  const auto args = cli_.positionalArguments();
  return args.isEmpty() ? QString() : args.front();
}

int StartCommandLine::event() const {
  return cli_.value(event_).toInt();
}

QString StartCommandLine::eventProblem() const {
  if (!cli_.isSet(event_)) return {};
  bool ok = false;
  const int n = cli_.value(event_).toInt(&ok);
  if (ok && n >= 1) return {};
  return QStringLiteral("--event %1: expected an event number, 1 or more").arg(cli_.value(event_));
}

QString StartCommandLine::mediaProblem() const {
  if (!cli_.isSet(media_)) return {};
  auto folder = pipeline::MediaLocator::open(cli_.value(media_).toStdString());
  return folder ? QString() : QString::fromStdString(folder.error());
}

QString StartCommandLine::usageProblem() const {
  const auto args = cli_.positionalArguments();
  if (args.size() > 1)
    return QStringLiteral("one database at a time (given: %1)")
        .arg(args.join(QStringLiteral(", ")));
  if (cli_.isSet(preset_)) {
    auto preset = config::loadPreset(cli_.value(preset_).toStdString());
    if (!preset)
      return QStringLiteral("--preset %1: %2")
          .arg(cli_.value(preset_), QString::fromStdString(preset.error()));
  }
  return {};
}

int parseStartCommandLine(QCommandLineParser& cli, const StartCommandLine& start,
                          const QStringList& arguments) {
  const auto say = [](const QString& line) {
    std::fprintf(stderr, "kicklab: %s\n", line.toUtf8().constData());
  };
  if (!cli.parse(arguments)) {
    say(cli.errorText() + QStringLiteral(" (kicklab --help lists the options)"));
    return 2;
  }
  if (cli.isSet(QStringLiteral("help"))) cli.showHelp(0);
  for (const QString& problem : {start.usageProblem(), start.mediaProblem(), start.eventProblem()})
    if (!problem.isEmpty()) {
      say(problem);
      return 2;
    }
  // Only replay import and labels import create a database; the app opens one.
  const QString db = start.database();
  if (!db.isEmpty() && !db::isServerUri(db.toStdString()) && !QFileInfo::exists(db)) {
    say(QStringLiteral("%1: no such database (create it with replay import)").arg(db));
    return 1;
  }
  return -1;
}

bool openStartDatabase(MainWindow& window, const StartCommandLine& start) {
  if (start.database().isEmpty()) return true;
  if (!window.openDatabase(start.database())) {
    std::fprintf(stderr, "kicklab: %s\n", window.lastError().toUtf8().constData());
    return false;
  }
  Workspace* w = window.workspace();
  const int event = start.event();
  if (w == nullptr || event <= 0) return true;
  const int n = static_cast<int>(w->session().events().size());
  if (event > n) {
    const QString line =
        QStringLiteral("--event %1: the game has %2 events; starting where it would without")
            .arg(event)
            .arg(n);
    std::fprintf(stderr, "kicklab: %s\n", line.toUtf8().constData());
    window.reportProblem(line);
    return true;
  }
  w->events().setCurrent(event - 1);
  return true;
}

}  // namespace kicklab::app
