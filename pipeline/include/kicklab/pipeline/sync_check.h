#pragma once
// `replay sync --check-against FILE`: each synchronised robot log's true error against a known
// truth, beside the ± the fit printed, so a team sees whether the ± can be trusted.
//
// The truth file has the shape of the demo's truth.json (docs/formats.md, "Sync truth"):
// {"game": NAME, "robots": [{"log": PATH, "number": N, "offset_s": S, "drift": D}, ...]} with
// PATH relative to the game folder and t_video = (1 + D) * t_log + S; other keys are ignored. A
// team writes one from clock mappings it trusts (e.g. frames it matched by hand).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "kicklab/core/result.h"
#include "kicklab/pipeline/sync.h"

namespace kicklab::pipeline {

struct SyncTruth {
  struct Robot {
    std::string log;  ///< relative to the game folder
    int number = 0;
    double offset = 0.0, drift = 0.0;
  };
  std::string file;  ///< where it was read from
  std::string game;
  std::vector<Robot> robots;
};

/// Reads a truth file; error "FILE: KEY: cause" for a missing or mistyped key.
core::Result<SyncTruth> loadSyncTruth(const std::string& path);

struct SyncCheck {
  std::string game, log;
  int robot = 0;
  double errorMs = 0.0;        ///< largest |fitted − true| video time over the log's span
  double uncertaintyMs = 0.0;  ///< the fit's ±
  bool covered() const { return errorMs <= uncertaintyMs; }
};

/// One row per synchronised log that a truth names (game name, and its log path ends with the
/// truth's path); the error is taken at the log's first and last cycle (`spans`: robot log id ->
/// begin, end s on the log clock).
std::vector<SyncCheck> checkSync(const std::vector<RobotSync>& rows,
                                 const std::vector<SyncTruth>& truths,
                                 const std::map<std::int64_t, std::pair<double, double>>& spans);

/// The rows as a table, and a last line "± covered the true error for N of M robot logs
/// (P %); worst error W ms".
std::string formatSyncChecks(const std::vector<SyncCheck>& checks);

}  // namespace kicklab::pipeline
