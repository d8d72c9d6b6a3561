#pragma once
// Plain record structs stored in the KickLab database. `id` is the row id (0 = not stored yet);
// foreign ids name the parent row. Units are SI and field coordinates (origin at the centre, +x
// towards the opponent goal) unless a name says otherwise (`Ms` = milliseconds, `Ns` = ns).
// Fields added later carry a default (`= {}`), so brace-initialisations that name only the
// earlier ones stay valid.

#include <cstdint>
#include <string>
#include <vector>

namespace kicklab::db {

/// One half of one game. Natural key: (name, half).
struct Game {
  std::int64_t id = 0;
  std::string name;   ///< e.g. "2015-07-22_RC15_NaoDevils"
  int half = 0;       ///< 1 or 2; 0 = unknown
  std::string event;  ///< competition, e.g. "RC15"
  std::string date;   ///< ISO 8601 date, may be empty
  std::string teamA, teamB;
  std::string groupTag;  ///< free tag reports group by ("old"/"new"); an empty tag on upsert
                         ///< keeps the stored one
};

/// One file of a video recorded as several chapter files (schema v4).
struct VideoChapter {
  std::string path;
  std::int64_t sizeBytes = 0;
  std::int64_t mtimeNs = 0;  ///< file modification time, ns since the Unix epoch
  std::string hash = {};     ///< content hash (hex, pipeline::fileFingerprint); "" = unknown (v7)
};

/// A match video of a game: one recording, stored as one file or as chapter files that form one
/// video clock. Natural key: (gameId, path); `path`, `sizeBytes` and `mtimeNs` are the first
/// file's.
struct Video {
  std::int64_t id = 0;
  std::int64_t gameId = 0;
  std::string path;
  std::int64_t sizeBytes = 0;
  std::int64_t mtimeNs = 0;  ///< file modification time, ns since the Unix epoch
  std::string hash;          ///< content hash (hex) of the first file, may be empty
  /// Its files in recording order, the first being `path` (v4). Read back, a one-file video (and
  /// every video stored before v4) has one chapter: itself. Empty on upsert means one file.
  std::vector<VideoChapter> chapters;
};

/// Another file of a game, e.g. kind "gc_log" for a GameController log. Natural key:
/// (gameId, path).
struct GameFile {
  std::int64_t id = 0;
  std::int64_t gameId = 0;
  std::string kind;
  std::string path;
  std::int64_t sizeBytes = 0;    ///< 0 = unknown (stored before v7); 0 on upsert keeps the stored
  std::string contentHash = {};  ///< hex; "" = unknown (before v7); "" on upsert keeps the stored
};

/// One robot's behavior log of a game. Natural key: (gameId, path).
struct RobotLog {
  std::int64_t id = 0;
  std::int64_t gameId = 0;
  std::string path;
  std::string contentHash;  ///< hex, may be empty
  int playerNumber = 0;
  std::string robotName;  ///< e.g. "Nao0225"
  std::int64_t firstFrame = 0, lastFrame = 0;
  std::int64_t beginMs = 0, endMs = 0;  ///< log time span (ms since robot start)
  /// File size (v7); 0 = unknown (stored before v7), and 0 on upsert keeps the stored size.
  std::int64_t sizeBytes = 0;
};

/// A clock mapping for one robot log: t_video = (1 + drift) * t_log + offset. Append-only
/// history; the newest (highest id) is current.
struct SyncResult {
  std::int64_t id = 0;
  std::int64_t robotLogId = 0;
  double offsetMs = 0.0;
  double drift = 0.0;  ///< dimensionless
  std::string method;  ///< e.g. "whistle", "gc", "manual"
  double residualMs = 0.0;
  std::string anchorsJson = "[]";  ///< per-anchor residuals, JSON text (opaque to db)
  std::int64_t createdMs = 0;      ///< wall clock, ms since the Unix epoch; 0 = now
  // Schema v5 (issue 14: how good a stored result is, so a worse one does not replace it).
  std::string basis;         ///< one line: what the fit rests on; "" before v5
  double uncertaintyMs = 0;  ///< how far the mapping may be off (ms); 0 when unknown
  /// Whistles heard in the video that the mapping rests on (directly or through the
  /// GameController log's placement); -1 when unknown (stored before v5, or manual).
  int videoWhistles = -1;
};

/// A kick (or turn) interval extracted from a robot log. Natural key: (robotLogId, beginFrame).
struct KickEvent {
  std::int64_t id = 0;
  std::int64_t robotLogId = 0;
  std::int64_t beginFrame = 0, endFrame = 0;  ///< inclusive log frame numbers
  std::int64_t beginMs = 0, endMs = 0;        ///< log time (ms since robot start)
  std::string action;                         ///< executed: "kick_short", "sidekick_left", ...
  std::string loggedBestAction;               ///< attack.best_action at the first frame
  double poseX = 0.0, poseY = 0.0;            ///< robot position at the first frame (field, m)
  double poseRot = 0.0;                       ///< robot rotation (rad)
  double ballX = 0.0, ballY = 0.0;            ///< ball position at the first frame (field, m)
};

/// The decision a parameter set makes when replayed on an event. Natural key:
/// (eventId, parameterSet).
struct ReplayedDecision {
  std::int64_t id = 0;
  std::int64_t eventId = 0;
  std::string parameterSet;   ///< preset name, e.g. "rc15"
  std::string chosenAction;   ///< action name
  std::string perActionJson;  ///< per-action shares and potential, JSON text (opaque to db)
  std::uint64_t seed = 0;
};

enum class LabelGroup { kBasis, kSituation, kResult };

/// One boolean label of a scheme. Natural key: (scheme, key).
struct LabelDef {
  std::string key;  ///< e.g. "balldirection"
  LabelGroup group = LabelGroup::kBasis;
  std::string text;    ///< human-readable description
  std::string hotkey;  ///< one key, may be empty
  int order = 0;       ///< display order within the scheme
};

/// A label scheme (the 15-label default, the 17-label 2018 scheme, ...). Natural key: name.
struct LabelScheme {
  std::int64_t id = 0;
  std::string name;
  std::string description;
  std::vector<LabelDef> labels;  ///< sorted by order
};

/// What one annotator said about one event: the set labels (keys, in scheme order) and a comment.
struct Annotation {
  std::int64_t id = 0;
  std::int64_t eventId = 0;
  std::string annotator;
  std::string scheme;
  std::vector<std::string> labels;
  std::string comment;
  std::int64_t updatedMs = 0;  ///< wall clock of the last change, ms since the Unix epoch
};

/// Names an annotation: one event, one annotator, the scheme its label keys belong to.
/// A suggested label value: decided yes or no from the evidence, or unknown (the evidence cannot
/// decide it; a person must).
enum class SuggestedValue { kYes, kNo, kUnknown };

/// What `replay suggest` proposes for one label of one kick event. Natural key: (eventId, key).
/// Stored apart from people's annotations (table suggestions), under the reserved annotator
/// name kSuggestionAnnotator in reports.
struct Suggestion {
  std::int64_t eventId = 0;
  std::string key;  ///< label key of the scheme, e.g. "oppgoal"
  SuggestedValue value = SuggestedValue::kUnknown;
  double confidence = 0.0;  ///< 0..1: how sure the rule is of `value`
  std::string evidence;     ///< one line: what the value rests on
  std::string rules;        ///< the rule set that made it, "NAME vVERSION"
};

/// The annotator name of the suggestions; people cannot label under it.
inline constexpr const char* kSuggestionAnnotator = "auto";

struct AnnotationRef {
  std::int64_t eventId = 0;
  std::string annotator;
  std::string scheme;
};

/// One row of the append-only audit trail.
struct AuditEntry {
  std::int64_t id = 0;
  std::int64_t atMs = 0;
  std::string actor;   ///< annotator, or "import"
  std::string action;  ///< "set_label", "clear_label", "set_comment", "upsert_game", ...
  std::string entity;  ///< table name
  std::int64_t entityId = 0;
  std::string detail;  ///< e.g. the label key or the new comment
};

/// A labeled event with its context, as reports need it: one row per event × annotator.
struct EventAnnotation {
  Game game;
  RobotLog robotLog;
  KickEvent event;
  Annotation annotation;
};

}  // namespace kicklab::db
