#pragma once
// Import and export of labels: the labeling tool's JSON (VideoLogLabeling, DESIGN.md §8) and CSV.
//
// Formats
// - Per robot log and annotator: `labels-<annotator>.json` = {"intervals": [{"type", "begin",
//   "end", "pose": {x, y, r}, "ball": {x, y}, "labels": {"basisLabels": [...],
//   "situationLabels": [...], "resultLabels": [...], "comment": "..."}}]}. begin/end are log
//   frame numbers; pose x/y and ball x/y in mm (field), r in rad. The file's place names the
//   game, half and robot log: .../<game>/<half>/<robotlog>/labels-<annotator>.json (the older
//   labeling-tool layout, DESIGN.md §3). The game must be stored with name <game> and half = the
//   digits of <half>; the robot log is the one whose game.log sits in a folder named <robotlog>.
// - The merged archive: {"<game>-<half>": [{"<annotator>": {"intervals": [...]}, ...}, ...]},
//   one array element per robot log. Where the game is stored, each element is matched to the
//   robot log whose kick events begin at every interval's begin frame; where it is not, the
//   game, robot logs (path "labels-archive/<game>-<half>/<index>") and events are created from
//   the intervals (log times are unknown then and stored as 0).
// - CSV: one row per event × annotator with the game, robot log and event columns, one 0/1
//   column per label key and the comment; creates what is missing.
//
// Error behaviour: an import is one transaction. A parse error, an unknown label key, a label in
// the wrong group, an interval that matches no stored event or a per-log file for a robot log
// that is not stored fails the whole import with one line naming the file and the place; nothing
// stored changes. Merging (default) only adds labels and replaces a comment with a non-empty one;
// `replace` makes the file authoritative for the annotations it names.
// Export → import into an empty database → export gives the same text (positions to 1 µm).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "kicklab/core/result.h"
#include "kicklab/db/database.h"

namespace kicklab::replay {

/// One interval of the labeling tool (units as in the tool: mm, rad, frame numbers).
struct LabeledInterval {
  std::string type;
  std::int64_t begin = 0, end = 0;
  double poseX = 0.0, poseY = 0.0, poseR = 0.0;
  double ballX = 0.0, ballY = 0.0;
  std::vector<std::string> basis, situation, result;
  std::string comment;
};

/// The labels of one robot log, per annotator.
using RobotLogLabels = std::map<std::string, std::vector<LabeledInterval>>;
/// The merged archive: "<game>-<half>" → one entry per robot log.
using LabelArchive = std::map<std::string, std::vector<RobotLogLabels>>;

/// {"intervals": [...]} → intervals. `source` names the text in errors.
core::Result<std::vector<LabeledInterval>> parseIntervals(const std::string& json,
                                                          const std::string& source);
core::Result<LabelArchive> parseLabelArchive(const std::string& json, const std::string& source);
std::string intervalsToJson(const std::vector<LabeledInterval>& intervals);
std::string labelArchiveToJson(const LabelArchive& archive);

/// "<game>-<half>" → (game, half): half = one digit 1..4 after the last '-' ("2", "half2"); a key
/// without such a suffix is all game name, half 0.
std::pair<std::string, int> splitGameKey(const std::string& key);
std::string gameKey(const std::string& name, int half);

/// `--group PATTERN=TAG`: games whose "<game>-<half>" key or name matches the glob get TAG.
struct GroupMapping {
  std::string pattern;
  std::string tag;
};
core::Result<GroupMapping> parseGroupMapping(const std::string& text);

struct LabelImportOptions {
  std::vector<GroupMapping> groups;  ///< first match wins
  std::string annotator;  ///< overrides the annotator a file names; required for labels.json
  std::string scheme = "default15";  ///< label scheme of the imported annotations
  bool replace = false;              ///< file is authoritative (labels not in it are cleared)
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

/// Every annotation: the merged archive (videologlabeling) or CSV.
core::Result<std::string> exportLabels(db::Database& db, LabelExportFormat format);

}  // namespace kicklab::replay
