// Hand-written BehaviorStateComplete/Sparse bytes (DESIGN.md §3 field numbers) decode to the
// expected frames, symbols, logged states and kick events.

#include <gtest/gtest.h>

#include <numbers>

#include "kicklab/log/log_analysis.h"
#include "wire.h"

namespace kicklab::log {
namespace {
using namespace wire;
using core::ActionType;

std::string element(std::int32_t value, std::string_view name) {
  return vint(1, value) + len(2, name);
}
std::string option(std::string_view name, std::initializer_list<std::string_view> states) {
  std::string s = len(1, name);
  for (auto st : states) s += len(3, len(1, st));
  return s;
}
std::string decimal(int id, std::string_view name, double v) {
  return len(1, vint(1, id) + len(2, name) + f64(3, v));
}
std::string boolean(int id, std::string_view name, bool v) {
  return len(2, vint(1, id) + len(2, name) + vint(3, v));
}
std::string enumerated(int id, std::string_view name, std::int32_t v, std::int32_t type) {
  return len(3, vint(1, id) + len(2, name) + vint(13, v) + vint(14, type));
}

// The 2015 naming: attack.action_type value 0 is "ball_position"; game.state elements are
// numbered differently from their position to prove mapping by element name.
std::string complete() {
  const std::string enums =
      len(10, len(1, "game.state_type") + len(2, element(5, "initial")) +
                  len(2, element(7, "playing")) + len(2, element(9, "finished"))) +
      len(10, len(1, "attack.action_type") + len(2, element(0, "ball_position")) +
                  len(2, element(1, "kick_short")) + len(2, element(2, "kick_long")));
  const std::string options =
      len(11, option("play_soccer", {"playing"})) +
      len(11, option("sidekick", {"sidekick_left_foot", "sidekick_right_foot"})) +
      len(11, option("kick_with_foot", {"kick"}));
  const std::string input =
      decimal(0, "robot_pose.x", 0) + decimal(1, "robot_pose.y", 0) +
      decimal(2, "robot_pose.rotation", 0) + decimal(3, "ball.position.field.x", 0) +
      decimal(4, "ball.position.field.y", 0) + boolean(0, "robot_pose.is_valid", false) +
      enumerated(0, "game.state", 5, 0);
  const std::string output = enumerated(0, "attack.best_action", 0, 1);
  return enums + options + len(12, len(1, "soccer") + len(2, "play_soccer")) + len(13, input) +
         len(14, output) + vint(15, 100);
}

// An Option action: type=2 (0), option=4 {id=1, timeOfExecution=3, activeState=4, stateTime=5,
// activeSubActions=9}.
std::string optionAction(int id, int state, const std::string& children = "") {
  return vint(2, 0) + len(4, vint(1, id) + vint(3, 400) + vint(4, state) + vint(5, 120) + children);
}

std::string sparse(const std::string& roots, const std::string& input, const std::string& output) {
  return len(1, "soccer") + roots + (input.empty() ? "" : len(10, input)) +
         (output.empty() ? "" : len(11, output));
}

std::string sparseDecimal(int id, double v) {
  return len(1, vint(1, id) + f64(3, v));
}

std::string fixtureLog() {
  const std::string sidekickLeft = len(2, optionAction(0, 0, len(9, optionAction(1, 0))));
  const std::string basicOnly = len(2, optionAction(0, 0, len(9, vint(2, 1))));  // BasicBehavior
  const std::string kickLong = len(2, optionAction(0, 0, len(9, optionAction(2, 0))));
  std::string log;
  log += entry(100, "BehaviorStateComplete", complete());
  log += entry(100, "BehaviorStateSparse",
               sparse(sidekickLeft,
                      sparseDecimal(0, 1000) + sparseDecimal(2, 90) + sparseDecimal(3, 1500) +
                          len(2, vint(1, 0) + vint(3, 1)) + len(3, vint(1, 0) + vint(13, 7)),
                      len(3, vint(1, 0) + vint(13, 2))));
  log += entry(100, "FrameInfo", frameInfo(100, 5000));
  // Rotation, validity, game state and best action absent: back to the Complete's values.
  log += entry(101, "BehaviorStateSparse", sparse(sidekickLeft, sparseDecimal(0, 1000), ""));
  log += entry(101, "FrameInfo", frameInfo(101, 5033));
  log += entry(102, "BehaviorStateSparse", sparse(basicOnly, "", ""));
  log += entry(102, "FrameInfo", frameInfo(102, 5066));
  log += entry(103, "BehaviorStateSparse", sparse(kickLong, sparseDecimal(3, 2000), ""));
  log += entry(103, "BallModel", vint(1, 1) + vint(2, 1) + len(3, vec2(250, -100)));
  log += entry(103, "FrameInfo", frameInfo(103, 5100));
  return log;
}

TEST(BehaviorFixture, ModelNamesOptionsStatesSymbolsAndEnumerations) {
  const auto reader = LogReader::fromBuffer("fixture.log", fixtureLog());
  const EntryRef* e = reader.index().findEntry(reader.index().frames()[0], "BehaviorStateComplete");
  ASSERT_NE(e, nullptr);
  const auto model = BehaviorModel::decode(reader.payload(*e));
  ASSERT_TRUE(model.ok()) << model.error();
  EXPECT_EQ(model->frameNumber(), 100u);
  ASSERT_EQ(model->definition().options.size(), 3u);
  EXPECT_EQ(model->definition().options[1].states[1], "sidekick_right_foot");
  ASSERT_EQ(model->definition().agents.size(), 1u);
  EXPECT_EQ(model->definition().agents[0].rootOption, "play_soccer");
  const auto state = model->findSymbol("game.state");
  ASSERT_TRUE(state);
  EXPECT_EQ(state->type, SymbolType::Enum);
  EXPECT_EQ(model->elementName(model->enumerationOf(*state), 7), "playing");
  EXPECT_FALSE(model->elementName(0, 6));
  const auto best = model->findSymbol("attack.best_action");
  ASSERT_TRUE(best);
  EXPECT_TRUE(best->output);
  EXPECT_EQ(model->symbolName(*best), "attack.best_action");
  EXPECT_FALSE(model->findSymbol("no.such.symbol"));
}

TEST(BehaviorFixture, FramesHonourAbsentMeansCompleteValue) {
  const auto reader = LogReader::fromBuffer("fixture.log", fixtureLog());
  std::vector<std::string> problems;
  struct Seen {
    std::uint32_t frame, time;
    std::vector<std::string> tree;
    double x, rotation;
    bool valid;
    SymbolValue state, best;
  };
  std::vector<Seen> seen;
  const auto n = forEachBehaviorFrame(
      reader,
      [&](const FrameRef&, const BehaviorFrame& b) {
        Seen s{b.frameNumber, b.timeMs, {}, 0, 0, false, 0.0, 0.0};
        for (const auto& a : b.activeOptions) {
          s.tree.push_back(std::string(a.depth, '-') + b.optionName(a) + ":" + b.stateName(a));
        }
        s.x = std::get<double>(*b.value("robot_pose.x"));
        s.rotation = std::get<double>(*b.value("robot_pose.rotation"));
        s.valid = std::get<bool>(*b.value("robot_pose.is_valid"));
        s.state = *b.value("game.state");
        s.best = *b.value("attack.best_action");
        seen.push_back(std::move(s));
      },
      [&](const LogProblem& p) { problems.push_back(p.message); });
  EXPECT_TRUE(problems.empty()) << problems[0];
  ASSERT_EQ(n, 4u);
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[0].frame, 100u);
  EXPECT_EQ(seen[0].time, 5000u);
  EXPECT_EQ(seen[0].tree,
            (std::vector<std::string>{"play_soccer:playing", "-sidekick:sidekick_left_foot"}));
  EXPECT_EQ(seen[0].x, 1000);
  EXPECT_EQ(seen[0].rotation, 90);
  EXPECT_TRUE(seen[0].valid);
  EXPECT_EQ(seen[0].state, SymbolValue(EnumElementName{"playing"}));
  EXPECT_EQ(seen[0].best, SymbolValue(EnumElementName{"kick_long"}));
  EXPECT_EQ(seen[1].frame, 101u);
  EXPECT_EQ(seen[1].time, 5033u);
  EXPECT_EQ(seen[1].x, 1000);
  EXPECT_EQ(seen[1].rotation, 0);  // absent: the Complete's 0, not frame 100's 90
  EXPECT_FALSE(seen[1].valid);
  EXPECT_EQ(seen[1].state, SymbolValue(EnumElementName{"initial"}));
  EXPECT_EQ(seen[1].best, SymbolValue(EnumElementName{"ball_position"}));
  EXPECT_EQ(seen[2].tree, (std::vector<std::string>{"play_soccer:playing"}));
  EXPECT_EQ(seen[2].x, 0);
  EXPECT_EQ(seen[3].tree,
            (std::vector<std::string>{"play_soccer:playing", "-kick_with_foot:kick"}));
}

TEST(BehaviorFixture, LoggedStatesAreInSiFieldUnits) {
  const auto reader = LogReader::fromBuffer("fixture.log", fixtureLog());
  const auto a = analyzeLog(reader, KickRules::naoth2015());
  // Issue 14: a symbol the extraction needs is missing: reported once, at the Complete.
  ASSERT_EQ(a.problems.size(), 1u);
  EXPECT_EQ(a.problems[0].message,
            "fixture.log: byte 0, frame 100: the behavior has no symbol ball.know_where_itis "
            "(boolean), ball.time_since_last_seen (decimal); what depends on it is unknown");
  ASSERT_EQ(a.states.size(), 4u);
  const LoggedState& s = a.states[0];
  EXPECT_EQ(s.frame, 100u);
  EXPECT_EQ(s.timeMs, 5000u);
  EXPECT_TRUE(s.hasPose);
  EXPECT_DOUBLE_EQ(s.robotPose.translation.x(), 1.0);
  EXPECT_DOUBLE_EQ(s.robotPose.rotation, std::numbers::pi / 2);
  EXPECT_TRUE(s.poseValid);
  EXPECT_DOUBLE_EQ(s.ballField.x(), 1.5);
  // Robot at (1, 0) facing +y; ball at (1.5, 0) is 0.5 m to its right.
  EXPECT_NEAR(s.ballRelative.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.ballRelative.y(), -0.5, 1e-12);
  EXPECT_EQ(s.gameState, "playing");
  EXPECT_EQ(s.bestAction, ActionType::KickLong);
  EXPECT_EQ(a.states[1].bestAction, ActionType::None);  // 2015's "ball_position"
  EXPECT_EQ(a.states[1].gameState, "initial");
  // Frame 103 logs a BallModel: robot-relative ball from it (mm -> m).
  EXPECT_DOUBLE_EQ(a.states[3].ballRelative.x(), 0.25);
  EXPECT_DOUBLE_EQ(a.states[3].ballRelative.y(), -0.1);
  EXPECT_DOUBLE_EQ(a.states[3].ballField.x(), 2.0);
}

TEST(BehaviorFixture, KickEvents) {
  const auto reader = LogReader::fromBuffer("fixture.log", fixtureLog());
  const auto a = analyzeLog(reader, KickRules::naoth2015());
  ASSERT_EQ(a.events.size(), 2u);
  const KickEvent& side = a.events[0];
  EXPECT_EQ(side.action, ActionType::SidekickRight);  // left foot kicks to the right
  EXPECT_EQ(side.beginFrame, 100u);
  EXPECT_EQ(side.endFrame, 101u);
  EXPECT_EQ(side.beginTimeMs, 5000u);
  EXPECT_EQ(side.endTimeMs, 5033u);
  EXPECT_DOUBLE_EQ(side.robotPose.translation.x(), 1.0);
  EXPECT_DOUBLE_EQ(side.ballField.x(), 1.5);
  EXPECT_EQ(side.loggedBestAction, ActionType::KickLong);
  EXPECT_EQ(a.events[1].action, ActionType::KickLong);
  EXPECT_EQ(a.events[1].beginFrame, 103u);
  EXPECT_EQ(a.events[1].endFrame, 103u);
}

TEST(BehaviorFixture, BadSparseIdsAreReportedAndTheFrameSkipped) {
  std::string log = fixtureLog();
  const std::string badOption = len(2, optionAction(0, 0, len(9, optionAction(9, 0))));
  const std::string badState = len(2, optionAction(1, 5));
  const std::uint64_t at1 = log.size();
  log += entry(104, "BehaviorStateSparse", sparse(badOption, "", ""));
  log += entry(104, "FrameInfo", frameInfo(104, 5133));
  const std::uint64_t at2 = log.size();
  log += entry(105, "BehaviorStateSparse", sparse(badState, "", ""));
  log += entry(105, "FrameInfo", frameInfo(105, 5166));
  const std::uint64_t at3 = log.size();
  log += entry(106, "BehaviorStateSparse", sparse("", sparseDecimal(42, 1), ""));
  log += entry(106, "FrameInfo", frameInfo(106, 5200));
  const std::uint64_t at4 = log.size();
  log += entry(107, "BehaviorStateSparse", "\xff\xff");
  log += entry(107, "FrameInfo", frameInfo(107, 5233));
  log += entry(108, "BehaviorStateSparse", sparse("", "", ""));
  log += entry(108, "FrameInfo", frameInfo(108, 5266));
  const auto reader = LogReader::fromBuffer("bad.log", log);
  auto a = analyzeLog(reader, KickRules::naoth2015());
  ASSERT_EQ(a.problems.size(), 5u);
  a.problems.erase(a.problems.begin());  // the fixture's missing ball symbols (tested above)
  EXPECT_EQ(a.problems[0].message,
            "bad.log: byte " + std::to_string(at1) +
                ", frame 104: active option id 9 out of range (3 options); frame skipped");
  EXPECT_EQ(
      a.problems[1].message,
      "bad.log: byte " + std::to_string(at2) +
          ", frame 105: option 'sidekick': active state 5 out of range (2 states); frame skipped");
  EXPECT_EQ(a.problems[2].message,
            "bad.log: byte " + std::to_string(at3) +
                ", frame 106: input decimal symbol id 42 out of range (5 symbols); frame skipped");
  EXPECT_EQ(a.problems[3].message,
            "bad.log: byte " + std::to_string(at4) +
                ", frame 107: cannot decode BehaviorStateSparse payload (2 bytes); frame skipped");
  ASSERT_EQ(a.states.size(), 5u);
  EXPECT_EQ(a.states.back().frame, 108u);
}

// Issue 14: a damaged BehaviorStateComplete leaves every later frame without a model; that is
// one problem and one summary, not one line per frame.
TEST(BehaviorFixture, ARepeatedCauseIsSummarised) {
  std::string log;
  for (std::uint32_t n = 1; n <= 50; ++n)
    log += entry(n, "BehaviorStateSparse", sparse("", "", "")) +
           entry(n, "FrameInfo", frameInfo(n, 10 * n));
  const auto reader = LogReader::fromBuffer("many.log", log);
  const auto a = analyzeLog(reader, KickRules::naoth2015());
  ASSERT_EQ(a.problems.size(), 2u);
  EXPECT_EQ(a.problems[1].message,
            "many.log: frames 1 to 50: 49 more frames skipped for the same reason "
            "(BehaviorStateSparse before any BehaviorStateComplete; frame skipped)");
}

TEST(BehaviorFixture, SparseBeforeAnyCompleteIsReported) {
  const std::string log =
      entry(1, "BehaviorStateSparse", sparse("", "", "")) + entry(1, "FrameInfo", frameInfo(1, 10));
  const auto a = analyzeLog(LogReader::fromBuffer("nocomplete.log", log), KickRules::naoth2015());
  ASSERT_EQ(a.problems.size(), 1u);
  EXPECT_EQ(
      a.problems[0].message,
      "nocomplete.log: byte 0, frame 1: BehaviorStateSparse before any BehaviorStateComplete; "
      "frame skipped");
  EXPECT_TRUE(a.states.empty());
}

}  // namespace
}  // namespace kicklab::log
