#pragma once
// What the labeling app makes of `replay suggest`'s suggestions (db::Suggestion, issue 16): how
// certain an event's suggestions are and how one is described (what the label panel shows and
// stores of them: label_sheet.h). Pure functions over db records; no database access, no Qt
// widgets.

#include <QString>
#include <set>
#include <string>
#include <vector>

#include "kicklab/db/records.h"

namespace kicklab::app {

/// A suggestion is certain when it says yes or no with at least this confidence (0..1). An event
/// whose suggestions are all certain can be accepted without a second look; any label of the
/// scheme below it, unknown or without a suggestion makes the event's suggestions uncertain (the
/// "uncertain" filter of the label panel).
inline constexpr double kCertainConfidence = 0.8;

/// How far an event's suggestions decide its labels.
enum class SuggestionState {
  kNone,       ///< no suggestion for any label of the scheme
  kCertain,    ///< every label of the scheme suggested yes or no, each certain
  kUncertain,  ///< some label unknown, below kCertainConfidence or without a suggestion
};

/// `suggestions` restricted to the labels of `scheme`, in scheme order (keys of other schemes
/// are left out: they cannot be stored under this scheme).
std::vector<db::Suggestion> suggestionsOfScheme(std::vector<db::Suggestion> suggestions,
                                                const db::LabelScheme& scheme);

/// True when `s` says yes or no with at least kCertainConfidence.
bool isCertain(const db::Suggestion& s);

/// The state of one event's suggestions (those of `scheme`, as suggestionsOfScheme gives them).
SuggestionState suggestionState(const std::vector<db::Suggestion>& suggestions,
                                const db::LabelScheme& scheme);

/// The labels of the scheme that are not certain (unknown, low confidence, no suggestion); 0
/// when there is no suggestion at all.
int uncertainCount(const std::vector<db::Suggestion>& suggestions, const db::LabelScheme& scheme);

/// "suggested: yes (0.93)", "suggested: no (0.88)", "suggested: unknown".
QString describeSuggestion(const db::Suggestion& s);

/// The check box tooltip of a label: its text, then (with a suggestion) the description, the
/// evidence and the rule set on their own lines.
QString suggestionTooltip(const QString& labelText, const db::Suggestion* s);

}  // namespace kicklab::app
