#pragma once
// What a BehaviorStateComplete declares: agents, options with their states, enumerations and
// the input/output symbols with their initial values. Used to write logs (BehaviorLogWriter) and
// produced when reading them (BehaviorModel::definition()).

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace kicklab::log {

enum class SymbolType { Decimal, Boolean, Enum };

/// An enum symbol's value: the element's name (element numbering changed between years).
struct EnumElementName {
  std::string name;
  bool operator==(const EnumElementName&) const = default;
};

/// A symbol value: decimal (double), boolean or enum element.
using SymbolValue = std::variant<double, bool, EnumElementName>;

SymbolType typeOf(const SymbolValue& value);

struct EnumElement {
  std::string name;
  std::int32_t value = 0;  ///< the number logged for this element
};

struct EnumerationDefinition {
  std::string name;  ///< e.g. "attack.action_type"
  std::vector<EnumElement> elements;
};

struct OptionDefinition {
  std::string name;
  std::vector<std::string> states;
};

struct AgentDefinition {
  std::string name;
  std::string rootOption;
};

struct SymbolDefinition {
  std::string name;         ///< e.g. "robot_pose.x"
  SymbolValue initial;      ///< its value in BehaviorStateComplete; its type is the symbol's type
  std::string enumeration;  ///< for enum symbols: the EnumerationDefinition's name
};

struct BehaviorDefinition {
  std::vector<AgentDefinition> agents;
  std::vector<OptionDefinition> options;
  std::vector<EnumerationDefinition> enumerations;
  std::vector<SymbolDefinition> inputSymbols;
  std::vector<SymbolDefinition> outputSymbols;
};

}  // namespace kicklab::log
