#pragma once
// The KickLab database: one SQLite file (WAL mode, foreign keys on, busy timeout) or a database
// on a PostgreSQL server (a `postgresql://` URI, libpq syntax), with typed access. No SQLite or
// libpq type appears here.
//
// Contracts
// - open() creates a new file or initialises an empty server database (OpenMode::kCreate only)
//   or migrates an older KickLab schema (SQLite: PRAGMA user_version; PostgreSQL: the
//   kicklab_schema table) in one transaction, keeping all data (not kReadOnly). Both backends
//   get the same tables through the same numbered migrations. A newer schema version, a foreign
//   database or a corrupt file is refused with a one-line error and left byte-for-byte
//   unchanged.
// - PostgreSQL credentials come only from libpq (~/.pgpass, PGPASSFILE, service files, the
//   environment); a URI with a password is refused. path() and every error show the URI as
//   given. A lost server connection is re-established on the next call outside a transaction.
// - Every label change (setLabel, setComment, putAnnotation) is its own committed transaction
//   with audit rows, durable before the call returns (synchronous=FULL unless
//   OpenOptions::syncEveryCommit is false). Called inside an open
//   Transaction it becomes a savepoint of that transaction instead.
// - Upserts use natural keys (see records.h): re-importing never duplicates rows and never
//   drops annotations. Each upsert that changes a row appends an audit row.
// - Concurrency: several processes may use one database; writers serialise through SQLite's
//   lock with a busy timeout (OpenOptions::busyTimeoutMs), on PostgreSQL through one advisory
//   lock per database taken by every write transaction (readers never wait). A Database object is
//   not thread-safe: use one per thread.
// - All SQL runs through prepared statements with bound parameters.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kicklab/db/records.h"
#include "kicklab/db/result.h"
#include "kicklab/db/transaction.h"

namespace kicklab::db {

/// The schema version this build writes.
inline constexpr int kSchemaVersion = 7;

/// Who may create a database, and who may write it (issue 14: only the commands that fill a
/// database create one; commands that only read never write).
enum class OpenMode {
  /// Opens or creates the file; a 0-byte file is initialised as a new database (it holds
  /// nothing to lose). Migrates an older schema. For the commands that fill a database
  /// (`replay import`, `replay labels import`) and tests.
  kCreate,
  /// The file must already be a KickLab database: a missing path, a 0-byte file or an empty
  /// SQLite file is refused ("no such database (create it with replay import)"). Migrates an
  /// older schema. For commands that add to a database's games (sync, run).
  kExisting,
  /// As kExisting, but opened read-only (SQLITE_OPEN_READONLY): never writes the file and, when
  /// no -wal file exists, creates no -wal/-shm either (works in a read-only folder). An older
  /// schema is refused (migrating would write). For report and labels export.
  kReadOnly,
  /// The database must be new: a missing or 0-byte file; on a server, a database with no
  /// tables, or a KickLab schema with no games, label schemes or audit rows (left by a failed
  /// copy). Anything else is refused unchanged. For `replay db copy`.
  kNew,
};

struct OpenOptions {
  OpenMode mode = OpenMode::kCreate;
  /// Milliseconds to wait for another process's lock before failing with "database is locked".
  int busyTimeoutMs = 10000;
  /// Schema version to create or migrate to; lower than kSchemaVersion only for migration tests
  /// and tools. A file already newer than this is refused.
  int schemaVersion = kSchemaVersion;
  /// true: synchronous=FULL, every commit is fsynced (survives power loss). false:
  /// synchronous=NORMAL, a commit survives a killed or crashed process but the last commits may
  /// be lost on power loss (never corrupting the file).
  bool syncEveryCommit = true;
  /// Wall clock (ms since the Unix epoch) for updated/created/audit times; empty = system clock.
  std::function<std::int64_t()> nowMs;
  /// false: migrating writes no "migrate" audit rows (for copyDatabase, which copies the
  /// source's own audit trail).
  bool recordMigrations = true;
};

/// `spec` names a PostgreSQL database (starts with postgresql:// or postgres://), not a file.
bool isServerUri(const std::string& spec);

/// Whether the server database `uri` has no table at all in its schema (a command that then
/// initialises it and fails can give it back as it was: uninitialiseServer).
Result<bool> serverDatabaseIsEmpty(const std::string& uri);

/// Drops KickLab's tables and functions from the server database `uri` again, in one
/// transaction, when it holds nothing but what initialising wrote (no game, no label scheme, no
/// audit row but "migrate"); otherwise leaves it and says why. For a command that initialised
/// an empty server database and then failed (issue 26: it stayed initialised).
Status uninitialiseServer(const std::string& uri);

class Database {
 public:
  /// Opens or creates `path` (":memory:" for an in-memory database).
  static Result<Database> open(const std::string& path, const OpenOptions& options = {});

  Database(Database&&) noexcept;
  Database& operator=(Database&&) noexcept;
  ~Database();

  /// The file or the server URI, as given to open().
  const std::string& path() const;
  /// The database is on a PostgreSQL server.
  bool isServer() const;
  Result<int> schemaVersion();
  /// PRAGMA integrity_check; an error lists the first problems.
  Status integrityCheck();

  /// Starts a write transaction (BEGIN IMMEDIATE; a savepoint when one is already open). The
  /// guard rolls back in its destructor unless committed. The Database must outlive it.
  Result<Transaction> begin();

  // --- Upserts by natural key; each returns the row id. ---
  Result<std::int64_t> upsertGame(const Game& game);
  /// A video with its chapters (records.h): chapter rows follow `video.chapters` (surplus ones
  /// are removed), and a game's other video rows whose path is one of its later chapters (made
  /// by an import before chapters were recognised) are removed, so each file is stored once.
  /// Several chapters need schema v4 (an error before).
  Result<std::int64_t> upsertVideo(const Video& video);
  Result<std::int64_t> upsertRobotLog(const RobotLog& log);
  Result<std::int64_t> upsertKickEvent(const KickEvent& event);
  Result<std::int64_t> upsertReplayedDecision(const ReplayedDecision& decision);
  /// Inserts or updates the scheme and its labels (by key); labels no longer listed are kept
  /// (annotations may use them).
  Result<std::int64_t> upsertLabelScheme(const LabelScheme& scheme);
  /// Registers another file of a game (e.g. a GameController log) by (gameId, path).
  Result<std::int64_t> upsertGameFile(const GameFile& file);
  /// Appends a sync result (history is kept).
  Result<std::int64_t> addSyncResult(const SyncResult& sync);

  // --- Reads. ---
  Result<std::vector<Game>> games();
  Result<std::optional<Game>> findGame(const std::string& name, int half);
  Result<std::vector<Video>> videos(std::int64_t gameId);
  Result<std::vector<RobotLog>> robotLogs(std::int64_t gameId);
  /// The robot log with this row id; empty when there is none.
  Result<std::optional<RobotLog>> robotLog(std::int64_t id);
  Result<std::vector<GameFile>> gameFiles(std::int64_t gameId);
  Result<std::optional<RobotLog>> findRobotLog(std::int64_t gameId, const std::string& path);
  Result<std::vector<KickEvent>> kickEvents(std::int64_t robotLogId);
  Result<std::optional<KickEvent>> findKickEvent(std::int64_t robotLogId, std::int64_t beginFrame);
  Result<std::optional<SyncResult>> latestSync(std::int64_t robotLogId);
  Result<std::vector<ReplayedDecision>> replayedDecisions(std::int64_t eventId);
  /// All replayed decisions of all events.
  Result<std::vector<ReplayedDecision>> allReplayedDecisions();
  Result<std::vector<std::string>> labelSchemeNames();
  Result<std::optional<LabelScheme>> labelScheme(const std::string& name);
  Result<std::optional<Annotation>> annotation(std::int64_t eventId, const std::string& annotator);
  Result<std::vector<Annotation>> annotations(std::int64_t eventId);
  /// Every annotation with its event, robot log and game, ordered by game, log, event, annotator.
  Result<std::vector<EventAnnotation>> eventAnnotations();
  /// Audit rows with id > afterId, oldest first.
  Result<std::vector<AuditEntry>> audit(std::int64_t afterId = 0);

  // --- Label changes: each one committed (with its audit row) before the call returns. ---
  /// Sets (on) or clears one label. Unknown key for the scheme, unknown event, or an existing
  /// annotation made with another scheme: error, nothing changes. Setting a set label is a no-op.
  Status setLabel(const AnnotationRef& ref, const std::string& key, bool on);
  Status setComment(const AnnotationRef& ref, const std::string& comment);
  /// Makes the annotation exactly `labels` + `comment` (one audit row per changed label).
  Status putAnnotation(const AnnotationRef& ref, const std::vector<std::string>& labels,
                       const std::string& comment);

  /// Removes the annotator's annotation of the event (labels and comment), one audit row
  /// "remove_annotation"; none there: nothing changes. The undo of a first change to an event
  /// (issue 24): the event is unlabeled by this person again.
  Status removeAnnotation(const AnnotationRef& ref);
  /// Moves every annotation of event `from` (labels and comment) to event `to`, except that of
  /// an annotator who has one on `to` already: that one stays on `from`. One audit row
  /// "move_annotation" per moved annotation (by `actor`). Returns how many moved. The step that
  /// joins a label archive's events to the robot log's own once the log is imported (issue 25).
  Result<int> moveAnnotations(std::int64_t from, std::int64_t to, const std::string& actor);
  /// Removes a robot log with its kick events and everything stored on them (annotations with
  /// their labels, suggestions, replayed decisions) and its sync results; one audit row
  /// "remove_robot_log" naming what went. A label archive's stand-in log after its
  /// annotations moved to the imported log (issue 25).
  Status removeRobotLog(std::int64_t robotLogId, const std::string& actor);

  // --- Label suggestions (`replay suggest`), apart from people's annotations. ---
  /// Makes the event's suggestions exactly `suggestions` (all of `eventId`; keys unique), in one
  /// committed transaction with one audit row (actor kSuggestionAnnotator, action "suggest") per
  /// changed, added or removed label; unchanged suggestions write nothing, so recomputing is
  /// idempotent. A confidence outside 0..1, a duplicate key or an unknown event: error, nothing
  /// changes. Never touches annotations.
  Status putSuggestions(std::int64_t eventId, const std::vector<Suggestion>& suggestions);
  /// The event's suggestions by label key.
  Result<std::vector<Suggestion>> suggestions(std::int64_t eventId);
  /// Every suggestion, by event id and label key.
  Result<std::vector<Suggestion>> allSuggestions();

  // --- Other writers' changes (live collaboration). ---
  /// Starts watching for changes committed through other connections: LISTEN on PostgreSQL
  /// (every audit row notifies channel "kicklab_changes" at commit), PRAGMA data_version on
  /// SQLite.
  Status watchChanges();
  /// A socket that becomes readable when a PostgreSQL notification arrives; -1 for SQLite
  /// (poll othersChanged() on a timer instead).
  int changeSocket() const;
  /// Whether anything was committed (by others, on SQLite; by anyone, on PostgreSQL) since the
  /// last call, or the connection was re-established (changes may have been missed). An error
  /// when the server cannot be reached.
  Result<bool> othersChanged();

  struct Impl;
  /// The backend, for db/'s own functions (copy.h); opaque elsewhere.
  Impl& impl() { return *impl_; }

 private:
  explicit Database(std::unique_ptr<Impl> impl);
  Status migrate(int target, bool record);
  friend class Transaction;
  std::unique_ptr<Impl> impl_;
};

std::string toString(LabelGroup group);
/// "yes", "no" or "unknown".
std::string toString(SuggestedValue value);
/// The reverse; anything else is an error naming `text`.
Result<SuggestedValue> parseSuggestedValue(const std::string& text);
/// "basis", "situation" or "result"; anything else is an error naming `text`.
Result<LabelGroup> parseLabelGroup(const std::string& text);

}  // namespace kicklab::db
