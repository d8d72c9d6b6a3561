// Label import: per-log interval files and the merged archive (CSV is in labels_csv.cpp).

#include <fnmatch.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "kicklab/db/transaction.h"
#include "kicklab/replay/labels_io.h"
#include "kicklab/replay/labels_scheme.h"
#include "labels_internal.h"

namespace kicklab::replay {

using core::Error;
namespace fs = std::filesystem;

namespace labels_detail {

std::string groupTagFor(const std::vector<GroupMapping>& groups, const std::string& name,
                        int half) {
  const std::string key = gameKey(name, half);
  for (const GroupMapping& g : groups) {
    if (fnmatch(g.pattern.c_str(), key.c_str(), 0) == 0 ||
        fnmatch(g.pattern.c_str(), name.c_str(), 0) == 0) {
      return g.tag;
    }
  }
  return {};
}

core::Status applyGroup(db::Database& db, const db::Game& game,
                        const std::vector<GroupMapping>& groups) {
  const std::string tag = groupTagFor(groups, game.name, game.half);
  if (tag.empty() || tag == game.groupTag) return core::Ok{};
  db::Game update;
  update.name = game.name;
  update.half = game.half;
  update.groupTag = tag;
  if (auto id = db.upsertGame(update); !id) return Error{id.error()};
  return core::Ok{};
}

core::Status writeAnnotation(db::Database& db, const db::LabelScheme& scheme, std::int64_t eventId,
                             const std::string& annotator, std::vector<std::string> labels,
                             const std::string& comment, bool replace,
                             LabelImportSummary& summary) {
  const db::AnnotationRef ref{eventId, annotator, scheme.name};
  auto existing = db.annotation(eventId, annotator);
  if (!existing) return Error{existing.error()};
  std::string newComment = comment;
  if (existing->has_value() && !replace) {
    const db::Annotation& a = **existing;
    for (const std::string& k : a.labels) labels.push_back(k);
    if (comment.empty()) newComment = a.comment;
  }
  std::set<std::string> unique(labels.begin(), labels.end());
  if (auto s = db.putAnnotation(ref, {unique.begin(), unique.end()}, newComment); !s) {
    return Error{s.error()};
  }
  ++summary.annotations;
  const bool changed =
      !existing->has_value() ||
      std::set<std::string>((*existing)->labels.begin(), (*existing)->labels.end()) != unique ||
      (*existing)->comment != newComment;
  summary.annotationsChanged += changed ? 1 : 0;
  return core::Ok{};
}

}  // namespace labels_detail

namespace {

using labels_detail::applyGroup;
using labels_detail::groupTagFor;
using labels_detail::writeAnnotation;

// Checks every key against the scheme and its group; returns the keys in file order.
core::Result<std::vector<std::string>> checkedKeys(const db::LabelScheme& scheme,
                                                   const LabeledInterval& i,
                                                   const std::string& where) {
  std::map<std::string, db::LabelGroup> groupOf;
  for (const auto& l : scheme.labels) groupOf.emplace(l.key, l.group);
  std::vector<std::string> keys;
  const std::pair<const std::vector<std::string>*, db::LabelGroup> lists[] = {
      {&i.basis, db::LabelGroup::kBasis},
      {&i.situation, db::LabelGroup::kSituation},
      {&i.result, db::LabelGroup::kResult}};
  for (const auto& [list, group] : lists) {
    for (const std::string& k : *list) {
      const auto it = groupOf.find(k);
      if (it == groupOf.end()) {
        return Error{where + ": unknown label '" + k + "' (scheme " + scheme.name + ")"};
      }
      if (it->second != group) {
        return Error{where + ": label '" + k + "' belongs to the " + db::toString(it->second) +
                     " labels, not " + db::toString(group)};
      }
      keys.push_back(k);
    }
  }
  return keys;
}

db::KickEvent eventFromInterval(std::int64_t logId, const LabeledInterval& i) {
  db::KickEvent e;
  e.robotLogId = logId;
  e.beginFrame = i.begin;
  e.endFrame = i.end;
  e.action = i.type;
  e.poseX = i.poseX / 1000.0;
  e.poseY = i.poseY / 1000.0;
  e.poseRot = i.poseR;
  e.ballX = i.ballX / 1000.0;
  e.ballY = i.ballY / 1000.0;
  return e;
}

core::Status importIntervals(db::Database& db, const db::LabelScheme& scheme, std::int64_t logId,
                             const std::string& annotator,
                             const std::vector<LabeledInterval>& intervals,
                             const std::string& where, const LabelImportOptions& options,
                             LabelImportSummary& summary) {
  for (std::size_t k = 0; k < intervals.size(); ++k) {
    const LabeledInterval& i = intervals[k];
    const std::string at = where + ".intervals[" + std::to_string(k) + "]";
    auto keys = checkedKeys(scheme, i, at);
    if (!keys) return Error{keys.error()};
    auto event = db.findKickEvent(logId, i.begin);
    if (!event) return Error{event.error()};
    if (!event->has_value()) {
      return Error{at + ": no kick event of this robot log begins at frame " +
                   std::to_string(i.begin)};
    }
    if (auto s = writeAnnotation(db, scheme, (*event)->id, annotator, std::move(*keys), i.comment,
                                 options.replace, summary);
        !s) {
      return s;
    }
  }
  return core::Ok{};
}

// Every begin frame an entry's intervals name (over all annotators).
std::set<std::int64_t> beginFrames(const RobotLogLabels& log) {
  std::set<std::int64_t> out;
  for (const auto& [annotator, intervals] : log) {
    for (const auto& i : intervals) out.insert(i.begin);
  }
  return out;
}

std::string archiveLogPath(const std::string& key, std::size_t index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02zu", index);
  return "labels-archive/" + key + "/" + buf;
}

// Finds the stored robot log for archive entry `index` of a stored game.
core::Result<std::int64_t> matchLog(db::Database& db, const db::Game& game, const std::string& key,
                                    std::size_t index, const RobotLogLabels& entry,
                                    std::set<std::int64_t>& used, const std::string& where) {
  auto logs = db.robotLogs(game.id);
  if (!logs) return Error{logs.error()};
  for (const db::RobotLog& l : *logs) {
    if (l.path == archiveLogPath(key, index)) {
      used.insert(l.id);
      return l.id;
    }
  }
  const std::set<std::int64_t> frames = beginFrames(entry);
  for (const db::RobotLog& l : *logs) {
    if (used.count(l.id) != 0) continue;
    auto events = db.kickEvents(l.id);
    if (!events) return Error{events.error()};
    std::set<std::int64_t> have;
    for (const auto& e : *events) have.insert(e.beginFrame);
    bool all = true;
    for (std::int64_t f : frames) all = all && have.count(f) != 0;
    if (all) {
      used.insert(l.id);
      return l.id;
    }
  }
  return Error{where + ": no stored robot log of " + key +
               " has kick events beginning at all of this entry's interval frames"};
}

core::Status importArchive(db::Database& db, const db::LabelScheme& scheme,
                           const LabelArchive& archive, const std::string& source,
                           const LabelImportOptions& options, LabelImportSummary& summary) {
  for (const auto& [key, entries] : archive) {
    const auto [name, half] = splitGameKey(key);
    const std::string where = source + ": " + key;
    auto stored = db.findGame(name, half);
    if (!stored) return Error{stored.error()};
    const bool create = !stored->has_value();
    db::Game game;
    if (create) {
      game.name = name;
      game.half = half;
      game.groupTag = groupTagFor(options.groups, name, half);
      auto id = db.upsertGame(game);
      if (!id) return Error{id.error()};
      game.id = *id;
      ++summary.gamesCreated;
    } else {
      game = **stored;
      if (auto s = applyGroup(db, game, options.groups); !s) return s;
    }
    std::set<std::int64_t> used;
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const std::string at = where + "[" + std::to_string(k) + "]";
      std::int64_t logId = 0;
      if (create) {
        db::RobotLog log;
        log.gameId = game.id;
        log.path = archiveLogPath(key, k);
        auto id = db.upsertRobotLog(log);
        if (!id) return Error{id.error()};
        logId = *id;
        ++summary.robotLogsCreated;
        std::set<std::int64_t> made;
        for (const auto& [annotator, intervals] : entries[k]) {
          for (const LabeledInterval& i : intervals) {
            if (!made.insert(i.begin).second) continue;
            if (auto e = db.upsertKickEvent(eventFromInterval(logId, i)); !e) {
              return Error{e.error()};
            }
            ++summary.eventsCreated;
          }
        }
      } else {
        auto id = matchLog(db, game, key, k, entries[k], used, at);
        if (!id) return Error{id.error()};
        logId = *id;
      }
      for (const auto& [annotator, intervals] : entries[k]) {
        const std::string who = options.annotator.empty() ? annotator : options.annotator;
        if (auto s = importIntervals(db, scheme, logId, who, intervals, at + "." + annotator,
                                     options, summary);
            !s) {
          return s;
        }
      }
    }
  }
  return core::Ok{};
}

// .../<game>/<half>/<robotlog>/labels-<annotator>.json
core::Status importPerLog(db::Database& db, const db::LabelScheme& scheme,
                          const std::vector<LabeledInterval>& intervals, const fs::path& source,
                          const LabelImportOptions& options, LabelImportSummary& summary) {
  const std::string file = source.string();
  std::string annotator = options.annotator;
  const std::string stem = source.stem().string();
  if (annotator.empty() && stem.starts_with("labels-")) annotator = stem.substr(7);
  if (annotator.empty()) {
    return Error{file +
                 ": the file does not name its annotator (labels-<annotator>.json); "
                 "pass --annotator NAME"};
  }
  const fs::path logDir = source.parent_path();
  // A label file next to an imported game.log belongs to that log, whatever the layout.
  {
    std::error_code ec;
    const fs::path sibling = fs::weakly_canonical(fs::absolute(logDir / "game.log"), ec);
    auto games = db.games();
    if (!games) return Error{games.error()};
    for (const db::Game& g : *games) {
      auto logs = db.robotLogs(g.id);
      if (!logs) return Error{logs.error()};
      for (const db::RobotLog& l : *logs) {
        if (fs::weakly_canonical(l.path, ec) != sibling) continue;
        if (auto s = applyGroup(db, g, options.groups); !s) return s;
        return importIntervals(db, scheme, l.id, annotator, intervals, file, options, summary);
      }
    }
  }
  const std::string logName = logDir.filename().string();
  const std::string halfName = logDir.parent_path().filename().string();
  const std::string gameName = logDir.parent_path().parent_path().filename().string();
  if (logName.empty() || halfName.empty() || gameName.empty()) {
    return Error{file + ": expected the layout <game>/<half>/<robotlog>/labels-<annotator>.json"};
  }
  const int half = splitGameKey("x-" + halfName).second;
  auto game = db.findGame(gameName, half);
  if (!game) return Error{game.error()};
  if (!game->has_value()) {
    return Error{file + ": game '" + gameName + "' half " + std::to_string(half) +
                 " is not imported; import the game first (or import the merged archive)"};
  }
  if (auto s = applyGroup(db, **game, options.groups); !s) return s;
  auto logs = db.robotLogs((*game)->id);
  if (!logs) return Error{logs.error()};
  const db::RobotLog* match = nullptr;
  for (const db::RobotLog& l : *logs) {
    if (fs::path(l.path).parent_path().filename() == logName) match = &l;
  }
  if (match == nullptr) {
    return Error{file + ": robot log '" + logName + "' of game '" + gameName + "' half " +
                 std::to_string(half) + " is not imported"};
  }
  return importIntervals(db, scheme, match->id, annotator, intervals, file, options, summary);
}

}  // namespace

core::Result<LabelImportSummary> importLabelsText(db::Database& db, const std::string& text,
                                                  const fs::path& source,
                                                  const LabelImportOptions& options) {
  if (source.extension() == ".csv") return labels_detail::importCsv(db, text, source, options);
  const std::string file = source.string();
  const auto firstBrace = text.find_first_not_of(" \t\r\n");
  if (firstBrace == std::string::npos || text[firstBrace] != '{') {
    return Error{file + ": not a label file (expected a JSON object or a .csv file)"};
  }
  bool perLog = false;
  try {
    const auto j = nlohmann::json::parse(text);
    perLog = j.is_object() && j.contains("intervals");
  } catch (const nlohmann::json::exception& e) {
    return Error{file + ": " + e.what()};
  }
  LabelImportSummary summary;
  auto tx = db.begin();
  if (!tx) return Error{tx.error()};
  auto scheme = ensureLabelScheme(db, options.scheme);
  if (!scheme) return Error{scheme.error()};
  if (perLog) {
    auto intervals = parseIntervals(text, file);
    if (!intervals) return Error{intervals.error()};
    if (auto s = importPerLog(db, *scheme, *intervals, source, options, summary); !s) {
      return Error{s.error()};
    }
  } else {
    auto archive = parseLabelArchive(text, file);
    if (!archive) return Error{archive.error()};
    if (auto s = importArchive(db, *scheme, *archive, file, options, summary); !s) {
      return Error{s.error()};
    }
  }
  if (auto c = tx->commit(); !c) return Error{c.error()};
  return summary;
}

core::Result<LabelImportSummary> importLabels(db::Database& db, const fs::path& file,
                                              const LabelImportOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file.string() + ": cannot open label file"};
  std::ostringstream text;
  text << in.rdbuf();
  return importLabelsText(db, text.str(), file, options);
}

}  // namespace kicklab::replay
