#include "schema.h"

namespace kicklab::db::detail {

namespace {

// Version 1: games, media, robot logs, sync, kick events, label schemes, annotations, audit.
const std::vector<std::string_view> kVersion1 = {
    R"(CREATE TABLE games(
         id INTEGER PRIMARY KEY,
         name TEXT NOT NULL,
         half INTEGER NOT NULL DEFAULT 0,
         event TEXT NOT NULL DEFAULT '',
         date TEXT NOT NULL DEFAULT '',
         team_a TEXT NOT NULL DEFAULT '',
         team_b TEXT NOT NULL DEFAULT '',
         group_tag TEXT NOT NULL DEFAULT '',
         UNIQUE(name, half)))",
    R"(CREATE TABLE videos(
         id INTEGER PRIMARY KEY,
         game_id INTEGER NOT NULL REFERENCES games(id),
         path TEXT NOT NULL,
         size_bytes INTEGER NOT NULL DEFAULT 0,
         mtime_ns INTEGER NOT NULL DEFAULT 0,
         hash TEXT NOT NULL DEFAULT '',
         UNIQUE(game_id, path)))",
    R"(CREATE TABLE robot_logs(
         id INTEGER PRIMARY KEY,
         game_id INTEGER NOT NULL REFERENCES games(id),
         path TEXT NOT NULL,
         content_hash TEXT NOT NULL DEFAULT '',
         player_number INTEGER NOT NULL DEFAULT 0,
         robot_name TEXT NOT NULL DEFAULT '',
         first_frame INTEGER NOT NULL DEFAULT 0,
         last_frame INTEGER NOT NULL DEFAULT 0,
         begin_ms INTEGER NOT NULL DEFAULT 0,
         end_ms INTEGER NOT NULL DEFAULT 0,
         UNIQUE(game_id, path)))",
    R"(CREATE TABLE sync_results(
         id INTEGER PRIMARY KEY,
         robot_log_id INTEGER NOT NULL REFERENCES robot_logs(id),
         offset_ms REAL NOT NULL,
         drift REAL NOT NULL,
         method TEXT NOT NULL,
         residual_ms REAL NOT NULL,
         anchors_json TEXT NOT NULL DEFAULT '[]',
         created_ms INTEGER NOT NULL))",
    R"(CREATE INDEX sync_results_log ON sync_results(robot_log_id))",
    R"(CREATE TABLE kick_events(
         id INTEGER PRIMARY KEY,
         robot_log_id INTEGER NOT NULL REFERENCES robot_logs(id),
         begin_frame INTEGER NOT NULL,
         end_frame INTEGER NOT NULL,
         begin_ms INTEGER NOT NULL,
         end_ms INTEGER NOT NULL,
         action TEXT NOT NULL,
         logged_best_action TEXT NOT NULL DEFAULT '',
         pose_x REAL NOT NULL DEFAULT 0,
         pose_y REAL NOT NULL DEFAULT 0,
         pose_rot REAL NOT NULL DEFAULT 0,
         ball_x REAL NOT NULL DEFAULT 0,
         ball_y REAL NOT NULL DEFAULT 0,
         UNIQUE(robot_log_id, begin_frame)))",
    R"(CREATE TABLE label_schemes(
         id INTEGER PRIMARY KEY,
         name TEXT NOT NULL UNIQUE,
         description TEXT NOT NULL DEFAULT ''))",
    R"(CREATE TABLE labels(
         id INTEGER PRIMARY KEY,
         scheme_id INTEGER NOT NULL REFERENCES label_schemes(id),
         key TEXT NOT NULL,
         grp TEXT NOT NULL CHECK(grp IN ('basis', 'situation', 'result')),
         text TEXT NOT NULL DEFAULT '',
         hotkey TEXT NOT NULL DEFAULT '',
         ord INTEGER NOT NULL DEFAULT 0,
         UNIQUE(scheme_id, key)))",
    R"(CREATE TABLE annotations(
         id INTEGER PRIMARY KEY,
         event_id INTEGER NOT NULL REFERENCES kick_events(id),
         annotator TEXT NOT NULL,
         scheme_id INTEGER NOT NULL REFERENCES label_schemes(id),
         comment TEXT NOT NULL DEFAULT '',
         updated_ms INTEGER NOT NULL,
         UNIQUE(event_id, annotator)))",
    R"(CREATE TABLE annotation_labels(
         annotation_id INTEGER NOT NULL REFERENCES annotations(id),
         label_id INTEGER NOT NULL REFERENCES labels(id),
         PRIMARY KEY(annotation_id, label_id)) WITHOUT ROWID)",
    R"(CREATE TABLE audit(
         id INTEGER PRIMARY KEY,
         at_ms INTEGER NOT NULL,
         actor TEXT NOT NULL,
         action TEXT NOT NULL,
         entity TEXT NOT NULL,
         entity_id INTEGER NOT NULL,
         detail TEXT NOT NULL DEFAULT ''))",
};

// Version 2: replayed decisions per parameter set; the audit trail becomes append-only.
const std::vector<std::string_view> kVersion2 = {
    R"(CREATE TABLE replayed_decisions(
         id INTEGER PRIMARY KEY,
         event_id INTEGER NOT NULL REFERENCES kick_events(id),
         parameter_set TEXT NOT NULL,
         chosen_action TEXT NOT NULL,
         per_action_json TEXT NOT NULL DEFAULT '{}',
         seed INTEGER NOT NULL DEFAULT 0,
         UNIQUE(event_id, parameter_set)))",
    R"(CREATE INDEX annotations_annotator ON annotations(annotator))",
    R"(CREATE TRIGGER audit_no_update BEFORE UPDATE ON audit
       BEGIN SELECT RAISE(ABORT, 'audit is append-only'); END)",
    R"(CREATE TRIGGER audit_no_delete BEFORE DELETE ON audit
       BEGIN SELECT RAISE(ABORT, 'audit is append-only'); END)",
};

// Version 3: other files of a game (GameController logs), found by import and read by sync.
const std::vector<std::string_view> kVersion3 = {
    R"(CREATE TABLE game_files(
         id INTEGER PRIMARY KEY,
         game_id INTEGER NOT NULL REFERENCES games(id),
         kind TEXT NOT NULL,
         path TEXT NOT NULL,
         UNIQUE(game_id, path)))",
};

// Version 4: a video may be several chapter files of one recording (issue 12). Every video
// stored before is one file: its own first chapter.
const std::vector<std::string_view> kVersion4 = {
    R"(CREATE TABLE video_chapters(
         video_id INTEGER NOT NULL REFERENCES videos(id),
         chapter INTEGER NOT NULL,
         path TEXT NOT NULL,
         size_bytes INTEGER NOT NULL DEFAULT 0,
         mtime_ns INTEGER NOT NULL DEFAULT 0,
         PRIMARY KEY(video_id, chapter)) WITHOUT ROWID)",
    R"(INSERT INTO video_chapters(video_id, chapter, path, size_bytes, mtime_ns)
       SELECT id, 0, path, size_bytes, mtime_ns FROM videos)",
};

// Version 5: what a sync result rests on, so that a later, worse automatic result does not
// supersede it unasked (issue 14). Rows stored before: basis unknown, whistles unknown (-1).
const std::vector<std::string_view> kVersion5 = {
    R"(ALTER TABLE sync_results ADD COLUMN basis TEXT NOT NULL DEFAULT '')",
    R"(ALTER TABLE sync_results ADD COLUMN uncertainty_ms REAL NOT NULL DEFAULT 0)",
    R"(ALTER TABLE sync_results ADD COLUMN video_whistles INTEGER NOT NULL DEFAULT -1)",
};

// Version 6: label suggestions from the evidence in the logs (issue 16), apart from annotations.
const std::vector<std::string_view> kVersion6 = {
    R"(CREATE TABLE suggestions(
         event_id INTEGER NOT NULL REFERENCES kick_events(id),
         label_key TEXT NOT NULL,
         value TEXT NOT NULL CHECK(value IN ('yes', 'no', 'unknown')),
         confidence REAL NOT NULL CHECK(confidence >= 0 AND confidence <= 1),
         evidence TEXT NOT NULL DEFAULT '',
         rules TEXT NOT NULL DEFAULT '',
         PRIMARY KEY(event_id, label_key)) WITHOUT ROWID)",
};

// Version 7: every media file known by size and content hash (issue 17), so that a shared
// database finds a machine's own copy of the game folder (pipeline/media.h). Rows stored
// before: size 0 and hash '' = unknown, found by their stored path only.
const std::vector<std::string_view> kVersion7 = {
    R"(ALTER TABLE robot_logs ADD COLUMN size_bytes INTEGER NOT NULL DEFAULT 0)",
    R"(ALTER TABLE game_files ADD COLUMN size_bytes INTEGER NOT NULL DEFAULT 0)",
    R"(ALTER TABLE game_files ADD COLUMN content_hash TEXT NOT NULL DEFAULT '')",
    R"(ALTER TABLE video_chapters ADD COLUMN hash TEXT NOT NULL DEFAULT '')",
};

}  // namespace

const std::vector<std::vector<std::string_view>>& migrationSteps() {
  static const std::vector<std::vector<std::string_view>> steps = {
      kVersion1, kVersion2, kVersion3, kVersion4, kVersion5, kVersion6, kVersion7};
  return steps;
}

namespace {

// PostgreSQL's form of SQLite's append-only audit triggers (version 2), plus a notification per
// audited table at commit, so that open apps follow other annotators' changes (LISTEN). The
// payload is only the table name: PostgreSQL sends one notification per distinct payload and
// transaction, however many rows it audited.
const std::vector<std::string_view> kPostgresVersion2Triggers = {
    R"(CREATE FUNCTION kicklab_audit_append_only() RETURNS trigger LANGUAGE plpgsql AS $$
       BEGIN RAISE EXCEPTION 'audit is append-only'; END $$)",
    R"(CREATE TRIGGER audit_no_change BEFORE UPDATE OR DELETE ON audit
       FOR EACH ROW EXECUTE FUNCTION kicklab_audit_append_only())",
    R"(CREATE TRIGGER audit_no_truncate BEFORE TRUNCATE ON audit
       FOR EACH STATEMENT EXECUTE FUNCTION kicklab_audit_append_only())",
    R"(CREATE FUNCTION kicklab_notify_change() RETURNS trigger LANGUAGE plpgsql AS $$
       BEGIN PERFORM pg_notify('kicklab_changes', NEW.entity); RETURN NULL; END $$)",
    R"(CREATE TRIGGER audit_notify AFTER INSERT ON audit
       FOR EACH ROW EXECUTE FUNCTION kicklab_notify_change())",
};

bool identifierChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

// `sql` with every whole-word occurrence of `from` (case-sensitive: SQLite's DDL here writes
// types in upper case, column names in lower case) replaced by `to`.
std::string replaceWord(const std::string& sql, std::string_view from, std::string_view to) {
  std::string out;
  std::size_t i = 0;
  while (i < sql.size()) {
    const std::size_t at = sql.find(from, i);
    if (at == std::string::npos) break;
    const bool starts = at == 0 || !identifierChar(sql[at - 1]);
    const std::size_t end = at + from.size();
    const bool ends = end == sql.size() || !identifierChar(sql[end]);
    out.append(sql, i, at - i);
    out.append(starts && ends ? to : from);
    i = end;
  }
  out.append(sql, i, std::string::npos);
  return out;
}

std::string toPostgres(std::string_view sqlite) {
  std::string sql(sqlite);
  sql = replaceWord(sql, "INTEGER PRIMARY KEY",
                    "BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY");
  sql = replaceWord(sql, "INTEGER", "BIGINT");
  sql = replaceWord(sql, "REAL", "DOUBLE PRECISION");
  sql = replaceWord(sql, "TEXT", "TEXT COLLATE \"C\"");
  return replaceWord(sql, "WITHOUT ROWID", "");
}

}  // namespace

std::vector<std::string> migrationSql(int index, Dialect dialect) {
  const auto& step = migrationSteps().at(static_cast<std::size_t>(index));
  std::vector<std::string> out;
  for (std::string_view sql : step) {
    if (dialect == Dialect::kSqlite) {
      out.emplace_back(sql);
    } else if (sql.find("CREATE TRIGGER") == std::string_view::npos) {
      out.push_back(toPostgres(sql));
    }
  }
  if (dialect == Dialect::kPostgres && index == 1) {
    for (std::string_view sql : kPostgresVersion2Triggers) out.emplace_back(sql);
  }
  return out;
}

const std::vector<std::string_view>& tablesInOrder() {
  static const std::vector<std::string_view> tables = {
      "games",         "videos",       "video_chapters", "game_files",
      "robot_logs",    "sync_results", "kick_events",    "replayed_decisions",
      "label_schemes", "labels",       "annotations",    "annotation_labels",
      "suggestions",   "audit"};
  return tables;
}

}  // namespace kicklab::db::detail
