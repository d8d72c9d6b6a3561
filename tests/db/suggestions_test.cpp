// Label suggestions (schema v6, issue 16): replaced per event in one transaction, idempotent,
// audited, apart from people's annotations, and refused when nonsensical.

#include <gtest/gtest.h>

#include <cmath>

#include "backends.h"
#include "db_fixture.h"
#include "kicklab/db/database.h"

namespace kicklab::db {
namespace {

Suggestion make(std::int64_t event, const std::string& key, SuggestedValue v, double c,
                const std::string& evidence = "test evidence") {
  return {event, key, v, c, evidence, "default v1"};
}

class Suggestions : public test::OnBothBackends {};
INSTANTIATE_TEST_SUITE_P(Both, Suggestions,
                         ::testing::Values(test::Backend::kSqlite, test::Backend::kPostgres),
                         test::backendName);

std::size_t auditRows(Database& db) {
  auto a = db.audit();
  EXPECT_TRUE(a) << a.error();
  return a ? a->size() : 0;
}

TEST_P(Suggestions, StoredReadBackAndRecomputedIdempotently) {
  auto db = Database::open(store_.spec());
  ASSERT_TRUE(db) << db.error();
  const auto s = test::seed(*db);
  const std::int64_t e = s.events[0];
  const std::vector<Suggestion> first = {make(e, "oppgoal", SuggestedValue::kYes, 0.95),
                                         make(e, "moved", SuggestedValue::kNo, 0.8),
                                         make(e, "delocalized", SuggestedValue::kUnknown, 0.0)};
  const std::size_t before = auditRows(*db);
  ASSERT_TRUE(db->putSuggestions(e, first));
  EXPECT_EQ(auditRows(*db), before + 3);
  auto back = db->suggestions(e);
  ASSERT_TRUE(back) << back.error();
  ASSERT_EQ(back->size(), 3u);
  EXPECT_EQ((*back)[0].key, "delocalized");
  EXPECT_EQ((*back)[0].value, SuggestedValue::kUnknown);
  EXPECT_EQ((*back)[2].key, "oppgoal");
  EXPECT_DOUBLE_EQ((*back)[2].confidence, 0.95);
  EXPECT_EQ((*back)[2].evidence, "test evidence");
  EXPECT_EQ((*back)[2].rules, "default v1");

  // The same again: nothing written.
  ASSERT_TRUE(db->putSuggestions(e, first));
  EXPECT_EQ(auditRows(*db), before + 3);

  // One changed, one gone: two audit rows, by the reserved annotator.
  ASSERT_TRUE(db->putSuggestions(e, {make(e, "oppgoal", SuggestedValue::kNo, 0.7),
                                     make(e, "moved", SuggestedValue::kNo, 0.8)}));
  auto audit = db->audit();
  ASSERT_TRUE(audit);
  ASSERT_EQ(audit->size(), before + 5);
  EXPECT_EQ(audit->back().actor, kSuggestionAnnotator);
  EXPECT_EQ(audit->back().action, "suggest");
  back = db->suggestions(e);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), 2u);
  auto all = db->allSuggestions();
  ASSERT_TRUE(all);
  EXPECT_EQ(all->size(), 2u);
}

TEST_P(Suggestions, NeverTouchAnnotations) {
  auto db = Database::open(store_.spec());
  ASSERT_TRUE(db);
  const auto s = test::seed(*db);
  const AnnotationRef anna{s.events[1], "anna", "test"};
  ASSERT_TRUE(db->setLabel(anna, "moved", true));
  ASSERT_TRUE(
      db->putSuggestions(s.events[1], {make(s.events[1], "moved", SuggestedValue::kNo, 1)}));
  auto a = db->annotation(s.events[1], "anna");
  ASSERT_TRUE(a && *a);
  EXPECT_EQ((*a)->labels, std::vector<std::string>{"moved"});
  auto all = db->annotations(s.events[1]);
  ASSERT_TRUE(all);
  EXPECT_EQ(all->size(), 1u);
}

TEST_P(Suggestions, NonsenseIsRefusedAndChangesNothing) {
  auto db = Database::open(store_.spec());
  ASSERT_TRUE(db);
  const auto s = test::seed(*db);
  const std::int64_t e = s.events[0];
  ASSERT_TRUE(db->putSuggestions(e, {make(e, "moved", SuggestedValue::kYes, 0.9)}));
  const std::size_t before = auditRows(*db);
  for (double bad : {-0.1, 1.5, std::nan("")}) {
    auto r = db->putSuggestions(e, {make(e, "moved", SuggestedValue::kNo, bad)});
    EXPECT_FALSE(r);
    EXPECT_NE(r.error().find("confidence"), std::string::npos) << r.error();
  }
  auto dup = db->putSuggestions(
      e, {make(e, "moved", SuggestedValue::kNo, 1), make(e, "moved", SuggestedValue::kYes, 1)});
  ASSERT_FALSE(dup);
  EXPECT_NE(dup.error().find("moved: suggested twice"), std::string::npos) << dup.error();
  auto unknown = db->putSuggestions(9999, {make(9999, "moved", SuggestedValue::kNo, 1)});
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().find("no kick event with id 9999"), std::string::npos);
  auto other = db->putSuggestions(e, {make(s.events[1], "moved", SuggestedValue::kNo, 1)});
  EXPECT_FALSE(other);
  EXPECT_EQ(auditRows(*db), before);
  auto back = db->suggestions(e);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), 1u);
  EXPECT_EQ((*back)[0].value, SuggestedValue::kYes);
}

TEST_P(Suggestions, TheReservedAnnotatorCannotLabel) {
  auto db = Database::open(store_.spec());
  ASSERT_TRUE(db);
  const auto s = test::seed(*db);
  auto r = db->setLabel({s.events[0], kSuggestionAnnotator, "test"}, "moved", true);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("reserved for suggestions"), std::string::npos) << r.error();
  auto p = db->putAnnotation({s.events[0], kSuggestionAnnotator, "test"}, {"moved"}, "");
  EXPECT_FALSE(p);
  auto a = db->annotations(s.events[0]);
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->empty());
}

TEST_P(Suggestions, AVersion5DatabaseMigratesKeepingItsAnnotations) {
  const std::string path = store_.spec();
  std::int64_t event = 0;
  {
    OpenOptions o;
    o.schemaVersion = 5;
    auto db = Database::open(path, o);
    ASSERT_TRUE(db) << db.error();
    const auto s = test::seed(*db);
    event = s.events[0];
    ASSERT_TRUE(db->setLabel({event, "anna", "test"}, "oppgoal", true));
  }
  auto db = Database::open(path);
  ASSERT_TRUE(db) << db.error();
  auto v = db->schemaVersion();
  ASSERT_TRUE(v);
  EXPECT_EQ(*v, kSchemaVersion);
  ASSERT_TRUE(db->putSuggestions(event, {make(event, "oppgoal", SuggestedValue::kYes, 0.9)}));
  auto a = db->annotation(event, "anna");
  ASSERT_TRUE(a && *a);
  EXPECT_EQ((*a)->labels, std::vector<std::string>{"oppgoal"});
}

}  // namespace
}  // namespace kicklab::db
