#pragma once
// Label suggestions for the app tests (issue 16), stored as `replay suggest` stores them: through
// db::Database::putSuggestions on the database file, before the app opens it. Three events of the
// demo game get them (the first three kick events by row id):
// - certain: every default15 label, moved yes 0.93 and balldirection yes 0.85, the rest no 0.90;
// - uncertain: oppgoal unknown, fall yes 0.60 (below kCertainConfidence), badView no 0.95, the
//   rest no 0.90;
// - partial: moved yes 0.99 only (the other labels have none, so it is uncertain too).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "kicklab/db/database.h"
#include "kicklab/labels/scheme.h"

namespace kicklab::app::test {

struct StoredSuggestions {
  std::int64_t certain = 0, uncertain = 0, partial = 0;  ///< event ids
};

inline constexpr const char* kMovedEvidence =
    "ball 1.20 m from where it was kicked 2.0 s later (kicker and 3 teammates agree)";
inline constexpr const char* kOppgoalEvidence = "no GameController log covers the kick";

inline StoredSuggestions storeSuggestions(const std::string& path) {
  StoredSuggestions out;
  auto db = db::Database::open(path);
  if (!db) {
    ADD_FAILURE() << db.error();
    return out;
  }
  auto scheme = labels::ensureLabelScheme(*db, "default15");
  auto games = db->games();
  if (!scheme || !games || games->empty()) {
    ADD_FAILURE() << "no default15 scheme or no game in " << path;
    return out;
  }
  std::vector<std::int64_t> ids;
  auto logs = db->robotLogs(games->front().id);
  if (!logs) {
    ADD_FAILURE() << logs.error();
    return out;
  }
  for (const auto& l : *logs) {
    auto events = db->kickEvents(l.id);
    if (!events) {
      ADD_FAILURE() << events.error();
      return out;
    }
    for (const auto& e : *events) ids.push_back(e.id);
  }
  std::sort(ids.begin(), ids.end());
  if (ids.size() < 3) {
    ADD_FAILURE() << "the demo game has fewer than 3 kick events";
    return out;
  }
  out = {ids[0], ids[1], ids[2]};
  const auto make = [](std::int64_t id, const std::string& key, db::SuggestedValue value,
                       double confidence, const std::string& evidence) {
    return db::Suggestion{id, key, value, confidence, evidence, "test-rules v1"};
  };
  std::vector<db::Suggestion> certain, uncertain;
  for (const auto& label : scheme->labels) {
    const std::string& k = label.key;
    if (k == "moved")
      certain.push_back(make(out.certain, k, db::SuggestedValue::kYes, 0.93, kMovedEvidence));
    else if (k == "balldirection")
      certain.push_back(make(out.certain, k, db::SuggestedValue::kYes, 0.85, "ball went forward"));
    else
      certain.push_back(make(out.certain, k, db::SuggestedValue::kNo, 0.90, "no evidence of it"));
    if (k == "oppgoal")
      uncertain.push_back(
          make(out.uncertain, k, db::SuggestedValue::kUnknown, 0.0, kOppgoalEvidence));
    else if (k == "fall")
      uncertain.push_back(
          make(out.uncertain, k, db::SuggestedValue::kYes, 0.60, "fall_down_state for 0.3 s"));
    else if (k == "badView")
      uncertain.push_back(make(out.uncertain, k, db::SuggestedValue::kNo, 0.95, "ball in view"));
    else
      uncertain.push_back(make(out.uncertain, k, db::SuggestedValue::kNo, 0.90, "no evidence"));
  }
  const std::vector<db::Suggestion> partial{
      make(out.partial, "moved", db::SuggestedValue::kYes, 0.99, "ball rolled 3 m")};
  for (const auto& [id, set] :
       {std::pair{out.certain, certain}, std::pair{out.uncertain, uncertain},
        std::pair{out.partial, partial}})
    if (auto s = db->putSuggestions(id, set); !s) ADD_FAILURE() << s.error();
  return out;
}

}  // namespace kicklab::app::test
