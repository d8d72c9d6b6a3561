#include "kicklab/log/behavior_writer.h"

#include "behavior.pb.h"

namespace kicklab::log {
using core::Error;
using core::Ok;

SymbolType typeOf(const SymbolValue& value) {
  return static_cast<SymbolType>(value.index());
}

namespace {

const char* typeName(SymbolType t) {
  switch (t) {
    case SymbolType::Decimal:
      return "decimal";
    case SymbolType::Boolean:
      return "boolean";
    case SymbolType::Enum:
      return "enum";
  }
  return "?";
}

}  // namespace

BehaviorLogWriter::BehaviorLogWriter(LogWriter& out, BehaviorDefinition definition)
    : out_(&out), definition_(std::move(definition)) {}

core::Result<BehaviorLogWriter> BehaviorLogWriter::create(LogWriter& out,
                                                          BehaviorDefinition definition) {
  BehaviorLogWriter writer(out, std::move(definition));
  if (auto s = writer.prepare(); !s) return Error{s.error()};
  return writer;
}

core::Status BehaviorLogWriter::restart(BehaviorDefinition definition) {
  BehaviorLogWriter next(*out_, std::move(definition));
  if (auto s = next.prepare(); !s) return s;
  *this = std::move(next);
  return Ok{};
}

core::Status BehaviorLogWriter::prepare() {
  options_.clear();
  states_.clear();
  symbols_.clear();
  elements_.clear();
  for (std::size_t i = 0; i < definition_.options.size(); ++i) {
    const auto& o = definition_.options[i];
    if (o.states.empty())
      return Error{"behavior definition: option '" + o.name + "' has no states"};
    if (!options_.emplace(o.name, static_cast<int>(i)).second) {
      return Error{"behavior definition: duplicate option '" + o.name + "'"};
    }
    auto& states = states_.emplace_back();
    for (std::size_t s = 0; s < o.states.size(); ++s) {
      if (!states.emplace(o.states[s], static_cast<int>(s)).second) {
        return Error{"behavior definition: option '" + o.name + "': duplicate state '" +
                     o.states[s] + "'"};
      }
    }
  }
  std::unordered_map<std::string, int> enumerations;
  for (std::size_t i = 0; i < definition_.enumerations.size(); ++i) {
    const auto& e = definition_.enumerations[i];
    if (!enumerations.emplace(e.name, static_cast<int>(i)).second) {
      return Error{"behavior definition: duplicate enumeration '" + e.name + "'"};
    }
    auto& elements = elements_.emplace_back();
    for (const auto& el : e.elements) {
      if (!elements.emplace(el.name, el.value).second) {
        return Error{"behavior definition: enumeration '" + e.name + "': duplicate element '" +
                     el.name + "'"};
      }
    }
  }
  for (const bool output : {false, true}) {
    const auto& list = output ? definition_.outputSymbols : definition_.inputSymbols;
    int counts[3] = {0, 0, 0};
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto& sym = list[i];
      SymbolSlot slot;
      slot.definition = static_cast<int>(i);
      slot.output = output;
      slot.type = typeOf(sym.initial);
      slot.index = counts[static_cast<int>(slot.type)]++;
      if (slot.type == SymbolType::Enum) {
        const auto it = enumerations.find(sym.enumeration);
        if (it == enumerations.end()) {
          return Error{"behavior definition: symbol '" + sym.name + "': unknown enumeration '" +
                       sym.enumeration + "'"};
        }
        slot.enumeration = it->second;
        if (!elements_[it->second].contains(std::get<EnumElementName>(sym.initial).name)) {
          return Error{"behavior definition: symbol '" + sym.name + "': '" +
                       std::get<EnumElementName>(sym.initial).name + "' is not an element of '" +
                       sym.enumeration + "'"};
        }
      }
      if (!symbols_.emplace(sym.name, slot).second) {
        return Error{"behavior definition: duplicate symbol '" + sym.name + "'"};
      }
    }
  }
  completePending_ = true;
  return Ok{};
}

namespace {

void addSymbols(naothmessages::SymbolValueList* out, const std::vector<SymbolDefinition>& list,
                const BehaviorDefinition& def,
                const std::vector<std::unordered_map<std::string, std::int32_t>>& elements) {
  int counts[3] = {0, 0, 0};
  for (const auto& sym : list) {
    const int id = counts[sym.initial.index()]++;
    switch (typeOf(sym.initial)) {
      case SymbolType::Decimal: {
        auto* d = out->add_decimal();
        d->set_id(id);
        d->set_name(sym.name);
        d->set_value(std::get<double>(sym.initial));
        break;
      }
      case SymbolType::Boolean: {
        auto* b = out->add_boolean();
        b->set_id(id);
        b->set_name(sym.name);
        b->set_value(std::get<bool>(sym.initial));
        break;
      }
      case SymbolType::Enum: {
        int typeId = 0;
        for (std::size_t i = 0; i < def.enumerations.size(); ++i) {
          if (def.enumerations[i].name == sym.enumeration) typeId = static_cast<int>(i);
        }
        auto* e = out->add_enumerated();
        e->set_id(id);
        e->set_name(sym.name);
        e->set_typeid_(typeId);
        e->set_value(elements[typeId].at(std::get<EnumElementName>(sym.initial).name));
        break;
      }
    }
  }
}

}  // namespace

std::string BehaviorLogWriter::encodeComplete(std::uint32_t frame) const {
  naothmessages::BehaviorStateComplete m;
  for (const auto& e : definition_.enumerations) {
    auto* em = m.add_enumerations();
    em->set_name(e.name);
    for (const auto& el : e.elements) {
      auto* elm = em->add_elements();
      elm->set_value(el.value);
      elm->set_name(el.name);
    }
  }
  for (const auto& o : definition_.options) {
    auto* om = m.add_options();
    om->set_name(o.name);
    for (const auto& s : o.states) om->add_states()->set_name(s);
  }
  for (const auto& a : definition_.agents) {
    auto* am = m.add_agents();
    am->set_name(a.name);
    am->set_rootoption(a.rootOption);
  }
  addSymbols(m.mutable_inputsymbollist(), definition_.inputSymbols, definition_, elements_);
  addSymbols(m.mutable_outputsymbollist(), definition_.outputSymbols, definition_, elements_);
  m.set_framenumber(frame);
  return m.SerializeAsString();
}

namespace {

struct TreeEncoder {
  const std::unordered_map<std::string, int>& options;
  const std::vector<std::unordered_map<std::string, int>>& states;

  core::Status encode(const ActiveOptionRecord& r, naothmessages::XABSLActionSparse* out) const {
    const auto o = options.find(r.option);
    if (o == options.end()) return Error{"unknown option '" + r.option + "'"};
    const auto s = states[o->second].find(r.state);
    if (s == states[o->second].end()) {
      return Error{"option '" + r.option + "' has no state '" + r.state + "'"};
    }
    out->set_type(naothmessages::XABSLActionSparse::Option);
    auto* opt = out->mutable_option();
    opt->set_id(o->second);
    opt->set_activestate(s->second);
    opt->set_timeofexecution(r.optionTimeMs);
    opt->set_statetime(r.stateTimeMs);
    for (const auto& child : r.children) {
      if (auto st = encode(child, opt->add_activesubactions()); !st) return st;
    }
    return Ok{};
  }
};

}  // namespace

core::Status BehaviorLogWriter::writeFrame(const FrameRecord& frame) {
  const std::string where = "frame " + std::to_string(frame.frameNumber) + ": ";
  naothmessages::BehaviorStateSparse sparse;
  const std::string& agent =
      !frame.agent.empty() || definition_.agents.empty() ? frame.agent : definition_.agents[0].name;
  if (!agent.empty()) sparse.set_agent(agent);
  sparse.set_framenumber(frame.frameNumber);
  const TreeEncoder tree{options_, states_};
  for (const auto& root : frame.activeOptions) {
    if (auto s = tree.encode(root, sparse.add_activerootactions()); !s) {
      return Error{where + s.error()};
    }
  }
  for (const auto& [name, value] : frame.symbols) {
    const auto it = symbols_.find(name);
    if (it == symbols_.end()) return Error{where + "unknown symbol '" + name + "'"};
    const SymbolSlot& slot = it->second;
    if (typeOf(value) != slot.type) {
      return Error{where + "symbol '" + name + "' is " + typeName(slot.type) + ", got " +
                   typeName(typeOf(value))};
    }
    const auto& defs = slot.output ? definition_.outputSymbols : definition_.inputSymbols;
    const SymbolDefinition* def = &defs[slot.definition];
    auto* list = slot.output ? sparse.mutable_outputsymbollist() : sparse.mutable_inputsymbollist();
    switch (slot.type) {
      case SymbolType::Decimal:
        if (std::get<double>(value) != std::get<double>(def->initial)) {
          auto* d = list->add_decimal();
          d->set_id(slot.index);
          d->set_value(std::get<double>(value));
        }
        break;
      case SymbolType::Boolean:
        if (std::get<bool>(value) != std::get<bool>(def->initial)) {
          auto* b = list->add_boolean();
          b->set_id(slot.index);
          b->set_value(std::get<bool>(value));
        }
        break;
      case SymbolType::Enum: {
        const auto& elements = elements_[slot.enumeration];
        const auto el = elements.find(std::get<EnumElementName>(value).name);
        if (el == elements.end()) {
          return Error{where + "symbol '" + name + "': '" + std::get<EnumElementName>(value).name +
                       "' is not an element of '" + def->enumeration + "'"};
        }
        if (el->second != elements.at(std::get<EnumElementName>(def->initial).name)) {
          auto* e = list->add_enumerated();
          e->set_id(slot.index);
          e->set_value(el->second);
        }
        break;
      }
    }
  }
  const std::uint32_t n = frame.frameNumber;
  if (completePending_) {
    if (auto s = out_->append(n, kBehaviorStateCompleteName, encodeComplete(n)); !s) return s;
    completePending_ = false;
  }
  if (auto s = out_->append(n, kBehaviorStateSparseName, sparse.SerializeAsString()); !s) return s;
  if (frame.ball) {
    if (auto s = out_->appendRepresentation(n, *frame.ball); !s) return s;
  }
  if (frame.pose) {
    if (auto s = out_->appendRepresentation(n, *frame.pose); !s) return s;
  }
  if (frame.whistle) {
    if (auto s = out_->appendRepresentation(n, *frame.whistle); !s) return s;
  }
  for (const auto& [name, payload] : frame.extra) {
    if (auto s = out_->append(n, name, payload); !s) return s;
  }
  return out_->appendRepresentation(n, FrameInfo{n, frame.timeMs});
}

}  // namespace kicklab::log
