// Label suggestions in the app (issue 16): the label panel shows them apart from confirmed labels,
// Return accepts them with one putAnnotation and one undo step, the suggestions filter and column,
// and "next unlabeled" still meaning not confirmed by this person. The real window on a copy of
// the demo database with suggestions stored by db::Database::putSuggestions.
#include <QCheckBox>
#include <QLineEdit>
#include <QPushButton>
#include <set>

#include "app_fixture.h"
#include "label_panel.h"
#include "label_suggestions.h"
#include "suggestion_fixture.h"

namespace kicklab::app::test {
namespace {

db::Suggestion suggestion(const std::string& key, db::SuggestedValue v, double confidence) {
  return db::Suggestion{1, key, v, confidence, "evidence of " + key, "r v1"};
}

db::LabelScheme scheme(std::initializer_list<const char*> keys) {
  db::LabelScheme s;
  s.name = "test";
  for (const char* k : keys) {
    db::LabelDef d;
    d.key = k;
    s.labels.push_back(d);
  }
  return s;
}

TEST(LabelSuggestions, CertainFromTheThresholdOnUnknownAndMissingLabelsAreUncertain) {
  const auto s = scheme({"a", "b"});
  using V = db::SuggestedValue;
  EXPECT_EQ(suggestionState({}, s), SuggestionState::kNone);
  EXPECT_EQ(uncertainCount({}, s), 0);
  EXPECT_EQ(suggestionState(
                {suggestion("a", V::kYes, kCertainConfidence), suggestion("b", V::kNo, 1.0)}, s),
            SuggestionState::kCertain);
  EXPECT_EQ(suggestionState({suggestion("a", V::kYes, 0.79), suggestion("b", V::kNo, 1.0)}, s),
            SuggestionState::kUncertain);
  EXPECT_EQ(suggestionState({suggestion("a", V::kUnknown, 1.0), suggestion("b", V::kNo, 1.0)}, s),
            SuggestionState::kUncertain);
  EXPECT_EQ(uncertainCount({suggestion("a", V::kYes, 0.9)}, s), 1);  // b has none
  // Keys of other schemes are left out, the rest put in scheme order.
  const auto kept = suggestionsOfScheme(
      {suggestion("b", V::kNo, 1.0), suggestion("zz", V::kYes, 1.0), suggestion("a", V::kYes, 1.0)},
      s);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].key, "a");
  EXPECT_EQ(kept[1].key, "b");
}

TEST(LabelSuggestions, DescriptionsSayTheValueAndConfidence) {
  using V = db::SuggestedValue;
  EXPECT_EQ(describeSuggestion(suggestion("x", V::kYes, 0.934)), "suggested: yes (0.93)");
  EXPECT_EQ(describeSuggestion(suggestion("x", V::kNo, 0.88)), "suggested: no (0.88)");
  EXPECT_EQ(describeSuggestion(suggestion("x", V::kUnknown, 0.0)), "suggested: unknown");
  const db::Suggestion s = suggestion("x", V::kYes, 0.5);
  EXPECT_EQ(suggestionTooltip("The x label", &s),
            "The x label\nsuggested: yes (0.50)\nevidence of x\nrules: r v1");
  EXPECT_EQ(suggestionTooltip("The x label", nullptr), "The x label");
}

class SuggestionsTest : public WindowTest {
 protected:
  void prepareDatabase(const std::string& path) override { stored_ = storeSuggestions(path); }

  int indexOf(std::int64_t id) { return w().session().eventIndex(id); }
  void show(std::int64_t id) {
    ASSERT_GE(indexOf(id), 0);
    w().events().setCurrent(indexOf(id));
    ASSERT_EQ(currentEventId(), id);
  }
  QCheckBox* box(const std::string& key) { return w().labelPanel()->box(key); }
  std::string suggestionShown(const std::string& key) {
    return box(key)->property("suggestion").toString().toStdString();
  }
  std::vector<db::AuditEntry> auditAfter(std::int64_t id) {
    auto db = readBack();
    auto a = db.audit(id);
    EXPECT_TRUE(a.ok()) << a.error();
    return a.ok() ? *a : std::vector<db::AuditEntry>{};
  }
  std::int64_t lastAuditId() {
    const auto all = auditAfter(0);
    return all.empty() ? 0 : all.back().id;
  }
  bool confirmedInDatabase(std::int64_t id) {
    auto db = readBack();
    auto a = db.annotation(id, "tester");
    return a.ok() && a->has_value();
  }

  StoredSuggestions stored_;
};

TEST_F(SuggestionsTest, PanelShowsSuggestionsUntilThePersonConfirmsTheEvent) {
  show(stored_.certain);
  EXPECT_EQ(suggestionShown("moved"), "yes");
  EXPECT_EQ(box("moved")->checkState(), Qt::Checked);
  EXPECT_TRUE(box("moved")->font().italic());
  EXPECT_TRUE(box("moved")->text().contains("yes 0.93")) << box("moved")->text().toStdString();
  EXPECT_TRUE(box("moved")->toolTip().contains("suggested: yes (0.93)"));
  EXPECT_TRUE(box("moved")->toolTip().contains(kMovedEvidence))
      << box("moved")->toolTip().toStdString();
  EXPECT_EQ(suggestionShown("fall"), "no");
  EXPECT_EQ(box("fall")->checkState(), Qt::Unchecked);
  EXPECT_TRUE(box("fall")->toolTip().contains("suggested: no (0.90)"));
  // Nothing is stored by showing suggestions.
  EXPECT_FALSE(confirmedInDatabase(stored_.certain));
  EXPECT_FALSE(w().session().events()[indexOf(stored_.certain)].labeled);

  show(stored_.uncertain);
  EXPECT_EQ(suggestionShown("oppgoal"), "unknown");
  EXPECT_EQ(box("oppgoal")->checkState(), Qt::PartiallyChecked);
  EXPECT_TRUE(box("oppgoal")->text().contains("unknown"));
  EXPECT_TRUE(box("oppgoal")->toolTip().contains("suggested: unknown"));
  EXPECT_TRUE(box("oppgoal")->toolTip().contains(kOppgoalEvidence));
  // Certain and uncertain suggestions are tinted differently.
  EXPECT_NE(box("oppgoal")->palette().color(QPalette::WindowText),
            box("badView")->palette().color(QPalette::WindowText));
  EXPECT_EQ(box("fall")->palette().color(QPalette::WindowText),
            box("oppgoal")->palette().color(QPalette::WindowText));  // 0.60: uncertain

  // An event without suggestions: plain boxes, the label text as tooltip.
  for (int i = 0; i < static_cast<int>(w().session().events().size()); ++i)
    if (w().session().events()[i].suggestions.empty()) {
      w().events().setCurrent(i);
      break;
    }
  ASSERT_TRUE(w().session().events()[w().events().current()].suggestions.empty());
  EXPECT_EQ(suggestionShown("moved"), "");
  EXPECT_FALSE(box("moved")->font().italic());
  EXPECT_FALSE(box("moved")->toolTip().contains("suggested"));

  // A label hotkey makes a draft (issue 24): the toggled label is the person's, every other box
  // still shows its suggestion, and what the panel shows is what is stored.
  show(stored_.certain);
  key(Qt::Key_Q);  // badView, suggested no
  EXPECT_EQ(storedLabels(stored_.certain),
            (std::vector<std::string>{"badView", "moved", "balldirection"}));
  EXPECT_EQ(w().undoStack().count(), 1);
  EXPECT_EQ(box("badView")->property("source").toString(), "touched");
  EXPECT_TRUE(box("badView")->isChecked());
  EXPECT_TRUE(box("badView")->font().underline());
  for (const char* k : {"moved", "fall"}) {
    EXPECT_NE(suggestionShown(k), "") << k << ": the first toggle hid the other suggestions";
    EXPECT_TRUE(box(k)->font().italic()) << k;
  }
  EXPECT_EQ(box("moved")->checkState(), Qt::Checked);
  EXPECT_TRUE(w().labelPanel()->returnText().contains("1 yours"))
      << w().labelPanel()->returnText().toStdString();
  EXPECT_TRUE(w().session().events()[indexOf(stored_.certain)].labeled);

  // A click on a box showing a suggestion flips what it shows, as its hotkey does.
  show(stored_.uncertain);
  ASSERT_EQ(box("fall")->checkState(), Qt::Checked);  // suggested yes
  box("fall")->click();
  EXPECT_TRUE(storedLabels(stored_.uncertain).empty());
  EXPECT_TRUE(confirmedInDatabase(stored_.uncertain));
  EXPECT_FALSE(box("fall")->isChecked());
  EXPECT_EQ(box("fall")->property("source").toString(), "touched");
  EXPECT_EQ(suggestionShown("oppgoal"), "unknown");
}

// Issue 24: Return stores exactly what the panel shows, once; on a confirmed event it only moves
// on; undo goes to the event it changes and names it.
TEST_F(SuggestionsTest, ReturnStoresWhatIsShownInOneUndoStepThenMovesOn) {
  // The person toggles oppgoal (suggested unknown) and badView (suggested no) first.
  show(stored_.uncertain);
  key(Qt::Key_Z);  // oppgoal
  key(Qt::Key_Q);  // badView
  const std::vector<std::string> shown{"badView", "fall", "oppgoal"};
  ASSERT_EQ(storedLabels(stored_.uncertain), shown) << "every toggle stores the whole sheet";
  const int steps = w().undoStack().count();
  const std::int64_t auditBefore = lastAuditId();
  const int at = indexOf(stored_.uncertain);

  key(Qt::Key_Return);
  EXPECT_EQ(storedLabels(stored_.uncertain), shown) << "Return threw the corrections away";
  EXPECT_EQ(w().undoStack().count(), steps + 1);
  EXPECT_EQ(auditAfter(auditBefore).size(), 0u) << "what was shown was stored already";
  EXPECT_GT(w().events().current(), at) << "moves to the next event";
  EXPECT_TRUE(window_->statusText().contains("stored as shown"))
      << window_->statusText().toStdString();

  // Ctrl+Z goes back to the event it changes: the draft again, then the toggles one by one.
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w().events().current(), at) << "undo changed an event that is not on screen";
  EXPECT_TRUE(window_->statusText().contains("undone")) << window_->statusText().toStdString();
  EXPECT_TRUE(window_->statusText().contains(QStringLiteral("event %1 (").arg(at + 1)))
      << window_->statusText().toStdString();
  EXPECT_EQ(box("badView")->property("source").toString(), "touched");
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(storedLabels(stored_.uncertain), (std::vector<std::string>{"fall", "oppgoal"}));
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_FALSE(confirmedInDatabase(stored_.uncertain)) << "undo of the first change";
  EXPECT_EQ(suggestionShown("oppgoal"), "unknown");
  for (int i = 0; i < 3; ++i) key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(storedLabels(stored_.uncertain), shown);

  // An event nobody labeled: the button does what Return does.
  show(stored_.certain);
  const int certainAt = indexOf(stored_.certain);
  ASSERT_FALSE(confirmedInDatabase(stored_.certain));
  w().labelPanel()->confirmButton()->click();
  EXPECT_EQ(storedLabels(stored_.certain), (std::vector<std::string>{"moved", "balldirection"}));
  EXPECT_TRUE(w().session().events()[certainAt].labeled);
  EXPECT_GT(w().events().current(), certainAt);
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w().events().current(), certainAt);
  EXPECT_FALSE(confirmedInDatabase(stored_.certain)) << "unlabeled again";

  // Return on a confirmed event writes nothing and moves on.
  show(stored_.uncertain);
  const std::int64_t auditSame = lastAuditId();
  const int stepsSame = w().undoStack().index();
  key(Qt::Key_Z);  // oppgoal off: the person's correction of a confirmed event
  key(Qt::Key_Return);
  EXPECT_EQ(storedLabels(stored_.uncertain), (std::vector<std::string>{"badView", "fall"}))
      << "Return reverted a confirmed event";
  EXPECT_EQ(auditAfter(auditSame).size(), 1u);
  EXPECT_EQ(w().undoStack().index(), stepsSame + 1);
  EXPECT_TRUE(window_->statusText().contains("confirmed already"))
      << window_->statusText().toStdString();
}

TEST_F(SuggestionsTest, ReturnOnAnEventWithoutSuggestionsStoresNoLabelAndMovesOn) {
  int plain = -1;
  for (int i = 0; i < w().events().rowCount() && plain < 0; ++i)
    if (w().session().events()[w().events().eventAt(i)].suggestions.empty())
      plain = w().events().eventAt(i);
  ASSERT_GE(plain, 0);
  w().events().setCurrent(plain);
  const std::int64_t id = currentEventId();
  EXPECT_TRUE(w().labelPanel()->returnText().contains("0 on"))
      << w().labelPanel()->returnText().toStdString();
  key(Qt::Key_Return);
  EXPECT_NE(w().events().current(), plain);
  EXPECT_TRUE(confirmedInDatabase(id));
  EXPECT_TRUE(storedLabels(id).empty());
  // The keypad's Enter is the same key.
  show(stored_.partial);
  key(Qt::Key_Enter);
  EXPECT_EQ(storedLabels(stored_.partial), std::vector<std::string>{"moved"});
}

// Return while the comment is being edited stores the comment (docs/labeling-app.md) with what
// the boxes show, as a draft; the next Return confirms it.
TEST_F(SuggestionsTest, ReturnInTheCommentStoresItAndConfirmsNothing) {
  show(stored_.certain);
  key(Qt::Key_Return, Qt::ControlModifier);
  auto* edit = w().labelPanel()->commentEdit();
  ASSERT_TRUE(edit->hasFocus());
  QTest::keyClicks(edit, "check the video");
  QTest::keyClick(edit, Qt::Key_Return);
  EXPECT_FALSE(edit->hasFocus());
  auto db = readBack();
  auto a = db.annotation(stored_.certain, "tester");
  ASSERT_TRUE(a.ok() && a->has_value());
  EXPECT_EQ((*a)->comment, "check the video");
  EXPECT_EQ((*a)->labels, (std::vector<std::string>{"moved", "balldirection"}))
      << "what the boxes showed is stored with the comment";
  EXPECT_EQ(currentEventId(), stored_.certain);
  EXPECT_EQ(suggestionShown("moved"), "yes") << "still a draft";
  // With the keys back, Return confirms.
  key(Qt::Key_Return);
  EXPECT_NE(currentEventId(), stored_.certain);
  EXPECT_EQ(storedLabels(stored_.certain), (std::vector<std::string>{"moved", "balldirection"}));
  a = readBack().annotation(stored_.certain, "tester");
  ASSERT_TRUE(a.ok() && a->has_value());
  EXPECT_EQ((*a)->comment, "check the video") << "confirming kept the comment";
}

TEST_F(SuggestionsTest, FilterAndColumnShowWhichSuggestionsAreUncertain) {
  const int n = static_cast<int>(w().session().events().size());
  EventFilter f;
  f.suggested = EventFilter::Suggested::kUncertain;
  w().events().setFilter(f);
  EXPECT_EQ(w().events().rowCount(), 2);  // the uncertain and the partial one
  std::set<std::int64_t> shown;
  for (int r = 0; r < w().events().rowCount(); ++r)
    shown.insert(w().session().events()[w().events().eventAt(r)].event.id);
  EXPECT_EQ(shown, (std::set<std::int64_t>{stored_.uncertain, stored_.partial}));
  f.suggested = EventFilter::Suggested::kCertain;
  w().events().setFilter(f);
  ASSERT_EQ(w().events().rowCount(), 1);
  EXPECT_EQ(w().session().events()[w().events().eventAt(0)].event.id, stored_.certain);
  f.suggested = EventFilter::Suggested::kNone;
  w().events().setFilter(f);
  EXPECT_EQ(w().events().rowCount(), n - 3);
  // Suggestions and the labeled filter combine.
  f.suggested = EventFilter::Suggested::kUncertain;
  f.labeled = EventFilter::Labeled::kUnlabeled;
  w().events().setFilter(f);
  EXPECT_EQ(w().events().rowCount(), 2);
  w().events().setFilter({});
  EXPECT_EQ(w().events().rowCount(), n);

  // The column: "certain", or how many labels are uncertain.
  const auto cell = [this](std::int64_t id) {
    const int row = w().events().rowOf(indexOf(id));
    return w()
        .events()
        .data(w().events().index(row, EventListModel::kSuggestions), Qt::DisplayRole)
        .toString()
        .toStdString();
  };
  EXPECT_EQ(cell(stored_.certain), "certain");
  EXPECT_EQ(cell(stored_.uncertain), "2 uncertain");  // oppgoal unknown, fall 0.60
  EXPECT_EQ(cell(stored_.partial), "14 uncertain");   // only moved has one
  EXPECT_EQ(w().events()
                .headerData(EventListModel::kSuggestions, Qt::Horizontal, Qt::DisplayRole)
                .toString(),
            "Suggestions");

  // "Next unlabeled" means not confirmed by this person, suggestions or not.
  show(stored_.certain);
  key(Qt::Key_Return);  // confirms it
  for (int i = 0; i < n; ++i) {
    w().events().setCurrent(i);
    ASSERT_TRUE(w().events().nextUnlabeled());
    const auto& e = w().session().events()[w().events().current()];
    EXPECT_FALSE(e.labeled);
    EXPECT_NE(e.event.id, stored_.certain);
  }
  const int uncertainAt = indexOf(stored_.uncertain);
  w().events().setCurrent(uncertainAt > 0 ? uncertainAt - 1 : n - 1);
  ASSERT_TRUE(w().events().nextUnlabeled());
  EXPECT_EQ(w().events().current(), uncertainAt) << "an event with suggestions is unlabeled";
}

}  // namespace
}  // namespace kicklab::app::test
