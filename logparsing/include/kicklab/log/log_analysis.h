#pragma once
// One pass over a log: behavior reconstruction, LoggedState per frame and kick events; what
// import uses. Problems (undecodable payloads, bad ids, frames without FrameInfo) are reported
// with file, byte offset and frame; the frame is skipped and the pass continues.

#include <functional>
#include <memory>
#include <vector>

#include "kicklab/log/behavior.h"
#include "kicklab/log/kick_events.h"
#include "kicklab/log/kick_rules.h"
#include "kicklab/log/log_reader.h"
#include "kicklab/log/logged_state.h"

namespace kicklab::log {

/// Called for every frame that has a BehaviorStateSparse and a model; `behavior` is reused
/// between calls: copy what you keep, or take it whole (swap it with a frame of your own; the
/// next frame is reconstructed into what you leave, whatever that holds).
using BehaviorVisitor = std::function<void(const FrameRef& frame, BehaviorFrame& behavior)>;

/// Reconstructs every frame's behavior in order. Returns the number of frames visited.
std::size_t forEachBehaviorFrame(const LogReader& reader, const BehaviorVisitor& visit,
                                 const ProblemSink& onProblem = {});

/// Which states analyzeLog keeps: every one, or only the first and the last (what import stores:
/// the log's span; memory independent of the log's length). Events are built from every frame
/// either way.
enum class KeepStates { kEvery, kFirstAndLast };

struct LogAnalysis {
  /// One per behavior frame, in log order (KeepStates::kFirstAndLast: the first and the last).
  std::vector<LoggedState> states;
  std::size_t stateCount = 0;  ///< behavior frames analysed, whatever was kept
  std::vector<KickEvent> events;
  std::vector<LogProblem> problems;            ///< indexing and decoding problems, in order
  std::shared_ptr<const BehaviorModel> model;  ///< the last BehaviorStateComplete's model
};

LogAnalysis analyzeLog(const LogReader& reader, const KickRules& rules,
                       const ProblemSink& onProblem = {}, KeepStates keep = KeepStates::kEvery);

/// When the robot heard a whistle (robot clock, ms): the FrameInfo time of the first frame of
/// each run of frames whose WhistlePercept reports whistleDetected, in log order. An entry that
/// does not decode counts as "not heard"; a frame without a decodable FrameInfo gives no time.
std::vector<std::uint32_t> heardWhistles(const LogReader& reader);

}  // namespace kicklab::log
