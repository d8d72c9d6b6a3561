// Label import/export as CSV (RFC 4180): one row per event × annotator, one 0/1 column per label.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "internal.h"
#include "kicklab/base/utf8.h"
#include "kicklab/core/action.h"
#include "kicklab/db/transaction.h"
#include "kicklab/labels/io.h"
#include "kicklab/labels/scheme.h"

namespace kicklab::labels::labels_detail {

using core::Error;

namespace {

const std::vector<std::string> kLeading = {
    "game",     "half",      "event",       "date",
    "team_a",   "team_b",    "group",       "robot_log",
    "player",   "robot",     "begin_frame", "end_frame",
    "begin_ms", "end_ms",    "action",      "logged_best_action",
    "pose_x",   "pose_y",    "pose_rot",    "ball_x",
    "ball_y",   "annotator", "scheme"};

std::string quote(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Shortest text that reads back as the same double.
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Splits CSV text into rows of fields; errors name the line.
core::Result<std::vector<std::vector<std::string>>> parseCsv(const std::string& text,
                                                             const std::string& source) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, fieldStarted = false;
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && !fieldStarted) {
      quoted = true;
      fieldStarted = true;
    } else if (c == ',') {
      row.push_back(std::move(field));
      field.clear();
      fieldStarted = false;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      row.push_back(std::move(field));
      field.clear();
      fieldStarted = false;
      if (!(row.size() == 1 && row[0].empty())) rows.push_back(std::move(row));
      row.clear();
      ++line;
    } else {
      field += c;
      fieldStarted = true;
    }
  }
  if (quoted) return Error{source + ":" + std::to_string(line) + ": unterminated quoted field"};
  if (fieldStarted || !row.empty()) {
    row.push_back(std::move(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

template <typename T>
bool parseNumber(const std::string& s, T& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// The numbers of one row, each checked: integers for frames and times (u32 of a robot log,
// begin <= end), finite positions (|x| <= 1 km) and rotations (|r| <= 2 pi), known actions.
core::Status parseRow(const std::vector<std::string>& row, db::Game& g, db::RobotLog& log,
                      db::KickEvent& e, const std::string& at) {
  const auto column = [&](std::size_t k) { return kLeading[k] + " '" + row[k] + "'"; };
  const auto integer = [&](std::size_t k, auto& out) -> core::Status {
    if (!parseNumber(row[k], out)) return Error{at + ": " + column(k) + " is not an integer"};
    return core::Ok{};
  };
  for (const auto& s : {integer(1, g.half), integer(8, log.playerNumber), integer(10, e.beginFrame),
                        integer(11, e.endFrame), integer(12, e.beginMs), integer(13, e.endMs)}) {
    if (!s) return s;
  }
  constexpr std::int64_t kMaxU32 = 4294967295;
  const std::pair<std::size_t, std::pair<std::int64_t, std::int64_t>> ranges[] = {
      {10, {0, kMaxU32}},
      {11, {e.beginFrame, kMaxU32}},
      {12, {0, kMaxU32}},
      {13, {e.beginMs, kMaxU32}}};
  const std::int64_t values[] = {e.beginFrame, e.endFrame, e.beginMs, e.endMs};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& [col, range] = ranges[k];
    if (values[k] < range.first || values[k] > range.second) {
      return Error{
          at + ": " + column(col) +
          (k % 2 == 1 && values[k] < range.first ? " is before the begin" : " is out of range")};
    }
  }
  double* const reals[] = {&e.poseX, &e.poseY, &e.poseRot, &e.ballX, &e.ballY};
  for (std::size_t k = 0; k < 5; ++k) {
    const std::size_t col = 16 + k;
    const double limit = col == 18 ? 2.0 * 3.141592653589793 : 1000.0;
    if (!parseNumber(row[col], *reals[k]) || !std::isfinite(*reals[k]) ||
        std::abs(*reals[k]) > limit) {
      return Error{at + ": " + column(col) + " is not a number in range"};
    }
  }
  static const std::set<std::string> kActions = {"turn", "kick_short", "kick_long", "sidekick_left",
                                                 "sidekick_right"};
  if (kActions.count(row[14]) == 0) {
    return Error{at + ": unknown action '" + row[14] +
                 "' (turn, kick_short, kick_long, sidekick_left, sidekick_right)"};
  }
  if (!row[15].empty() && !core::parseActionType(row[15])) {
    return Error{at + ": unknown logged_best_action '" + row[15] + "'"};
  }
  return core::Ok{};
}

}  // namespace

core::Result<std::string> exportCsv(db::Database& db) {
  auto rows = db.eventAnnotations();
  if (!rows) return Error{rows.error()};
  // Label columns: the keys of every scheme in use, in scheme order, schemes by name.
  std::set<std::string> schemeNames;
  for (const auto& r : *rows) schemeNames.insert(r.annotation.scheme);
  std::vector<std::string> keys;
  std::map<std::string, std::set<std::string>> keysOf;
  for (const std::string& name : schemeNames) {
    auto s = db.labelScheme(name);
    if (!s) return Error{s.error()};
    if (!s->has_value()) return Error{db.path() + ": label scheme '" + name + "' missing"};
    for (const auto& l : (*s)->labels) {
      keysOf[name].insert(l.key);
      if (std::find(keys.begin(), keys.end(), l.key) == keys.end()) keys.push_back(l.key);
    }
  }
  std::string out;
  for (const auto& h : kLeading) out += h + ",";
  for (const auto& k : keys) out += quote(k) + ",";
  out += "comment\n";
  for (const auto& r : *rows) {
    const std::vector<std::string> cells = {r.game.name,
                                            std::to_string(r.game.half),
                                            r.game.event,
                                            r.game.date,
                                            r.game.teamA,
                                            r.game.teamB,
                                            r.game.groupTag,
                                            r.robotLog.path,
                                            std::to_string(r.robotLog.playerNumber),
                                            r.robotLog.robotName,
                                            std::to_string(r.event.beginFrame),
                                            std::to_string(r.event.endFrame),
                                            std::to_string(r.event.beginMs),
                                            std::to_string(r.event.endMs),
                                            r.event.action,
                                            r.event.loggedBestAction,
                                            exact(r.event.poseX),
                                            exact(r.event.poseY),
                                            exact(r.event.poseRot),
                                            exact(r.event.ballX),
                                            exact(r.event.ballY),
                                            r.annotation.annotator,
                                            r.annotation.scheme};
    for (const auto& c : cells) out += quote(c) + ",";
    const std::set<std::string> set(r.annotation.labels.begin(), r.annotation.labels.end());
    const auto& inScheme = keysOf[r.annotation.scheme];
    for (const auto& k : keys) {
      out += inScheme.count(k) == 0 ? "" : (set.count(k) != 0 ? "1" : "0");
      out += ",";
    }
    out += quote(r.annotation.comment) + "\n";
  }
  return out;
}

core::Result<LabelImportSummary> importCsv(db::Database& db, const std::string& text,
                                           const std::filesystem::path& source,
                                           const LabelImportOptions& options) {
  const std::string file = source.string();
  // Text stored must be well-formed UTF-8 (issue 26): an export would fail on it later.
  if (const auto bad = base::firstInvalidUtf8(text); bad != std::string_view::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(bad), '\n');
    return Error{file + ":" + std::to_string(line) + ": not valid UTF-8 (byte " +
                 std::to_string(bad + 1) + " of the file); save it as UTF-8"};
  }
  auto rows = parseCsv(text, file);
  if (!rows) return Error{rows.error()};
  if (rows->empty()) return Error{file + ": empty CSV file"};
  const std::vector<std::string>& header = rows->front();
  if (header.size() < kLeading.size() + 1 ||
      !std::equal(kLeading.begin(), kLeading.end(), header.begin()) || header.back() != "comment") {
    return Error{file + ":1: header must start with " + kLeading.front() +
                 ",...,scheme and end "
                 "with comment (as written by replay labels export --format csv)"};
  }
  const std::vector<std::string> keys(header.begin() + static_cast<long>(kLeading.size()),
                                      header.end() - 1);
  for (std::size_t a = 0; a < header.size(); ++a)
    for (std::size_t b = a + 1; b < header.size(); ++b)
      if (header[a] == header[b])
        return Error{file + ":1: column '" + header[a] + "' appears twice (columns " +
                     std::to_string(a + 1) + " and " + std::to_string(b + 1) + ")"};
  LabelImportSummary summary;
  // The first line of each (game, half, robot log, begin frame, annotator), and of each game
  // this import creates (its later rows must describe it alike).
  std::map<std::tuple<std::string, int, std::string, std::int64_t, std::string>, std::size_t>
      lineOfRow;
  std::map<std::pair<std::string, int>, std::size_t> lineOfNewGame;
  std::set<std::int64_t> createdLogs;
  auto tx = db.begin();
  if (!tx) return Error{tx.error()};
  std::map<std::string, db::LabelScheme> schemes;
  for (std::size_t n = 1; n < rows->size(); ++n) {
    const auto& row = (*rows)[n];
    const std::string at = file + ":" + std::to_string(n + 1);
    if (row.size() != header.size()) {
      return Error{at + ": " + std::to_string(row.size()) + " fields, header has " +
                   std::to_string(header.size())};
    }
    db::Game g;
    db::RobotLog log;
    db::KickEvent e;
    if (auto s = parseRow(row, g, log, e, at); !s) return Error{s.error()};
    g.name = row[0];
    g.event = row[2];
    g.date = row[3];
    g.teamA = row[4];
    g.teamB = row[5];
    const std::string mapped = groupTagFor(options.groups, g.name, g.half);
    g.groupTag = mapped.empty() ? row[6] : mapped;
    log.path = row[7];
    log.robotName = row[9];
    e.action = row[14];
    e.loggedBestAction = row[15];
    const std::string annotator = options.annotator.empty() ? row[21] : options.annotator;
    const std::string schemeName = row[22];

    if (log.path.empty()) return Error{at + ": robot_log is empty"};
    const auto key = std::make_tuple(g.name, g.half, log.path, e.beginFrame, annotator);
    if (const auto [it, first] = lineOfRow.emplace(key, n + 1); !first) {
      return Error{at + ": the same event and annotator as line " + std::to_string(it->second) +
                   " (robot_log " + log.path + ", begin_frame " + std::to_string(e.beginFrame) +
                   ", annotator " + annotator + ")"};
    }

    auto stored = db.findGame(g.name, g.half);
    if (!stored) return Error{stored.error()};
    if (!stored->has_value() && g.half != 1 && g.half != 2) {
      return Error{at + ": half '" + row[1] + "' is not 1 or 2"};
    }
    if (!stored->has_value()) {
      ++summary.gamesCreated;
      lineOfNewGame[{g.name, g.half}] = n + 1;
    } else {
      // A label import does not change a game: its other columns must be what is stored.
      const db::Game& was = **stored;
      const auto newGame = lineOfNewGame.find({g.name, g.half});
      const std::string where = newGame != lineOfNewGame.end()
                                    ? "line " + std::to_string(newGame->second) + "'s"
                                    : "the stored game's";
      for (const auto& [column, value, storedValue] :
           {std::tuple{"event", g.event, was.event}, std::tuple{"date", g.date, was.date},
            std::tuple{"team_a", g.teamA, was.teamA}, std::tuple{"team_b", g.teamB, was.teamB}}) {
        if (value != storedValue) {
          return Error{at + ": " + column + " '" + value + "' differs from " + where + " '" +
                       storedValue + "' (game " + g.name + " half " + std::to_string(g.half) +
                       "; a label import does not change a game)"};
        }
      }
      if (mapped.empty()) g.groupTag.clear();  // keep the stored tag unless a mapping says so
    }
    auto gameId = db.upsertGame(g);
    if (!gameId) return Error{gameId.error()};
    log.gameId = *gameId;
    auto storedLog = db.findRobotLog(*gameId, log.path);
    if (!storedLog) return Error{storedLog.error()};
    std::int64_t logId = 0;
    // Strict about a log stored before this import; one this import created grows by row.
    const bool logStored = storedLog->has_value() && createdLogs.count((*storedLog)->id) == 0;
    if (storedLog->has_value()) {
      const db::RobotLog& was = **storedLog;
      if (was.playerNumber != log.playerNumber || was.robotName != log.robotName) {
        return Error{at + ": player " + row[8] + " robot '" + log.robotName + "', but the stored " +
                     log.path + " is player " + std::to_string(was.playerNumber) + " robot '" +
                     was.robotName + "'"};
      }
      logId = was.id;
    } else {
      auto id = db.upsertRobotLog(log);
      if (!id) return Error{id.error()};
      logId = *id;
      createdLogs.insert(logId);
      ++summary.robotLogsCreated;
    }
    e.robotLogId = logId;
    auto storedEvent = db.findKickEvent(logId, e.beginFrame);
    if (!storedEvent) return Error{storedEvent.error()};
    std::int64_t eventId = 0;
    if (storedEvent->has_value()) {
      const db::KickEvent& was = **storedEvent;
      if (was.action != e.action || was.endFrame != e.endFrame) {
        return Error{at + ": " + e.action + " at frames " + std::to_string(e.beginFrame) + "-" +
                     std::to_string(e.endFrame) + ", but the stored event of " + log.path +
                     " there is a " + was.action + " at frames " + std::to_string(was.beginFrame) +
                     "-" + std::to_string(was.endFrame)};
      }
      eventId = was.id;
    } else if (logStored) {
      // The log's events are what its import found (or an earlier label file created): a row
      // naming another one is a mistake, as in a JSON file.
      return Error{at + ": no kick event of " + log.path + " begins at frame " +
                   std::to_string(e.beginFrame)};
    } else {
      auto id = db.upsertKickEvent(e);
      if (!id) return Error{id.error()};
      eventId = *id;
      ++summary.eventsCreated;
    }

    auto it = schemes.find(schemeName);
    if (it == schemes.end()) {
      auto s = ensureLabelScheme(db, schemeName);
      if (!s) return Error{at + ": " + s.error()};
      it = schemes.emplace(schemeName, std::move(*s)).first;
    }
    std::set<std::string> known;
    for (const auto& l : it->second.labels) {
      known.insert(l.key);
      if (std::find(keys.begin(), keys.end(), l.key) == keys.end()) {
        return Error{at + ": the header has no column for label '" + l.key + "' of scheme " +
                     schemeName + " (its value would be lost)"};
      }
    }
    std::vector<std::string> labels;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const std::string& v = row[kLeading.size() + k];
      if (v.empty() || v == "0") continue;
      if (v != "1") return Error{at + ": column " + keys[k] + ": expected 0, 1 or empty"};
      if (known.count(keys[k]) == 0) {
        return Error{at + ": unknown label '" + keys[k] + "' (scheme " + schemeName + ")"};
      }
      labels.push_back(keys[k]);
    }
    if (auto s = writeAnnotation(db, it->second, eventId, annotator, std::move(labels), row.back(),
                                 options.replace, summary);
        !s) {
      return Error{at + ": " + s.error()};
    }
  }
  if (auto c = tx->commit(); !c) return Error{c.error()};
  return summary;
}

}  // namespace kicklab::labels::labels_detail
