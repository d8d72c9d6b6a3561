#include "kicklab/log/behavior.h"

#include "kicklab/log/enum_names.h"

#include "behavior.pb.h"

namespace kicklab::log {
using core::Error;
using core::Ok;

namespace {

template <typename Message>
bool parse(Message& message, std::string_view payload) {
  return payload.size() <= static_cast<std::size_t>(INT32_MAX) &&
         message.ParseFromArray(payload.data(), static_cast<int>(payload.size()));
}

const std::string kEmpty;

}  // namespace

core::Result<BehaviorModel> BehaviorModel::decode(std::string_view payload) {
  naothmessages::BehaviorStateComplete m;
  if (!parse(m, payload)) {
    return Error{"cannot decode BehaviorStateComplete payload (" + std::to_string(payload.size()) +
                 " bytes)"};
  }
  BehaviorModel model;
  auto& def = model.definition_;
  model.frameNumber_ = m.framenumber();
  for (const auto& e : m.enumerations()) {
    auto& out = def.enumerations.emplace_back();
    out.name = e.name();
    for (const auto& el : e.elements()) out.elements.push_back({el.name(), el.value()});
  }
  for (const auto& o : m.options()) {
    auto& out = def.options.emplace_back();
    out.name = o.name();
    for (const auto& s : o.states()) out.states.push_back(s.name());
    model.options_.emplace(o.name(), static_cast<std::int32_t>(def.options.size() - 1));
  }
  for (const auto& a : m.agents()) def.agents.push_back({a.name(), a.rootoption()});
  const auto enumCount = static_cast<std::int32_t>(def.enumerations.size());
  for (const bool output : {false, true}) {
    const auto& list = output ? m.outputsymbollist() : m.inputsymbollist();
    auto& names = output ? model.output_ : model.input_;
    auto& values = output ? model.initialOutput_ : model.initialInput_;
    auto& defs = output ? def.outputSymbols : def.inputSymbols;
    for (const auto& d : list.decimal()) {
      model.symbols_.emplace(d.name(), SymbolRef{output, SymbolType::Decimal,
                                                 static_cast<std::int32_t>(names.decimals.size())});
      names.decimals.push_back(d.name());
      values.decimals.push_back(d.value());
      defs.push_back({d.name(), d.value(), {}});
    }
    for (const auto& b : list.boolean()) {
      model.symbols_.emplace(b.name(), SymbolRef{output, SymbolType::Boolean,
                                                 static_cast<std::int32_t>(names.booleans.size())});
      names.booleans.push_back(b.name());
      values.booleans.push_back(b.value() ? 1 : 0);
      defs.push_back({b.name(), b.value(), {}});
    }
    for (const auto& e : list.enumerated()) {
      if (e.typeid_() < 0 || e.typeid_() >= enumCount) {
        return Error{"BehaviorStateComplete: enum symbol '" + e.name() + "' has typeId " +
                     std::to_string(e.typeid_()) + " but there are " + std::to_string(enumCount) +
                     " enumerations"};
      }
      model.symbols_.emplace(e.name(), SymbolRef{output, SymbolType::Enum,
                                                 static_cast<std::int32_t>(names.enums.size())});
      names.enums.push_back(e.name());
      names.enumTypes.push_back(e.typeid_());
      values.enums.push_back(e.value());
      const auto element = model.elementName(e.typeid_(), e.value());
      defs.push_back({e.name(), EnumElementName{std::string(element.value_or(""))},
                      def.enumerations[e.typeid_()].name});
    }
  }
  return model;
}

std::optional<SymbolRef> BehaviorModel::findSymbol(std::string_view name) const {
  // Input first: emplace keeps the first insertion, and inputs are inserted first.
  const auto it = symbols_.find(std::string(name));
  if (it == symbols_.end()) return std::nullopt;
  return it->second;
}

const std::string& BehaviorModel::symbolName(SymbolRef ref) const {
  const Names& n = ref.output ? output_ : input_;
  const auto& list = ref.type == SymbolType::Decimal   ? n.decimals
                     : ref.type == SymbolType::Boolean ? n.booleans
                                                       : n.enums;
  return ref.index >= 0 && static_cast<std::size_t>(ref.index) < list.size() ? list[ref.index]
                                                                             : kEmpty;
}

std::int32_t BehaviorModel::enumerationOf(SymbolRef ref) const {
  const Names& n = ref.output ? output_ : input_;
  if (ref.type != SymbolType::Enum || ref.index < 0 ||
      static_cast<std::size_t>(ref.index) >= n.enumTypes.size()) {
    return -1;
  }
  return n.enumTypes[ref.index];
}

std::optional<std::string_view> BehaviorModel::elementName(std::int32_t enumeration,
                                                           std::int32_t value) const {
  if (enumeration < 0 || static_cast<std::size_t>(enumeration) >= definition_.enumerations.size()) {
    return std::nullopt;
  }
  for (const auto& el : definition_.enumerations[enumeration].elements) {
    if (el.value == value) return std::string_view(el.name);
  }
  return std::nullopt;
}

std::optional<std::string> BehaviorModel::elementKey(std::int32_t enumeration,
                                                     std::int32_t value) const {
  const auto name = elementName(enumeration, value);
  if (!name) return std::nullopt;
  return enumElementKey(definition_.enumerations[enumeration].name, *name);
}

std::optional<std::int32_t> BehaviorModel::findOption(std::string_view name) const {
  const auto it = options_.find(std::string(name));
  if (it == options_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::int32_t> BehaviorModel::findState(std::int32_t option,
                                                     std::string_view state) const {
  if (option < 0 || static_cast<std::size_t>(option) >= definition_.options.size()) {
    return std::nullopt;
  }
  const auto& states = definition_.options[option].states;
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (states[i] == state) return static_cast<std::int32_t>(i);
  }
  return std::nullopt;
}

const std::string& BehaviorFrame::optionName(const ActiveOption& a) const {
  return model->definition().options[a.option].name;
}

const std::string& BehaviorFrame::stateName(const ActiveOption& a) const {
  return model->definition().options[a.option].states[a.state];
}

SymbolValue BehaviorFrame::value(SymbolRef ref) const {
  switch (ref.type) {
    case SymbolType::Decimal:
      return decimal(ref);
    case SymbolType::Boolean:
      return boolean(ref);
    case SymbolType::Enum:
      break;
  }
  const auto name = model->elementName(model->enumerationOf(ref), enumValue(ref));
  return EnumElementName{std::string(name.value_or(""))};
}

std::optional<SymbolValue> BehaviorFrame::value(std::string_view name) const {
  const auto ref = model ? model->findSymbol(name) : std::nullopt;
  if (!ref) return std::nullopt;
  return value(*ref);
}

struct BehaviorReconstructor::Scratch {
  naothmessages::BehaviorStateSparse sparse;
};

BehaviorReconstructor::BehaviorReconstructor() : scratch_(std::make_unique<Scratch>()) {}
BehaviorReconstructor::~BehaviorReconstructor() = default;
BehaviorReconstructor::BehaviorReconstructor(BehaviorReconstructor&&) noexcept = default;
BehaviorReconstructor& BehaviorReconstructor::operator=(BehaviorReconstructor&&) noexcept = default;

core::Status BehaviorReconstructor::applyComplete(std::string_view payload) {
  auto model = BehaviorModel::decode(payload);
  if (!model) return Error{model.error()};
  model_ = std::make_shared<const BehaviorModel>(std::move(model).value());
  return Ok{};
}

namespace {

struct TreeReader {
  const BehaviorDefinition& def;
  std::vector<ActiveOption>& out;

  core::Status read(const naothmessages::XABSLActionSparse& action, std::int32_t parent,
                    std::int32_t depth) {
    if (action.type() != naothmessages::XABSLActionSparse::Option || !action.has_option()) {
      return Ok{};  // basic behaviors and symbol assignments carry no option state
    }
    if (depth > 64) return Error{"active option tree deeper than 64"};
    const auto& o = action.option();
    if (o.id() < 0 || static_cast<std::size_t>(o.id()) >= def.options.size()) {
      return Error{"active option id " + std::to_string(o.id()) + " out of range (" +
                   std::to_string(def.options.size()) + " options)"};
    }
    const auto& states = def.options[o.id()].states;
    if (o.activestate() < 0 || static_cast<std::size_t>(o.activestate()) >= states.size()) {
      return Error{"option '" + def.options[o.id()].name + "': active state " +
                   std::to_string(o.activestate()) + " out of range (" +
                   std::to_string(states.size()) + " states)"};
    }
    const auto self = static_cast<std::int32_t>(out.size());
    out.push_back({o.id(), o.activestate(), parent, depth, o.timeofexecution(), o.statetime()});
    for (const auto& child : o.activesubactions()) {
      if (auto s = read(child, self, depth + 1); !s) return s;
    }
    return Ok{};
  }
};

template <typename List, typename Values>
core::Status applySymbols(const List& list, Values& values, const char* kind, const char* dir) {
  for (const auto& s : list) {
    if (s.id() < 0 || static_cast<std::size_t>(s.id()) >= values.size()) {
      return Error{std::string(dir) + " " + kind + " symbol id " + std::to_string(s.id()) +
                   " out of range (" + std::to_string(values.size()) + " symbols)"};
    }
    values[s.id()] = s.value();
  }
  return Ok{};
}

core::Status applyList(const naothmessages::SymbolValueList& list, SymbolValues& values,
                       const char* dir) {
  if (auto s = applySymbols(list.decimal(), values.decimals, "decimal", dir); !s) return s;
  if (auto s = applySymbols(list.boolean(), values.booleans, "boolean", dir); !s) return s;
  return applySymbols(list.enumerated(), values.enums, "enum", dir);
}

}  // namespace

core::Status BehaviorReconstructor::reconstruct(std::string_view payload, BehaviorFrame& frame) {
  if (!model_) return Error{"BehaviorStateSparse before any BehaviorStateComplete"};
  auto& sparse = scratch_->sparse;
  sparse.Clear();
  if (!parse(sparse, payload)) {
    return Error{"cannot decode BehaviorStateSparse payload (" + std::to_string(payload.size()) +
                 " bytes)"};
  }
  frame.model = model_;
  frame.agent = sparse.agent();
  frame.activeOptions.clear();
  TreeReader tree{model_->definition(), frame.activeOptions};
  for (const auto& root : sparse.activerootactions()) {
    if (auto s = tree.read(root, -1, 0); !s) return s;
  }
  // Absent means "the Complete's value": start every frame from the initial values.
  frame.input = model_->initial(false);
  frame.output = model_->initial(true);
  if (auto s = applyList(sparse.inputsymbollist(), frame.input, "input"); !s) return s;
  return applyList(sparse.outputsymbollist(), frame.output, "output");
}

}  // namespace kicklab::log
