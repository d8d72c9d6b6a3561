// The suggestion rules file (data/suggestion_rules.json): the shipped one loads, and a wrong
// one is refused with one line naming the file and the key.

#include <gtest/gtest.h>

#include "kicklab/config/defaults.h"
#include "kicklab/config/suggestion_rules.h"

namespace kicklab::config {
namespace {

std::string errorOf(const std::string& json) {
  auto r = parseSuggestionRules(json, "rules.json");
  return r ? std::string() : r.error();
}

TEST(SuggestionRulesFile, TheShippedRulesLoad) {
  auto r = loadSuggestionRules(kDefaultSuggestionRules);
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->name, "default");
  EXPECT_EQ(r->version, 1);
  EXPECT_DOUBLE_EQ(r->confidentFrom, 0.8);
  EXPECT_LT(r->moved.stillM, r->moved.movedM);
  EXPECT_LE(r->noBall.teammatesOnM, r->noBall.teammatesOffM);
  EXPECT_DOUBLE_EQ(r->beforeKickS, 0.3);
  // Issue 27: calibrated, and it says from what.
  EXPECT_FALSE(r->calibration.empty());
  ASSERT_FALSE(r->calibration.source.empty());
  EXPECT_NE(r->calibration.source.back().find("bench/suggest/calibration.sh"), std::string::npos);
  for (const auto& e : r->calibration.entries) {
    EXPECT_LE(e.agreed, e.events) << e.label;
    if (!e.pooled) {
      EXPECT_NEAR(e.confidence, (e.agreed + 0.5) / (e.events + 1), 1e-4) << e.label;
    }
  }
}

TEST(SuggestionRulesFile, AMinimalFileTakesTheDefaultsAndABomIsNoContent) {
  auto r = parseSuggestionRules(
      "\xEF\xBB\xBF{\"format\": \"kicklab-suggestion-rules\", \"version\": 1}", "mine.json");
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->name, "mine");
  EXPECT_DOUBLE_EQ(r->fall.afterS, SuggestionRules{}.fall.afterS);
}

TEST(SuggestionRulesFile, NonsenseIsRefusedNamingThePlace) {
  const std::string head = R"({"format": "kicklab-suggestion-rules", "version": 1, )";
  EXPECT_NE(errorOf(R"({"format": "kicklab-presets", "version": 1})").find("format"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"format": "kicklab-suggestion-rules", "version": 2})")
                .find("version: 2 is not supported"),
            std::string::npos);
  EXPECT_NE(errorOf(head + R"("moved": {"moved_m": -1}})").find("rules.json: moved.moved_m"),
            std::string::npos);
  EXPECT_NE(errorOf(head + R"("moved": {"movde_m": 1}})").find("unknown key 'movde_m'"),
            std::string::npos);
  EXPECT_NE(errorOf(head + R"("fall": {"after_s": "long"}})").find("fall.after_s: not a number"),
            std::string::npos);
  EXPECT_NE(errorOf(head + R"("confident_from": 1.5})").find("confident_from"), std::string::npos);
  EXPECT_NE(errorOf(head + R"("moved": {"still_m": 0.5, "moved_m": 0.3}})").find("still_m"),
            std::string::npos);
  EXPECT_NE(errorOf(head + R"("nokick": {"kick_motions": [1]}})").find("kick_motions[0]"),
            std::string::npos);
  // Issue 26: a motion NaoTH does not have (a typo) would flip every nokick to yes.
  EXPECT_NE(errorOf(head + R"("nokick": {"kick_motions": ["kick", "kikc"]}})")
                .find("nokick.kick_motions[1]: unknown motion 'kikc'"),
            std::string::npos);
  EXPECT_EQ(errorOf(head + R"("nokick": {"kick_motions": ["kick", "kick_right"]}})"), "");
  // Issue 16's thresholds.
  EXPECT_NE(errorOf(head + R"("game_controller": {"rest_bin_s": 0}})").find("rest_bin_s"),
            std::string::npos);
  EXPECT_NE(errorOf(head + R"("game_controller": {"rest_m": 1, "moved_again_m": 0.5}})")
                .find("game_controller.rest_m must not exceed"),
            std::string::npos);
  EXPECT_NE(errorOf(head + R"("touch": {"moving_m": -1}})").find("rules.json: touch.moving_m"),
            std::string::npos);
  EXPECT_NE(errorOf(head + R"("before_kick_s": 0})").find("rules.json: before_kick_s"),
            std::string::npos);
  EXPECT_NE(errorOf(head + R"("noBall": {"seen_now_s": -0.1}})").find("noBall.seen_now_s"),
            std::string::npos);
  EXPECT_NE(errorOf(head + R"("noBall": {"kick_spot_m": 2}})").find("noBall.kick_spot_m"),
            std::string::npos);
  EXPECT_NE(errorOf(head + R"("noBall": {"teammates_off_m": 0.1, "teammates_on_m": 0.3}})")
                .find("noBall.teammates_on_m must not exceed noBall.teammates_off_m"),
            std::string::npos);
  EXPECT_NE(errorOf("{").find("rules.json"), std::string::npos);
  auto missing = loadSuggestionRules("/nonexistent/rules.json");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error(), "/nonexistent/rules.json: cannot open file");
}

}  // namespace
}  // namespace kicklab::config
