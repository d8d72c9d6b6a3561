#include "kicklab/log/naoth_conventions.h"

namespace kicklab::log {
namespace {

using core::ActionType;

EnumerationDefinition qualified(const std::string& type,
                                std::initializer_list<std::pair<const char*, int>> elements) {
  EnumerationDefinition e{type, {}};
  for (const auto& [name, value] : elements) e.elements.push_back({type + "." + name, value});
  return e;
}

}  // namespace

std::string_view logStyleName(LogStyle style) {
  return style == LogStyle::Naoth2015 ? "2015" : "2019";
}

std::optional<LogStyle> parseLogStyle(std::string_view name) {
  if (name == "2015") return LogStyle::Naoth2015;
  if (name == "2019") return LogStyle::Naoth2019;
  return std::nullopt;
}

EnumerationDefinition gameStateEnumeration(LogStyle style) {
  // 2015: GameData::GameState {initial, ready, set, playing, penalized, finished, unknown}, the
  // names built from gameStateToString. 2016 on: PlayerInfo::RobotState, the SPL STATE_*
  // numbers (finished = 4) and penalized after them.
  if (style == LogStyle::Naoth2015)
    return qualified("game.state", {{"_initial_", 0},
                                    {"ready", 1},
                                    {"set", 2},
                                    {"playing", 3},
                                    {"penalized", 4},
                                    {"finished", 5},
                                    {"unknown", 6}});
  return qualified("game.state", {{"_initial_", 0},
                                  {"ready", 1},
                                  {"set", 2},
                                  {"playing", 3},
                                  {"finished", 4},
                                  {"penalized", 5}});
}

EnumerationDefinition actionTypeEnumeration(LogStyle style) {
  if (style == LogStyle::Naoth2015)
    return qualified("attack.action_type", {{"ball_position", 0},
                                            {"kick_short", 1},
                                            {"kick_long", 2},
                                            {"sidekick_left", 3},
                                            {"sidekick_right", 4},
                                            {"none", 5}});
  return qualified("attack.action_type", {{"none", 0},
                                          {"kick_short", 1},
                                          {"kick_long", 2},
                                          {"sidekick_left", 3},
                                          {"sidekick_right", 4}});
}

std::string gameStateElement(std::string_view state) {
  return "game.state." + (state == "initial" ? std::string("_initial_") : std::string(state));
}

std::string actionTypeElement(LogStyle style, ActionType action) {
  // In 2015 the value logged was ActionModel::myAction, whose `none` is 0: the element
  // registered for 0 is "ball_position" ("none" = 5 is never logged).
  if (action == ActionType::None && style == LogStyle::Naoth2015)
    return "attack.action_type.ball_position";
  return "attack.action_type." + std::string(core::actionName(action));
}

EnumerationDefinition fallDownStateEnumeration() {
  return qualified("fall_down_state", {{"undefined", 0},
                                       {"upright", 1},
                                       {"lying_on_front", 2},
                                       {"lying_on_back", 3},
                                       {"lying_on_left_side", 4},
                                       {"lying_on_right_side", 5}});
}

std::string fallDownStateElement(std::string_view state) {
  return "fall_down_state." + std::string(state);
}

EnumerationDefinition motionTypeEnumeration(LogStyle style) {
  // MotionID in enum order; getName(num_of_motions) is "num_of_motion", and the registration
  // loop runs up to and including it.
  static const std::vector<const char*> ids2015 = {
      "empty",
      "init",
      "dead",
      "sit",
      "stand",
      "walk",
      "kick",
      "dance",
      "protect_falling",
      "parallel_stepper",
      "parallel_dance",
      "stand_up_from_front",
      "stand_up_from_back",
      "stand_up_from_back_arms_back",
      "block_middle",
      "goalie_get_down",
      "goalie_sit",
      "goalie_sit_small",
      "goalie_get_fast_down",
      "fall_left",
      "fall_right",
      "kick_right",
      "goalie_dive_right_test",
      "goalie_dive_left_test",
      "goalie_sit_block",
      "goalie_sit_n_dive_left",
      "goalie_sit_n_dive_right",
      "goalie_sit_n_dive_left_test",
      "goalie_sit_n_dive_right_test",
      "play_editor_motionnet",
      "num_of_motion",
  };
  static const std::vector<const char*> ids2019 = {
      "empty",
      "init",
      "dead",
      "falling",
      "sit",
      "stand",
      "walk",
      "kick",
      "dance",
      "protect_falling",
      "parallel_stepper",
      "parallel_dance",
      "stand_up_from_front",
      "stand_up_from_back",
      "stand_up_from_back_arms_back",
      "stand_up_from_side",
      "block_middle",
      "goalie_get_down",
      "goalie_sit",
      "goalie_sit_small",
      "goalie_get_fast_down",
      "fall_left",
      "fall_right",
      "kick_right",
      "goalie_sit_block",
      "goalie_sit_n_dive_left",
      "goalie_sit_n_dive_right",
      "jump_indicator_left",
      "jump_indicator_right",
      "play_editor_motionnet",
      "num_of_motion",
  };
  const auto& ids = style == LogStyle::Naoth2015 ? ids2015 : ids2019;
  EnumerationDefinition e{"motion.type", {}};
  for (std::size_t i = 0; i < ids.size(); ++i)
    e.elements.push_back({motionTypeElement(ids[i]), static_cast<std::int32_t>(i)});
  return e;
}

std::string motionTypeElement(std::string_view motion) {
  return "motion.type." + std::string(motion);
}

std::vector<std::string> collisionSymbols(LogStyle style) {
  if (style == LogStyle::Naoth2015) return {"collision.colliding"};
  return {"body.collision.arm.left", "body.collision.arm.right"};
}

bool logsBallModel(LogStyle style) {
  return style != LogStyle::Naoth2015;
}

bool logsWhistlePercept(LogStyle style) {
  return style != LogStyle::Naoth2015;
}

std::vector<OptionDefinition> rc15AttackOptions() {
  return {
      {"new_selection_attack",
       {"decide", "turn", "sidekick_left", "sidekick_right", "long_kick", "short_kick", "done"}},
      {"turn_to_attack_direction", {"decide", "turn_right_around", "turn_left_around"}},
      {"new_sidekick_left", {"approach_sidekick_to_left", "sidekick_to_left", "done"}},
      {"new_sidekick_right", {"approach_sidekick_to_right", "sidekick_to_right", "done"}},
      {"new_kick_long_with_approach",
       {"decide", "approach_for_right", "do_kick_with_right_foot", "approach_for_left",
        "do_kick_with_left_foot", "done"}},
      {"new_kick_short_with_approach",
       {"decide", "approach_for_right", "attack_with_right_foot", "approach_for_left",
        "attack_with_left_foot", "done"}},
      {"sidekick",
       {"direction", "sidekick_left_foot", "sidekick_right_foot", "short_freeze", "finished"}},
      {"fast_forward_kick",
       {"wait", "kick_with_right_foot", "kick_with_left_foot", "short_freeze", "finished"}},
      {"kick_with_foot",
       {"decide_foot", "prepare_right_kick", "prepare_left_kick", "kick_right_foot",
        "kick_left_foot", "reset_controls", "finished"}},
      {"go_to_ball_with_USOA", {"walk"}},
  };
}

ActiveOptionRecord rc15AttackTree(ActionType kick, bool turn, std::int64_t sinceMs) {
  if (turn)
    return {"new_selection_attack",
            "turn",
            {{"turn_to_attack_direction", "turn_left_around", {}, sinceMs, sinceMs}},
            sinceMs,
            sinceMs};
  ActiveOptionRecord skill;
  std::string state;
  switch (kick) {
    case ActionType::SidekickLeft:
      // sidekick(to = left) kicks with the right foot: state sidekick_right_foot.
      skill = {"new_sidekick_left",
               "sidekick_to_left",
               {{"sidekick", "sidekick_right_foot", {}, sinceMs, sinceMs}}};
      state = "sidekick_left";
      break;
    case ActionType::SidekickRight:
      skill = {"new_sidekick_right",
               "sidekick_to_right",
               {{"sidekick", "sidekick_left_foot", {}, sinceMs, sinceMs}}};
      state = "sidekick_right";
      break;
    case ActionType::KickLong:
      skill = {"new_kick_long_with_approach",
               "do_kick_with_right_foot",
               {{"kick_with_foot", "kick_right_foot", {}, sinceMs, sinceMs}}};
      state = "long_kick";
      break;
    default:
      skill = {"new_kick_short_with_approach",
               "attack_with_right_foot",
               {{"fast_forward_kick", "kick_with_right_foot", {}, sinceMs, sinceMs}}};
      state = "short_kick";
      break;
  }
  skill.optionTimeMs = skill.stateTimeMs = sinceMs;
  return {"new_selection_attack", state, {std::move(skill)}, sinceMs, sinceMs};
}

ActiveOptionRecord rc15ApproachTree() {
  return {"new_selection_attack", "decide", {{"go_to_ball_with_USOA", "walk", {}}}};
}

}  // namespace kicklab::log
