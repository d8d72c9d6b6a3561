#pragma once
// Conformance fixtures: game.log bytes written by hand, entry by entry, from the NaoTH robot code
// (repository BerlinUnited/NaoTH) and the field numbers of DESIGN.md §3, not by KickLab's
// writer and not from its naoth_conventions tables.
//
// - naoth2015Log(): as a GO15 robot logged (branch develop-go15, commit 1aea0b907, 2015-04-24).
//   GameSymbols.cpp builds the game.state elements in a loop from GameData::gameStateToString,
//   "_initial_" for initial, numbered as GameData::GameState: initial 0, ready 1, set 2,
//   playing 3, penalized 4, finished 5, unknown 6. StrategySymbols.cpp registers
//   attack.action_type: ball_position 0, kick_short 1, kick_long 2, sidekick_left 3,
//   sidekick_right 4, none 5, and attack.best_action as an *input* symbol whose value is
//   ActionModel::myAction (none = 0, logged as "ball_position"). The active tree is the GO15
//   striker's: situation_selection_attack → kick_long_with_approach → kick_with_foot, and
//   sidekick_left_with_approach_left → sidekick(to = left) in state sidekick_right_foot.
//   GameLogger.cpp: BehaviorStateComplete and RobotInfo on the first frame, per frame
//   BehaviorStateSparse, further representations, FrameInfo last; no WhistlePercept (the
//   message is not in the 2015 protos); in INITIAL only the first frame.
// - naoth2016Log(): numbering from April 2016 on (StrategySymbols.cpp after 3e2d28d01:
//   none 0 and the rest in KickActionModel::ActionId order; PlayerInfo::RobotState: finished 4,
//   penalized 5), the RC15 striker's tree (tag rc15/game/qf/htwk: new_selection_attack →
//   new_kick_short_with_approach → fast_forward_kick; new_sidekick_right → sidekick in state
//   sidekick_left_foot) and WhistlePercept entries {counter = 1, whistleDetected = 4} when heard.
//
// - Both (issue 16): `fall_down_state` (SensorSymbols.cpp: elements "fall_down_state.<state>"
//   numbered as BodyState::State, undefined 0, upright 1, lying_on_front 2, lying_on_back 3,
//   lying_on_left_side 4, lying_on_right_side 5, the same at rc15/game/qf/htwk 5a0ae2e93 and
//   rc19/game/round2/nomadz b45b09914) and `executed_motion.type` of the enumeration
//   "motion.type" (MotionSymbols.cpp: "motion.type." + motion::getName(i), numbered as
//   MotionID.h: 2015 stand 4, walk 5, stand_up_from_front 11; 2019 with "falling" = 3 inserted:
//   stand 5, walk 6, stand_up_from_front 12). Collisions: 2015 registers the boolean
//   `collision.colliding` (never true: nothing provided CollisionModel); the 2016 fixture has
//   `body.collision.arm.left/right` as robots logged them from 4584b7ea4 (2017-07-05) on.
//
// Both logs hold the same game: expectations are the kNaoth* constants below.

#include <string>

#include "wire.h"

namespace kicklab::log::naothfixture {
using namespace wire;

inline std::string element(std::int32_t value, std::string_view name) {
  return len(2, vint(1, value) + len(2, name));
}
inline std::string enumeration(std::string_view name, const std::string& elements) {
  return len(10, len(1, name) + elements);
}
inline std::string option(std::string_view name, std::initializer_list<std::string_view> states) {
  std::string s = len(1, name);
  for (auto st : states) s += len(3, len(1, st));
  return len(11, s);
}
inline std::string decimal(int id, std::string_view name, double v) {
  return len(1, vint(1, id) + len(2, name) + f64(3, v));
}
inline std::string boolean(int id, std::string_view name, bool v) {
  return len(2, vint(1, id) + len(2, name) + vint(3, v));
}
inline std::string enumerated(int id, std::string_view name, std::int32_t v, std::int32_t type) {
  return len(3, vint(1, id) + len(2, name) + vint(13, v) + vint(14, type));
}
// Sparse symbols: id and value only.
inline std::string sDecimal(int id, double v) {
  return len(1, vint(1, id) + f64(3, v));
}
inline std::string sBoolean(int id, bool v) {
  return len(2, vint(1, id) + vint(3, v));
}
inline std::string sEnum(int id, std::int32_t v) {
  return len(3, vint(1, id) + vint(13, v));
}
// XABSLActionSparse of type Option (0): option = 4 {id, timeOfExecution, activeState, stateTime,
// activeSubActions = 9}.
inline std::string act(int option, int state, const std::string& children = "") {
  return vint(2, 0) +
         len(4, vint(1, option) + vint(3, 200) + vint(4, state) + vint(5, 100) + children);
}
inline std::string sub(const std::string& action) {
  return len(9, action);
}

// Input symbol ids, the same in both fixtures: decimals, booleans, enums (per kind).
enum Decimal { kPoseX, kPoseY, kPoseRot, kBallX, kBallY, kBallAge, kPlayerNumber };
enum Boolean { kPoseValid, kBallKnows, kCollisionFirst, kCollisionSecond };
enum Enum { kOwnColor, kGameState, kBestAction, kFallDownState, kExecutedMotion };
// Enumeration indices in the Complete: team colour 0, game.state 1, attack.action_type 2,
// motion.type 3, fall_down_state 4.

// `collisions`: the year's boolean collision symbols (ids kCollisionFirst, ...).
inline std::string inputSymbols(std::int32_t initialState, std::int32_t noneAction,
                                std::int32_t standMotion, const std::string& collisions) {
  return len(13, decimal(kPoseX, "robot_pose.x", 0) + decimal(kPoseY, "robot_pose.y", 0) +
                     decimal(kPoseRot, "robot_pose.rotation", 0) +
                     decimal(kBallX, "ball.position.field.x", 0) +
                     decimal(kBallY, "ball.position.field.y", 0) +
                     decimal(kBallAge, "ball.time_since_last_seen", 0) +
                     decimal(kPlayerNumber, "game.player_number", 3) +
                     boolean(kPoseValid, "robot_pose.is_valid", false) +
                     boolean(kBallKnows, "ball.know_where_itis", false) +
                     enumerated(kOwnColor, "game.own_team_color", 0, 0) +
                     enumerated(kGameState, "game.state", initialState, 1) + collisions +
                     enumerated(kBestAction, "attack.best_action", noneAction, 2) +
                     enumerated(kFallDownState, "fall_down_state", 1, 4) +
                     enumerated(kExecutedMotion, "executed_motion.type", standMotion, 3));
}
inline std::string fallDownStates() {
  return enumeration("fall_down_state", element(0, "fall_down_state.undefined") +
                                            element(1, "fall_down_state.upright") +
                                            element(2, "fall_down_state.lying_on_front") +
                                            element(3, "fall_down_state.lying_on_back") +
                                            element(4, "fall_down_state.lying_on_left_side") +
                                            element(5, "fall_down_state.lying_on_right_side"));
}
// An output enum of another enumeration, so that ids are checked per direction.
inline std::string outputSymbols() {
  return len(14, enumerated(0, "motion.type", 0, 3) + decimal(0, "head.angle", 0));
}

inline std::string sparse(const std::string& roots, const std::string& input, std::uint32_t frame) {
  return len(1, "spl_soccer") + roots + vint(5, frame) + (input.empty() ? "" : len(10, input));
}

// What both fixtures hold (frames, robot clock ms, game states, kicks).
inline constexpr std::uint32_t kNaothFirstFrame = 6000;
inline constexpr std::uint32_t kNaothBootMs = 200000;  // FrameInfo.time of the first frame

struct NaothFrame {
  std::uint32_t frame;
  std::uint32_t timeMs;
};
inline NaothFrame at(std::uint32_t offset) {
  return {kNaothFirstFrame + offset, kNaothBootMs + offset * 33 + offset / 3};
}

// The game, frame offsets from kNaothFirstFrame: INITIAL 0 (only the first frame is logged),
// READY 300, SET 600, PLAYING 720, kick_long 800–802 (best kick_long), turn 803 (best none),
// sidekick_left 900–901 (best sidekick_left), a fall 910–912, PENALIZED 950, FINISHED 1000.
// Executed motion: walk while kicking, else the Complete's stand. The fall: 910 lying on the
// front while still walking (the arm hit something: the first collision symbol true), 911
// standing up from the front, 912 upright and standing again (all symbols at their initial).
// In the 2015 fixture the first collision symbol is collision.colliding, which real RC15 robots
// never set: it is set here so that the test shows it is not read as an arm collision.
template <class Encoding>
std::string naothGameLog(const Encoding& enc) {
  std::string log;
  const auto frame = [&](std::uint32_t offset, const std::string& roots, const std::string& in,
                         const std::string& extra = "") {
    const NaothFrame f = at(offset);
    std::string s = entry(f.frame, "BehaviorStateSparse", sparse(roots, in, f.frame));
    s += entry(f.frame, "OdometryData", len(1, vec2(0, 0)));  // logged, not read: skipped
    s += extra;
    s += entry(f.frame, "FrameInfo", frameInfo(f.frame, f.timeMs));
    log += s;
  };
  const NaothFrame first = at(0);
  log += entry(first.frame, "BehaviorStateComplete", enc.complete(first.frame));
  log += entry(first.frame, "RobotInfo", len(1, "Nao0223"));
  const std::string root = len(2, act(0, 0));
  frame(0, root, "");
  frame(300, root, sEnum(kGameState, enc.ready));
  frame(600, root, sEnum(kGameState, enc.set));
  const std::string playing = sEnum(kGameState, enc.playing);
  frame(720, root, playing, enc.whistle(at(720).frame));
  const std::string pose = sDecimal(kPoseX, -1200) + sDecimal(kPoseY, 450) +
                           sDecimal(kPoseRot, 30) + sBoolean(kPoseValid, true) +
                           sDecimal(kBallX, -1000) + sDecimal(kBallY, 500) +
                           sBoolean(kBallKnows, true) + sDecimal(kBallAge, 66);
  for (std::uint32_t o = 800; o <= 802; ++o)
    frame(o, len(2, act(0, 0, sub(enc.kickLongTree()))),
          playing + pose + sEnum(kBestAction, 2) + sEnum(kExecutedMotion, enc.walk));
  // Best action absent: back to the Complete's value, "none".
  frame(803, len(2, act(0, 0, sub(enc.turnTree()))), playing + pose);
  for (std::uint32_t o = 900; o <= 901; ++o)
    frame(o, len(2, act(0, 0, sub(enc.sideTree()))),
          playing + pose + sEnum(kBestAction, 3) + sEnum(kExecutedMotion, enc.walk));
  frame(910, root,
        playing + sEnum(kFallDownState, 2) + sEnum(kExecutedMotion, enc.walk) +
            sBoolean(kCollisionFirst, true));
  frame(911, root, playing + sEnum(kFallDownState, 2) + sEnum(kExecutedMotion, enc.standUpFront));
  frame(912, root, playing);
  frame(950, root, sEnum(kGameState, enc.penalized));
  frame(1000, root, sEnum(kGameState, enc.finished), enc.whistle(at(1000).frame));
  return log;
}

struct Naoth2015 {
  std::int32_t initial = 0, ready = 1, set = 2, playing = 3, penalized = 4, finished = 5;
  std::int32_t stand = 4, walk = 5, standUpFront = 11;
  std::string complete(std::uint32_t frame) const {
    const std::string enums =
        enumeration("game.team_color",
                    element(0, "game.team_color.blue") + element(1, "game.team_color.red")) +
        enumeration("game.state",
                    element(0, "game.state._initial_") + element(1, "game.state.ready") +
                        element(2, "game.state.set") + element(3, "game.state.playing") +
                        element(4, "game.state.penalized") + element(5, "game.state.finished") +
                        element(6, "game.state.unknown")) +
        enumeration("attack.action_type", element(0, "attack.action_type.ball_position") +
                                              element(1, "attack.action_type.kick_short") +
                                              element(2, "attack.action_type.kick_long") +
                                              element(3, "attack.action_type.sidekick_left") +
                                              element(4, "attack.action_type.sidekick_right") +
                                              element(5, "attack.action_type.none")) +
        enumeration("motion.type",
                    element(0, "motion.type.empty") + element(1, "motion.type.init") +
                        element(4, "motion.type.stand") + element(5, "motion.type.walk") +
                        element(6, "motion.type.kick") +
                        element(11, "motion.type.stand_up_from_front") +
                        element(12, "motion.type.stand_up_from_back")) +
        fallDownStates();
    const std::string options =
        option("spl_play_soccer", {"play_soccer"}) +  // 0
        option("situation_selection_attack", {"decide", "turn", "sidekick_left", "sidekick_right",
                                              "long_kick", "short_kick", "done"}) +  // 1
        option("turn_to_attack_direction", {"decide", "turn_right_around", "turn_left_around"}) +
        option("kick_long_with_approach",
               {"decide", "approach_for_right", "do_kick_with_right_foot", "approach_for_left",
                "do_kick_with_left_foot", "done"}) +  // 3
        option("kick_with_foot",
               {"decide_foot", "prepare_right_kick", "prepare_left_kick", "kick_right_foot",
                "kick_left_foot", "reset_controls", "finished"}) +  // 4
        option("sidekick_left_with_approach_left",
               {"approach_sidekick_to_left", "sidekick_to_left", "done"}) +  // 5
        option("sidekick", {"direction", "sidekick_left_foot", "sidekick_right_foot",
                            "short_freeze", "finished"});  // 6
    return enums + options + len(12, len(1, "spl_soccer") + len(2, "spl_play_soccer")) +
           inputSymbols(initial, 0, stand, boolean(kCollisionFirst, "collision.colliding", false)) +
           outputSymbols() + vint(15, frame);
  }
  std::string kickLongTree() const {  // long_kick → do_kick_with_right_foot → kick_right_foot
    return act(1, 4, sub(act(3, 2, sub(act(4, 3)))));
  }
  std::string turnTree() const { return act(1, 1, sub(act(2, 2))); }
  std::string sideTree() const {  // sidekick(to = left) is state sidekick_right_foot
    return act(1, 2, sub(act(5, 1, sub(act(6, 2)))));
  }
  std::string whistle(std::uint32_t) const { return ""; }
};

struct Naoth2016 {
  std::int32_t initial = 0, ready = 1, set = 2, playing = 3, penalized = 5, finished = 4;
  std::int32_t stand = 5, walk = 6, standUpFront = 12;
  std::string complete(std::uint32_t frame) const {
    const std::string enums =
        enumeration("game.team_color",
                    element(0, "game.team_color.blue") + element(1, "game.team_color.red")) +
        enumeration("game.state",
                    element(0, "game.state._initial_") + element(1, "game.state.ready") +
                        element(2, "game.state.set") + element(3, "game.state.playing") +
                        element(5, "game.state.penalized") + element(4, "game.state.finished")) +
        enumeration("attack.action_type", element(0, "attack.action_type.none") +
                                              element(1, "attack.action_type.kick_short") +
                                              element(2, "attack.action_type.kick_long") +
                                              element(3, "attack.action_type.sidekick_left") +
                                              element(4, "attack.action_type.sidekick_right")) +
        enumeration("motion.type",
                    element(0, "motion.type.empty") + element(1, "motion.type.init") +
                        element(3, "motion.type.falling") + element(5, "motion.type.stand") +
                        element(6, "motion.type.walk") + element(7, "motion.type.kick") +
                        element(12, "motion.type.stand_up_from_front") +
                        element(13, "motion.type.stand_up_from_back")) +
        fallDownStates();
    const std::string options =
        option("spl_play_soccer", {"play_soccer"}) +  // 0
        option("new_selection_attack", {"decide", "turn", "sidekick_left", "sidekick_right",
                                        "long_kick", "short_kick", "done"}) +  // 1
        option("turn_to_attack_direction", {"decide", "turn_right_around", "turn_left_around"}) +
        option("new_kick_long_with_approach",
               {"decide", "approach_for_right", "do_kick_with_right_foot", "approach_for_left",
                "do_kick_with_left_foot", "done"}) +  // 3
        option("kick_with_foot",
               {"decide_foot", "prepare_right_kick", "prepare_left_kick", "kick_right_foot",
                "kick_left_foot", "reset_controls", "finished"}) +  // 4
        option("new_sidekick_left", {"approach_sidekick_to_left", "sidekick_to_left", "done"}) +
        option("sidekick", {"direction", "sidekick_left_foot", "sidekick_right_foot",
                            "short_freeze", "finished"});  // 6
    return enums + options + len(12, len(1, "spl_soccer") + len(2, "spl_play_soccer")) +
           inputSymbols(initial, 0, stand,
                        boolean(kCollisionFirst, "body.collision.arm.left", false) +
                            boolean(kCollisionSecond, "body.collision.arm.right", false)) +
           outputSymbols() + vint(15, frame);
  }
  std::string kickLongTree() const { return act(1, 4, sub(act(3, 4, sub(act(4, 4))))); }
  std::string turnTree() const { return act(1, 1, sub(act(2, 1))); }
  std::string sideTree() const { return act(1, 2, sub(act(5, 1, sub(act(6, 2))))); }
  // WhistlePercept {counter = 1, whistleDetected = 4}.
  std::string whistle(std::uint32_t frame) const {
    return entry(frame, "WhistlePercept", vint(1, 1) + vint(4, 1));
  }
};

}  // namespace kicklab::log::naothfixture
