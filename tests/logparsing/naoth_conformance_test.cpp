// Issue 12: logs named as the NaoTH robot code names things (qualified enum elements, the 2015
// and the 2016+ numbering, attack.best_action as an input symbol, the GO15 and RC15 option
// trees) read as the same game. The bytes are written by hand (naoth_fixtures.h).

#include <gtest/gtest.h>

#include <map>
#include <numbers>

#include "kicklab/log/behavior_writer.h"
#include "kicklab/log/enum_names.h"
#include "kicklab/log/log_analysis.h"
#include "kicklab/log/naoth_conventions.h"
#include "naoth_fixtures.h"
#include "test_behavior.h"

namespace kicklab::log {
namespace {
using core::ActionType;
using namespace naothfixture;

struct Style {
  const char* name;
  std::string bytes;
  bool whistles;
};

class NaothConformance : public ::testing::TestWithParam<int> {
 protected:
  Style style() const {
    if (GetParam() == 0) return {"2015", naothGameLog(Naoth2015{}), false};
    return {"2016", naothGameLog(Naoth2016{}), true};
  }
};

// Issue 14: a flipped bit that renames robot_pose.rotation makes every pose unknown, reported
// once; it no longer reads as rotation 0 with a valid pose.
TEST(NaothNames, MissingRotationMakesThePoseUnknownAndIsReported) {
  std::string bytes = naothGameLog(Naoth2015{});
  const auto at = bytes.find("robot_pose.rotation");
  ASSERT_NE(at, std::string::npos);
  bytes[at + 11] = 'R';  // "robot_pose.Rotation"
  const auto reader = LogReader::fromBuffer("game.log", bytes);
  const auto a = analyzeLog(reader, KickRules::naoth2015());
  ASSERT_EQ(a.problems.size(), 1u);
  EXPECT_NE(a.problems[0].message.find("no symbol robot_pose.rotation (decimal)"),
            std::string::npos)
      << a.problems[0].message;
  ASSERT_EQ(a.events.size(), 3u);
  for (const auto& e : a.events) {
    EXPECT_FALSE(e.hasPose);
    EXPECT_FALSE(e.poseValid);
  }
}

TEST(EnumElementKey, StripsTheTypePrefixAndReservedWordUnderscores) {
  EXPECT_EQ(enumElementKey("game.state", "game.state._initial_"), "initial");
  EXPECT_EQ(enumElementKey("game.state", "game.state.playing"), "playing");
  EXPECT_EQ(enumElementKey("attack.action_type", "attack.action_type.ball_position"),
            "ball_position");
  EXPECT_EQ(enumElementKey("attack.action_type", "attack.action_type.sidekick_left"),
            "sidekick_left");
  // Another qualifier than the type's own name: the last part.
  EXPECT_EQ(enumElementKey("game.state_type", "game.state.finished"), "finished");
  // Bare names, as KickLab's databases and earlier demo logs hold them.
  EXPECT_EQ(enumElementKey("game.state", "playing"), "playing");
  EXPECT_EQ(enumElementKey("game.state", "initial"), "initial");
  EXPECT_EQ(enumElementKey("", "_initial_"), "initial");
}

TEST_P(NaothConformance, GameStatesByElementName) {
  const Style s = style();
  const auto reader = LogReader::fromBuffer("game.log", s.bytes);
  const auto a = analyzeLog(reader, KickRules::naoth2015());
  EXPECT_TRUE(a.problems.empty()) << a.problems.front().message;
  std::vector<std::pair<std::uint32_t, std::string>> changes;
  for (const auto& st : a.states)
    if (changes.empty() || changes.back().second != st.gameState)
      changes.emplace_back(st.frame - kNaothFirstFrame, st.gameState);
  EXPECT_EQ(changes, (std::vector<std::pair<std::uint32_t, std::string>>{{0, "initial"},
                                                                         {300, "ready"},
                                                                         {600, "set"},
                                                                         {720, "playing"},
                                                                         {950, "penalized"},
                                                                         {1000, "finished"}}))
      << s.name;
  EXPECT_EQ(a.states.front().timeMs, kNaothBootMs);
}

TEST_P(NaothConformance, LoggedBestActionIsAnInputSymbol) {
  const Style s = style();
  const auto reader = LogReader::fromBuffer("game.log", s.bytes);
  const auto a = analyzeLog(reader, KickRules::naoth2015());
  std::map<std::uint32_t, std::optional<ActionType>> best;
  for (const auto& st : a.states) best[st.frame - kNaothFirstFrame] = st.bestAction;
  EXPECT_EQ(best[0], ActionType::None) << s.name;  // 2015: "ball_position"; 2016: "none"
  EXPECT_EQ(best[800], ActionType::KickLong) << s.name;
  EXPECT_EQ(best[803], ActionType::None) << s.name;
  EXPECT_EQ(best[900], ActionType::SidekickLeft) << s.name;
}

TEST_P(NaothConformance, KickEventsOfTheStrikersOptionTree) {
  const Style s = style();
  const auto reader = LogReader::fromBuffer("game.log", s.bytes);
  const auto a = analyzeLog(reader, KickRules::naoth2015());
  ASSERT_EQ(a.events.size(), 3u) << s.name;
  EXPECT_EQ(a.events[0].action, ActionType::KickLong);
  EXPECT_EQ(a.events[0].beginFrame, kNaothFirstFrame + 800);
  EXPECT_EQ(a.events[0].endFrame, kNaothFirstFrame + 802);
  EXPECT_EQ(a.events[0].beginTimeMs, at(800).timeMs);
  EXPECT_EQ(a.events[0].loggedBestAction, ActionType::KickLong);
  EXPECT_DOUBLE_EQ(a.events[0].robotPose.translation.x(), -1.2);
  EXPECT_DOUBLE_EQ(a.events[0].robotPose.translation.y(), 0.45);
  EXPECT_NEAR(a.events[0].robotPose.rotation, std::numbers::pi / 6, 1e-12);  // 30 degrees
  EXPECT_TRUE(a.events[0].poseValid);
  EXPECT_DOUBLE_EQ(a.events[0].ballField.x(), -1.0);
  EXPECT_EQ(a.events[1].action, ActionType::Turn);
  EXPECT_EQ(a.events[1].beginFrame, kNaothFirstFrame + 803);
  EXPECT_EQ(a.events[1].loggedBestAction, ActionType::None);
  // sidekick(to = left) runs in state sidekick_right_foot: the ball goes left.
  EXPECT_EQ(a.events[2].action, ActionType::SidekickLeft);
  EXPECT_EQ(a.events[2].beginFrame, kNaothFirstFrame + 900);
  EXPECT_EQ(a.events[2].endFrame, kNaothFirstFrame + 901);
  EXPECT_EQ(a.events[2].loggedBestAction, ActionType::SidekickLeft);
}

// Issue 16: the body and motion evidence, by element name in both numberings.
TEST_P(NaothConformance, FallDownStateExecutedMotionAndArmCollisions) {
  const Style s = style();
  const auto reader = LogReader::fromBuffer("game.log", s.bytes);
  const auto a = analyzeLog(reader, KickRules::naoth2015());
  EXPECT_TRUE(a.problems.empty()) << a.problems.front().message;
  std::map<std::uint32_t, const LoggedState*> by;
  for (const auto& st : a.states) by[st.frame - kNaothFirstFrame] = &st;
  ASSERT_TRUE(by.count(0) && by.count(800) && by.count(910) && by.count(911) && by.count(912));
  EXPECT_EQ(by[0]->fallDownState, "upright") << s.name;
  EXPECT_EQ(by[0]->executedMotion, "stand") << s.name;
  EXPECT_EQ(by[800]->executedMotion, "walk") << s.name;  // a step-control kick of the walk
  EXPECT_EQ(by[800]->fallDownState, "upright") << s.name;
  EXPECT_EQ(by[803]->executedMotion, "stand") << s.name;  // absent: the Complete's value
  EXPECT_EQ(by[910]->fallDownState, "lying_on_front") << s.name;
  EXPECT_EQ(by[910]->executedMotion, "walk") << s.name;
  EXPECT_EQ(by[911]->fallDownState, "lying_on_front") << s.name;
  EXPECT_EQ(by[911]->executedMotion, "stand_up_from_front") << s.name;
  EXPECT_EQ(by[912]->fallDownState, "upright") << s.name;
  EXPECT_EQ(by[912]->executedMotion, "stand") << s.name;
  if (GetParam() == 0) {
    // collision.colliding is logged (and even set at 910) but is no arm collision symbol.
    for (const auto& st : a.states) EXPECT_FALSE(st.armCollision.has_value()) << st.frame;
  } else {
    EXPECT_EQ(by[800]->armCollision, false);
    EXPECT_EQ(by[910]->armCollision, true);
    EXPECT_EQ(by[911]->armCollision, false);
  }
}

TEST(NaothNames, LogsWithoutTheBodySymbolsReadAsBefore) {
  std::string bytes;
  LogWriter out(bytes);
  auto writer = BehaviorLogWriter::create(out, testing::kickBehavior());
  ASSERT_TRUE(writer) << writer.error();
  FrameRecord f;
  f.frameNumber = 1;
  f.activeOptions = {{"play_soccer", "playing", {}}};
  ASSERT_TRUE(writer->writeFrame(f));
  const auto a = analyzeLog(LogReader::fromBuffer("old.log", bytes), KickRules::naoth2015());
  ASSERT_EQ(a.states.size(), 1u);
  EXPECT_EQ(a.states[0].fallDownState, "");
  EXPECT_EQ(a.states[0].executedMotion, "");
  EXPECT_FALSE(a.states[0].armCollision);
  for (const auto& p : a.problems)
    EXPECT_EQ(p.message.find("fall_down_state"), std::string::npos) << p.message;
}

TEST_P(NaothConformance, WhistlePerceptsOnlyFrom2016On) {
  const Style s = style();
  const auto reader = LogReader::fromBuffer("game.log", s.bytes);
  const auto heard = heardWhistles(reader);
  if (!s.whistles) {
    EXPECT_TRUE(heard.empty());
  } else {
    EXPECT_EQ(heard, (std::vector<std::uint32_t>{at(720).timeMs, at(1000).timeMs}));
  }
}

// The same frames written with the robot's qualified names (2015 numbering, best_action as an
// input) and with bare names read as the same states, decisions and kick events.
std::string writeGame(bool qualified) {
  BehaviorDefinition d = testing::kickBehavior();
  const auto state = [&](std::string_view s) {
    return EnumElementName{qualified ? gameStateElement(s) : std::string(s)};
  };
  const auto action = [&](ActionType a) {
    return EnumElementName{qualified ? actionTypeElement(LogStyle::Naoth2015, a)
                                     : std::string(core::actionName(a))};
  };
  if (qualified) {
    d.enumerations = {gameStateEnumeration(LogStyle::Naoth2015),
                      actionTypeEnumeration(LogStyle::Naoth2015)};
    d.inputSymbols.back() = {"game.state", state("initial"), "game.state"};
    d.inputSymbols.push_back(
        {"attack.best_action", action(ActionType::None), "attack.action_type"});
    d.outputSymbols.erase(d.outputSymbols.begin());
  }
  std::string bytes;
  LogWriter out(bytes);
  auto writer = BehaviorLogWriter::create(out, d);
  EXPECT_TRUE(writer) << writer.error();
  const std::vector<std::pair<const char*, ActionType>> script{
      {"initial", ActionType::None},      {"ready", ActionType::None},
      {"playing", ActionType::None},      {"playing", ActionType::KickShort},
      {"playing", ActionType::KickShort}, {"playing", ActionType::SidekickRight},
      {"playing", ActionType::None},      {"finished", ActionType::None}};
  for (std::uint32_t n = 0; n < script.size(); ++n) {
    FrameRecord f;
    f.frameNumber = 10 + n;
    f.timeMs = 1000 + 33 * n;
    const auto [st, best] = script[n];
    ActiveOptionRecord root{
        "play_soccer", std::string(st) == "initial" ? "initial" : "playing", {}};
    if (best == ActionType::KickShort)
      root.children.push_back({"attack", "kick", {{"fast_forward_kick", "kick", {}}}});
    if (best == ActionType::SidekickRight)
      root.children.push_back({"attack", "kick", {{"sidekick", "sidekick_left_foot", {}}}});
    f.activeOptions = {root};
    f.symbols["game.state"] = state(st);
    f.symbols["attack.best_action"] = action(best);
    f.symbols["robot_pose.x"] = 100.0 * n;
    EXPECT_TRUE(writer->writeFrame(f));
  }
  return bytes;
}

TEST(NaothNames, QualifiedAndBareNamesReadAlike) {
  const auto qualified = LogReader::fromBuffer("q.log", writeGame(true));
  const auto bare = LogReader::fromBuffer("b.log", writeGame(false));
  const auto a = analyzeLog(qualified, KickRules::naoth2015());
  const auto b = analyzeLog(bare, KickRules::naoth2015());
  ASSERT_EQ(a.states.size(), 8u);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    EXPECT_EQ(a.states[i].gameState, b.states[i].gameState) << i;
    EXPECT_EQ(a.states[i].bestAction, b.states[i].bestAction) << i;
  }
  EXPECT_EQ(a.states[1].gameState, "ready");
  EXPECT_EQ(a.states[3].bestAction, ActionType::KickShort);
  ASSERT_EQ(a.events.size(), 2u);
  ASSERT_EQ(b.events.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.events[i].action, b.events[i].action);
    EXPECT_EQ(a.events[i].beginFrame, b.events[i].beginFrame);
    EXPECT_EQ(a.events[i].loggedBestAction, b.events[i].loggedBestAction);
  }
  EXPECT_EQ(a.events[1].loggedBestAction, ActionType::SidekickRight);
}

INSTANTIATE_TEST_SUITE_P(Styles, NaothConformance, ::testing::Values(0, 1),
                         [](const auto& p) { return p.param == 0 ? "go15" : "rc16"; });

}  // namespace
}  // namespace kicklab::log
