// The one rule for Return and what every toggle stores (issue 24), on the plain LabelSheet model
// without widgets or a database: what is stored is exactly what the panel shows.
#include "label_sheet.h"

#include <gtest/gtest.h>

namespace kicklab::app {
namespace {

db::LabelScheme scheme() {
  db::LabelScheme s;
  s.name = "test";
  for (const char* key : {"badView", "moved", "touch", "fall", "oppgoal"})
    s.labels.push_back({key, db::LabelGroup::kSituation, key, "", 0});
  return s;
}

db::Suggestion suggest(const std::string& key, db::SuggestedValue v, double c = 0.9) {
  return {7, key, v, c, "evidence", "rules v1"};
}

// moved yes, touch no, fall no, oppgoal unknown; badView without a suggestion.
std::vector<db::Suggestion> suggestions() {
  return {suggest("moved", db::SuggestedValue::kYes), suggest("touch", db::SuggestedValue::kNo),
          suggest("fall", db::SuggestedValue::kNo),
          suggest("oppgoal", db::SuggestedValue::kUnknown, 0)};
}

using Keys = std::set<std::string>;

TEST(LabelSheet, AnEventWithSuggestionsShowsThemAndReturnStoresExactlyThat) {
  const LabelSheet sheet(scheme(), {}, suggestions());
  EXPECT_EQ(sheet.state(), SheetState::kSuggested);
  EXPECT_EQ(sheet.label("moved")->source, LabelSource::kSuggested);
  EXPECT_TRUE(sheet.label("moved")->on);
  EXPECT_TRUE(sheet.label("oppgoal")->unknown);
  EXPECT_EQ(sheet.label("badView")->source, LabelSource::kNone);
  const auto stored = sheet.afterReturn();
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->labels, Keys{"moved"});
  EXPECT_FALSE(stored->draft) << "Return confirms";
  EXPECT_EQ(sheet.returnText(),
            "Return stores what is shown (1 on, 4 off; 1 unknown as off) and moves on");
}

// The walk of issue 24: `f s Return` stores fall and touch as toggled and the rest as suggested.
TEST(LabelSheet, TogglesBeforeReturnKeepTheirStateAndTheOtherSuggestionsStay) {
  LabelSheet sheet(scheme(), {}, suggestions());
  auto afterF = sheet.afterToggle("fall");
  ASSERT_TRUE(afterF);
  EXPECT_EQ(afterF->labels, (Keys{"moved", "fall"})) << "a toggle stores the whole sheet";
  ASSERT_TRUE(afterF->draft);
  EXPECT_EQ(*afterF->draft, (LabelDraft{{"fall", true}}));
  sheet = LabelSheet(scheme(), *afterF, suggestions());
  EXPECT_EQ(sheet.state(), SheetState::kDraft);
  EXPECT_EQ(sheet.label("moved")->source, LabelSource::kSuggested)
      << "the other suggestions stay on screen";
  EXPECT_EQ(sheet.label("fall")->source, LabelSource::kTouched);

  auto afterS = sheet.afterToggle("touch");
  ASSERT_TRUE(afterS);
  sheet = LabelSheet(scheme(), *afterS, suggestions());
  EXPECT_EQ(sheet.shownSet(), (Keys{"moved", "fall", "touch"}));
  EXPECT_NE(sheet.returnText().find("2 yours, 3 untouched"), std::string::npos)
      << sheet.returnText();
  const auto stored = sheet.afterReturn();
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->labels, (Keys{"moved", "fall", "touch"}));
  EXPECT_FALSE(stored->draft);
}

TEST(LabelSheet, TogglingASuggestedYesOrAnUnknownFlipsWhatIsShown) {
  const LabelSheet sheet(scheme(), {}, suggestions());
  EXPECT_EQ(sheet.afterToggle("moved")->labels, Keys{}) << "moved was shown on";
  EXPECT_EQ(sheet.afterToggle("oppgoal")->labels, (Keys{"moved", "oppgoal"}))
      << "unknown is shown off: a toggle sets it";
  EXPECT_FALSE(sheet.afterToggle("nokey"));
}

TEST(LabelSheet, ReturnOnAConfirmedEventStoresNothing) {
  const LabelSheet sheet(scheme(), {Keys{"badView"}, std::nullopt}, suggestions());
  EXPECT_EQ(sheet.state(), SheetState::kConfirmed);
  EXPECT_FALSE(sheet.afterReturn()) << "Return never overwrites a confirmed event";
  EXPECT_EQ(sheet.label("moved")->source, LabelSource::kStored);
  EXPECT_FALSE(sheet.label("moved")->on) << "the person's labels, not the suggestion";
  EXPECT_EQ(sheet.returnText(), "confirmed: Return moves on and changes nothing");
  const auto toggled = sheet.afterToggle("moved");
  EXPECT_EQ(toggled->labels, (Keys{"badView", "moved"}));
  EXPECT_FALSE(toggled->draft) << "a toggle of a confirmed event stays confirmed";
}

TEST(LabelSheet, AnEventWithoutSuggestionsIsOpenAndReturnConfirmsWhatIsShown) {
  LabelSheet sheet(scheme(), {}, {});
  EXPECT_EQ(sheet.state(), SheetState::kOpen);
  EXPECT_EQ(sheet.afterReturn()->labels, Keys{});
  sheet = LabelSheet(scheme(), *sheet.afterToggle("fall"), {});
  EXPECT_EQ(sheet.state(), SheetState::kDraft);
  EXPECT_EQ(sheet.afterReturn()->labels, Keys{"fall"});
}

TEST(LabelSheet, SuggestionsOfOtherSchemesAreNotShown) {
  const LabelSheet sheet(scheme(), {}, {suggest("notInScheme", db::SuggestedValue::kYes)});
  EXPECT_EQ(sheet.state(), SheetState::kOpen);
  EXPECT_EQ(sheet.labels().size(), 5u);
}

}  // namespace
}  // namespace kicklab::app
