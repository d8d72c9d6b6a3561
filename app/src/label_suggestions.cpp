#include "label_suggestions.h"

#include <QObject>
#include <algorithm>
#include <map>

namespace kicklab::app {

std::vector<db::Suggestion> suggestionsOfScheme(std::vector<db::Suggestion> suggestions,
                                                const db::LabelScheme& scheme) {
  std::map<std::string, std::size_t> order;
  for (std::size_t i = 0; i < scheme.labels.size(); ++i) order.emplace(scheme.labels[i].key, i);
  std::erase_if(suggestions, [&order](const db::Suggestion& s) { return !order.count(s.key); });
  std::stable_sort(suggestions.begin(), suggestions.end(),
                   [&order](const db::Suggestion& a, const db::Suggestion& b) {
                     return order.at(a.key) < order.at(b.key);
                   });
  return suggestions;
}

bool isCertain(const db::Suggestion& s) {
  return s.value != db::SuggestedValue::kUnknown && s.confidence >= kCertainConfidence;
}

int uncertainCount(const std::vector<db::Suggestion>& suggestions, const db::LabelScheme& scheme) {
  if (suggestions.empty()) return 0;
  int n = 0;
  for (const auto& label : scheme.labels) {
    const auto it = std::find_if(suggestions.begin(), suggestions.end(),
                                 [&label](const db::Suggestion& s) { return s.key == label.key; });
    n += it == suggestions.end() || !isCertain(*it);
  }
  return n;
}

SuggestionState suggestionState(const std::vector<db::Suggestion>& suggestions,
                                const db::LabelScheme& scheme) {
  if (suggestions.empty()) return SuggestionState::kNone;
  return uncertainCount(suggestions, scheme) > 0 ? SuggestionState::kUncertain
                                                 : SuggestionState::kCertain;
}

QString describeSuggestion(const db::Suggestion& s) {
  if (s.value == db::SuggestedValue::kUnknown) return QObject::tr("suggested: unknown");
  return QObject::tr("suggested: %1 (%2)")
      .arg(s.value == db::SuggestedValue::kYes ? QObject::tr("yes") : QObject::tr("no"))
      .arg(s.confidence, 0, 'f', 2);
}

QString suggestionTooltip(const QString& labelText, const db::Suggestion* s) {
  if (s == nullptr) return labelText;
  QString tip = labelText + QLatin1Char('\n') + describeSuggestion(*s);
  if (s->value == db::SuggestedValue::kUnknown)
    tip += QObject::tr(" (confidence %1)").arg(s->confidence, 0, 'f', 2);
  if (!s->evidence.empty()) tip += QLatin1Char('\n') + QString::fromStdString(s->evidence);
  if (!s->rules.empty()) tip += QObject::tr("\nrules: %1").arg(QString::fromStdString(s->rules));
  return tip;
}

}  // namespace kicklab::app
