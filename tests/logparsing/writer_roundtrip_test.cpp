// LogWriter / BehaviorLogWriter -> LogReader round trips through memory.

#include <gtest/gtest.h>

#include "kicklab/log/behavior_writer.h"
#include "kicklab/log/log_analysis.h"
#include "kicklab/log/naoth_conventions.h"
#include "test_behavior.h"

namespace kicklab::log {
namespace {

FrameRecord record(std::uint32_t n) {
  FrameRecord r;
  r.frameNumber = n;
  r.timeMs = 1000 + 33 * n;
  return r;
}

TEST(LogWriter, RawEntriesRoundTrip) {
  std::string bytes;
  LogWriter w(bytes);
  ASSERT_TRUE(w.append(3, "Custom", std::string("a\0b", 3)).ok());
  ASSERT_TRUE(w.appendRepresentation(3, FrameInfo{3, 99}).ok());
  ASSERT_TRUE(w.appendRepresentation(4, WhistlePercept{2, true}).ok());
  ASSERT_TRUE(w.appendRepresentation(4, FrameInfo{4, 132}).ok());
  EXPECT_EQ(w.bytesWritten(), bytes.size());
  const auto r = LogReader::fromBuffer("mem", bytes);
  ASSERT_EQ(r.index().frames().size(), 2u);
  EXPECT_TRUE(r.index().problems().empty());
  EXPECT_EQ(r.payload(r.index().entries(r.index().frames()[0])[0]), std::string("a\0b", 3));
  const auto whistle = r.decode<WhistlePercept>(r.index().frames()[1]);
  ASSERT_TRUE(whistle.ok());
  EXPECT_EQ(whistle->frameWhenWhistleDetected, 2u);
  EXPECT_TRUE(whistle->whistleDetected);
  EXPECT_EQ(r.decode<FrameInfo>(r.index().frames()[1])->timeMs, 132u);
}

TEST(HeardWhistles, FirstFrameOfEachRunInRobotTime) {
  std::string bytes;
  LogWriter w(bytes);
  // Frames 0..7: heard in 2–3 and 5; frame 6 carries a percept that does not decode.
  const bool heard[] = {false, false, true, true, false, true, false, true};
  for (std::uint32_t f = 0; f < 8; ++f) {
    ASSERT_TRUE(w.appendRepresentation(f, FrameInfo{f, 1000 + 33 * f}).ok());
    if (f == 6)
      ASSERT_TRUE(w.append(f, WhistlePercept::kName, "\xff\xff").ok());
    else
      ASSERT_TRUE(w.appendRepresentation(f, WhistlePercept{f, heard[f]}).ok());
  }
  const auto r = LogReader::fromBuffer("mem", bytes);
  EXPECT_EQ(heardWhistles(r), (std::vector<std::uint32_t>{1066, 1165, 1231}));
}

TEST(LogWriter, RejectsDecreasingFramesAndBadNames) {
  std::string bytes;
  LogWriter w(bytes);
  ASSERT_TRUE(w.append(5, "A", "").ok());
  const auto back = w.append(4, "A", "");
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.error(),
            "<memory>: byte 10, frame 4: frame number is smaller than the previous 5");
  EXPECT_FALSE(w.append(5, "", "").ok());
  EXPECT_FALSE(w.append(5, "tab\there", "").ok());
  EXPECT_FALSE(w.append(5, std::string(256, 'x'), "").ok());
  EXPECT_EQ(bytes.size(), 10u);  // nothing written by the failed calls
}

TEST(LogWriter, FileRoundTrip) {
  const auto path = std::filesystem::path(KICKLAB_BINARY_DIR) / "logwriter_roundtrip.log";
  {
    auto w = LogWriter::create(path);
    ASSERT_TRUE(w.ok()) << w.error();
    ASSERT_TRUE(w->appendRepresentation(1, FrameInfo{1, 10}).ok());
    ASSERT_TRUE(w->close().ok());
  }
  const auto r = LogReader::open(path);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r->index().frames().size(), 1u);
  EXPECT_EQ(r->decode<FrameInfo>(r->index().frames()[0])->timeMs, 10u);
  std::filesystem::remove(path);
  EXPECT_FALSE(LogWriter::create("/nonexistent/dir/x.log").ok());
}

TEST(BehaviorLogWriter, RoundTripPreservesEveryField) {
  std::string bytes;
  LogWriter out(bytes);
  auto writer = BehaviorLogWriter::create(out, testing::kickBehavior());
  ASSERT_TRUE(writer.ok()) << writer.error();
  FrameRecord a = record(10);
  a.activeOptions = {{"play_soccer",
                      "playing",
                      {{"attack", "kick", {{"sidekick", "sidekick_right_foot", {}, 5, 6}}, 3, 4}},
                      1,
                      2}};
  a.symbols["robot_pose.x"] = -1234.5;
  a.symbols["robot_pose.rotation"] = 45.0;
  a.symbols["robot_pose.is_valid"] = true;
  a.symbols["game.state"] = EnumElementName{"playing"};
  a.symbols["attack.best_action"] = EnumElementName{"sidekick_left"};
  a.symbols["head.look_at_ball"] = false;
  a.ball = BallModel{true, true, {100, -200}, {1, 2}, {3, 4}};
  a.pose = RobotPose{{-1234.5, 50}, 0.785, true};
  a.whistle = WhistlePercept{9, true};
  ASSERT_TRUE(writer->writeFrame(a).ok());
  FrameRecord b = record(11);
  b.activeOptions = {{"play_soccer", "initial", {}, 0, 0}};
  ASSERT_TRUE(writer->writeFrame(b).ok());

  const auto reader = LogReader::fromBuffer("rt.log", bytes);
  ASSERT_TRUE(reader.index().problems().empty());
  const auto& frames = reader.index().frames();
  ASSERT_EQ(frames.size(), 2u);
  // Entry order: Complete first, FrameInfo last.
  const auto e = reader.index().entries(frames[0]);
  ASSERT_EQ(e.size(), 6u);
  EXPECT_EQ(reader.index().name(e[0]), "BehaviorStateComplete");
  EXPECT_EQ(reader.index().name(e[1]), "BehaviorStateSparse");
  EXPECT_EQ(reader.index().name(e[5]), "FrameInfo");
  EXPECT_EQ(reader.index().entries(frames[1]).size(), 2u);

  const auto ball = reader.decode<BallModel>(frames[0]);
  ASSERT_TRUE(ball.ok());
  EXPECT_EQ(ball->position.y, -200);
  EXPECT_EQ(ball->speed.y, 2);
  EXPECT_EQ(ball->positionPreview.x, 3);
  const auto pose = reader.decode<RobotPose>(frames[0]);
  EXPECT_EQ(pose->translation.y, 50);
  EXPECT_EQ(pose->rotation, 0.785);
  EXPECT_EQ(reader.decode<WhistlePercept>(frames[0])->frameWhenWhistleDetected, 9u);

  std::vector<BehaviorFrame> seen;
  forEachBehaviorFrame(reader, [&](const FrameRef&, const BehaviorFrame& f) { seen.push_back(f); });
  ASSERT_EQ(seen.size(), 2u);
  const BehaviorFrame& f = seen[0];
  EXPECT_EQ(f.frameNumber, 10u);
  EXPECT_EQ(f.timeMs, 1330u);
  EXPECT_EQ(f.agent, "soccer");
  ASSERT_EQ(f.activeOptions.size(), 3u);
  EXPECT_EQ(f.optionName(f.activeOptions[2]), "sidekick");
  EXPECT_EQ(f.stateName(f.activeOptions[2]), "sidekick_right_foot");
  EXPECT_EQ(f.activeOptions[2].parent, 1);
  EXPECT_EQ(f.activeOptions[2].depth, 2);
  EXPECT_EQ(f.activeOptions[2].optionTimeMs, 5);
  EXPECT_EQ(f.activeOptions[2].stateTimeMs, 6);
  EXPECT_EQ(f.activeOptions[0].optionTimeMs, 1);
  for (const auto& [name, value] : a.symbols) EXPECT_EQ(*f.value(name), value) << name;
  EXPECT_EQ(std::get<double>(*f.value("robot_pose.y")), 0.0);
  // The model read back is the definition written.
  const auto& def = f.model->definition();
  const auto expected = testing::kickBehavior();
  ASSERT_EQ(def.options.size(), expected.options.size());
  for (std::size_t i = 0; i < def.options.size(); ++i) {
    EXPECT_EQ(def.options[i].name, expected.options[i].name);
    EXPECT_EQ(def.options[i].states, expected.options[i].states);
  }
  ASSERT_EQ(def.enumerations.size(), 2u);
  EXPECT_EQ(def.enumerations[1].elements[4].name, "sidekick_right");
  EXPECT_EQ(def.enumerations[1].elements[4].value, 4);
  EXPECT_EQ(def.agents[0].rootOption, "play_soccer");
  for (const auto& sym : expected.inputSymbols) {
    const auto ref = f.model->findSymbol(sym.name);
    ASSERT_TRUE(ref) << sym.name;
    EXPECT_FALSE(ref->output);
    EXPECT_EQ(*seen[1].value(sym.name), sym.initial) << sym.name;
  }
  EXPECT_TRUE(f.model->findSymbol("head.look_at_ball")->output);
  EXPECT_EQ(std::get<bool>(*seen[1].value("head.look_at_ball")), true);
}

TEST(BehaviorLogWriter, SymbolReturningToItsInitialValueIsNotWrittenAndReadsBack) {
  std::string bytes;
  LogWriter out(bytes);
  auto writer = BehaviorLogWriter::create(out, testing::kickBehavior());
  ASSERT_TRUE(writer.ok());
  const std::vector<double> xs = {0.0, 500.0, 0.0, 750.0, 750.0, 0.0};
  for (std::uint32_t i = 0; i < xs.size(); ++i) {
    FrameRecord r = record(i + 1);
    r.symbols["robot_pose.x"] = xs[i];
    r.symbols["game.state"] = EnumElementName{i % 2 ? "playing" : "initial"};
    ASSERT_TRUE(writer->writeFrame(r).ok());
  }
  const auto reader = LogReader::fromBuffer("delta.log", bytes);
  const auto& frames = reader.index().frames();
  ASSERT_EQ(frames.size(), xs.size());
  // Frames 1, 3, 6 carry no symbol at all: their Sparse payloads are identical.
  const auto sparseOf = [&](int i) {
    return reader.payload(*reader.index().findEntry(frames[i], "BehaviorStateSparse"));
  };
  const std::string empty(sparseOf(0));
  EXPECT_NE(sparseOf(1).size(), empty.size());
  EXPECT_EQ(sparseOf(2).size(), empty.size() + 0u);
  std::vector<double> back;
  std::vector<std::string> states;
  forEachBehaviorFrame(reader, [&](const FrameRef&, const BehaviorFrame& f) {
    back.push_back(std::get<double>(*f.value("robot_pose.x")));
    states.push_back(std::get<EnumElementName>(*f.value("game.state")).name);
  });
  EXPECT_EQ(back, xs);
  EXPECT_EQ(states, (std::vector<std::string>{"initial", "playing", "initial", "playing", "initial",
                                              "playing"}));
}

TEST(BehaviorLogWriter, LaterCompleteReplacesTheEarlierOne) {
  std::string bytes;
  LogWriter out(bytes);
  auto writer = BehaviorLogWriter::create(out, testing::kickBehavior());
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE(writer->writeFrame(record(1)).ok());
  auto reloaded = testing::kickBehavior();
  reloaded.inputSymbols[0].initial = 42.0;  // robot_pose.x
  reloaded.options.push_back({"new_option", {"s"}});
  ASSERT_TRUE(writer->restart(reloaded).ok());
  FrameRecord r = record(2);
  r.activeOptions = {{"new_option", "s", {}, 0, 0}};
  ASSERT_TRUE(writer->writeFrame(r).ok());
  ASSERT_TRUE(writer->writeFrame(record(3)).ok());
  const auto reader = LogReader::fromBuffer("reload.log", bytes);
  std::vector<double> xs;
  std::vector<std::size_t> optionCounts;
  forEachBehaviorFrame(reader, [&](const FrameRef&, const BehaviorFrame& f) {
    xs.push_back(std::get<double>(*f.value("robot_pose.x")));
    optionCounts.push_back(f.model->definition().options.size());
  });
  EXPECT_EQ(xs, (std::vector<double>{0.0, 42.0, 42.0}));
  EXPECT_EQ(optionCounts, (std::vector<std::size_t>{6, 7, 7}));
  EXPECT_EQ(reader.index().findEntry(reader.index().frames()[2], "BehaviorStateComplete"), nullptr);
}

TEST(BehaviorLogWriter, RejectsBadDefinitionsAndRecords) {
  std::string bytes;
  LogWriter out(bytes);
  auto dup = testing::kickBehavior();
  dup.outputSymbols.push_back({"robot_pose.x", 1.0, ""});
  EXPECT_EQ(BehaviorLogWriter::create(out, dup).error(),
            "behavior definition: duplicate symbol 'robot_pose.x'");
  auto badEnum = testing::kickBehavior();
  badEnum.inputSymbols.push_back({"x.mode", EnumElementName{"a"}, "no.such_type"});
  EXPECT_EQ(BehaviorLogWriter::create(out, badEnum).error(),
            "behavior definition: symbol 'x.mode': unknown enumeration 'no.such_type'");
  auto noStates = testing::kickBehavior();
  noStates.options.push_back({"empty", {}});
  EXPECT_FALSE(BehaviorLogWriter::create(out, noStates).ok());

  auto writer = BehaviorLogWriter::create(out, testing::kickBehavior());
  ASSERT_TRUE(writer.ok());
  FrameRecord r = record(1);
  r.activeOptions = {{"play_soccer", "dancing", {}, 0, 0}};
  EXPECT_EQ(writer->writeFrame(r).error(), "frame 1: option 'play_soccer' has no state 'dancing'");
  r.activeOptions = {{"juggle", "x", {}, 0, 0}};
  EXPECT_EQ(writer->writeFrame(r).error(), "frame 1: unknown option 'juggle'");
  r.activeOptions.clear();
  r.symbols["robot_pose.x"] = true;
  EXPECT_EQ(writer->writeFrame(r).error(),
            "frame 1: symbol 'robot_pose.x' is decimal, got boolean");
  r.symbols = {{"game.state", EnumElementName{"dancing"}}};
  EXPECT_EQ(writer->writeFrame(r).error(),
            "frame 1: symbol 'game.state': 'dancing' is not an element of 'game.state_type'");
  r.symbols = {{"nope", 1.0}};
  EXPECT_EQ(writer->writeFrame(r).error(), "frame 1: unknown symbol 'nope'");
  EXPECT_TRUE(bytes.empty());
}

}  // namespace
}  // namespace kicklab::log

namespace kicklab::log {
namespace {

// Issue 16: fall_down_state, executed_motion.type and the year's collision symbols written with
// the naoth_conventions tables read back as LoggedState fields, in both numberings.
class BodySymbolsRoundTrip : public ::testing::TestWithParam<LogStyle> {};

TEST_P(BodySymbolsRoundTrip, EveryStateAndMotionReadsBackByName) {
  const LogStyle style = GetParam();
  BehaviorDefinition d = testing::kickBehavior();
  d.enumerations.push_back(fallDownStateEnumeration());
  d.enumerations.push_back(motionTypeEnumeration(style));
  d.inputSymbols.push_back(
      {"fall_down_state", EnumElementName{fallDownStateElement("upright")}, "fall_down_state"});
  d.inputSymbols.push_back(
      {"executed_motion.type", EnumElementName{motionTypeElement("stand")}, "motion.type"});
  for (const auto& name : collisionSymbols(style)) d.inputSymbols.push_back({name, false, ""});
  std::string bytes;
  LogWriter out(bytes);
  auto writer = BehaviorLogWriter::create(out, d);
  ASSERT_TRUE(writer) << writer.error();
  const std::vector<std::string> states = {
      "upright",  "lying_on_front", "lying_on_back", "lying_on_left_side", "lying_on_right_side",
      "undefined"};
  const std::vector<std::string> motions = {
      "walk", "stand_up_from_front", "stand_up_from_back", "kick", "stand", "num_of_motion"};
  for (std::uint32_t i = 0; i < states.size(); ++i) {
    FrameRecord r = record(i + 1);
    r.symbols["fall_down_state"] = EnumElementName{fallDownStateElement(states[i])};
    r.symbols["executed_motion.type"] = EnumElementName{motionTypeElement(motions[i])};
    r.symbols[collisionSymbols(style).back()] = i == 2;
    ASSERT_TRUE(writer->writeFrame(r)) << i;
  }
  const auto a = analyzeLog(LogReader::fromBuffer("body.log", bytes), KickRules::naoth2015());
  ASSERT_EQ(a.states.size(), states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    EXPECT_EQ(a.states[i].fallDownState, states[i]) << i;
    EXPECT_EQ(a.states[i].executedMotion, motions[i]) << i;
    if (style == LogStyle::Naoth2015)
      EXPECT_FALSE(a.states[i].armCollision) << "collision.colliding is not read";
    else
      EXPECT_EQ(a.states[i].armCollision, i == 2) << i;
  }
}

TEST(NaothConventions, MotionIdsAreNumberedAsEachYear) {
  const auto number = [](LogStyle style, const std::string& motion) {
    for (const auto& e : motionTypeEnumeration(style).elements)
      if (e.name == motionTypeElement(motion)) return e.value;
    return -1;
  };
  EXPECT_EQ(number(LogStyle::Naoth2015, "stand"), 4);
  EXPECT_EQ(number(LogStyle::Naoth2015, "walk"), 5);
  EXPECT_EQ(number(LogStyle::Naoth2015, "falling"), -1);
  EXPECT_EQ(number(LogStyle::Naoth2019, "falling"), 3);
  EXPECT_EQ(number(LogStyle::Naoth2019, "walk"), 6);
  EXPECT_EQ(number(LogStyle::Naoth2019, "stand_up_from_front"), 12);
}

INSTANTIATE_TEST_SUITE_P(Styles, BodySymbolsRoundTrip,
                         ::testing::Values(LogStyle::Naoth2015, LogStyle::Naoth2019),
                         [](const auto& p) {
                           return std::string("y") + std::string(logStyleName(p.param));
                         });

}  // namespace
}  // namespace kicklab::log
