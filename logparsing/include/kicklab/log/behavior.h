#pragma once
// Behavior reconstruction (DESIGN.md §3): a BehaviorModel decoded from BehaviorStateComplete
// names every option, state, enumeration and symbol; each BehaviorStateSparse is turned into a
// BehaviorFrame holding the active option tree and the value of every symbol, where an absent
// symbol takes the Complete's value (not the previous frame's).
//
// Values are in log units (mm, ms, degrees as the behavior has them); logged_state.h converts.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "kicklab/core/result.h"
#include "kicklab/log/behavior_definition.h"

namespace kicklab::log {

/// A symbol's place: direction, kind and index within the Complete list of that kind.
struct SymbolRef {
  bool output = false;
  SymbolType type = SymbolType::Decimal;
  std::int32_t index = 0;
};

/// Values of one direction's symbols, by kind, indexed like the Complete lists.
struct SymbolValues {
  std::vector<double> decimals;
  std::vector<std::uint8_t> booleans;
  std::vector<std::int32_t> enums;  ///< element values as logged
};

class BehaviorModel {
 public:
  /// Decodes a BehaviorStateComplete payload. Errors: undecodable, an enum symbol's typeId
  /// outside the enumerations. Duplicate names: the first wins in lookups.
  static core::Result<BehaviorModel> decode(std::string_view payload);

  /// Agents, options, enumerations; symbols listed decimals, booleans, enums per direction.
  const BehaviorDefinition& definition() const { return definition_; }
  std::uint32_t frameNumber() const { return frameNumber_; }

  /// Looks a symbol up by name: input symbols first, then output.
  std::optional<SymbolRef> findSymbol(std::string_view name) const;
  const std::string& symbolName(SymbolRef ref) const;
  /// The enumeration (index into definition().enumerations) of an enum symbol.
  std::int32_t enumerationOf(SymbolRef ref) const;
  /// The name of element `value` of enumeration `enumeration`, or nullopt.
  std::optional<std::string_view> elementName(std::int32_t enumeration, std::int32_t value) const;
  /// KickLab's name for that element (enum_names.h: "game.state._initial_" → "initial").
  std::optional<std::string> elementKey(std::int32_t enumeration, std::int32_t value) const;
  std::optional<std::int32_t> findOption(std::string_view name) const;
  std::optional<std::int32_t> findState(std::int32_t option, std::string_view state) const;

  const SymbolValues& initial(bool output) const { return output ? initialOutput_ : initialInput_; }

 private:
  struct Names {
    std::vector<std::string> decimals, booleans, enums;
    std::vector<std::int32_t> enumTypes;
  };
  BehaviorDefinition definition_;
  std::uint32_t frameNumber_ = 0;
  Names input_, output_;
  SymbolValues initialInput_, initialOutput_;
  std::unordered_map<std::string, SymbolRef> symbols_;
  std::unordered_map<std::string, std::int32_t> options_;
};

/// One node of the active option tree, stored in pre-order.
struct ActiveOption {
  std::int32_t option = 0;   ///< index into the model's options
  std::int32_t state = 0;    ///< index into that option's states
  std::int32_t parent = -1;  ///< index into BehaviorFrame::activeOptions, -1 for a root
  std::int32_t depth = 0;
  std::int64_t optionTimeMs = 0;
  std::int64_t stateTimeMs = 0;
};

struct BehaviorFrame {
  std::uint32_t frameNumber = 0;
  std::uint32_t timeMs = 0;  ///< from the frame's FrameInfo (ms since robot start)
  std::shared_ptr<const BehaviorModel> model;
  std::string agent;
  std::vector<ActiveOption> activeOptions;  ///< pre-order: every parent before its children
  SymbolValues input, output;

  const std::string& optionName(const ActiveOption& a) const;
  const std::string& stateName(const ActiveOption& a) const;
  double decimal(SymbolRef ref) const { return values(ref).decimals[ref.index]; }
  bool boolean(SymbolRef ref) const { return values(ref).booleans[ref.index] != 0; }
  std::int32_t enumValue(SymbolRef ref) const { return values(ref).enums[ref.index]; }
  /// A symbol's value; enums by element name ("" when the value is no element).
  SymbolValue value(SymbolRef ref) const;
  std::optional<SymbolValue> value(std::string_view name) const;

 private:
  const SymbolValues& values(SymbolRef ref) const { return ref.output ? output : input; }
};

/// Turns a log's behavior entries into BehaviorFrames. Not thread-safe; one per log pass.
class BehaviorReconstructor {
 public:
  BehaviorReconstructor();
  ~BehaviorReconstructor();
  BehaviorReconstructor(BehaviorReconstructor&&) noexcept;
  BehaviorReconstructor& operator=(BehaviorReconstructor&&) noexcept;

  /// Installs the model of a BehaviorStateComplete; it replaces the earlier one from now on.
  core::Status applyComplete(std::string_view payload);
  /// Fills `frame` (model, agent, option tree, symbols) from a BehaviorStateSparse; frameNumber
  /// and timeMs are left to the caller. Errors (cause only): no model yet, undecodable, an option,
  /// state or symbol id out of range. `frame` is reused to avoid allocations.
  core::Status reconstruct(std::string_view payload, BehaviorFrame& frame);
  const std::shared_ptr<const BehaviorModel>& model() const { return model_; }

 private:
  struct Scratch;
  std::shared_ptr<const BehaviorModel> model_;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace kicklab::log
