#pragma once
// `replay experiment NAME`: the thesis' chapter-4 experiments (samples, strategies, field).
// Each writes CSV/JSON data, PNG figures and summary.txt into the output folder and returns the
// summary text. Multi-threaded; results depend on the seed only, never on the thread count.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "kicklab/config/defaults.h"
#include "kicklab/core/result.h"

namespace kicklab::experiments {

struct ExperimentOptions {
  bool quick = false;                            ///< a reduced run (coarse grid, fewer repetitions)
  std::filesystem::path outDir = "experiments";  ///< created when missing
  int threads = 0;                               ///< 0: all hardware threads
  std::uint64_t seed = 1;
  std::string preset;                         ///< empty: the experiment's default (thesis)
  std::string field = config::kDefaultField;  ///< field geometry name or file
  /// Progress messages (one line each); may be empty. Called from the calling thread only.
  std::function<void(const std::string&)> progress;
};

struct ExperimentReport {
  std::string summary;                       ///< also written to outDir/summary-NAME.txt
  std::vector<std::filesystem::path> files;  ///< everything written
};

/// "samples", "strategies", "field".
std::vector<std::string> experimentNames();

/// Runs experiment `name`. Errors (unknown name, bad preset or field, unwritable folder) are one
/// line each.
core::Result<ExperimentReport> runExperiment(const std::string& name,
                                             const ExperimentOptions& options);

}  // namespace kicklab::experiments
