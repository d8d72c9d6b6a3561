#pragma once
// How NaoTH robot code of a given year names and numbers what KickLab reads: the writer's side,
// so that the demo generator and the benchmarks log what the robots logged. The reader never
// uses these tables (it maps by name, enum_names.h); hand-written fixtures check it apart.
//
// Sources, repository BerlinUnited/NaoTH (README and docs/formats.md, "Real-log conventions", list
// them with their versions):
// - enum elements: .../XABSLBehaviorControl/Symbols/GameSymbols.cpp and StrategySymbols.cpp;
//   2015 numbering from Framework/.../Infrastructure/GameData.h (GameState) and
//   NaoTHSoccer/Source/Representations/Modeling/ActionModel.h (ActionId, the value logged);
//   2016 on from PlayerInfo.h (RobotState) and KickActionModel.h;
// - the option tree: .../Options/Soccer/Strategy/newStriker/*.xabsl and .../Options/Skills/
//   (tag rc15/game/qf/htwk);
// - which representations are logged: .../Infrastructure/GameLogger/GameLogger.cpp.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kicklab/core/action.h"
#include "kicklab/log/behavior_definition.h"
#include "kicklab/log/behavior_writer.h"

namespace kicklab::log {

/// The robot code whose logging conventions a log follows.
enum class LogStyle {
  Naoth2015,  ///< GO15/RC15: 2015 numbering, attack.best_action "none" logged as
              ///< ball_position (value 0), no BallModel and no WhistlePercept entries
  Naoth2019,  ///< 2016 numbering (none = 0), BallModel each frame, WhistlePercept when heard
};

/// "2015" / "2019"; parse also accepts those names only.
std::string_view logStyleName(LogStyle style);
std::optional<LogStyle> parseLogStyle(std::string_view name);

/// The enumeration "game.state" as the robot registers it (qualified elements, year numbering).
EnumerationDefinition gameStateEnumeration(LogStyle style);
/// The enumeration "attack.action_type" (input symbol attack.best_action is of this type).
EnumerationDefinition actionTypeEnumeration(LogStyle style);
/// "initial" → "game.state._initial_", "playing" → "game.state.playing".
std::string gameStateElement(std::string_view state);
/// The element the robot logs for `action` (None in 2015: "attack.action_type.ball_position").
std::string actionTypeElement(LogStyle style, core::ActionType action);

/// The enumeration "fall_down_state" (SensorSymbols.cpp, BodyState::State numbering, the same
/// in 2015 and 2019) and its element for a KickLab name: "upright" → "fall_down_state.upright".
EnumerationDefinition fallDownStateEnumeration();
std::string fallDownStateElement(std::string_view state);
/// The enumeration "motion.type" (MotionSymbols.cpp: "motion.type." + motion::getName(i) for
/// i = 0..num_of_motions, MotionID.h of rc15/game/qf/htwk 5a0ae2e93 resp. rc19/game/round2/
/// nomadz b45b09914) and its element for a motion id name: "walk" → "motion.type.walk".
EnumerationDefinition motionTypeEnumeration(LogStyle style);
std::string motionTypeElement(std::string_view motion);
/// The collision symbols the robot code of `style` registers: 2015 `collision.colliding`
/// (registered, never set: no module provided CollisionModel), 2019 `body.collision.arm.left`
/// and `body.collision.arm.right` (from 4584b7ea4, 2017-07-05, on).
std::vector<std::string> collisionSymbols(LogStyle style);

bool logsBallModel(LogStyle style);
bool logsWhistlePercept(LogStyle style);

/// The options (with their states) of the RC15 striker's attack, from `new_selection_attack`
/// down to the kick skills, as its BehaviorStateComplete declares them.
std::vector<OptionDefinition> rc15AttackOptions();

/// The active sub-tree of `new_selection_attack` while the robot executes `kick` (one of the
/// four kicks) with the right foot where the skill has a choice; `turn` = turning instead
/// (turn_to_attack_direction, state turn_left_around). `sinceMs`: time in the kick or turn.
ActiveOptionRecord rc15AttackTree(core::ActionType kick, bool turn, std::int64_t sinceMs);
/// The same option while it walks to the ball (state decide, before a kick is chosen).
ActiveOptionRecord rc15ApproachTree();

}  // namespace kicklab::log
