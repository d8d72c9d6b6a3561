// Label export in the labeling tool's merged-archive JSON, runs and times as the tool writes them.

#include <filesystem>
#include <map>

#include "internal.h"
#include "kicklab/labels/io.h"
#include "kicklab/pipeline/media.h"

namespace kicklab::labels {

using core::Error;

namespace {

// key → group, per scheme name, read once per export.
class SchemeGroups {
 public:
  explicit SchemeGroups(db::Database& db) : db_(db) {}
  core::Result<const std::map<std::string, db::LabelGroup>*> of(const std::string& scheme) {
    if (auto it = cache_.find(scheme); it != cache_.end()) return &it->second;
    auto s = db_.labelScheme(scheme);
    if (!s) return Error{s.error()};
    if (!s->has_value()) return Error{db_.path() + ": label scheme '" + scheme + "' missing"};
    auto& groups = cache_[scheme];
    for (const auto& l : (*s)->labels) groups.emplace(l.key, l.group);
    return &groups;
  }

 private:
  db::Database& db_;
  std::map<std::string, std::map<std::string, db::LabelGroup>> cache_;
};

// The intervals of one robot log before labels: its runs from the game.log when that still has
// the stored events, else the stored events; `index` maps an event's first frame to its interval.
core::Result<std::vector<LabeledInterval>> baseIntervals(
    db::Database& db, const db::RobotLog& log, pipeline::MediaLocator& media,
    std::map<std::int64_t, std::size_t>& index) {
  auto events = db.kickEvents(log.id);
  if (!events) return Error{events.error()};
  index.clear();
  if (auto local = media.locate(pipeline::mediaRef(log))) {
    if (auto runs = logRuns(*local)) {
      std::vector<LabeledInterval> out;
      for (const LogRun& r : *runs) {
        if (r.interval.type != "none") index[r.firstFrame] = out.size();
        out.push_back(r.interval);
      }
      bool same = true;
      for (const db::KickEvent& e : *events) {
        const auto it = index.find(e.beginFrame);
        same = same && it != index.end() && out[it->second].type == toolTypeOfAction(e.action);
      }
      if (same) return out;
      index.clear();
    }
  }
  bool timed = false;
  for (const db::KickEvent& e : *events) timed = timed || e.beginMs != 0 || e.endMs != 0;
  if (!timed) {
    return Error{log.path +
                 ": the robot log has no log times (created from a frame-number label "
                 "archive); the labeling tool's format needs them: import the game's logs, or "
                 "export --format csv"};
  }
  std::vector<LabeledInterval> out;
  for (const db::KickEvent& e : *events) {
    LabeledInterval i;
    i.type = toolTypeOfAction(e.action);
    if (i.type.empty())
      return Error{log.path + ": event at frame " + std::to_string(e.beginFrame) +
                   ": unknown action '" + e.action + "'"};
    i.begin = toolSeconds(e.beginMs);
    i.end = toolSeconds(e.endMs);
    i.poseX = e.poseX * 1000.0;
    i.poseY = e.poseY * 1000.0;
    i.poseR = e.poseRot;
    i.ballX = e.ballX * 1000.0;
    i.ballY = e.ballY * 1000.0;
    index[e.beginFrame] = out.size();
    out.push_back(std::move(i));
  }
  return out;
}

// One annotated robot log as the tool has it: its runs, and per annotator the runs with labels.
struct ExportedLog {
  db::Game game;
  db::RobotLog log;
  std::size_t index = 0;  ///< among the game's robot logs
  std::vector<LabeledInterval> runs;
  RobotLogLabels annotators;
};

// Every annotated robot log, games and their logs in stored order; `logCount` per game id.
core::Result<std::vector<ExportedLog>> collect(db::Database& db,
                                               std::map<std::int64_t, std::size_t>& logCount,
                                               pipeline::MediaLocator* media) {
  pipeline::MediaLocator storedPaths;
  pipeline::MediaLocator& locator = media != nullptr ? *media : storedPaths;
  auto rows = db.eventAnnotations();
  if (!rows) return Error{rows.error()};
  SchemeGroups schemes(db);
  // game → its robot logs; robot log → annotator → its annotations.
  std::map<std::int64_t, std::vector<db::RobotLog>> logsOf;
  std::map<std::int64_t, std::map<std::string, std::vector<const db::EventAnnotation*>>> rowsOf;
  std::map<std::int64_t, db::Game> games;
  for (const db::EventAnnotation& row : *rows) {
    if (!logsOf.count(row.game.id)) {
      auto logs = db.robotLogs(row.game.id);
      if (!logs) return Error{logs.error()};
      logsOf[row.game.id] = std::move(*logs);
      games[row.game.id] = row.game;
    }
    rowsOf[row.robotLog.id][row.annotation.annotator].push_back(&row);
  }
  std::vector<ExportedLog> out;
  for (const auto& [gameId, logs] : logsOf) {
    logCount[gameId] = logs.size();
    for (std::size_t k = 0; k < logs.size(); ++k) {
      const auto annotated = rowsOf.find(logs[k].id);
      if (annotated == rowsOf.end()) continue;
      ExportedLog e{games.at(gameId), logs[k], k, {}, {}};
      std::map<std::int64_t, std::size_t> index;
      auto base = baseIntervals(db, logs[k], locator, index);
      if (!base) return Error{base.error()};
      e.runs = std::move(*base);
      for (auto& i : e.runs) i.hasLabels = true;
      for (const auto& [annotator, list] : annotated->second) {
        IntervalList& labeled = e.annotators[annotator];
        labeled.intervals = e.runs;
        for (const db::EventAnnotation* row : list) {
          auto groups = schemes.of(row->annotation.scheme);
          if (!groups) return Error{groups.error()};
          LabeledInterval& i = labeled.intervals.at(index.at(row->event.beginFrame));
          for (const std::string& key : row->annotation.labels) {
            switch ((*groups)->at(key)) {
              case db::LabelGroup::kBasis:
                i.basis.push_back(key);
                break;
              case db::LabelGroup::kSituation:
                i.situation.push_back(key);
                break;
              case db::LabelGroup::kResult:
                i.result.push_back(key);
                break;
            }
          }
          i.comment = row->annotation.comment;
        }
      }
      out.push_back(std::move(e));
    }
  }
  return out;
}

}  // namespace

core::Result<std::string> exportLabels(db::Database& db, LabelExportFormat format,
                                       pipeline::MediaLocator* media) {
  if (format == LabelExportFormat::kCsv) return labels_detail::exportCsv(db);
  std::map<std::int64_t, std::size_t> logCount;
  auto logs = collect(db, logCount, media);
  if (!logs) return Error{logs.error()};
  LabelArchive archive;
  for (ExportedLog& e : *logs) {
    std::vector<RobotLogLabels>& entries = archive[toolGameKey(e.game.name, e.game.half)];
    entries.resize(logCount.at(e.game.id));
    entries[e.index] = std::move(e.annotators);
  }
  return labelArchiveToJson(archive);
}

core::Result<std::map<std::filesystem::path, std::string>> exportLabelFiles(
    db::Database& db, pipeline::MediaLocator* media) {
  std::map<std::int64_t, std::size_t> logCount;
  auto logs = collect(db, logCount, media);
  if (!logs) return Error{logs.error()};
  std::map<std::filesystem::path, std::string> files;
  for (const ExportedLog& e : *logs) {
    const std::filesystem::path folder = std::filesystem::path(e.game.name) /
                                         ("half" + std::to_string(e.game.half)) /
                                         std::filesystem::path(e.log.path).parent_path().filename();
    if (files.count(folder / "labels.json") != 0) {
      return Error{e.log.path + ": a second robot log of " + e.game.name + " half " +
                   std::to_string(e.game.half) + " in a folder named " +
                   folder.filename().string() + "; the tool's layout needs one per folder"};
    }
    // labels.json: the tool's own file of the log (runall.py writes it); "labels": {} too, since
    // the tool's listcontents.php (86d17bf) lists it as annotator "new" for labeledData.php and
    // evaluateKickLabels.py reads event["labels"] of every interval.
    files[folder / "labels.json"] = intervalsToJson(e.runs);
    for (const auto& [annotator, list] : e.annotators) {
      if (annotator.find_first_of("/\\") != std::string::npos || annotator == "." ||
          annotator == "..") {
        return Error{e.log.path + ": annotator '" + annotator + "' cannot name a file"};
      }
      files[folder / ("labels-" + annotator + ".json")] = intervalsToJson(list.intervals);
    }
  }
  return files;
}

}  // namespace kicklab::labels
