#include "kicklab/pipeline/label_archive.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "kicklab/db/database.h"
#include "kicklab/db/transaction.h"

namespace kicklab::pipeline {
namespace {

bool isStandIn(const db::RobotLog& l) {
  return l.path.rfind(kLabelArchivePrefix, 0) == 0;
}

// An archive in frame numbers stores no times (labels/io.h: log times 0).
bool byFrame(const db::KickEvent& e) {
  return e.beginMs == 0 && e.endMs == 0;
}

// The event of `events` that archive event `a` names, or nullptr.
const db::KickEvent* counterpart(const db::KickEvent& a, const std::vector<db::KickEvent>& events) {
  const db::KickEvent* best = nullptr;
  double bestDistance = kToolTimeToleranceMs;
  for (const db::KickEvent& e : events) {
    if (e.action != a.action) continue;
    if (byFrame(a)) {
      if (e.beginFrame == a.beginFrame) return &e;
      continue;
    }
    const double d = std::abs(static_cast<double>(e.beginMs - a.beginMs));
    if (d <= bestDistance) {
      bestDistance = d;
      best = &e;
    }
  }
  return best;
}

}  // namespace

core::Result<std::vector<std::string>> joinLabelArchive(db::Database& db, std::int64_t gameId) {
  auto logs = db.robotLogs(gameId);
  if (!logs) return core::Error{logs.error()};
  std::vector<std::string> lines;
  std::set<std::int64_t> taken;
  for (const db::RobotLog& standIn : *logs) {
    if (!isStandIn(standIn)) continue;
    auto archived = db.kickEvents(standIn.id);
    if (!archived) return core::Error{archived.error()};
    std::vector<const db::KickEvent*> labeled;
    for (const db::KickEvent& a : *archived) {
      auto notes = db.annotations(a.id);
      if (!notes) return core::Error{notes.error()};
      if (!notes->empty()) labeled.push_back(&a);
    }
    // The imported log of which every labeled archive event names an event.
    std::vector<std::pair<std::int64_t, std::int64_t>> pairs;  // archive event, log event
    const db::RobotLog* target = nullptr;
    for (const db::RobotLog& l : *logs) {
      if (isStandIn(l) || taken.count(l.id) != 0) continue;
      auto events = db.kickEvents(l.id);
      if (!events) return core::Error{events.error()};
      std::vector<std::pair<std::int64_t, std::int64_t>> found;
      for (const db::KickEvent* a : labeled)
        if (const db::KickEvent* e = counterpart(*a, *events)) found.emplace_back(a->id, e->id);
      if (!labeled.empty() && found.size() == labeled.size()) {
        target = &l;
        pairs = std::move(found);
        break;
      }
    }
    if (labeled.empty()) {
      // No labels on it: the imported logs hold its kicks; nothing would be lost.
      const bool imported = std::any_of(logs->begin(), logs->end(),
                                        [](const db::RobotLog& l) { return !isStandIn(l); });
      if (!imported) continue;
      if (auto s = db.removeRobotLog(standIn.id, "import"); !s) return core::Error{s.error()};
      lines.push_back(standIn.path + ": removed (no labels on it; the imported logs hold its " +
                      std::to_string(archived->size()) + " events)");
      continue;
    }
    if (target == nullptr) {
      lines.push_back(standIn.path +
                      ": kept; no imported robot log of this game has kick "
                      "events where all of its " +
                      std::to_string(labeled.size()) +
                      " labeled events begin (same action, FrameInfo.time within 1/30 s)");
      continue;
    }
    taken.insert(target->id);
    auto tx = db.begin();
    if (!tx) return core::Error{tx.error()};
    int moved = 0, left = 0;
    for (const auto& [from, to] : pairs) {
      auto n = db.moveAnnotations(from, to, "import");
      if (!n) return core::Error{n.error()};
      moved += *n;
      auto rest = db.annotations(from);
      if (!rest) return core::Error{rest.error()};
      left += static_cast<int>(rest->size());
    }
    if (left == 0) {
      if (auto s = db.removeRobotLog(standIn.id, "import"); !s) return core::Error{s.error()};
    }
    if (auto c = tx->commit(); !c) return core::Error{c.error()};
    lines.push_back(
        standIn.path + ": joined to " + target->path + " (" + std::to_string(moved) +
        (moved == 1 ? " annotation" : " annotations") + " moved to its events" +
        (left == 0 ? ")"
                   : "; kept with " + std::to_string(left) +
                         " that the same annotators also made on the imported log's events)"));
  }
  return lines;
}

}  // namespace kicklab::pipeline
