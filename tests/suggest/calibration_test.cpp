// Issue 27: the calibration of the suggestions' confidences (section "calibration" of the rules
// file): how it is read, fitted and applied; `replay calibrate` itself runs through the real
// binary in tests/replay/suggest_cli_test.cpp.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "kicklab/config/suggestion_rules.h"
#include "kicklab/suggest/calibrate.h"
#include "kicklab/suggest/rules_engine.h"

namespace kicklab::suggest {
namespace {

const std::string kHead = R"({"format": "kicklab-suggestion-rules", "version": 1, )";

std::string errorOf(const std::string& calibration) {
  auto r =
      config::parseSuggestionRules(kHead + R"("calibration": )" + calibration + "}", "rules.json");
  return r ? std::string() : r.error();
}

TEST(Calibration, ASectionIsReadAndEveryNonsenseRefusedNamingThePlace) {
  auto r = config::parseSuggestionRules(
      kHead + R"("calibration": {"source": ["made by hand"], "unknown_below": 0.55,
        "min_events": 5, "entries": [
        {"label": "pushed", "value": "yes", "raw": 0.85, "events": 47, "agreed": 26,
         "confidence": 0.5526},
        {"label": "pushed", "value": "yes", "raw": "other", "events": 50, "agreed": 27,
         "confidence": 0.5392, "pooled": true}]}})",
      "rules.json");
  ASSERT_TRUE(r) << r.error();
  const auto& c = r->calibration;
  EXPECT_DOUBLE_EQ(c.unknownBelow, 0.55);
  EXPECT_EQ(c.minEvents, 5);
  ASSERT_EQ(c.source, std::vector<std::string>{"made by hand"});
  ASSERT_EQ(c.entries.size(), 2u);
  EXPECT_EQ(c.find("pushed", true, 0.85), &c.entries[0]);
  EXPECT_EQ(c.find("pushed", true, 0.85 + 4e-5), &c.entries[0]);  // within 5e-5
  EXPECT_EQ(c.find("pushed", true, 0.9), &c.entries[1]);          // the catch-all
  EXPECT_EQ(c.find("pushed", false, 0.85), nullptr);              // never seen
  EXPECT_EQ(c.find("moved", true, 0.85), nullptr);

  const std::string entry =
      R"("label": "pushed", "value": "yes", "raw": 0.85, "events": 4, "agreed": 2, )";
  EXPECT_NE(errorOf(R"({"entries": [{)" + entry + R"("confidence": 0.5, "x": 1}]})")
                .find("rules.json: calibration.entries[0]: unknown key 'x'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"entries": [{"label": "pushd", "value": "yes", "raw": 0.85,
                       "events": 4, "agreed": 2, "confidence": 0.5}]})")
                .find("calibration.entries[0].label: unknown label 'pushd'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"entries": [{"label": "pushed", "value": "maybe", "raw": 0.85,
                       "events": 4, "agreed": 2, "confidence": 0.5}]})")
                .find("calibration.entries[0].value: must be yes or no"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"entries": [{"label": "pushed", "value": "yes", "raw": 0.85,
                       "events": 4, "agreed": 5, "confidence": 0.5}]})")
                .find("calibration.entries[0].agreed: must be in [0, events]"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"entries": [{)" + entry + R"("confidence": 1.5}]})")
                .find("calibration.entries[0].confidence: must be in [0, 1], not 1.5"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"entries": [{)" + entry + R"("confidence": 0.5}, {)" + entry +
                    R"("confidence": 0.6}]})")
                .find("calibration.entries[1]: a second entry for pushed yes at raw 0.85"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"entries": [{"label": "pushed", "value": "yes", "raw": "any",
                       "events": 4, "agreed": 2, "confidence": 0.5}]})")
                .find("calibration.entries[0].raw: must be a confidence or \"other\""),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"unknown_below": 0.6})").find("calibration.entries: missing"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"entries": [], "min_events": 0})")
                .find("calibration.min_events: must be in [1, 1e+06], not 0"),
            std::string::npos);
}

db::Suggestion suggestion(const std::string& key, db::SuggestedValue value, double confidence) {
  return {1, key, value, confidence, "the evidence", "default v1"};
}

TEST(Calibration, AppliedConfidencesAreTheMeasuredSharesAndUnreliableKindsBecomeUnknown) {
  config::SuggestionCalibration c;
  c.unknownBelow = 0.6;
  c.entries = {{"pushed", true, 0.85, 47, 26, 0.5526, false},
               {"pushed", false, 0.8, 200, 190, 0.9478, false},
               {"moved", true, -1.0, 90, 80, 0.8846, true}};
  auto yes = suggestion("pushed", db::SuggestedValue::kYes, 0.85);
  calibrate(yes, c);
  EXPECT_EQ(yes.value, db::SuggestedValue::kUnknown);
  EXPECT_DOUBLE_EQ(yes.confidence, 0.0);
  EXPECT_EQ(yes.evidence,
            "calibrated: 'yes' here agreed 26 of 47 times (0.55, below 0.60), so unknown; the "
            "evidence");
  auto no = suggestion("pushed", db::SuggestedValue::kNo, 0.8);
  calibrate(no, c);
  EXPECT_EQ(no.value, db::SuggestedValue::kNo);
  EXPECT_DOUBLE_EQ(no.confidence, 0.9478);
  EXPECT_EQ(no.evidence, "the evidence");
  auto moved = suggestion("moved", db::SuggestedValue::kYes, 0.95);  // the catch-all
  calibrate(moved, c);
  EXPECT_DOUBLE_EQ(moved.confidence, 0.8846);
  auto unseen = suggestion("fall", db::SuggestedValue::kYes, 0.95);
  calibrate(unseen, c);
  EXPECT_DOUBLE_EQ(unseen.confidence, 0.95);
  auto unknown = suggestion("moved", db::SuggestedValue::kUnknown, 0.0);
  calibrate(unknown, c);
  EXPECT_EQ(unknown.value, db::SuggestedValue::kUnknown);
  EXPECT_EQ(unknown.evidence, "the evidence");
}

TEST(Calibration, KindsWithFewEventsTakeTheirLabelsPooledShare) {
  AgreementData data;
  data.kinds[{"moved", true, 9500}] = {40, 36};
  data.kinds[{"moved", true, 8000}] = {3, 0};
  data.kinds[{"moved", false, 9500}] = {25, 25};
  const auto c = fitCalibration(data, 20, 0.6, {"a line"});
  EXPECT_EQ(c.source, std::vector<std::string>{"a line"});
  EXPECT_EQ(c.minEvents, 20);
  ASSERT_EQ(c.entries.size(), 5u);  // 2 + catch-all for yes, 1 + catch-all for no
  const auto* own = c.find("moved", true, 0.95);
  ASSERT_NE(own, nullptr);
  EXPECT_FALSE(own->pooled);
  EXPECT_DOUBLE_EQ(own->confidence, 36.5 / 41);
  const auto* few = c.find("moved", true, 0.8);
  ASSERT_NE(few, nullptr);
  EXPECT_TRUE(few->pooled);
  EXPECT_EQ(few->events, 3);
  EXPECT_EQ(few->agreed, 0);
  EXPECT_DOUBLE_EQ(few->confidence, 36.5 / 44);
  const auto* other = c.find("moved", true, 0.7);
  ASSERT_NE(other, nullptr);
  EXPECT_LT(other->raw, 0);
  EXPECT_EQ(other->events, 43);
  EXPECT_DOUBLE_EQ(other->confidence, 36.5 / 44);
  EXPECT_DOUBLE_EQ(c.find("moved", false, 0.95)->confidence, 25.5 / 26);
  EXPECT_EQ(c.find("fall", true, 0.95), nullptr);
}

TEST(Calibration, TheWrittenFileKeepsEveryOtherKeyAndReadsBack) {
  const std::string rules = kHead + R"("name": "mine", "fall": {"after_s": 2.5},
      "calibration": {"entries": []}})";
  config::SuggestionCalibration c;
  c.source = {"from a test"};
  c.entries = {{"fall", true, 0.95, 30, 29, 29.5 / 31, false},
               {"fall", true, -1.0, 30, 29, 29.5 / 31, true}};
  auto text = withCalibration(rules, c);
  ASSERT_TRUE(text) << text.error();
  const auto j = nlohmann::ordered_json::parse(*text);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"format", "version", "name", "fall", "calibration"}));
  EXPECT_EQ(j["calibration"]["entries"][1]["raw"], "other");
  EXPECT_EQ(j["calibration"]["entries"][0]["confidence"], 0.9516);
  auto back = config::parseSuggestionRules(*text, "back.json");
  ASSERT_TRUE(back) << back.error();
  EXPECT_DOUBLE_EQ(back->fall.afterS, 2.5);
  ASSERT_EQ(back->calibration.entries.size(), 2u);
  EXPECT_EQ(back->calibration.source, c.source);
  EXPECT_FALSE(withCalibration("[1, 2]", c));
  EXPECT_FALSE(withCalibration("{", c));
}

}  // namespace
}  // namespace kicklab::suggest
