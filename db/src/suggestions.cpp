// Label suggestions (schema v6): stored apart from annotations, replaced per event in one
// transaction with an audit row per change (database.h).

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "database_impl.h"
#include "kicklab/db/database.h"

namespace kicklab::db {

std::string toString(SuggestedValue value) {
  switch (value) {
    case SuggestedValue::kYes:
      return "yes";
    case SuggestedValue::kNo:
      return "no";
    case SuggestedValue::kUnknown:
      return "unknown";
  }
  return "unknown";
}

Result<SuggestedValue> parseSuggestedValue(const std::string& text) {
  if (text == "yes") return SuggestedValue::kYes;
  if (text == "no") return SuggestedValue::kNo;
  if (text == "unknown") return SuggestedValue::kUnknown;
  return Error{"'" + text + "' is not a suggested value (yes, no, unknown)"};
}

namespace {

using detail::Query;

constexpr const char* kColumns = "event_id, label_key, value, confidence, evidence, rules";

Result<std::vector<Suggestion>> readSuggestions(Database::Impl& impl, std::int64_t eventId) {
  auto s = impl.prepare(std::string("SELECT ") + kColumns +
                            " FROM suggestions WHERE ?1 = 0 OR event_id = ?1 ORDER BY event_id, "
                            "label_key",
                        "read suggestions");
  if (!s) return Error{s.error()};
  Query q(*s);
  q.bind(1, eventId);
  std::vector<Suggestion> out;
  int rc = detail::kRow;
  while ((rc = q.step()) == detail::kRow) {
    Suggestion g;
    g.eventId = q.i64(0);
    g.key = q.text(1);
    auto value = parseSuggestedValue(q.text(2));
    if (!value) return impl.error("read suggestions", value.error());
    g.value = *value;
    g.confidence = q.f64(3);
    g.evidence = q.text(4);
    g.rules = q.text(5);
    out.push_back(std::move(g));
  }
  if (rc != detail::kDone) return impl.error("read suggestions");
  return out;
}

bool same(const Suggestion& a, const Suggestion& b) {
  return a.value == b.value && a.confidence == b.confidence && a.evidence == b.evidence &&
         a.rules == b.rules;
}

std::string describe(const Suggestion& g) {
  char confidence[16];
  std::snprintf(confidence, sizeof confidence, "%.2f", g.confidence);
  return toString(g.value) + " (" + confidence + ")";
}

}  // namespace

Result<std::vector<Suggestion>> Database::suggestions(std::int64_t eventId) {
  if (eventId == 0) return std::vector<Suggestion>{};
  return readSuggestions(*impl_, eventId);
}

Result<std::vector<Suggestion>> Database::allSuggestions() {
  return readSuggestions(*impl_, 0);
}

Status Database::putSuggestions(std::int64_t eventId, const std::vector<Suggestion>& wanted) {
  const std::string what = "suggestions of event " + std::to_string(eventId);
  std::map<std::string, const Suggestion*> byKey;
  for (const Suggestion& g : wanted) {
    if (g.eventId != eventId)
      return impl_->error(what, "a suggestion of event " + std::to_string(g.eventId));
    if (g.key.empty()) return impl_->error(what, "a suggestion without a label key");
    if (!std::isfinite(g.confidence) || g.confidence < 0.0 || g.confidence > 1.0)
      return impl_->error(
          what, g.key + ": confidence " + std::to_string(g.confidence) + " is not in 0..1");
    if (!byKey.emplace(g.key, &g).second) return impl_->error(what, g.key + ": suggested twice");
  }
  auto tx = begin();
  if (!tx) return Error{tx.error()};
  {
    auto s = impl_->prepare("SELECT 1 FROM kick_events WHERE id = ?1", "find kick event");
    if (!s) return Error{s.error()};
    Query q(*s);
    q.bind(1, eventId);
    const int rc = q.step();
    if (rc == detail::kDone)
      return impl_->error(what, "no kick event with id " + std::to_string(eventId));
    if (rc != detail::kRow) return impl_->error("find kick event");
  }
  auto stored = readSuggestions(*impl_, eventId);
  if (!stored) return Error{stored.error()};
  std::map<std::string, Suggestion> old;
  for (Suggestion& g : *stored) old.emplace(g.key, std::move(g));

  for (const auto& [key, g] : byKey) {
    const auto it = old.find(key);
    if (it != old.end() && same(it->second, *g)) continue;
    auto s = impl_->prepare(
        std::string("INSERT INTO suggestions(") + kColumns +
            ") VALUES(?1, ?2, ?3, ?4, ?5, ?6) ON CONFLICT(event_id, label_key) DO UPDATE SET "
            "value = excluded.value, confidence = excluded.confidence, evidence = "
            "excluded.evidence, rules = excluded.rules",
        "store suggestion");
    if (!s) return Error{s.error()};
    Query q(*s);
    q.bind(1, eventId).bind(2, key).bind(3, toString(g->value)).bind(4, g->confidence);
    q.bind(5, g->evidence).bind(6, g->rules);
    if (q.step() != detail::kDone) return impl_->error("store suggestion");
    const std::string detail = key + ": " +
                               (it == old.end() ? std::string("none") : describe(it->second)) +
                               " -> " + describe(*g) + "; " + g->evidence;
    if (auto a = impl_->audit(kSuggestionAnnotator, "suggest", "kick_event", eventId, detail); !a)
      return a;
  }
  for (const auto& [key, g] : old) {
    if (byKey.count(key)) continue;
    auto s = impl_->prepare("DELETE FROM suggestions WHERE event_id = ?1 AND label_key = ?2",
                            "remove suggestion");
    if (!s) return Error{s.error()};
    Query q(*s);
    q.bind(1, eventId).bind(2, key);
    if (q.step() != detail::kDone) return impl_->error("remove suggestion");
    if (auto a = impl_->audit(kSuggestionAnnotator, "suggest", "kick_event", eventId,
                              key + ": " + describe(g) + " -> none");
        !a)
      return a;
  }
  return tx->commit();
}

}  // namespace kicklab::db
