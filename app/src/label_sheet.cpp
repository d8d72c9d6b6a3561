#include "label_sheet.h"

namespace kicklab::app {

LabelSheet::LabelSheet(const db::LabelScheme& scheme, LabelSnapshot stored,
                       const std::vector<db::Suggestion>& suggestions)
    : stored_(std::move(stored)) {
  const bool hasSuggestions = [&] {
    for (const auto& l : scheme.labels)
      for (const auto& s : suggestions)
        if (s.key == l.key) return true;
    return false;
  }();
  if (stored_.labels && stored_.draft)
    state_ = SheetState::kDraft;
  else if (stored_.labels)
    state_ = SheetState::kConfirmed;
  else
    state_ = hasSuggestions ? SheetState::kSuggested : SheetState::kOpen;

  for (const auto& l : scheme.labels) {
    ShownLabel shown;
    shown.key = l.key;
    for (const auto& s : suggestions)
      if (s.key == l.key) shown.suggestion = s;
    if (state_ == SheetState::kConfirmed) {
      shown.on = stored_.labels->count(l.key) != 0;
      shown.source = LabelSource::kStored;
    } else if (state_ == SheetState::kDraft && stored_.draft->count(l.key)) {
      shown.on = stored_.draft->at(l.key);
      shown.source = LabelSource::kTouched;
    } else if (shown.suggestion) {
      shown.on = shown.suggestion->value == db::SuggestedValue::kYes;
      shown.unknown = shown.suggestion->value == db::SuggestedValue::kUnknown;
      shown.source = LabelSource::kSuggested;
    }
    labels_.push_back(std::move(shown));
  }
}

const ShownLabel* LabelSheet::label(const std::string& key) const {
  for (const auto& l : labels_)
    if (l.key == key) return &l;
  return nullptr;
}

std::set<std::string> LabelSheet::shownSet() const {
  std::set<std::string> out;
  for (const auto& l : labels_)
    if (l.on) out.insert(l.key);
  return out;
}

int LabelSheet::touchedCount() const {
  int n = 0;
  for (const auto& l : labels_) n += l.source == LabelSource::kTouched;
  return n;
}

int LabelSheet::unknownCount() const {
  int n = 0;
  for (const auto& l : labels_) n += l.unknown;
  return n;
}

std::optional<LabelSnapshot> LabelSheet::afterToggle(const std::string& key) const {
  const ShownLabel* l = label(key);
  if (l == nullptr) return std::nullopt;
  LabelSnapshot after;
  if (state_ == SheetState::kConfirmed) {
    after.labels = *stored_.labels;
    if (!after.labels->erase(key)) after.labels->insert(key);
    return after;
  }
  after.draft = stored_.draft.value_or(LabelDraft{});
  (*after.draft)[key] = !l->on;
  after.labels = shownSet();
  if (l->on)
    after.labels->erase(key);
  else
    after.labels->insert(key);
  return after;
}

std::optional<LabelSnapshot> LabelSheet::afterReturn() const {
  if (state_ == SheetState::kConfirmed) return std::nullopt;
  return LabelSnapshot{shownSet(), std::nullopt};
}

std::string LabelSheet::returnText() const {
  if (state_ == SheetState::kConfirmed) return "confirmed: Return moves on and changes nothing";
  const std::set<std::string> on = shownSet();
  std::string what =
      std::to_string(on.size()) + " on, " + std::to_string(labels_.size() - on.size()) + " off";
  if (const int u = unknownCount(); u > 0) what += "; " + std::to_string(u) + " unknown as off";
  if (state_ == SheetState::kDraft) {
    const int t = touchedCount();
    what += "; " + std::to_string(t) + " yours, " +
            std::to_string(static_cast<int>(labels_.size()) - t) + " untouched";
  }
  return "Return stores what is shown (" + what + ") and moves on";
}

}  // namespace kicklab::app
