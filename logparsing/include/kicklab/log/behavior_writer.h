#pragma once
// Writes behavior logs frame by frame, the way a NaoTH robot does: BehaviorStateComplete on the
// first frame (and again after restart()), then per frame BehaviorStateSparse (active option
// tree; only symbols whose value differs from the Complete's initial value), the optional
// BallModel, RobotPose and WhistlePercept, and FrameInfo last.
//
// Usage (the demo game generator calls writeFrame once per cycle):
//   std::string bytes;  LogWriter out(bytes);          // or LogWriter::create(path)
//   auto writer = BehaviorLogWriter::create(out, definition);   // validates the definition
//   FrameRecord r;  r.frameNumber = 1;  r.timeMs = 33;
//   r.activeOptions = {{"play_soccer", "attack", {{"sidekick", "sidekick_left_foot"}}}};
//   r.symbols["robot_pose.x"] = 1200.0;  r.symbols["attack.best_action"] =
//   EnumElementName{"kick_long"}; writer->writeFrame(r);
//
// Units are the log's: mm, ms, degrees where the behavior uses them (robot_pose.rotation).
// Not thread-safe. The LogWriter must outlive the BehaviorLogWriter.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "kicklab/core/result.h"
#include "kicklab/log/behavior_definition.h"
#include "kicklab/log/log_writer.h"
#include "kicklab/log/representations.h"

namespace kicklab::log {

/// One active option of the tree: its name, active state and active sub-options.
struct ActiveOptionRecord {
  std::string option;
  std::string state;
  std::vector<ActiveOptionRecord> children;
  std::int64_t optionTimeMs = 0;  ///< time since the option became active
  std::int64_t stateTimeMs = 0;   ///< time since the state became active
};

struct FrameRecord {
  std::uint32_t frameNumber = 0;
  std::uint32_t timeMs = 0;                       ///< ms since robot start
  std::string agent;                              ///< empty: the definition's first agent (or none)
  std::vector<ActiveOptionRecord> activeOptions;  ///< root options
  /// Symbol values by name (input or output); absent symbols keep their initial value.
  std::map<std::string, SymbolValue, std::less<>> symbols;
  std::optional<BallModel> ball;
  std::optional<RobotPose> pose;
  std::optional<WhistlePercept> whistle;
  /// Further representations (name, serialized payload), written before FrameInfo.
  std::vector<std::pair<std::string, std::string>> extra;
};

class BehaviorLogWriter {
 public:
  /// Errors: duplicate option/enumeration/symbol names, an enum symbol referencing an unknown
  /// enumeration or element, an option without states.
  static core::Result<BehaviorLogWriter> create(LogWriter& out, BehaviorDefinition definition);

  /// Writes one frame. Errors (nothing of the frame is written): unknown option, state,
  /// symbol or enum element, a value of the wrong type, a frame number below the previous one.
  core::Status writeFrame(const FrameRecord& frame);

  /// The next frame starts with a BehaviorStateComplete of `definition` (a behavior reload).
  core::Status restart(BehaviorDefinition definition);

  const BehaviorDefinition& definition() const { return definition_; }

 private:
  struct SymbolSlot {
    bool output = false;
    SymbolType type = SymbolType::Decimal;
    int index = 0;         ///< index within its kind and direction
    int enumeration = -1;  ///< index into definition_.enumerations
    int definition = 0;    ///< index into its direction's symbol list
  };
  BehaviorLogWriter(LogWriter& out, BehaviorDefinition definition);
  core::Status prepare();
  std::string encodeComplete(std::uint32_t frame) const;

  LogWriter* out_;
  BehaviorDefinition definition_;
  std::unordered_map<std::string, int> options_;
  std::vector<std::unordered_map<std::string, int>> states_;
  std::unordered_map<std::string, SymbolSlot> symbols_;
  std::vector<std::unordered_map<std::string, std::int32_t>> elements_;
  bool completePending_ = true;
};

}  // namespace kicklab::log
