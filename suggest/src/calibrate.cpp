#include "kicklab/suggest/calibrate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "kicklab/db/database.h"

namespace kicklab::suggest {
namespace {

using core::Error;

int rawKey(double confidence) {
  return static_cast<int>(std::lround(confidence * 1e4));
}

double share(int agreed, int events) {
  return (agreed + 0.5) / (events + 1.0);
}

}  // namespace

core::Result<AgreementData> measureAgreement(db::Database& db, const SuggestOptions& options,
                                             const config::SuggestionRules& rules,
                                             const core::FieldGeometry& field,
                                             const std::string& annotator) {
  config::SuggestionRules raw = rules;
  raw.calibration = {};
  auto annotations = db.eventAnnotations();
  if (!annotations) return Error{annotations.error()};
  std::map<std::int64_t, const db::Annotation*> labeled;  // event -> the person's labels
  for (const db::EventAnnotation& a : *annotations)
    if (a.annotation.annotator == annotator) labeled[a.event.id] = &a.annotation;
  // Per scheme name the keys of its labels (nullopt: no such scheme), read once.
  std::map<std::string, std::optional<std::set<std::string>>> schemes;
  auto games = db.games();
  if (!games) return Error{games.error()};
  AgreementData out;
  const auto report = [&](const std::string& line) {
    out.problems.push_back(line);
    if (options.report) options.report(line);
  };
  bool found = options.game.empty();
  for (const db::Game& game : *games) {
    if (!options.game.empty() && game.name != options.game) continue;
    found = true;
    if (labeled.empty()) continue;  // nothing to read the game's logs for
    auto input = gatherEvidence(db, game, report, options.media);
    if (!input) return Error{input.error()};
    input->evidence.ownSide = ownSideFromGoals(input->evidence, field);
    int events = 0;
    for (const KickOnClock& k : input->kicks) {
      const auto person = labeled.find(k.eventId);
      if (person == labeled.end()) continue;
      const db::Annotation& a = *person->second;
      auto scheme = schemes.find(a.scheme);
      if (scheme == schemes.end()) {
        auto read = db.labelScheme(a.scheme);
        if (!read) return Error{read.error()};
        std::optional<std::set<std::string>> keys;
        if (*read) {
          keys.emplace();
          for (const db::LabelDef& l : (*read)->labels) keys->insert(l.key);
        }
        scheme = schemes.emplace(a.scheme, std::move(keys)).first;
      }
      if (!scheme->second) continue;
      const std::set<std::string>& inScheme = *scheme->second;
      ++events;
      for (const db::Suggestion& g : suggestLabels(k, input->kicks, input->evidence, raw, field)) {
        if (g.value == db::SuggestedValue::kUnknown || !inScheme.count(g.key)) continue;
        const bool yes = g.value == db::SuggestedValue::kYes;
        const bool set = std::find(a.labels.begin(), a.labels.end(), g.key) != a.labels.end();
        KindCount& c = out.kinds[{g.key, yes, rawKey(g.confidence)}];
        ++c.events;
        c.agreed += yes == set;
      }
    }
    if (events > 0) out.games.push_back(game.name + " half " + std::to_string(game.half));
    out.events += events;
  }
  if (!found) return Error{"no game named '" + options.game + "' in " + db.path()};
  if (out.events == 0)
    return Error{"no kick event labeled by '" + annotator + "' in " + db.path() +
                 (options.game.empty() ? "" : " (game " + options.game + ")") +
                 ": nothing to calibrate against"};
  return out;
}

void addAgreement(AgreementData& into, AgreementData more) {
  for (const auto& [kind, n] : more.kinds) {
    KindCount& c = into.kinds[kind];
    c.events += n.events;
    c.agreed += n.agreed;
  }
  into.games.insert(into.games.end(), more.games.begin(), more.games.end());
  into.events += more.events;
  into.problems.insert(into.problems.end(), more.problems.begin(), more.problems.end());
}

config::SuggestionCalibration fitCalibration(const AgreementData& data, int minEvents,
                                             double unknownBelow, std::vector<std::string> source) {
  config::SuggestionCalibration c;
  c.minEvents = minEvents;
  c.unknownBelow = unknownBelow;
  c.source = std::move(source);
  std::map<std::pair<std::string, bool>, KindCount> pooled;
  for (const auto& [kind, n] : data.kinds) {
    KindCount& p = pooled[{std::get<0>(kind), std::get<1>(kind)}];
    p.events += n.events;
    p.agreed += n.agreed;
  }
  for (const std::string& label : config::suggestionLabels()) {
    for (const bool yes : {true, false}) {
      const auto p = pooled.find({label, yes});
      if (p == pooled.end()) continue;
      for (const auto& [kind, n] : data.kinds) {
        if (std::get<0>(kind) != label || std::get<1>(kind) != yes) continue;
        config::SuggestionCalibration::Entry e;
        e.label = label;
        e.yes = yes;
        e.raw = std::get<2>(kind) / 1e4;
        e.events = n.events;
        e.agreed = n.agreed;
        e.pooled = n.events < minEvents;
        e.confidence =
            e.pooled ? share(p->second.agreed, p->second.events) : share(n.agreed, n.events);
        c.entries.push_back(std::move(e));
      }
      config::SuggestionCalibration::Entry other;
      other.label = label;
      other.yes = yes;
      other.events = p->second.events;
      other.agreed = p->second.agreed;
      other.pooled = true;
      other.confidence = share(p->second.agreed, p->second.events);
      c.entries.push_back(std::move(other));
    }
  }
  return c;
}

core::Result<std::string> withCalibration(const std::string& rulesText,
                                          const config::SuggestionCalibration& calibration) {
  using nlohmann::ordered_json;
  ordered_json j;
  try {
    j = ordered_json::parse(rulesText.starts_with("\xEF\xBB\xBF") ? rulesText.substr(3)
                                                                  : rulesText);
  } catch (const ordered_json::exception& e) {
    return Error{std::string("not JSON: ") + e.what()};
  }
  if (!j.is_object()) return Error{"not a JSON object"};
  ordered_json entries = ordered_json::array();
  const auto rounded = [](double v) { return std::round(v * 1e4) / 1e4; };
  for (const auto& e : calibration.entries) {
    ordered_json x;
    x["label"] = e.label;
    x["value"] = e.yes ? "yes" : "no";
    if (e.raw < 0)
      x["raw"] = "other";
    else
      x["raw"] = rounded(e.raw);
    x["events"] = e.events;
    x["agreed"] = e.agreed;
    x["confidence"] = rounded(e.confidence);
    if (e.pooled) x["pooled"] = true;
    entries.push_back(std::move(x));
  }
  ordered_json c;
  c["source"] = calibration.source;
  c["unknown_below"] = calibration.unknownBelow;
  c["min_events"] = calibration.minEvents;
  c["entries"] = std::move(entries);
  j.erase("calibration");
  j["calibration"] = std::move(c);
  return j.dump(2) + "\n";
}

std::string formatCalibration(const config::SuggestionCalibration& calibration) {
  std::ostringstream o;
  char line[160];
  std::snprintf(line, sizeof line, "%-14s %-5s %7s %7s %7s %11s\n", "label", "value", "raw",
                "events", "agreed", "confidence");
  o << line;
  for (const auto& e : calibration.entries) {
    char raw[16];
    if (e.raw < 0)
      std::snprintf(raw, sizeof raw, "other");
    else
      std::snprintf(raw, sizeof raw, "%.2f", e.raw);
    std::snprintf(line, sizeof line, "%-14s %-5s %7s %7d %7d %7.3f%s%s\n", e.label.c_str(),
                  e.yes ? "yes" : "no", raw, e.events, e.agreed, e.confidence,
                  e.pooled && e.raw >= 0 ? " (pooled)" : "",
                  e.confidence < calibration.unknownBelow ? " -> unknown" : "");
    o << line;
  }
  return o.str();
}

}  // namespace kicklab::suggest
