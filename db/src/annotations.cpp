// Annotations: label changes (each its own committed transaction with audit rows) and reads.

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "database_impl.h"
#include "kicklab/base/utf8.h"
#include "kicklab/db/database.h"
#include "kicklab/db/transaction.h"

namespace kicklab::db {

namespace {

using detail::Query;

struct SchemeLabels {
  std::int64_t schemeId = 0;
  std::map<std::string, std::int64_t> idByKey;
};

Result<SchemeLabels> schemeLabels(Database::Impl& impl, const std::string& scheme) {
  auto s = impl.prepare(
      "SELECT s.id, l.id, l.key FROM label_schemes s LEFT JOIN labels l ON l.scheme_id = s.id "
      "WHERE s.name = ?1",
      "read label scheme");
  if (!s) return Error{s.error()};
  Query q(*s);
  q.bind(1, scheme);
  SchemeLabels out;
  int rc = detail::kRow;
  bool found = false;
  while ((rc = q.step()) == detail::kRow) {
    found = true;
    out.schemeId = q.i64(0);
    if (!q.isNull(1)) out.idByKey.emplace(q.text(2), q.i64(1));
  }
  if (rc != detail::kDone) return impl.error("read label scheme " + scheme);
  if (!found) return impl.error("label change", "unknown label scheme '" + scheme + "'");
  return out;
}

// Finds or creates the annotation row of `ref`; checks the event exists and the scheme matches.
Result<std::int64_t> ensureAnnotation(Database::Impl& impl, const AnnotationRef& ref,
                                      std::int64_t schemeId) {
  if (ref.annotator.empty()) return impl.error("label change", "empty annotator name");
  if (ref.annotator == kSuggestionAnnotator)
    return impl.error("label change", std::string("annotator '") + kSuggestionAnnotator +
                                          "' is reserved for suggestions (replay suggest)");
  {
    auto s = impl.prepare(
        "SELECT a.id, a.scheme_id, s.name FROM annotations a JOIN label_schemes s ON s.id = "
        "a.scheme_id WHERE a.event_id = ?1 AND a.annotator = ?2",
        "find annotation");
    if (!s) return Error{s.error()};
    Query q(*s);
    q.bind(1, ref.eventId).bind(2, ref.annotator);
    const int rc = q.step();
    if (rc == detail::kRow) {
      if (q.i64(1) != schemeId) {
        return impl.error("label change", "annotation of event " + std::to_string(ref.eventId) +
                                              " by " + ref.annotator + " uses scheme '" +
                                              q.text(2) + "', not '" + ref.scheme + "'");
      }
      return q.i64(0);
    }
    if (rc != detail::kDone) return impl.error("find annotation");
  }
  {
    auto s = impl.prepare("SELECT 1 FROM kick_events WHERE id = ?1", "find kick event");
    if (!s) return Error{s.error()};
    Query q(*s);
    q.bind(1, ref.eventId);
    const int rc = q.step();
    if (rc == detail::kDone) {
      return impl.error("label change", "unknown kick event " + std::to_string(ref.eventId));
    }
    if (rc != detail::kRow) return impl.error("find kick event");
  }
  auto s = impl.prepare(
      "INSERT INTO annotations(event_id, annotator, scheme_id, updated_ms) VALUES(?1, ?2, ?3, ?4) "
      "RETURNING id",
      "create annotation");
  if (!s) return Error{s.error()};
  Query q(*s);
  q.bind(1, ref.eventId).bind(2, ref.annotator).bind(3, schemeId).bind(4, impl.nowMs());
  if (q.step() != detail::kRow) return impl.error("create annotation");
  const std::int64_t id = q.i64(0);
  while (q.step() == detail::kRow) {
  }
  return id;
}

Status touch(Database::Impl& impl, std::int64_t annotationId) {
  auto s = impl.prepare("UPDATE annotations SET updated_ms = ?2 WHERE id = ?1", "touch annotation");
  if (!s) return Error{s.error()};
  Query q(*s);
  q.bind(1, annotationId).bind(2, impl.nowMs());
  if (q.step() != detail::kDone) return impl.error("touch annotation");
  return Ok{};
}

// Sets or clears one label inside the caller's transaction; returns whether it changed.
Result<bool> applyLabel(Database::Impl& impl, const AnnotationRef& ref, std::int64_t annotationId,
                        std::int64_t labelId, const std::string& key, bool on) {
  auto s = impl.prepare(on ? "INSERT INTO annotation_labels(annotation_id, label_id) "
                             "VALUES(?1, ?2) ON CONFLICT DO NOTHING"
                           : "DELETE FROM annotation_labels WHERE annotation_id = ?1 AND "
                             "label_id = ?2",
                        on ? "set label" : "clear label");
  if (!s) return Error{s.error()};
  {
    Query q(*s);
    q.bind(1, annotationId).bind(2, labelId);
    if (q.step() != detail::kDone) return impl.error(on ? "set label " : "clear label " + key);
  }
  if (impl.changes() == 0) return false;
  if (auto a = impl.audit(ref.annotator, on ? "set_label" : "clear_label", "annotations",
                          annotationId, key);
      !a) {
    return Error{a.error()};
  }
  return true;
}

Result<bool> applyComment(Database::Impl& impl, const AnnotationRef& ref, std::int64_t annotationId,
                          const std::string& comment) {
  auto s = impl.prepare(
      "UPDATE annotations SET comment = ?2 WHERE id = ?1 AND comment IS DISTINCT FROM ?2",
      "set comment");
  if (!s) return Error{s.error()};
  {
    Query q(*s);
    q.bind(1, annotationId).bind(2, comment);
    if (q.step() != detail::kDone) return impl.error("set comment");
  }
  if (impl.changes() == 0) return false;
  if (auto a = impl.audit(ref.annotator, "set_comment", "annotations", annotationId, comment); !a) {
    return Error{a.error()};
  }
  return true;
}

Result<std::int64_t> labelId(Database::Impl& impl, const SchemeLabels& labels,
                             const AnnotationRef& ref, const std::string& key) {
  const auto it = labels.idByKey.find(key);
  if (it == labels.idByKey.end()) {
    return impl.error("label change", "unknown label '" + key + "' in scheme '" + ref.scheme + "'");
  }
  return it->second;
}

}  // namespace

Status Database::setLabel(const AnnotationRef& ref, const std::string& key, bool on) {
  auto tx = begin();
  if (!tx) return Error{tx.error()};
  auto labels = schemeLabels(*impl_, ref.scheme);
  if (!labels) return Error{labels.error()};
  auto label = labelId(*impl_, *labels, ref, key);
  if (!label) return Error{label.error()};
  auto annotationId = ensureAnnotation(*impl_, ref, labels->schemeId);
  if (!annotationId) return Error{annotationId.error()};
  auto changed = applyLabel(*impl_, ref, *annotationId, *label, key, on);
  if (!changed) return Error{changed.error()};
  if (*changed) {
    if (auto t = touch(*impl_, *annotationId); !t) return t;
  }
  return tx->commit();
}

Status Database::setComment(const AnnotationRef& ref, const std::string& comment) {
  if (base::firstInvalidUtf8(comment) != std::string_view::npos)
    return impl_->error("set comment", "the comment is not valid UTF-8");
  auto tx = begin();
  if (!tx) return Error{tx.error()};
  auto labels = schemeLabels(*impl_, ref.scheme);
  if (!labels) return Error{labels.error()};
  auto annotationId = ensureAnnotation(*impl_, ref, labels->schemeId);
  if (!annotationId) return Error{annotationId.error()};
  auto changed = applyComment(*impl_, ref, *annotationId, comment);
  if (!changed) return Error{changed.error()};
  if (*changed) {
    if (auto t = touch(*impl_, *annotationId); !t) return t;
  }
  return tx->commit();
}

Status Database::putAnnotation(const AnnotationRef& ref, const std::vector<std::string>& labels,
                               const std::string& comment) {
  if (base::firstInvalidUtf8(comment) != std::string_view::npos)
    return impl_->error("put annotation", "the comment is not valid UTF-8");
  auto tx = begin();
  if (!tx) return Error{tx.error()};
  auto scheme = schemeLabels(*impl_, ref.scheme);
  if (!scheme) return Error{scheme.error()};
  std::map<std::int64_t, std::string> wanted;
  for (const std::string& key : labels) {
    auto id = labelId(*impl_, *scheme, ref, key);
    if (!id) return Error{id.error()};
    wanted.emplace(*id, key);
  }
  auto annotationId = ensureAnnotation(*impl_, ref, scheme->schemeId);
  if (!annotationId) return Error{annotationId.error()};
  bool any = false;
  for (const auto& [key, id] : scheme->idByKey) {
    auto changed = applyLabel(*impl_, ref, *annotationId, id, key, wanted.count(id) > 0);
    if (!changed) return Error{changed.error()};
    any = any || *changed;
  }
  auto changed = applyComment(*impl_, ref, *annotationId, comment);
  if (!changed) return Error{changed.error()};
  if (any || *changed) {
    if (auto t = touch(*impl_, *annotationId); !t) return t;
  }
  return tx->commit();
}

Status Database::removeAnnotation(const AnnotationRef& ref) {
  auto tx = begin();
  if (!tx) return Error{tx.error()};
  std::int64_t annotationId = 0;
  {
    auto s = impl_->prepare("SELECT id FROM annotations WHERE event_id = ?1 AND annotator = ?2",
                            "find annotation");
    if (!s) return Error{s.error()};
    Query q(*s);
    q.bind(1, ref.eventId).bind(2, ref.annotator);
    const int rc = q.step();
    if (rc == detail::kDone) return tx->commit();  // nothing to remove
    if (rc != detail::kRow) return impl_->error("find annotation");
    annotationId = q.i64(0);
  }
  for (const char* sql : {"DELETE FROM annotation_labels WHERE annotation_id = ?1",
                          "DELETE FROM annotations WHERE id = ?1"}) {
    auto s = impl_->prepare(sql, "remove annotation");
    if (!s) return Error{s.error()};
    Query q(*s);
    q.bind(1, annotationId);
    if (q.step() != detail::kDone) return impl_->error("remove annotation");
  }
  if (auto a = impl_->audit(ref.annotator, "remove_annotation", "annotations", annotationId,
                            "event " + std::to_string(ref.eventId));
      !a) {
    return Error{a.error()};
  }
  return tx->commit();
}

Result<int> Database::moveAnnotations(std::int64_t from, std::int64_t to,
                                      const std::string& actor) {
  auto tx = begin();
  if (!tx) return Error{tx.error()};
  std::vector<std::pair<std::int64_t, std::string>> moving;
  {
    auto s = impl_->prepare(
        "SELECT id, annotator FROM annotations WHERE event_id = ?1 AND annotator NOT IN "
        "(SELECT annotator FROM annotations WHERE event_id = ?2) ORDER BY id",
        "find annotations to move");
    if (!s) return Error{s.error()};
    Query q(*s);
    q.bind(1, from).bind(2, to);
    int rc;
    while ((rc = q.step()) == detail::kRow) moving.emplace_back(q.i64(0), q.text(1));
    if (rc != detail::kDone) return impl_->error("find annotations to move");
  }
  for (const auto& [id, annotator] : moving) {
    auto s =
        impl_->prepare("UPDATE annotations SET event_id = ?2 WHERE id = ?1", "move annotation");
    if (!s) return Error{s.error()};
    {
      Query q(*s);
      q.bind(1, id).bind(2, to);
      if (q.step() != detail::kDone) return impl_->error("move annotation");
    }
    if (auto a = impl_->audit(
            actor, "move_annotation", "annotations", id,
            "event " + std::to_string(from) + " -> " + std::to_string(to) + " (" + annotator + ")");
        !a) {
      return Error{a.error()};
    }
  }
  if (auto c = tx->commit(); !c) return Error{c.error()};
  return static_cast<int>(moving.size());
}

Status Database::removeRobotLog(std::int64_t robotLogId, const std::string& actor) {
  auto tx = begin();
  if (!tx) return Error{tx.error()};
  std::string path;
  {
    auto s = impl_->prepare("SELECT path FROM robot_logs WHERE id = ?1", "find robot log");
    if (!s) return Error{s.error()};
    Query q(*s);
    q.bind(1, robotLogId);
    const int rc = q.step();
    if (rc == detail::kDone) return tx->commit();  // nothing to remove
    if (rc != detail::kRow) return impl_->error("find robot log");
    path = q.text(0);
  }
  std::int64_t events = 0, annotations = 0;
  {
    auto s = impl_->prepare(
        "SELECT (SELECT COUNT(*) FROM kick_events WHERE robot_log_id = ?1), (SELECT COUNT(*) "
        "FROM annotations a JOIN kick_events e ON e.id = a.event_id WHERE e.robot_log_id = ?1)",
        "count what a robot log holds");
    if (!s) return Error{s.error()};
    Query q(*s);
    q.bind(1, robotLogId);
    if (q.step() != detail::kRow) return impl_->error("count what a robot log holds");
    events = q.i64(0);
    annotations = q.i64(1);
  }
  // Children first: every table that refers to the log's events, then the events, then the log.
  for (const char* sql :
       {"DELETE FROM annotation_labels WHERE annotation_id IN (SELECT a.id FROM annotations a "
        "JOIN kick_events e ON e.id = a.event_id WHERE e.robot_log_id = ?1)",
        "DELETE FROM annotations WHERE event_id IN (SELECT id FROM kick_events WHERE "
        "robot_log_id = ?1)",
        "DELETE FROM suggestions WHERE event_id IN (SELECT id FROM kick_events WHERE "
        "robot_log_id = ?1)",
        "DELETE FROM replayed_decisions WHERE event_id IN (SELECT id FROM kick_events WHERE "
        "robot_log_id = ?1)",
        "DELETE FROM kick_events WHERE robot_log_id = ?1",
        "DELETE FROM sync_results WHERE robot_log_id = ?1",
        "DELETE FROM robot_logs WHERE id = ?1"}) {
    auto s = impl_->prepare(sql, "remove robot log");
    if (!s) return Error{s.error()};
    Query q(*s);
    q.bind(1, robotLogId);
    if (q.step() != detail::kDone) return impl_->error("remove robot log");
  }
  if (auto a = impl_->audit(actor, "remove_robot_log", "robot_logs", robotLogId,
                            path + ": " + std::to_string(events) + " events, " +
                                std::to_string(annotations) + " annotations");
      !a) {
    return Error{a.error()};
  }
  return tx->commit();
}

namespace {

// Label keys (scheme order) per annotation id, optionally only those of one event.
Result<std::map<std::int64_t, std::vector<std::string>>> labelsByAnnotation(Database::Impl& impl,
                                                                            std::int64_t eventId) {
  auto s = impl.prepare(
      "SELECT al.annotation_id, l.key FROM annotation_labels al JOIN labels l ON l.id = "
      "al.label_id JOIN annotations a ON a.id = al.annotation_id WHERE ?1 = 0 OR a.event_id = ?1 "
      "ORDER BY al.annotation_id, l.ord, l.key",
      "read annotation labels");
  if (!s) return Error{s.error()};
  Query q(*s);
  q.bind(1, eventId);
  std::map<std::int64_t, std::vector<std::string>> out;
  int rc = detail::kRow;
  while ((rc = q.step()) == detail::kRow) out[q.i64(0)].push_back(q.text(1));
  if (rc != detail::kDone) return impl.error("read annotation labels");
  return out;
}

Annotation readAnnotation(const Query& q, int c) {
  Annotation a;
  a.id = q.i64(c);
  a.eventId = q.i64(c + 1);
  a.annotator = q.text(c + 2);
  a.scheme = q.text(c + 3);
  a.comment = q.text(c + 4);
  a.updatedMs = q.i64(c + 5);
  return a;
}
const char* const kAnnotationColumns =
    "a.id, a.event_id, a.annotator, s.name, a.comment, a.updated_ms";

}  // namespace

Result<std::vector<Annotation>> Database::annotations(std::int64_t eventId) {
  auto labels = labelsByAnnotation(*impl_, eventId);
  if (!labels) return Error{labels.error()};
  auto s = impl_->prepare(std::string("SELECT ") + kAnnotationColumns +
                              " FROM annotations a JOIN label_schemes s ON s.id = a.scheme_id "
                              "WHERE a.event_id = ?1 ORDER BY a.annotator",
                          "list annotations");
  if (!s) return Error{s.error()};
  Query q(*s);
  q.bind(1, eventId);
  std::vector<Annotation> out;
  int rc = detail::kRow;
  while ((rc = q.step()) == detail::kRow) {
    out.push_back(readAnnotation(q, 0));
    out.back().labels = (*labels)[out.back().id];
  }
  if (rc != detail::kDone) return impl_->error("list annotations");
  return out;
}

Result<std::optional<Annotation>> Database::annotation(std::int64_t eventId,
                                                       const std::string& annotator) {
  auto all = annotations(eventId);
  if (!all) return Error{all.error()};
  for (auto& a : *all) {
    if (a.annotator == annotator) return std::optional<Annotation>(std::move(a));
  }
  return std::optional<Annotation>{};
}

Result<std::vector<EventAnnotation>> Database::eventAnnotations() {
  auto labels = labelsByAnnotation(*impl_, 0);
  if (!labels) return Error{labels.error()};
  const std::string sql =
      std::string("SELECT ") + detail::kGameColumnsOf +
      ", r.id, r.game_id, r.path, r.content_hash, r.player_number, r.robot_name, r.first_frame, "
      "r.last_frame, r.begin_ms, r.end_ms, e.id, e.robot_log_id, e.begin_frame, e.end_frame, "
      "e.begin_ms, e.end_ms, e.action, e.logged_best_action, e.pose_x, e.pose_y, e.pose_rot, "
      "e.ball_x, e.ball_y, " +
      kAnnotationColumns +
      " FROM annotations a JOIN label_schemes s ON s.id = a.scheme_id JOIN kick_events e ON "
      "e.id = a.event_id JOIN robot_logs r ON r.id = e.robot_log_id JOIN games g ON g.id = "
      "r.game_id ORDER BY g.name, g.half, r.player_number, r.path, e.begin_frame, a.annotator";
  auto s = impl_->prepare(sql, "list event annotations");
  if (!s) return Error{s.error()};
  Query q(*s);
  std::vector<EventAnnotation> out;
  int rc = detail::kRow;
  while ((rc = q.step()) == detail::kRow) {
    EventAnnotation ea;
    ea.game = detail::readGameAt(q, 0);
    ea.robotLog = detail::readRobotLogAt(q, 8);
    ea.event = detail::readKickEventAt(q, 18);
    ea.annotation = readAnnotation(q, 31);
    ea.annotation.labels = (*labels)[ea.annotation.id];
    out.push_back(std::move(ea));
  }
  if (rc != detail::kDone) return impl_->error("list event annotations");
  return out;
}

Result<std::vector<AuditEntry>> Database::audit(std::int64_t afterId) {
  auto s = impl_->prepare(
      "SELECT id, at_ms, actor, action, entity, entity_id, detail FROM audit WHERE id > ?1 "
      "ORDER BY id",
      "read audit");
  if (!s) return Error{s.error()};
  Query q(*s);
  q.bind(1, afterId);
  std::vector<AuditEntry> out;
  int rc = detail::kRow;
  while ((rc = q.step()) == detail::kRow) {
    out.push_back(
        AuditEntry{q.i64(0), q.i64(1), q.text(2), q.text(3), q.text(4), q.i64(5), q.text(6)});
  }
  if (rc != detail::kDone) return impl_->error("read audit");
  return out;
}

}  // namespace kicklab::db
