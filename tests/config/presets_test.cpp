#include "kicklab/config/presets.h"

#include <gtest/gtest.h>

namespace kicklab::config {

TEST(Presets, EveryDataPresetLoads) {
  const auto names = presetNames();
  ASSERT_GE(names.size(), 4u);
  for (const std::string& name : names) {
    const auto p = loadPreset(name);
    ASSERT_TRUE(p.ok()) << name << ": " << p.error();
    EXPECT_EQ(p->name, name);
    EXPECT_FALSE(p->kicks.empty()) << name;
    EXPECT_GT(p->rollingResistance, 0.0) << name;
  }
}

TEST(Presets, Rc15MatchesDesign) {
  const auto p = loadPreset("rc15");
  ASSERT_TRUE(p.ok()) << p.error();
  ASSERT_EQ(p->kicks.size(), 4u);
  EXPECT_DOUBLE_EQ(p->rollingResistance, 0.024);
  EXPECT_EQ(p->samples, 30);
  EXPECT_DOUBLE_EQ(p->kicks[0].speed, 0.78);
  EXPECT_NEAR(p->kicks[2].angle, core::degToRad(85), 1e-12);
  EXPECT_EQ(p->averaging, core::Averaging::All);
}

TEST(Presets, TurnPresetUsesTheTurnStrategy) {
  const auto p = loadPreset("turn");
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_EQ(p->algorithm, core::Algorithm::TurnStrategy);
  EXPECT_EQ(p->turn.particles, 60);
}

// Each bad preset gives exactly one line naming the source and the cause.
void expectOneLineError(const std::string& json, const std::string& mentions) {
  const auto p = parsePreset(json, "bad.json");
  ASSERT_FALSE(p.ok()) << json;
  EXPECT_EQ(p.error().find('\n'), std::string::npos) << p.error();
  EXPECT_NE(p.error().find("bad.json"), std::string::npos) << p.error();
  EXPECT_NE(p.error().find(mentions), std::string::npos) << p.error();
}

TEST(Presets, BadFilesGiveOneLineErrors) {
  const std::string kick = R"({"type": "kick_short", "speed": 1.0})";
  expectOneLineError("{", "parse error");
  expectOneLineError("[1, 2]", "JSON object");
  expectOneLineError(R"({"kicks": []})", "kicks");
  expectOneLineError(R"({"kicks": [{"type": "fly", "speed": 1}]})", "kicks[0]");
  expectOneLineError(R"({"kicks": [{"type": "kick_short"}]})", "speed");
  expectOneLineError(R"({"kicks": [{"type": "kick_short", "speed": -1}]})",
                     "speed must be a finite number in [0, 20]");
  expectOneLineError(R"({"sampels": 30, "kicks": [)" + kick + "]}", "unknown key 'sampels'");
  expectOneLineError(R"({"t0": 5, "kicks": [)" + kick + "]}", "t0 must be");
  expectOneLineError(R"({"algorithm": "magic", "kicks": [)" + kick + "]}", "algorithm");
  expectOneLineError(R"({"averaging": "median", "kicks": [)" + kick + "]}", "averaging");
  expectOneLineError(R"({"samples": 0, "kicks": [)" + kick + "]}", "samples");
  expectOneLineError(R"({"rolling_resistance": 0, "kicks": [)" + kick + "]}", "rolling_resistance");
  // Issue 14: type errors name the key path; a float too large for an int was UB (a cast).
  expectOneLineError(R"({"samples": "many", "kicks": [)" + kick + "]}",
                     "samples: not a number (\"many\")");
  expectOneLineError(R"({"samples": 1e300, "kicks": [)" + kick + "]}", "samples: not an integer");
  expectOneLineError(R"({"turn": {"iterations": -1e12}, "kicks": [)" + kick + "]}",
                     "turn.iterations: not an integer");
  expectOneLineError(R"({"kicks": [{"speed": 1}]})", "kicks[0].type: missing");
  expectOneLineError("\xEF\xBB\xBF{\"kicks\": 5}", "kicks: need a non-empty array");
}

TEST(Presets, MissingPresetNamesTheKnownOnes) {
  const auto p = loadPreset("no_such_preset");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().find('\n'), std::string::npos);
  EXPECT_NE(p.error().find("no_such_preset"), std::string::npos);
  EXPECT_NE(p.error().find("rc15"), std::string::npos);
}

TEST(Presets, FieldsLoadAndBadFieldsFail) {
  const auto f = loadField("spl2015");
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_DOUBLE_EQ(f->xOpponentGoal, 4.5);
  const auto bad = parseField(R"({"x_opponent_goal": 4.5})", "f.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("f.json"), std::string::npos);
  EXPECT_EQ(bad.error().find('\n'), std::string::npos);
}

}  // namespace kicklab::config
