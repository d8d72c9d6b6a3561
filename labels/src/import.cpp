// Label import: per-log interval files and the merged archive (CSV is in labels_csv.cpp).

#include <fnmatch.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "internal.h"
#include "kicklab/base/input_file.h"
#include "kicklab/db/transaction.h"
#include "kicklab/labels/io.h"
#include "kicklab/labels/scheme.h"
#include "kicklab/pipeline/import.h"
#include "kicklab/pipeline/label_archive.h"

namespace kicklab::labels {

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
  e.beginFrame = static_cast<std::int64_t>(i.begin);
  e.endFrame = static_cast<std::int64_t>(i.end);
  e.action = i.type;
  e.poseX = i.poseX / 1000.0;
  e.poseY = i.poseY / 1000.0;
  e.poseRot = i.poseR;
  e.ballX = i.ballX / 1000.0;
  e.ballY = i.ballY / 1000.0;
  return e;
}

// The labeling tool's cycle rate: its intervals are runs of 30 Hz behavior frames.
constexpr double kCyclesPerSecond = 30.0;

// An event of a list in seconds (the tool's types, FrameInfo.time / 1000) whose robot log is
// not stored: its times are the tool's; its frame numbers are not in the file and stand as
// time × 30 cycles/s, NaoTH's FrameInfo.frameNumber for a log without dropped cycles (they key
// the event until the log is imported: pipeline/label_archive.h).
db::KickEvent eventFromSeconds(std::int64_t logId, const LabeledInterval& i) {
  db::KickEvent e = eventFromInterval(logId, i);
  e.beginMs = std::llround(i.begin * 1000.0);
  e.endMs = std::llround(i.end * 1000.0);
  e.beginFrame = std::llround(i.begin * kCyclesPerSecond);
  e.endFrame = std::max<std::int64_t>(e.beginFrame, std::llround(i.end * kCyclesPerSecond) - 1);
  e.action = actionOfToolType(i.type);
  return e;
}

using pipeline::kToolTimeToleranceMs;

bool hasContent(const LabeledInterval& i) {
  return !i.basis.empty() || !i.situation.empty() || !i.result.empty() || !i.comment.empty();
}

std::string placeOf(const LabeledInterval& i, IntervalUnit unit) {
  if (unit != IntervalUnit::kSeconds) return "frame " + std::to_string(std::llround(i.begin));
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, i.begin);  // shortest: "248.462"
  return std::string(buf, r.ptr) + " s";
}

// The stored event an interval names, or an error saying why there is none.
core::Result<const db::KickEvent*> matchEvent(const std::vector<db::KickEvent>& events,
                                              const LabeledInterval& i, IntervalUnit unit) {
  const db::KickEvent* best = nullptr;
  if (unit == IntervalUnit::kSeconds) {
    const double ms = i.begin * 1000.0;
    double bestDistance = kToolTimeToleranceMs;
    for (const db::KickEvent& e : events) {
      const double d = std::abs(static_cast<double>(e.beginMs) - ms);
      if (d <= bestDistance) {
        bestDistance = d;
        best = &e;
      }
    }
    if (best == nullptr) {
      return Error{"no kick event of this robot log begins at " + placeOf(i, unit) +
                   " (FrameInfo.time within 1/30 s)"};
    }
    if (toolTypeOfAction(best->action) != i.type) {
      return Error{"type " + i.type + " at " + placeOf(i, unit) + ", but the event at frame " +
                   std::to_string(best->beginFrame) + " is a " + best->action + " (" +
                   toolTypeOfAction(best->action) + ")"};
    }
    return best;
  }
  const auto frame = static_cast<std::int64_t>(i.begin);
  for (const db::KickEvent& e : events)
    if (e.beginFrame == frame && static_cast<double>(frame) == i.begin) best = &e;
  if (best == nullptr)
    return Error{"no kick event of this robot log begins at " + placeOf(i, unit)};
  if (best->action != i.type) {
    return Error{"type " + i.type + " at " + placeOf(i, unit) + ", but the event there is a " +
                 best->action};
  }
  return best;
}

// The unit of a list whose content did not tell: frames if every labeled interval names an
// event by its first frame, else seconds if every one does by its time (labels_io.h); neither:
// frames, so that errors name the frame of KickLab's older files.
IntervalUnit resolveUnit(const std::vector<db::KickEvent>& events, const IntervalList& list) {
  if (list.unit != IntervalUnit::kUndecided) return list.unit;
  const auto all = [&](IntervalUnit unit) {
    for (const LabeledInterval& i : list.intervals)
      if (hasContent(i) && !matchEvent(events, i, unit)) return false;
    return true;
  };
  if (all(IntervalUnit::kFrames)) return IntervalUnit::kFrames;
  return all(IntervalUnit::kSeconds) ? IntervalUnit::kSeconds : IntervalUnit::kFrames;
}

// An interval that writes something: labels or a comment, or with --replace an empty "labels"
// object (which clears).
bool writes(const LabeledInterval& i, bool replace) {
  return i.type != "none" && (hasContent(i) || (replace && i.hasLabels));
}

// Whether every interval of the list that writes names an event of `events`.
bool allMatch(const std::vector<db::KickEvent>& events, const IntervalList& list, bool replace) {
  const IntervalUnit unit = resolveUnit(events, list);
  for (const LabeledInterval& i : list.intervals) {
    if (writes(i, replace) && !matchEvent(events, i, unit)) return false;
  }
  return true;
}

core::Status importIntervals(db::Database& db, const db::LabelScheme& scheme, std::int64_t logId,
                             const std::string& annotator, const IntervalList& list,
                             const std::string& where, const LabelImportOptions& options,
                             LabelImportSummary& summary) {
  auto events = db.kickEvents(logId);
  if (!events) return Error{events.error()};
  const IntervalUnit unit = resolveUnit(*events, list);
  for (std::size_t k = 0; k < list.intervals.size(); ++k) {
    const LabeledInterval& i = list.intervals[k];
    const std::string at = where + ".intervals[" + std::to_string(k) + "]";
    auto keys = checkedKeys(scheme, i, at);
    if (!keys) return Error{keys.error()};
    if (i.type == "none") {
      if (hasContent(i)) {
        return Error{at + ": labels on a 'none' interval (" + placeOf(i, unit) +
                     "); KickLab labels kick and turn events only"};
      }
      continue;
    }
    // Unlabeled intervals store nothing; with --replace an empty "labels" clears a stored one.
    const bool clears = options.replace && i.hasLabels;
    if (!hasContent(i) && !clears) continue;
    auto event = matchEvent(*events, i, unit);
    if (!event) {
      if (!hasContent(i)) continue;
      return Error{at + ": " + event.error()};
    }
    if (!hasContent(i)) {
      auto existing = db.annotation((*event)->id, annotator);
      if (!existing) return Error{existing.error()};
      if (!existing->has_value()) continue;
    }
    if (auto s = writeAnnotation(db, scheme, (*event)->id, annotator, std::move(*keys), i.comment,
                                 options.replace, summary);
        !s) {
      return s;
    }
  }
  return core::Ok{};
}

bool anyWrites(const RobotLogLabels& log, bool replace) {
  for (const auto& [annotator, list] : log)
    for (const auto& i : list.intervals)
      if (writes(i, replace)) return true;
  return false;
}

// A list in seconds cannot create events: frame numbers are unknown.
bool inSeconds(const RobotLogLabels& log) {
  for (const auto& [annotator, list] : log)
    if (list.unit == IntervalUnit::kSeconds) return true;
  return false;
}

std::string archiveLogPath(const std::string& key, std::size_t index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02zu", index);
  return "labels-archive/" + key + "/" + buf;
}

// Finds the stored robot log for archive entry `index` of a stored game.
core::Result<std::int64_t> matchLog(db::Database& db, const db::Game& game, const std::string& key,
                                    std::size_t index, const RobotLogLabels& entry, bool replace,
                                    std::set<std::int64_t>& used, const std::string& where) {
  auto logs = db.robotLogs(game.id);
  if (!logs) return Error{logs.error()};
  for (const db::RobotLog& l : *logs) {
    if (l.path == archiveLogPath(key, index)) {
      used.insert(l.id);
      return l.id;
    }
  }
  for (const db::RobotLog& l : *logs) {
    if (used.count(l.id) != 0) continue;
    auto events = db.kickEvents(l.id);
    if (!events) return Error{events.error()};
    bool all = true;
    for (const auto& [annotator, list] : entry) all = all && allMatch(*events, list, replace);
    if (all) {
      used.insert(l.id);
      return l.id;
    }
  }
  return Error{where + ": no stored robot log of " + key +
               " has kick events where all of this entry's labeled intervals begin (by frame or, "
               "in seconds, by FrameInfo.time within 1/30 s, and of the same type)"};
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
        // The game's robot logs are not stored: a stand-in log per entry holds its events,
        // from frame numbers (KickLab's older files) or from the tool's seconds; `replay
        // import` of the logs later joins it to its log (pipeline/label_archive.h).
        const bool seconds = inSeconds(entries[k]);
        db::RobotLog log;
        log.gameId = game.id;
        log.path = archiveLogPath(key, k);
        auto id = db.upsertRobotLog(log);
        if (!id) return Error{id.error()};
        logId = *id;
        ++summary.robotLogsCreated;
        std::map<std::int64_t, double> firstFrames;  // first frame -> begin of the interval
        for (const auto& [annotator, list] : entries[k]) {
          for (std::size_t n = 0; n < list.intervals.size(); ++n) {
            const LabeledInterval& i = list.intervals[n];
            if (seconds && i.type == "none") continue;  // the runs between kicks
            const db::KickEvent e =
                seconds ? eventFromSeconds(logId, i) : eventFromInterval(logId, i);
            const auto [it, added] = firstFrames.emplace(e.beginFrame, i.begin);
            if (!added) {
              if (it->second == i.begin) continue;  // the same interval of another annotator
              return Error{at + "." + annotator + ".intervals[" + std::to_string(n) + "]: begins " +
                           placeOf(i, list.unit) +
                           ", within one frame of another interval's begin"};
            }
            if (auto eventId = db.upsertKickEvent(e); !eventId) return Error{eventId.error()};
            ++summary.eventsCreated;
          }
        }
      } else {
        if (!anyWrites(entries[k], options.replace)) continue;
        auto id = matchLog(db, game, key, k, entries[k], options.replace, used, at);
        if (!id) return Error{id.error()};
        logId = *id;
      }
      for (const auto& [annotator, list] : entries[k]) {
        const std::string who = options.annotator.empty() ? annotator : options.annotator;
        if (auto s = importIntervals(db, scheme, logId, who, list, at + "." + annotator, options,
                                     summary);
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
                          const IntervalList& intervals, const fs::path& source,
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
  // A label file next to an imported game.log belongs to that log, whatever the layout: the log
  // stored at that path, else (a game folder copied elsewhere, issue 17) the one stored with
  // that game.log's size and content hash (schema v7).
  {
    std::error_code ec;
    const fs::path sibling = fs::weakly_canonical(fs::absolute(logDir / "game.log"), ec);
    auto games = db.games();
    if (!games) return Error{games.error()};
    std::vector<std::pair<db::Game, db::RobotLog>> all;
    for (const db::Game& g : *games) {
      auto logs = db.robotLogs(g.id);
      if (!logs) return Error{logs.error()};
      for (db::RobotLog& l : *logs) all.emplace_back(g, std::move(l));
    }
    const auto take = [&](const db::Game& g, const db::RobotLog& l) -> core::Status {
      if (auto s = applyGroup(db, g, options.groups); !s) return s;
      return importIntervals(db, scheme, l.id, annotator, intervals, file, options, summary);
    };
    for (const auto& [g, l] : all)
      if (fs::weakly_canonical(l.path, ec) == sibling) return take(g, l);
    const auto size = fs::is_regular_file(sibling, ec) ? fs::file_size(sibling, ec) : 0;
    std::optional<std::string> hash;
    for (const auto& [g, l] : all) {
      if (ec || size == 0 || l.sizeBytes != static_cast<std::int64_t>(size)) continue;
      if (!hash) {
        auto h = pipeline::fileFingerprint(sibling);
        hash = h ? *h : std::string();
      }
      if (!hash->empty() && *hash == l.contentHash) return take(g, l);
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

core::Result<LabelImportSummary> importLabelsText(db::Database& db, const std::string& content,
                                                  const fs::path& source,
                                                  const LabelImportOptions& options) {
  // A UTF-8 byte order mark (as editors on Windows write it) is not content.
  const std::string text = content.starts_with("\xEF\xBB\xBF") ? content.substr(3) : content;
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
  auto text = base::readInputFile(file, base::kRecordFileLimit, "label file");
  if (!text) return Error{text.error()};
  return importLabelsText(db, *text, file, options);
}

}  // namespace kicklab::labels
