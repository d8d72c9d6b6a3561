// Kick extraction on a scripted behavior sequence, and the rule table as data.

#include <gtest/gtest.h>

#include "kicklab/log/behavior_writer.h"
#include "kicklab/log/log_analysis.h"
#include "test_behavior.h"

namespace kicklab::log {
namespace {
using core::ActionType;

ActiveOptionRecord under(ActiveOptionRecord child) {
  return {"play_soccer", "playing", {{"attack", "kick", {std::move(child)}, 0, 0}}, 0, 0};
}

// Approaching the ball: no kick option active.
const ActiveOptionRecord kApproach{
    "play_soccer", "playing", {{"attack", "approach", {}, 0, 0}}, 0, 0};

// (frames, active sub-option of attack or none, best action)
struct Step {
  int frames;
  std::vector<ActiveOptionRecord> tree;
  const char* best;
};

std::string scriptedLog(const std::vector<Step>& script) {
  std::string bytes;
  LogWriter out(bytes);
  auto writer = BehaviorLogWriter::create(out, testing::kickBehavior());
  std::uint32_t n = 100;
  for (const Step& s : script) {
    for (int i = 0; i < s.frames; ++i, ++n) {
      FrameRecord r;
      r.frameNumber = n;
      r.timeMs = 10 * n;
      r.activeOptions = s.tree;
      r.symbols["robot_pose.x"] = static_cast<double>(n);
      r.symbols["robot_pose.is_valid"] = true;
      r.symbols["ball.position.field.x"] = static_cast<double>(n) + 200.0;
      r.symbols["attack.best_action"] = EnumElementName{s.best};
      if (!writer->writeFrame(r).ok()) return {};
    }
  }
  return bytes;
}

TEST(KickEvents, ScriptedSequence) {
  const ActiveOptionRecord& approach = kApproach;
  const std::vector<Step> script = {
      {3, {approach}, "none"},
      {4, {under({"sidekick", "sidekick_left_foot", {}, 0, 0})}, "sidekick_right"},
      {2, {under({"sidekick", "sidekick_right_foot", {}, 0, 0})}, "sidekick_left"},
      {2, {approach}, "none"},
      {3, {under({"fast_forward_kick", "kick", {}, 0, 0})}, "kick_short"},
      // Two rules match; the earlier one (turn) wins.
      {2,
       {under({"turn_to_attack_direction", "turn", {{"kick_with_foot", "kick", {}, 0, 0}}, 0, 0})},
       "kick_long"},
      {2, {under({"kick_with_foot", "kick", {}, 0, 0})}, "kick_long"},
  };
  const auto reader = LogReader::fromBuffer("script.log", scriptedLog(script));
  const auto a = analyzeLog(reader, KickRules::naoth2015());
  ASSERT_TRUE(a.problems.empty());
  ASSERT_EQ(a.states.size(), 18u);
  struct Expected {
    ActionType action;
    std::uint32_t begin, end;
    ActionType best;
  };
  const std::vector<Expected> expected = {
      {ActionType::SidekickRight, 103, 106, ActionType::SidekickRight},
      {ActionType::SidekickLeft, 107, 108, ActionType::SidekickLeft},
      {ActionType::KickShort, 111, 113, ActionType::KickShort},
      {ActionType::Turn, 114, 115, ActionType::KickLong},
      {ActionType::KickLong, 116, 117, ActionType::KickLong},
  };
  ASSERT_EQ(a.events.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const KickEvent& e = a.events[i];
    EXPECT_EQ(e.action, expected[i].action) << i;
    EXPECT_EQ(e.beginFrame, expected[i].begin) << i;
    EXPECT_EQ(e.endFrame, expected[i].end) << i;
    EXPECT_EQ(e.beginTimeMs, 10 * expected[i].begin) << i;
    EXPECT_EQ(e.endTimeMs, 10 * expected[i].end) << i;
    EXPECT_DOUBLE_EQ(e.robotPose.translation.x(), expected[i].begin / 1000.0) << i;
    EXPECT_DOUBLE_EQ(e.ballField.x(), (expected[i].begin + 200.0) / 1000.0) << i;
    EXPECT_TRUE(e.poseValid);
    EXPECT_EQ(e.loggedBestAction, expected[i].best) << i;
  }
}

// What import keeps (KeepStates::kFirstAndLast): the same events and problems, the first and the
// last state, and the count of every state.
TEST(KickEvents, KeepingFirstAndLastStateGivesTheSameEvents) {
  const ActiveOptionRecord& approach = kApproach;
  const std::vector<Step> script = {
      {3, {approach}, "none"},
      {4, {under({"sidekick", "sidekick_left_foot", {}, 0, 0})}, "sidekick_right"},
      {2, {approach}, "none"},
      {3, {under({"fast_forward_kick", "kick", {}, 0, 0})}, "kick_short"},
  };
  const auto reader = LogReader::fromBuffer("script.log", scriptedLog(script));
  const auto every = analyzeLog(reader, KickRules::naoth2015());
  const auto ends = analyzeLog(reader, KickRules::naoth2015(), {}, KeepStates::kFirstAndLast);
  ASSERT_EQ(every.states.size(), 12u);
  EXPECT_EQ(every.stateCount, 12u);
  EXPECT_EQ(ends.stateCount, 12u);
  ASSERT_EQ(ends.states.size(), 2u);
  EXPECT_EQ(ends.states.front().frame, every.states.front().frame);
  EXPECT_EQ(ends.states.back().frame, every.states.back().frame);
  EXPECT_EQ(ends.states.back().timeMs, every.states.back().timeMs);
  // The last state is built after the pass (it begins no event): in full, from its own frame.
  EXPECT_EQ(ends.states.back().gameState, every.states.back().gameState);
  EXPECT_EQ(ends.states.back().bestAction, every.states.back().bestAction);
  EXPECT_EQ(ends.states.back().robotPose.translation, every.states.back().robotPose.translation);
  EXPECT_EQ(ends.states.back().ballField, every.states.back().ballField);
  EXPECT_NE(ends.states.back().robotPose.translation, every.states[10].robotPose.translation);
  ASSERT_EQ(ends.events.size(), every.events.size());
  ASSERT_EQ(every.events.size(), 2u);
  for (std::size_t i = 0; i < every.events.size(); ++i) {
    EXPECT_EQ(ends.events[i].action, every.events[i].action) << i;
    EXPECT_EQ(ends.events[i].beginFrame, every.events[i].beginFrame) << i;
    EXPECT_EQ(ends.events[i].endFrame, every.events[i].endFrame) << i;
    EXPECT_EQ(ends.events[i].robotPose.translation, every.events[i].robotPose.translation) << i;
    EXPECT_EQ(ends.events[i].loggedBestAction, every.events[i].loggedBestAction) << i;
  }
  EXPECT_EQ(ends.problems.size(), every.problems.size());
}

TEST(KickEvents, RulesFromDataFileEqualTheBuiltInTable) {
  const auto rules = KickRules::load(std::filesystem::path(KICKLAB_DATA_DIR) / "kick_rules.json");
  ASSERT_TRUE(rules.ok()) << rules.error();
  const auto builtIn = KickRules::naoth2015();
  ASSERT_EQ(rules->rules.size(), builtIn.rules.size());
  for (std::size_t i = 0; i < builtIn.rules.size(); ++i) {
    EXPECT_EQ(rules->rules[i].option, builtIn.rules[i].option);
    EXPECT_EQ(rules->rules[i].state, builtIn.rules[i].state);
    EXPECT_EQ(rules->rules[i].action, builtIn.rules[i].action);
  }
}

TEST(KickEvents, ExtendedTableClassifiesOtherYearsOptions) {
  auto def = testing::kickBehavior();
  def.options.push_back({"forwardkick_left", {"kick"}});
  std::string bytes;
  LogWriter out(bytes);
  auto writer = BehaviorLogWriter::create(out, def);
  for (std::uint32_t n = 1; n <= 3; ++n) {
    FrameRecord r;
    r.frameNumber = n;
    r.activeOptions = {{"forwardkick_left", "kick", {}, 0, 0}};
    ASSERT_TRUE(writer->writeFrame(r).ok());
  }
  const auto reader = LogReader::fromBuffer("2017.log", bytes);
  EXPECT_TRUE(analyzeLog(reader, KickRules::naoth2015()).events.empty());
  const auto rules = KickRules::parse(
      R"({"rules": [{"option": "forwardkick_left", "action": "kick_short"}]})", "rules.json");
  ASSERT_TRUE(rules.ok()) << rules.error();
  const auto a = analyzeLog(reader, *rules);
  ASSERT_EQ(a.events.size(), 1u);
  EXPECT_EQ(a.events[0].action, ActionType::KickShort);
  EXPECT_EQ(a.events[0].endFrame, 3u);
}

TEST(KickEvents, BadRuleFilesAreReported) {
  EXPECT_EQ(
      KickRules::parse(R"({"rules": [{"option": "a", "action": "kik_long"}]})", "r.json").error(),
      "r.json: rules[0]: unknown action 'kik_long'");
  EXPECT_EQ(KickRules::parse(R"({"rules": [{"action": "turn"}]})", "r.json").error(),
            "r.json: rules[0]: \"option\" must be a non-empty string");
  EXPECT_EQ(
      KickRules::parse(R"({"rules": [{"option": "a", "state": 3, "action": "turn"}]})", "r.json")
          .error(),
      "r.json: rules[0]: \"state\" must be a string");
  EXPECT_EQ(KickRules::parse(R"([1, 2])", "r.json").error(),
            "r.json: expected an object with a \"rules\" array");
  EXPECT_FALSE(KickRules::parse("{", "r.json").ok());
  EXPECT_EQ(KickRules::load("/nonexistent/rules.json").error(),
            "/nonexistent/rules.json: cannot open file");
}

}  // namespace
}  // namespace kicklab::log
