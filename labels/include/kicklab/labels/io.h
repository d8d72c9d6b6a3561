#pragma once
// Import and export of labels: the labeling tool's JSON (VideoLogLabeling, DESIGN.md §8) and CSV.
//
// The labeling tool's JSON, as its sources write and read it (docs/formats.md "The labeling tool's
// format" cites file and commit of each convention):
// - Per robot log and annotator: `labels-<annotator>.json` = {"intervals": [{"type", "begin",
//   "end", "pose": {x, y, r}, "ball": {x, y}, "labels": {"basisLabels": [...],
//   "situationLabels": [...], "resultLabels": [...], "comment": "..."}}]}. Every run of
//   behavior frames of the log is one interval, in log order, the runs between kicks too
//   (type "none"). begin = the run's first FrameInfo.time in seconds (toolSeconds), end = the
//   next run's begin (the last run: its last frame's time); type is none, turn, kick_short,
//   kick_long, kick_left or kick_right (where the ball goes: KickLab's sidekick_left is
//   kick_left); pose x/y and ball x/y in mm (field) and r in rad, at the run's first frame.
//   "labels" is absent or {} on an unlabeled interval; empty lists and an empty comment are
//   not written (the tool's evaluateKickLabels.py counts a "comment" key as a label).
//   The file's place names the game, half and robot log: .../<game>/<half>/<robotlog>/
//   labels-<annotator>.json (the older labeling-tool layout, DESIGN.md §3), or it lies next to
//   an imported game.log.
// - The merged archive (the tool's labeledData.php, read by evaluateKickLabels.py):
//   {"<game>-<half>": [{"<annotator>": {"intervals": [...]}, ...}, ...]}, one array element per
//   robot log; each element is matched to the stored robot log whose kick events the labeled
//   intervals name.
// - KickLab's older files (written until issue 12) give begin/end as log frame numbers and use
//   KickLab's action names (sidekick_left/right), no none intervals. They stay importable. The
//   unit of one interval list ({"intervals": [...]}) is decided from its content:
//   seconds if any begin/end is written with a fraction or exponent ("248.0") or any type is
//   none/kick_left/kick_right; frames if any type is sidekick_left/sidekick_right (both: an
//   error); otherwise (integers only, types turn/kick_short/kick_long) frames if every labeled
//   interval begins at a stored event's first frame, else seconds.
// - CSV: one row per event × annotator with the game, robot log and event columns, one 0/1
//   column per label key and the comment. A row of a game, robot log or event that is not
//   stored creates it (a CSV moves labels between databases); a row of a stored one must
//   agree with it: the game's event, date and teams, the log's player and robot, the event's
//   action and end frame; and a stored robot log's events are the only ones a row may name (as
//   in a JSON file). Half is 1 or 2 for a new game; a column twice in the header, or one
//   (game, half, robot log, begin frame, annotator) on two lines, fails with both places.
//
// Matching (seconds): an interval names the stored event of its robot log whose first frame's
// FrameInfo.time lies within one frame (1/30 s) of begin, and whose action is its type.
// Intervals without labels or comment are checked but store nothing (with `replace`, an empty
// "labels" object clears the annotation of a matched event); a none interval may not carry
// labels. An archive of a game half that is not stored (the team's labeledData.json without
// its hundreds of GB of logs) creates the game, one stand-in robot log per entry (path
// "labels-archive/<game>-<half>/<NN>") and its events from the intervals: from frame numbers
// (log times 0), or from the tool's seconds (times as written, frame numbers time × 30, none
// intervals skipped), with type, pose and ball. `replay import` of the half's logs later joins
// each stand-in to the log whose events it names and removes it (pipeline/label_archive.h),
// so no kick is stored twice.
//
// Error behaviour: an import is one transaction. A parse error, an unknown key, type or label,
// a label in the wrong group, a number that is not finite or out of range (begin < 0, end before
// begin, past the robot clock's 2^32 ms), "labels": null, an interval that matches no stored
// event, a CSV row that lacks a label column of its scheme, or a per-log file for a robot log
// that is not stored fails the whole import with one line naming the file and the place
// (interval index, CSV line); nothing stored changes. Merging (default) only adds labels and
// replaces a comment with a non-empty one; `replace` makes the file authoritative for the
// annotations it names. A UTF-8 byte order mark at the start of a file is skipped.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "kicklab/config/defaults.h"
#include "kicklab/core/result.h"
#include "kicklab/db/database.h"

namespace kicklab::pipeline {
class MediaLocator;
}

namespace kicklab::labels {

/// One interval of the labeling tool (units as in the tool: mm, rad; begin/end in the unit of
/// its list: seconds of the robot clock, or frame numbers in KickLab's older files).
struct LabeledInterval {
  std::string type;
  double begin = 0.0, end = 0.0;
  double poseX = 0.0, poseY = 0.0, poseR = 0.0;
  double ballX = 0.0, ballY = 0.0;
  bool hasLabels = false;  ///< the interval has a "labels" object (maybe {})
  std::vector<std::string> basis, situation, result;
  std::string comment;
};

/// How an interval list gives begin/end (see the rule above).
enum class IntervalUnit {
  kSeconds,    ///< the labeling tool: FrameInfo.time / 1000
  kFrames,     ///< KickLab's older files: log frame numbers
  kUndecided,  ///< integers only and no telling type: decided by matching
};

/// The content of one {"intervals": [...]}.
struct IntervalList {
  IntervalUnit unit = IntervalUnit::kSeconds;
  std::vector<LabeledInterval> intervals;
};

/// The labels of one robot log, per annotator.
using RobotLogLabels = std::map<std::string, IntervalList>;
/// The merged archive: "<game>-<half>" → one entry per robot log.
using LabelArchive = std::map<std::string, std::vector<RobotLogLabels>>;

/// {"intervals": [...]} → intervals, checked as described above. `source` names the text in
/// errors.
core::Result<IntervalList> parseIntervals(const std::string& json, const std::string& source);
core::Result<LabelArchive> parseLabelArchive(const std::string& json, const std::string& source);
/// The tool's text of one list (2-space indent, as its web front end saves). Writes begin/end
/// as seconds: every list must be in kSeconds with the tool's type names.
std::string intervalsToJson(const std::vector<LabeledInterval>& intervals);
std::string labelArchiveToJson(const LabelArchive& archive);

/// FrameInfo.time (ms) → the tool's seconds, computed as its mainExportKicks.py does
/// (time / (1000.0 * 60) * 60), so that the same double and text come out.
double toolSeconds(std::int64_t ms);
/// KickLab's action name ↔ the tool's type name ("sidekick_left" ↔ "kick_left"); "" if unknown.
std::string toolTypeOfAction(const std::string& action);
std::string actionOfToolType(const std::string& type);

/// One run of behavior frames of a robot log, cut as the tool's mainExportKicks.py cuts them:
/// consecutive frames of one KickLab event, or the frames between events (type "none").
struct LogRun {
  std::int64_t firstFrame = 0;  ///< log frame number of the run's first frame
  LabeledInterval interval;     ///< seconds, the tool's type, pose/ball at the first frame
};
/// Reads `gameLog` (with the shipped kick rules) and returns its runs in log order. An event
/// split by missing behavior frames stays two runs (the tool would merge them).
core::Result<std::vector<LogRun>> logRuns(const std::filesystem::path& gameLog);

/// "<game>-<half>" → (game, half): half = one digit 1..4 after the last '-' ("2", "half2"); a key
/// without such a suffix is all game name, half 0.
std::pair<std::string, int> splitGameKey(const std::string& key);
std::string gameKey(const std::string& name, int half);
/// The merged archive's key as the tool's labeledData.php writes it, "<game>-half<N>" (the
/// video of half N is log/<game>/half<N>.mp4); just the name when the half is unknown.
std::string toolGameKey(const std::string& name, int half);

/// `--group PATTERN=TAG`: games whose "<game>-<half>" key or name matches the glob get TAG.
struct GroupMapping {
  std::string pattern;
  std::string tag;
};
core::Result<GroupMapping> parseGroupMapping(const std::string& text);

struct LabelImportOptions {
  std::vector<GroupMapping> groups;  ///< first match wins
  std::string annotator;  ///< overrides the annotator a file names; required for labels.json
  std::string scheme = config::kDefaultLabelScheme;  ///< label scheme of the imported annotations
  bool replace = false;  ///< file is authoritative (labels not in it are cleared)
};

struct LabelImportSummary {
  int gamesCreated = 0, robotLogsCreated = 0, eventsCreated = 0;
  int annotations = 0;  ///< annotations written (created or merged)
  int annotationsChanged = 0;
};

/// Imports a per-log JSON file, a merged archive or a CSV file (by content; CSV when the name ends
/// in ".csv").
core::Result<LabelImportSummary> importLabels(db::Database& db, const std::filesystem::path& file,
                                              const LabelImportOptions& options);
/// Same from text; `source` is the file's path (its place names game/half/log for per-log files).
core::Result<LabelImportSummary> importLabelsText(db::Database& db, const std::string& text,
                                                  const std::filesystem::path& source,
                                                  const LabelImportOptions& options);

enum class LabelExportFormat { kVideoLogLabeling, kCsv };
core::Result<LabelExportFormat> parseLabelExportFormat(const std::string& text);

/// Every annotation: the merged archive (videologlabeling) or CSV. The archive holds, per
/// annotator and robot log, every run of the log as the tool writes it (read from the stored
/// game.log with logRuns(), found through `media` (`--media`, pipeline/media.h; nullptr = at
/// its stored path)); where that file is not found or no longer has the stored events,
/// the stored events alone (begin/end = their first and last frame's time). A robot log without
/// log times (created from a frame-number archive) cannot be written in seconds: an error.
core::Result<std::string> exportLabels(db::Database& db, LabelExportFormat format,
                                       pipeline::MediaLocator* media = nullptr);
/// The same labels as the tool's per-log files, for its web front end: relative path
/// "<game>/half<N>/<robot log folder>/labels-<annotator>.json" → text, and for each annotated
/// robot log its unlabeled "labels.json" (the tool's own file, which its front end requires).
/// Errors as exportLabels, and when two robot logs of a half share a folder name or an annotator
/// name cannot be a file name.
core::Result<std::map<std::filesystem::path, std::string>> exportLabelFiles(
    db::Database& db, pipeline::MediaLocator* media = nullptr);

}  // namespace kicklab::labels
