// Upserts by natural key and reads of games, media, robot logs, sync results, kick events,
// replayed decisions and label schemes.

#include <functional>

#include "database_impl.h"
#include "kicklab/db/database.h"
#include "kicklab/db/transaction.h"

namespace kicklab::db {

namespace {

using detail::Query;
using Binder = std::function<void(Query&)>;

// Runs `upsertSql` (INSERT ... ON CONFLICT DO UPDATE ... WHERE <changed> RETURNING id) in its
// own transaction. A returned row means the row was inserted or changed, which is audited; no
// row means it was already up to date, and `selectSql` finds its id.
Result<std::int64_t> upsertRow(Database& db, Database::Impl& impl, const std::string& upsertSql,
                               const Binder& bindUpsert, const std::string& selectSql,
                               const Binder& bindSelect, const std::string& entity,
                               const std::string& detail) {
  auto tx = db.begin();
  if (!tx) return Error{tx.error()};
  auto s = impl.prepare(upsertSql, "upsert " + entity);
  if (!s) return Error{s.error()};
  std::int64_t id = 0;
  bool changed = false;
  {
    Query q(*s);
    bindUpsert(q);
    const int rc = q.step();
    if (rc == detail::kRow) {
      id = q.i64(0);
      changed = true;
      while (q.step() == detail::kRow) {
      }
    } else if (rc != detail::kDone) {
      return impl.error("upsert " + entity + " " + detail);
    }
  }
  if (!changed) {
    auto sel = impl.prepare(selectSql, "find " + entity);
    if (!sel) return Error{sel.error()};
    Query q(*sel);
    bindSelect(q);
    if (q.step() != detail::kRow) return impl.error("find " + entity + " " + detail);
    id = q.i64(0);
  } else if (auto a = impl.audit("import", "upsert", entity, id, detail); !a) {
    return Error{a.error()};
  }
  if (auto c = tx->commit(); !c) return Error{c.error()};
  return id;
}

// Keeps the stored text when the new one is empty.
std::string keep(const std::string& column) {
  return column + " = CASE WHEN excluded." + column + " = '' THEN cur." + column +
         " ELSE excluded." + column + " END";
}
std::string differs(const std::string& column) {
  return "(excluded." + column + " <> '' AND excluded." + column + " IS DISTINCT FROM cur." +
         column + ")";
}
// The same for a number where 0 means unknown (sizes stored before v7).
std::string keepNonZero(const std::string& column) {
  return column + " = CASE WHEN excluded." + column + " = 0 THEN cur." + column +
         " ELSE excluded." + column + " END";
}
std::string differsNonZero(const std::string& column) {
  return "(excluded." + column + " <> 0 AND excluded." + column + " IS DISTINCT FROM cur." +
         column + ")";
}

Game readGame(const Query& q, int c) {
  Game g;
  g.id = q.i64(c);
  g.name = q.text(c + 1);
  g.half = q.i32(c + 2);
  g.event = q.text(c + 3);
  g.date = q.text(c + 4);
  g.teamA = q.text(c + 5);
  g.teamB = q.text(c + 6);
  g.groupTag = q.text(c + 7);
  return g;
}
const char* const kGameColumns = "id, name, half, event, date, team_a, team_b, group_tag";

RobotLog readRobotLog(const Query& q, int c) {
  RobotLog r;
  r.id = q.i64(c);
  r.gameId = q.i64(c + 1);
  r.path = q.text(c + 2);
  r.contentHash = q.text(c + 3);
  r.playerNumber = q.i32(c + 4);
  r.robotName = q.text(c + 5);
  r.firstFrame = q.i64(c + 6);
  r.lastFrame = q.i64(c + 7);
  r.beginMs = q.i64(c + 8);
  r.endMs = q.i64(c + 9);
  return r;
}
const char* const kRobotLogColumns =
    "id, game_id, path, content_hash, player_number, robot_name, first_frame, last_frame, "
    "begin_ms, end_ms";
// kRobotLogColumns and the size (v7; 0 = unknown before) as column 10.
std::string robotLogColumnsWithSize(int version) {
  return std::string(kRobotLogColumns) + (version >= 7 ? ", size_bytes" : ", 0");
}
RobotLog readRobotLogWithSize(const Query& q) {
  RobotLog r = readRobotLog(q, 0);
  r.sizeBytes = q.i64(10);
  return r;
}

KickEvent readKickEvent(const Query& q, int c) {
  KickEvent e;
  e.id = q.i64(c);
  e.robotLogId = q.i64(c + 1);
  e.beginFrame = q.i64(c + 2);
  e.endFrame = q.i64(c + 3);
  e.beginMs = q.i64(c + 4);
  e.endMs = q.i64(c + 5);
  e.action = q.text(c + 6);
  e.loggedBestAction = q.text(c + 7);
  e.poseX = q.f64(c + 8);
  e.poseY = q.f64(c + 9);
  e.poseRot = q.f64(c + 10);
  e.ballX = q.f64(c + 11);
  e.ballY = q.f64(c + 12);
  return e;
}
const char* const kKickEventColumns =
    "id, robot_log_id, begin_frame, end_frame, begin_ms, end_ms, action, logged_best_action, "
    "pose_x, pose_y, pose_rot, ball_x, ball_y";

ReplayedDecision readDecision(const Query& q) {
  ReplayedDecision d;
  d.id = q.i64(0);
  d.eventId = q.i64(1);
  d.parameterSet = q.text(2);
  d.chosenAction = q.text(3);
  d.perActionJson = q.text(4);
  d.seed = static_cast<std::uint64_t>(q.i64(5));
  return d;
}

// Collects every row of a query into a vector.
template <typename T, typename Read>
Result<std::vector<T>> readAll(Database::Impl& impl, const std::string& sql, const Binder& bind,
                               const std::string& what, Read read) {
  auto s = impl.prepare(sql, what);
  if (!s) return Error{s.error()};
  Query q(*s);
  bind(q);
  std::vector<T> out;
  int rc = detail::kRow;
  while ((rc = q.step()) == detail::kRow) out.push_back(read(q));
  if (rc != detail::kDone) return impl.error(what);
  return out;
}

template <typename T>
Result<std::optional<T>> first(Result<std::vector<T>> all) {
  if (!all) return Error{all.error()};
  if (all->empty()) return std::optional<T>{};
  return std::optional<T>{std::move(all->front())};
}

const Binder kNoBind = [](Query&) {};

}  // namespace

Result<std::int64_t> Database::upsertGame(const Game& g) {
  if (g.name.empty()) return impl_->error("upsert game", "empty game name");
  const std::string sql =
      "INSERT INTO games AS cur(name, half, event, date, team_a, team_b, group_tag) "
      "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7) ON CONFLICT(name, half) DO UPDATE SET " +
      keep("event") + ", " + keep("date") + ", " + keep("team_a") + ", " + keep("team_b") + ", " +
      keep("group_tag") + " WHERE " + differs("event") + " OR " + differs("date") + " OR " +
      differs("team_a") + " OR " + differs("team_b") + " OR " + differs("group_tag") +
      " RETURNING id";
  return upsertRow(
      *this, *impl_, sql,
      [&](Query& q) {
        q.bind(1, g.name).bind(2, g.half).bind(3, g.event).bind(4, g.date).bind(5, g.teamA);
        q.bind(6, g.teamB).bind(7, g.groupTag);
      },
      "SELECT id FROM games WHERE name = ?1 AND half = ?2",
      [&](Query& q) { q.bind(1, g.name).bind(2, g.half); }, "games",
      g.name + " half " + std::to_string(g.half));
}

Result<std::int64_t> Database::upsertVideo(const Video& v) {
  std::vector<VideoChapter> chapters = v.chapters;
  if (chapters.empty()) chapters.push_back({v.path, v.sizeBytes, v.mtimeNs, v.hash});
  if (chapters.front().path != v.path)
    return impl_->error("upsert video " + v.path, "its first chapter is " + chapters.front().path);
  auto version = schemaVersion();
  if (!version) return Error{version.error()};
  if (*version < 4 && chapters.size() > 1)
    return impl_->error("upsert video " + v.path, "chapters need schema version 4");
  auto tx = begin();
  if (!tx) return Error{tx.error()};
  const std::string sql =
      "INSERT INTO videos AS cur(game_id, path, size_bytes, mtime_ns, hash) VALUES(?1, ?2, ?3, ?4, "
      "?5) "
      "ON CONFLICT(game_id, path) DO UPDATE SET size_bytes = excluded.size_bytes, "
      "mtime_ns = excluded.mtime_ns, " +
      keep("hash") +
      " WHERE cur.size_bytes IS DISTINCT FROM excluded.size_bytes OR cur.mtime_ns IS DISTINCT FROM "
      "excluded.mtime_ns OR " +
      differs("hash") + " RETURNING id";
  auto id = upsertRow(
      *this, *impl_, sql,
      [&](Query& q) {
        q.bind(1, v.gameId).bind(2, v.path).bind(3, v.sizeBytes).bind(4, v.mtimeNs).bind(5, v.hash);
      },
      "SELECT id FROM videos WHERE game_id = ?1 AND path = ?2",
      [&](Query& q) { q.bind(1, v.gameId).bind(2, v.path); }, "videos", v.path);
  if (!id) return id;
  if (*version < 4) {
    if (auto c = tx->commit(); !c) return Error{c.error()};
    return id;
  }
  // Chapter rows: changed ones are audited, surplus ones (fewer chapters found) removed.
  // v7: each chapter's content hash ("" keeps the stored one).
  const std::string chapterSql =
      *version >= 7
          ? "INSERT INTO video_chapters AS cur(video_id, chapter, path, size_bytes, mtime_ns, "
            "hash) VALUES(?1, ?2, ?3, ?4, ?5, ?6) ON CONFLICT(video_id, chapter) DO UPDATE SET "
            "path = excluded.path, size_bytes = excluded.size_bytes, mtime_ns = "
            "excluded.mtime_ns, " +
                keep("hash") +
                " WHERE cur.path IS DISTINCT FROM excluded.path OR cur.size_bytes IS DISTINCT "
                "FROM excluded.size_bytes OR cur.mtime_ns IS DISTINCT FROM excluded.mtime_ns OR " +
                differs("hash") + " RETURNING chapter"
          : "INSERT INTO video_chapters AS cur(video_id, chapter, path, size_bytes, mtime_ns) "
            "VALUES(?1, ?2, ?3, ?4, ?5) ON CONFLICT(video_id, chapter) DO UPDATE SET "
            "path = excluded.path, size_bytes = excluded.size_bytes, mtime_ns = excluded.mtime_ns "
            "WHERE cur.path IS DISTINCT FROM excluded.path OR cur.size_bytes IS DISTINCT FROM "
            "excluded.size_bytes OR "
            "cur.mtime_ns IS DISTINCT FROM excluded.mtime_ns RETURNING chapter";
  for (size_t c = 0; c < chapters.size(); ++c) {
    const VideoChapter& ch = chapters[c];
    auto up = impl_->prepare(chapterSql, "upsert video chapter");
    if (!up) return Error{up.error()};
    Query q(*up);
    q.bind(1, *id).bind(2, static_cast<std::int64_t>(c)).bind(3, ch.path);
    q.bind(4, ch.sizeBytes).bind(5, ch.mtimeNs);
    if (*version >= 7) q.bind(6, ch.hash);
    const int rc = q.step();
    if (rc == detail::kRow) {
      while (q.step() == detail::kRow) {
      }
      if (auto a = impl_->audit("import", "upsert", "video_chapters", *id,
                                "chapter " + std::to_string(c + 1) + ": " + ch.path);
          !a)
        return Error{a.error()};
    } else if (rc != detail::kDone) {
      return impl_->error("upsert video chapter " + ch.path);
    }
  }
  {
    auto del = impl_->prepare("DELETE FROM video_chapters WHERE video_id = ?1 AND chapter >= ?2",
                              "remove surplus video chapters");
    if (!del) return Error{del.error()};
    Query q(*del);
    q.bind(1, *id).bind(2, static_cast<std::int64_t>(chapters.size()));
    if (q.step() != detail::kDone) return impl_->error("remove surplus chapters of " + v.path);
  }
  // A later chapter stored as a video of its own (imported before chapters were recognised).
  for (size_t c = 1; c < chapters.size(); ++c) {
    std::int64_t stale = 0;
    {
      auto find =
          impl_->prepare("SELECT id FROM videos WHERE game_id = ?1 AND path = ?2", "find videos");
      if (!find) return Error{find.error()};
      Query q(*find);
      q.bind(1, v.gameId).bind(2, chapters[c].path);
      if (q.step() == detail::kRow) stale = q.i64(0);
    }
    if (stale == 0 || stale == *id) continue;
    for (const char* remove :
         {"DELETE FROM video_chapters WHERE video_id = ?1", "DELETE FROM videos WHERE id = ?1"}) {
      auto del = impl_->prepare(remove, "remove a chapter stored as a video");
      if (!del) return Error{del.error()};
      Query q(*del);
      q.bind(1, stale);
      if (q.step() != detail::kDone) return impl_->error("remove video " + chapters[c].path);
    }
    if (auto a = impl_->audit(
            "import", "delete", "videos", stale,
            chapters[c].path + " is chapter " + std::to_string(c + 1) + " of " + v.path);
        !a)
      return Error{a.error()};
  }
  if (auto c = tx->commit(); !c) return Error{c.error()};
  return id;
}

Result<std::int64_t> Database::upsertRobotLog(const RobotLog& r) {
  auto version = schemaVersion();
  if (!version) return Error{version.error()};
  const bool v7 = *version >= 7;
  // v7 adds the size (0 keeps the stored one); before, the statement is v6's.
  const std::string sql =
      std::string(
          "INSERT INTO robot_logs AS cur(game_id, path, content_hash, player_number, "
          "robot_name, first_frame, last_frame, begin_ms, end_ms") +
      (v7 ? ", size_bytes) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10) "
          : ") VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9) ") +
      "ON CONFLICT(game_id, path) DO UPDATE SET " + keep("content_hash") + ", " +
      keep("robot_name") + (v7 ? ", " + keepNonZero("size_bytes") : std::string()) +
      ", player_number = excluded.player_number, first_frame = excluded.first_frame, "
      "last_frame = excluded.last_frame, begin_ms = excluded.begin_ms, end_ms = excluded.end_ms "
      "WHERE " +
      differs("content_hash") + " OR " + differs("robot_name") +
      " OR cur.player_number IS DISTINCT FROM excluded.player_number OR cur.first_frame IS "
      "DISTINCT FROM "
      "excluded.first_frame OR cur.last_frame IS DISTINCT FROM excluded.last_frame OR cur.begin_ms "
      "IS DISTINCT FROM "
      "excluded.begin_ms OR cur.end_ms IS DISTINCT FROM excluded.end_ms" +
      (v7 ? " OR " + differsNonZero("size_bytes") : std::string()) + " RETURNING id";
  return upsertRow(
      *this, *impl_, sql,
      [&](Query& q) {
        q.bind(1, r.gameId).bind(2, r.path).bind(3, r.contentHash).bind(4, r.playerNumber);
        q.bind(5, r.robotName).bind(6, r.firstFrame).bind(7, r.lastFrame).bind(8, r.beginMs);
        q.bind(9, r.endMs);
        if (v7) q.bind(10, r.sizeBytes);
      },
      "SELECT id FROM robot_logs WHERE game_id = ?1 AND path = ?2",
      [&](Query& q) { q.bind(1, r.gameId).bind(2, r.path); }, "robot_logs", r.path);
}

Result<std::int64_t> Database::upsertKickEvent(const KickEvent& e) {
  const std::string sql =
      "INSERT INTO kick_events AS cur(robot_log_id, begin_frame, end_frame, begin_ms, end_ms, "
      "action, "
      "logged_best_action, pose_x, pose_y, pose_rot, ball_x, ball_y) "
      "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12) "
      "ON CONFLICT(robot_log_id, begin_frame) DO UPDATE SET end_frame = excluded.end_frame, "
      "begin_ms = excluded.begin_ms, end_ms = excluded.end_ms, " +
      keep("action") + ", " + keep("logged_best_action") +
      ", pose_x = excluded.pose_x, pose_y = excluded.pose_y, pose_rot = excluded.pose_rot, "
      "ball_x = excluded.ball_x, ball_y = excluded.ball_y WHERE cur.end_frame IS DISTINCT FROM "
      "excluded.end_frame OR cur.begin_ms IS DISTINCT FROM excluded.begin_ms OR cur.end_ms IS "
      "DISTINCT FROM excluded.end_ms "
      "OR " +
      differs("action") + " OR " + differs("logged_best_action") +
      " OR cur.pose_x IS DISTINCT FROM excluded.pose_x OR cur.pose_y IS DISTINCT FROM "
      "excluded.pose_y OR cur.pose_rot IS DISTINCT FROM "
      "excluded.pose_rot OR cur.ball_x IS DISTINCT FROM excluded.ball_x OR cur.ball_y IS DISTINCT "
      "FROM excluded.ball_y "
      "RETURNING id";
  return upsertRow(
      *this, *impl_, sql,
      [&](Query& q) {
        q.bind(1, e.robotLogId).bind(2, e.beginFrame).bind(3, e.endFrame).bind(4, e.beginMs);
        q.bind(5, e.endMs).bind(6, e.action).bind(7, e.loggedBestAction).bind(8, e.poseX);
        q.bind(9, e.poseY).bind(10, e.poseRot).bind(11, e.ballX).bind(12, e.ballY);
      },
      "SELECT id FROM kick_events WHERE robot_log_id = ?1 AND begin_frame = ?2",
      [&](Query& q) { q.bind(1, e.robotLogId).bind(2, e.beginFrame); }, "kick_events",
      "log " + std::to_string(e.robotLogId) + " frame " + std::to_string(e.beginFrame));
}

Result<std::int64_t> Database::upsertReplayedDecision(const ReplayedDecision& d) {
  const std::string sql =
      "INSERT INTO replayed_decisions AS cur(event_id, parameter_set, chosen_action, "
      "per_action_json, "
      "seed) VALUES(?1, ?2, ?3, ?4, ?5) ON CONFLICT(event_id, parameter_set) DO UPDATE SET "
      "chosen_action = excluded.chosen_action, per_action_json = excluded.per_action_json, "
      "seed = excluded.seed WHERE cur.chosen_action IS DISTINCT FROM excluded.chosen_action OR "
      "cur.per_action_json IS DISTINCT FROM excluded.per_action_json OR cur.seed IS DISTINCT FROM "
      "excluded.seed RETURNING id";
  return upsertRow(
      *this, *impl_, sql,
      [&](Query& q) {
        q.bind(1, d.eventId).bind(2, d.parameterSet).bind(3, d.chosenAction);
        q.bind(4, d.perActionJson).bind(5, static_cast<std::int64_t>(d.seed));
      },
      "SELECT id FROM replayed_decisions WHERE event_id = ?1 AND parameter_set = ?2",
      [&](Query& q) { q.bind(1, d.eventId).bind(2, d.parameterSet); }, "replayed_decisions",
      d.parameterSet + " event " + std::to_string(d.eventId));
}

Result<std::int64_t> Database::upsertLabelScheme(const LabelScheme& scheme) {
  if (scheme.name.empty()) return impl_->error("upsert label scheme", "empty scheme name");
  auto tx = begin();
  if (!tx) return Error{tx.error()};
  auto id = upsertRow(
      *this, *impl_,
      "INSERT INTO label_schemes AS cur(name, description) VALUES(?1, ?2) ON CONFLICT(name) DO "
      "UPDATE "
      "SET description = excluded.description WHERE cur.description IS DISTINCT FROM "
      "excluded.description "
      "RETURNING id",
      [&](Query& q) { q.bind(1, scheme.name).bind(2, scheme.description); },
      "SELECT id FROM label_schemes WHERE name = ?1", [&](Query& q) { q.bind(1, scheme.name); },
      "label_schemes", scheme.name);
  if (!id) return id;
  for (const LabelDef& l : scheme.labels) {
    if (l.key.empty()) return impl_->error("upsert label scheme " + scheme.name, "empty label key");
    auto labelId = upsertRow(
        *this, *impl_,
        "INSERT INTO labels AS cur(scheme_id, key, grp, text, hotkey, ord) VALUES(?1, ?2, ?3, ?4, "
        "?5, ?6) "
        "ON CONFLICT(scheme_id, key) DO UPDATE SET grp = excluded.grp, text = excluded.text, "
        "hotkey = excluded.hotkey, ord = excluded.ord WHERE cur.grp IS DISTINCT FROM excluded.grp "
        "OR cur.text IS "
        "DISTINCT FROM excluded.text OR cur.hotkey IS DISTINCT FROM excluded.hotkey OR cur.ord IS "
        "DISTINCT FROM excluded.ord "
        "RETURNING id",
        [&](Query& q) {
          q.bind(1, *id).bind(2, l.key).bind(3, toString(l.group)).bind(4, l.text);
          q.bind(5, l.hotkey).bind(6, l.order);
        },
        "SELECT id FROM labels WHERE scheme_id = ?1 AND key = ?2",
        [&](Query& q) { q.bind(1, *id).bind(2, l.key); }, "labels", scheme.name + "/" + l.key);
    if (!labelId) return labelId;
  }
  if (auto c = tx->commit(); !c) return Error{c.error()};
  return id;
}

Result<std::int64_t> Database::addSyncResult(const SyncResult& s) {
  auto version = schemaVersion();
  if (!version) return Error{version.error()};
  auto tx = begin();
  if (!tx) return Error{tx.error()};
  auto st = impl_->prepare(
      *version >= 5
          ? "INSERT INTO sync_results(robot_log_id, offset_ms, drift, method, residual_ms, "
            "anchors_json, created_ms, basis, uncertainty_ms, video_whistles) "
            "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10) RETURNING id"
          : "INSERT INTO sync_results(robot_log_id, offset_ms, drift, method, residual_ms, "
            "anchors_json, created_ms) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7) RETURNING id",
      "add sync result");
  if (!st) return Error{st.error()};
  std::int64_t id = 0;
  {
    Query q(*st);
    q.bind(1, s.robotLogId).bind(2, s.offsetMs).bind(3, s.drift).bind(4, s.method);
    q.bind(5, s.residualMs).bind(6, s.anchorsJson);
    q.bind(7, s.createdMs != 0 ? s.createdMs : impl_->nowMs());
    if (*version >= 5) q.bind(8, s.basis).bind(9, s.uncertaintyMs).bind(10, s.videoWhistles);
    if (q.step() != detail::kRow) return impl_->error("add sync result");
    id = q.i64(0);
    while (q.step() == detail::kRow) {
    }
  }
  if (auto a = impl_->audit("sync", "add", "sync_results", id, s.method); !a) {
    return Error{a.error()};
  }
  if (auto c = tx->commit(); !c) return Error{c.error()};
  return id;
}

Result<std::vector<Game>> Database::games() {
  return readAll<Game>(*impl_,
                       std::string("SELECT ") + kGameColumns + " FROM games ORDER BY name, half",
                       kNoBind, "list games", [](const Query& q) { return readGame(q, 0); });
}

Result<std::optional<Game>> Database::findGame(const std::string& name, int half) {
  return first(readAll<Game>(
      *impl_, std::string("SELECT ") + kGameColumns + " FROM games WHERE name = ?1 AND half = ?2",
      [&](Query& q) { q.bind(1, name).bind(2, half); }, "find game",
      [](const Query& q) { return readGame(q, 0); }));
}

Result<std::vector<Video>> Database::videos(std::int64_t gameId) {
  auto videos = readAll<Video>(
      *impl_,
      "SELECT id, game_id, path, size_bytes, mtime_ns, hash FROM videos WHERE game_id = ?1 "
      "ORDER BY path",
      [&](Query& q) { q.bind(1, gameId); }, "list videos",
      [](const Query& q) {
        return Video{q.i64(0), q.i64(1), q.text(2), q.i64(3), q.i64(4), q.text(5), {}};
      });
  if (!videos) return videos;
  auto version = schemaVersion();
  if (!version) return Error{version.error()};
  for (Video& v : *videos) {
    if (*version >= 4) {
      auto chapters = readAll<VideoChapter>(
          *impl_,
          std::string("SELECT path, size_bytes, mtime_ns, ") + (*version >= 7 ? "hash" : "''") +
              " FROM video_chapters WHERE video_id = ?1 ORDER BY chapter",
          [&](Query& q) { q.bind(1, v.id); }, "list video chapters",
          [](const Query& q) {
            return VideoChapter{q.text(0), q.i64(1), q.i64(2), q.text(3)};
          });
      if (!chapters) return Error{chapters.error()};
      v.chapters = std::move(*chapters);
    }
    if (v.chapters.empty()) v.chapters.push_back({v.path, v.sizeBytes, v.mtimeNs, v.hash});
    // Before v7 the first chapter's hash lives on the video only.
    if (v.chapters.front().hash.empty()) v.chapters.front().hash = v.hash;
  }
  return videos;
}

Result<std::vector<RobotLog>> Database::robotLogs(std::int64_t gameId) {
  auto version = schemaVersion();
  if (!version) return Error{version.error()};
  return readAll<RobotLog>(
      *impl_,
      "SELECT " + robotLogColumnsWithSize(*version) +
          " FROM robot_logs WHERE game_id = ?1 ORDER BY player_number, path",
      [&](Query& q) { q.bind(1, gameId); }, "list robot logs", readRobotLogWithSize);
}

Result<std::optional<RobotLog>> Database::findRobotLog(std::int64_t gameId,
                                                       const std::string& path) {
  auto version = schemaVersion();
  if (!version) return Error{version.error()};
  return first(readAll<RobotLog>(
      *impl_,
      "SELECT " + robotLogColumnsWithSize(*version) +
          " FROM robot_logs WHERE game_id = ?1 AND path = ?2",
      [&](Query& q) { q.bind(1, gameId).bind(2, path); }, "find robot log", readRobotLogWithSize));
}

Result<std::optional<RobotLog>> Database::robotLog(std::int64_t id) {
  auto version = schemaVersion();
  if (!version) return Error{version.error()};
  return first(readAll<RobotLog>(
      *impl_, "SELECT " + robotLogColumnsWithSize(*version) + " FROM robot_logs WHERE id = ?1",
      [&](Query& q) { q.bind(1, id); }, "find robot log", readRobotLogWithSize));
}

Result<std::vector<KickEvent>> Database::kickEvents(std::int64_t robotLogId) {
  return readAll<KickEvent>(
      *impl_,
      std::string("SELECT ") + kKickEventColumns +
          " FROM kick_events WHERE robot_log_id = ?1 ORDER BY begin_frame",
      [&](Query& q) { q.bind(1, robotLogId); }, "list kick events",
      [](const Query& q) { return readKickEvent(q, 0); });
}

Result<std::optional<KickEvent>> Database::findKickEvent(std::int64_t robotLogId,
                                                         std::int64_t beginFrame) {
  return first(readAll<KickEvent>(
      *impl_,
      std::string("SELECT ") + kKickEventColumns +
          " FROM kick_events WHERE robot_log_id = ?1 AND begin_frame = ?2",
      [&](Query& q) { q.bind(1, robotLogId).bind(2, beginFrame); }, "find kick event",
      [](const Query& q) { return readKickEvent(q, 0); }));
}

Result<std::optional<SyncResult>> Database::latestSync(std::int64_t robotLogId) {
  auto version = schemaVersion();
  if (!version) return Error{version.error()};
  const bool v5 = *version >= 5;
  return first(readAll<SyncResult>(
      *impl_,
      std::string("SELECT id, robot_log_id, offset_ms, drift, method, residual_ms, anchors_json, "
                  "created_ms, ") +
          (v5 ? "basis, uncertainty_ms, video_whistles" : "'', 0.0, -1") +
          " FROM sync_results WHERE robot_log_id = ?1 ORDER BY id DESC LIMIT 1",
      [&](Query& q) { q.bind(1, robotLogId); }, "read sync result",
      [](const Query& q) {
        return SyncResult{q.i64(0),  q.i64(1), q.f64(2),  q.f64(3), q.text(4), q.f64(5),
                          q.text(6), q.i64(7), q.text(8), q.f64(9), q.i32(10)};
      }));
}

Result<std::vector<ReplayedDecision>> Database::replayedDecisions(std::int64_t eventId) {
  return readAll<ReplayedDecision>(
      *impl_,
      "SELECT id, event_id, parameter_set, chosen_action, per_action_json, seed FROM "
      "replayed_decisions WHERE event_id = ?1 ORDER BY parameter_set",
      [&](Query& q) { q.bind(1, eventId); }, "list replayed decisions", readDecision);
}

Result<std::vector<ReplayedDecision>> Database::allReplayedDecisions() {
  return readAll<ReplayedDecision>(
      *impl_,
      "SELECT id, event_id, parameter_set, chosen_action, per_action_json, seed FROM "
      "replayed_decisions ORDER BY event_id, parameter_set",
      kNoBind, "list replayed decisions", readDecision);
}

Result<std::vector<std::string>> Database::labelSchemeNames() {
  return readAll<std::string>(*impl_, "SELECT name FROM label_schemes ORDER BY name", kNoBind,
                              "list label schemes", [](const Query& q) { return q.text(0); });
}

Result<std::optional<LabelScheme>> Database::labelScheme(const std::string& name) {
  auto head = first(readAll<LabelScheme>(
      *impl_, "SELECT id, name, description FROM label_schemes WHERE name = ?1",
      [&](Query& q) { q.bind(1, name); }, "read label scheme",
      [](const Query& q) {
        return LabelScheme{q.i64(0), q.text(1), q.text(2), {}};
      }));
  if (!head || !head->has_value()) return head;
  std::string groupError;
  auto labels = readAll<LabelDef>(
      *impl_,
      "SELECT key, grp, text, hotkey, ord FROM labels WHERE scheme_id = ?1 ORDER BY ord, key",
      [&](Query& q) { q.bind(1, (*head)->id); }, "read labels",
      [&](const Query& q) {
        auto group = parseLabelGroup(q.text(1));
        if (!group) groupError = group.error();
        return LabelDef{q.text(0), group ? *group : LabelGroup::kBasis, q.text(2), q.text(3),
                        q.i32(4)};
      });
  if (!labels) return Error{labels.error()};
  if (!groupError.empty()) return impl_->error("read labels of " + name, groupError);
  (*head)->labels = std::move(*labels);
  return head;
}

// Used by annotations.cpp for the joined report query.
namespace detail {
Game readGameAt(const Query& q, int c) {
  return readGame(q, c);
}
RobotLog readRobotLogAt(const Query& q, int c) {
  return readRobotLog(q, c);
}
KickEvent readKickEventAt(const Query& q, int c) {
  return readKickEvent(q, c);
}
}  // namespace detail

}  // namespace kicklab::db

namespace kicklab::db {

Result<std::int64_t> Database::upsertGameFile(const GameFile& f) {
  auto version = schemaVersion();
  if (!version) return Error{version.error()};
  const bool v7 = *version >= 7;
  const std::string sql =
      v7 ? "INSERT INTO game_files AS cur(game_id, kind, path, size_bytes, content_hash) "
           "VALUES(?1, ?2, ?3, ?4, ?5) ON CONFLICT(game_id, path) DO UPDATE SET kind = "
           "excluded.kind, " +
               keepNonZero("size_bytes") + ", " + keep("content_hash") +
               " WHERE cur.kind IS DISTINCT FROM excluded.kind OR " + differsNonZero("size_bytes") +
               " OR " + differs("content_hash") + " RETURNING id"
         : "INSERT INTO game_files AS cur(game_id, kind, path) VALUES(?1, ?2, ?3) "
           "ON CONFLICT(game_id, path) DO UPDATE SET kind = excluded.kind "
           "WHERE cur.kind IS DISTINCT FROM excluded.kind RETURNING id";
  return upsertRow(
      *this, *impl_, sql,
      [&](Query& q) {
        q.bind(1, f.gameId).bind(2, f.kind).bind(3, f.path);
        if (v7) q.bind(4, f.sizeBytes).bind(5, f.contentHash);
      },
      "SELECT id FROM game_files WHERE game_id = ?1 AND path = ?2",
      [&](Query& q) { q.bind(1, f.gameId).bind(2, f.path); }, "game_files", f.path);
}

Result<std::vector<GameFile>> Database::gameFiles(std::int64_t gameId) {
  auto version = schemaVersion();
  if (!version) return Error{version.error()};
  return readAll<GameFile>(
      *impl_,
      std::string("SELECT id, game_id, kind, path, ") +
          (*version >= 7 ? "size_bytes, content_hash" : "0, ''") +
          " FROM game_files WHERE game_id = ?1 ORDER BY path",
      [&](Query& q) { q.bind(1, gameId); }, "list game files",
      [](const Query& q) {
        return GameFile{q.i64(0), q.i64(1), q.text(2), q.text(3), q.i64(4), q.text(5)};
      });
}

}  // namespace kicklab::db
