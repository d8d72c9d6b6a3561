#pragma once
// The suggestion rules: for one kick event, a value (yes / no / unknown), a confidence and a
// one-line evidence per label of the default scheme, from GameEvidence only (never from video
// or truth). Pure and deterministic; the thresholds are config::SuggestionRules.
//
// What each label reads (docs/formats.md, "Suggestion rules", has the full table):
//   noBall       the kicker's ball.know_where_itis / time_since_last_seen / ball distance; a
//                view older than noBall.seen_now_s is checked first against the teammates' ball
//                before the kick (before_kick_s): yes when it lies noBall.teammates_off_m or
//                more from the kicker's ball or its kick spot (noBall.kick_spot_m in front of
//                it), no within noBall.teammates_on_m; a kicker that saw the ball fresh at its
//                feet yet delocalized.disagree_m off its teammates is delocalized: no
//   delocalized  robot_pose.is_valid; the kicker's ball (field) against the teammates' median
//   fall         fall_down_state (lying_*) from the kick until fall.after_s after it
//   nokick       executed_motion.type during the kick
//   moved, balldirection, ballToOppGoal, ballToOwnGoal
//                the ball's displacement as each robot saw it before (the last before_kick_s)
//                and after the kick (moved.early_*: still_m / moved_m); moved is no when
//                noBall is yes (a kick cannot move a ball that is not at the feet)
//   oppgoal, sideOut, ownOut, oppOut
//                GameController goals and set plays after the kick (none between: no); an
//                out after the ball lay still and moved again (game_controller.rest_*,
//                moved_again_m) is someone else's: no
//   pushed       GameController pushing penalties of the other team around the kick
//   touch        the ball moving (touch.moving_m), or a teammate at it, before the kick (weak:
//                below confident_from)
//   badView      never decided (needs the video)

#include <string>
#include <vector>

#include "kicklab/config/suggestion_rules.h"
#include "kicklab/core/field.h"
#include "kicklab/db/records.h"
#include "kicklab/suggest/evidence.h"

namespace kicklab::suggest {

/// A kick event on the game clock.
struct KickOnClock {
  std::int64_t eventId = 0;
  std::size_t robot = 0;          ///< index into GameEvidence::robots
  double begin = 0.0, end = 0.0;  ///< s, game clock
  std::string action;             ///< "kick_short", "sidekick_left", ...
};

/// The labels the rules know, in the default scheme's order.
const std::vector<std::string>& suggestedLabels();

/// `g` with its confidence taken from `calibration` (config::SuggestionCalibration): the
/// share of its kind that agreed with a person's labels; a kind below unknownBelow becomes
/// unknown, its evidence saying why. Unchanged when the kind was never calibrated.
void calibrate(db::Suggestion& g, const config::SuggestionCalibration& calibration);

/// Suggestions for `kick`; `kicks` are all kick events of the game (to find the next kick).
/// `rulesName` is stored with each suggestion ("NAME vVERSION").
std::vector<db::Suggestion> suggestLabels(const KickOnClock& kick,
                                          const std::vector<KickOnClock>& kicks,
                                          const GameEvidence& evidence,
                                          const config::SuggestionRules& rules,
                                          const core::FieldGeometry& field);

}  // namespace kicklab::suggest
