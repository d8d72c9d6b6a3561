#pragma once
// `replay calibrate`: how often each kind of suggestion agrees with a person's labels, and the
// rules file that stores those shares as the suggestions' confidences
// (config::SuggestionCalibration; docs/formats.md, "Suggestion rules").
//
// A kind is one rule's answer: a label, a value (yes or no) and the confidence the rule itself
// gives it. The rules are run as `replay suggest` runs them, with the file's calibration set
// aside, on every event the person labeled; nothing is stored.

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "kicklab/config/suggestion_rules.h"
#include "kicklab/core/field.h"
#include "kicklab/core/result.h"
#include "kicklab/suggest/suggest.h"

namespace kicklab::suggest {

struct KindCount {
  int events = 0;  ///< suggestions of the kind
  int agreed = 0;  ///< of them, how many the person's label agreed with
};

struct AgreementData {
  /// (label, yes, raw confidence in 1e-4) -> counts, over the events the person labeled.
  std::map<std::tuple<std::string, bool, int>, KindCount> kinds;
  std::vector<std::string> games;  ///< "NAME half H" of every game that contributed
  int events = 0;                  ///< events both suggested and labeled
  std::vector<std::string> problems;
};

/// The rules' answers (calibration ignored) on every event `annotator` labeled, against their
/// labels (a label of the person's scheme that is not set counts as no). Error when the
/// database cannot be read, `options.game` is unknown or the person labeled no such event.
core::Result<AgreementData> measureAgreement(db::Database& db, const SuggestOptions& options,
                                             const config::SuggestionRules& rules,
                                             const core::FieldGeometry& field,
                                             const std::string& annotator);

/// `more`'s counts, games, events and problems added to `into` (several databases).
void addAgreement(AgreementData& into, AgreementData more);

/// Every kind's confidence: (agreed + 0.5) / (events + 1) with at least `minEvents` events,
/// else its label's and value's pooled share (pooled = true); one catch-all entry (raw < 0)
/// per label and value with the pooled share. `source` is stored as given.
config::SuggestionCalibration fitCalibration(const AgreementData& data, int minEvents,
                                             double unknownBelow, std::vector<std::string> source);

/// `rulesText` (a rules file) with its "calibration" section replaced by `calibration`; every
/// other key and its order kept. Error when the text is not a JSON object.
core::Result<std::string> withCalibration(const std::string& rulesText,
                                          const config::SuggestionCalibration& calibration);

/// The fit as a table: per label and value, each kind's raw and calibrated confidence.
std::string formatCalibration(const config::SuggestionCalibration& calibration);

}  // namespace kicklab::suggest
