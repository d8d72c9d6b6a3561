#pragma once
// The rules and thresholds of `replay suggest` as data (data/suggestion_rules.json, format
// "kicklab-suggestion-rules" version 1; docs/formats.md). Every number a rule compares against
// is here, so a team tunes its suggestions without a rebuild. Times in s, distances in m,
// angles in degrees, confidences in 0..1.

#include <string>
#include <vector>

#include "kicklab/core/result.h"

namespace kicklab::config {

/// How often each kind of suggestion agreed with a person's labels, measured by `replay
/// calibrate` (section "calibration" of the rules file): the confidence a suggestion is stored
/// with. A suggestion is one rule's answer, known by its label, its value and the confidence the
/// rule gives it (`raw`); every such kind seen in the calibration data has an entry.
struct SuggestionCalibration {
  struct Entry {
    std::string label;        ///< a label of suggestionLabels()
    bool yes = false;         ///< the suggested value (yes or no)
    double raw = -1.0;        ///< the rule's own confidence; < 0: any raw not listed for this value
    int events = 0;           ///< suggestions of this kind in the calibration data
    int agreed = 0;           ///< of them, how many the person's label agreed with
    double confidence = 0.0;  ///< the calibrated confidence: (agreed + 0.5) / (events + 1)
    bool pooled = false;      ///< too few events of its own: the share of the label and value
  };
  std::vector<Entry> entries;
  /// A suggestion whose calibrated confidence is below this is stored as unknown: its evidence
  /// cannot tell yes from no reliably enough.
  double unknownBelow = 0.6;
  /// Kinds with fewer events take their label's and value's pooled share.
  int minEvents = 20;
  /// Where the numbers came from, one line each (annotator, database, games, events, when).
  std::vector<std::string> source;

  bool empty() const { return entries.empty(); }
  /// The entry for a `yes` (or no) of `label` at raw confidence `raw` (within 5e-5): its own,
  /// else the value's catch-all (raw < 0); nullptr when the label and value were never seen.
  const Entry* find(const std::string& label, bool yes, double raw) const;
};

struct SuggestionRules {
  std::string name = "default";
  int version = 1;
  std::string description;
  /// Events with a label unknown or below this confidence count as uncertain.
  double confidentFrom = 0.8;
  /// A ball observation counts when ball.know_where_itis and ball.time_since_last_seen <= this.
  double freshBallAge = 0.5;
  /// The ball before the kick (noBall, moved, toward goal): fresh observations in
  /// [begin - this, begin]; short, so a ball still rolling in is taken where the kick found it.
  double beforeKickS = 0.3;

  struct NoBall {
    double lostAge = 1.5;  ///< yes: the ball not known, or last seen longer ago, at the kick
    double nearM = 0.6;    ///< no: seen fresh and at most this far from the robot
    /// The kicker's own view decides alone only when ball.time_since_last_seen <= this; an
    /// older view is checked against the teammates' first (the ball may have rolled since).
    double seenNowS = 0.15;
    /// The teammates' ball (median) this far from where the kicker believed it: yes at
    /// least teammatesOffM, no at most teammatesOnM (between: the kicker's own view decides).
    double teammatesOffM = 0.38, teammatesOnM = 0.2;
    /// Where a kick meets the ball: this far in front of the robot's origin (the larger of the
    /// teammates' distances to it and to the kicker's ball is compared).
    double kickSpotM = 0.18;
  } noBall;
  struct Delocalized {
    double windowS = 1.0;    ///< teammates' fresh observations this close to the kick's start
    double disagreeM = 1.2;  ///< yes: kicker's ball this far from the teammates' median
    double agreeM = 0.6;     ///< no: at most this far
    int minTeammates = 1;    ///< teammates needed for a judgement from ball beliefs
  } delocalized;
  struct Fall {
    double afterS = 3.0;  ///< fall_down_state lying_* from the kick's start to this after its end
  } fall;
  struct NoKick {
    /// executed_motion.type elements (without "motion.") that are kick motions.
    std::vector<std::string> kickMotions;
  } nokick;
  struct Moved {
    /// After the kick's end: what the kick itself did (before the kicker walks into the ball).
    double earlyFromS = 0.0, earlyToS = 0.5;
    double settleFromS = 1.0, settleToS = 3.0;  ///< after the kick's end: where the ball lies
    double movedM = 0.13;  ///< yes: displaced at least this far in the early window
    double stillM = 0.11;  ///< no: displaced at most this far
  } moved;
  struct Touch {
    /// yes: the kicker saw the ball move at least this far in the 2 s before the kick (its own
    /// threshold: a rolling ball before the kick is a weaker sign than a kicked one after it).
    double movingM = 0.35;
  } touch;
  struct Direction {
    double withinDeg = 35.0;  ///< yes: displacement within this of the kick's direction
    double beyondDeg = 55.0;  ///< no: farther off than this (between: unknown)
  } direction;
  struct TowardGoal {
    double closerM = 0.2;   ///< yes: at least this much closer to the goal after the kick
    double marginM = 0.15;  ///< unknown band around closerM
  } towardGoal;
  struct GameController {
    double windowS = 10.0;  ///< a goal or a set play this long after the kick is its result
    double pushedBeforeS = 1.0, pushedAfterS = 3.0;  ///< a pushing penalty around the kick
    /// A ball that lay still after the kick (the robots' median moved at most restM from one
    /// bin of restBinS to the next) and then moved movedAgainM or more before a set play was
    /// set going by someone else: the out is not this kick's.
    double restBinS = 0.5, restM = 0.05, movedAgainM = 0.25;
  } gameController;
  SuggestionCalibration calibration;  ///< empty: the rules' own confidences are stored
};

/// The labels the suggestion rules decide, in the default scheme's order.
const std::vector<std::string>& suggestionLabels();

/// Loads rules by name (dataDir()/NAME.json) or path; errors name the file and the key path.
core::Result<SuggestionRules> loadSuggestionRules(const std::string& nameOrPath);
core::Result<SuggestionRules> parseSuggestionRules(const std::string& json,
                                                   const std::string& source);
/// The path `nameOrPath` names (as loadSuggestionRules resolves it).
std::string suggestionRulesPath(const std::string& nameOrPath);

}  // namespace kicklab::config
