// The suggestions (`replay suggest`) against one person's labels: per label agreement,
// precision, recall and Cohen's kappa, the disagreements, and the label changes left after
// accepting the suggestions.

#include <algorithm>
#include <cmath>
#include <map>

#include "kicklab/db/database.h"
#include "kicklab/labels/io.h"
#include "kicklab/report/report.h"
#include "kicklab/report/stats.h"

namespace kicklab::report {
namespace {

std::optional<double> ratio(int num, int den) {
  if (den == 0) return std::nullopt;
  return static_cast<double>(num) / den;
}

void addTo(std::vector<ReliabilityBin>& bins, double confidence, bool agreed) {
  for (std::size_t i = 0; i < bins.size(); ++i) {
    ReliabilityBin& b = bins[i];
    if (confidence < b.to || i + 1 == bins.size()) {
      ++b.suggestions;
      b.agreed += agreed;
      b.confidenceSum += confidence;
      return;
    }
  }
}

}  // namespace

std::optional<double> ReliabilityBin::meanConfidence() const {
  if (suggestions == 0) return std::nullopt;
  return confidenceSum / suggestions;
}
std::optional<double> ReliabilityBin::share() const {
  return ratio(agreed, suggestions);
}

std::vector<ReliabilityBin> reliabilityBins() {
  std::vector<ReliabilityBin> bins;
  bins.push_back({0.0, 0.5});
  for (int i = 5; i < 10; ++i) bins.push_back({i / 10.0, (i + 1) / 10.0});
  return bins;
}

std::optional<double> calibrationError(const std::vector<ReliabilityBin>& bins) {
  int n = 0;
  double sum = 0.0;
  for (const ReliabilityBin& b : bins) {
    if (b.suggestions == 0) continue;
    n += b.suggestions;
    sum += b.suggestions * std::abs(*b.share() - *b.meanConfidence());
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

std::optional<double> SuggestionAgreement::agreement() const {
  return ratio(truePositive + trueNegative, decided());
}
std::optional<double> SuggestionAgreement::precision() const {
  return ratio(truePositive, truePositive + falsePositive);
}
std::optional<double> SuggestionAgreement::recall() const {
  return ratio(truePositive, truePositive + falseNegative);
}

core::Result<SuggestionComparison> compareSuggestions(db::Database& db,
                                                      const std::string& annotator) {
  if (annotator == db::kSuggestionAnnotator)
    return core::Error{std::string("compare the suggestions ('") + db::kSuggestionAnnotator +
                       "') with a person, e.g. --compare auto,anna"};
  auto all = db.eventAnnotations();
  if (!all) return core::Error{all.error()};
  auto suggestions = db.allSuggestions();
  if (!suggestions) return core::Error{suggestions.error()};
  std::map<std::int64_t, std::map<std::string, const db::Suggestion*>> byEvent;
  for (const db::Suggestion& g : *suggestions) byEvent[g.eventId][g.key] = &g;

  SuggestionComparison out;
  out.annotator = annotator;
  std::map<std::string, SuggestionAgreement> perLabel;
  std::map<std::string, std::vector<std::pair<bool, bool>>> pairs;
  std::vector<std::string> order;
  std::map<std::string, std::optional<db::LabelScheme>> schemes;  // read once per scheme
  for (const db::EventAnnotation& a : *all) {
    if (a.annotation.annotator != annotator) continue;
    const auto ev = byEvent.find(a.event.id);
    if (ev == byEvent.end()) continue;  // not suggested: nothing to compare
    auto known = schemes.find(a.annotation.scheme);
    if (known == schemes.end()) {
      auto read = db.labelScheme(a.annotation.scheme);
      if (!read) return core::Error{read.error()};
      known = schemes.emplace(a.annotation.scheme, std::move(*read)).first;
    }
    const std::optional<db::LabelScheme>* scheme = &known->second;
    if (!*scheme) continue;
    ++out.events;
    const auto& set = a.annotation.labels;
    out.labelsSet += static_cast<int>(set.size());
    for (const db::LabelDef& l : (*scheme)->labels) {
      const bool person = std::find(set.begin(), set.end(), l.key) != set.end();
      const auto it = ev->second.find(l.key);
      if (it == ev->second.end()) {
        out.changesAfterAccept += person;  // nothing suggested: the person sets it by hand
        continue;
      }
      if (!perLabel.count(l.key)) order.push_back(l.key);
      SuggestionAgreement& s = perLabel[l.key];
      s.key = l.key;
      ++s.events;
      const db::Suggestion& g = *it->second;
      if (g.value == db::SuggestedValue::kUnknown) {
        ++s.unknown;
        out.changesAfterAccept += person;
        continue;
      }
      const bool suggested = g.value == db::SuggestedValue::kYes;
      pairs[l.key].emplace_back(suggested, person);
      addTo(s.reliability, g.confidence, suggested == person);
      addTo(out.reliability, g.confidence, suggested == person);
      if (suggested && person) ++s.truePositive;
      if (suggested && !person) ++s.falsePositive;
      if (!suggested && person) ++s.falseNegative;
      if (!suggested && !person) ++s.trueNegative;
      if (suggested != person) {
        ++out.changesAfterAccept;
        SuggestionDisagreement d;
        d.game = labels::gameKey(a.game.name, a.game.half);
        d.robot = a.robotLog.robotName.empty() ? a.robotLog.path : a.robotLog.robotName;
        d.beginFrame = a.event.beginFrame;
        d.key = l.key;
        d.suggested = suggested;
        d.confidence = g.confidence;
        d.evidence = g.evidence;
        out.disagreements.push_back(std::move(d));
      }
    }
  }
  if (out.events == 0)
    return core::Error{"no event both suggested (replay suggest) and labeled by '" + annotator +
                       "' in " + db.path()};
  for (const std::string& key : order) {
    SuggestionAgreement s = perLabel[key];
    s.kappa = cohensKappa(pairs[key]);
    out.labels.push_back(std::move(s));
  }
  return out;
}

}  // namespace kicklab::report
