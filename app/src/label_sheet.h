#pragma once
// What the label panel shows for one event and what its keys do there (issue 24): per label of
// the scheme the value shown and where it comes from, and the one rule for Return. Plain data:
// no Qt widgets, no database. The panel draws a LabelSheet; the undo commands store the
// LabelSnapshot it says; tests check the rule without widgets.
//
// An event is in one of four states for the annotator:
// - kOpen: no annotation and no suggestion: every label shown off.
// - kSuggested: no annotation; labels with a suggestion show it (yes on, no off, unknown as
//   unknown), the others off.
// - kDraft: the annotator toggled labels of a not yet confirmed event in this session and has
//   not pressed Return: the toggled labels show the chosen value ("touched"), the others still
//   their suggestion. What is shown is what is stored: every toggle stores the whole sheet, so a
//   crash or a kill right after keeps exactly what was on screen.
// - kConfirmed: the annotator's annotation, confirmed (Return, or read from the database with
//   no draft of this session): the stored labels.
//
// The rule for Return: on kOpen, kSuggested and kDraft it stores exactly what is shown (unknown
// is stored as not set: labels are yes or no) and confirms the event; on kConfirmed it stores
// nothing. In every state it then moves on.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "kicklab/db/records.h"

namespace kicklab::app {

/// The annotator's toggles of an event not yet confirmed: label key → the value chosen.
using LabelDraft = std::map<std::string, bool>;

/// What is stored for one event, and whether it is a draft: the state an undo command goes to.
struct LabelSnapshot {
  /// The annotator's labels as stored; nothing = no annotation of the event.
  std::optional<std::set<std::string>> labels;
  /// The draft of this session; nothing = none (confirmed when `labels` is there).
  std::optional<LabelDraft> draft;
  bool operator==(const LabelSnapshot&) const = default;
};

enum class SheetState { kOpen, kSuggested, kDraft, kConfirmed };

/// Where a shown value comes from.
enum class LabelSource {
  kNone,       ///< not confirmed, no suggestion, not touched: off
  kSuggested,  ///< the suggestion (not touched)
  kTouched,    ///< toggled by the annotator in the draft
  kStored,     ///< the confirmed annotation
};

struct ShownLabel {
  std::string key;
  bool on = false;
  bool unknown = false;  ///< suggested unknown (shown as neither; stored as off)
  LabelSource source = LabelSource::kNone;
  std::optional<db::Suggestion> suggestion;  ///< the event's suggestion, whatever the source
};

class LabelSheet {
 public:
  /// `suggestions`: the event's suggestions of the scheme (any order; other keys ignored).
  LabelSheet(const db::LabelScheme& scheme, LabelSnapshot stored,
             const std::vector<db::Suggestion>& suggestions);

  SheetState state() const { return state_; }
  /// One per label of the scheme, in scheme order.
  const std::vector<ShownLabel>& labels() const { return labels_; }
  const ShownLabel* label(const std::string& key) const;
  /// The label set the sheet shows: keys shown on (unknown counts as off).
  std::set<std::string> shownSet() const;
  int touchedCount() const;
  int unknownCount() const;

  /// What toggling `key` stores: on kConfirmed the stored labels with `key` flipped; otherwise a
  /// draft with `key` set to the opposite of what is shown (unknown → on) and the labels as then
  /// shown. Nothing for a key the scheme has not.
  std::optional<LabelSnapshot> afterToggle(const std::string& key) const;
  /// What Return stores: nothing on kConfirmed; otherwise the shown set, confirmed (no draft).
  std::optional<LabelSnapshot> afterReturn() const;
  /// One line saying what Return will do, e.g. "Return stores what is shown (3 on, 12 off; 2
  /// unknown as off) and moves on" or "confirmed: Return moves on and changes nothing".
  std::string returnText() const;

 private:
  SheetState state_ = SheetState::kOpen;
  LabelSnapshot stored_;
  std::vector<ShownLabel> labels_;
};

}  // namespace kicklab::app
