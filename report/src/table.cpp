// Builds the report: Table 4.1 rows per group, annotator agreement, action agreement, kick map.

#include <algorithm>
#include <map>
#include <set>

#include "kicklab/labels/io.h"
#include "kicklab/report/report.h"

namespace kicklab::report {

using core::Error;

namespace {

struct Flags {
  std::set<std::string> on;
  bool has(const char* key) const { return on.count(key) != 0; }
};

bool labeled(const db::Annotation& a) {
  return !a.labels.empty() || !a.comment.empty();
}

std::string groupKey(const db::EventAnnotation& r, GroupBy by) {
  switch (by) {
    case GroupBy::kTag:
      return r.game.groupTag.empty() ? "(untagged)" : r.game.groupTag;
    case GroupBy::kEvent:
      return r.game.event.empty() ? "(no event)" : r.game.event;
    case GroupBy::kRobot:
      if (!r.robotLog.robotName.empty()) return r.robotLog.robotName;
      return r.robotLog.playerNumber != 0 ? "player " + std::to_string(r.robotLog.playerNumber)
                                          : r.robotLog.path;
    case GroupBy::kAnnotator:
      return r.annotation.annotator;
  }
  return {};
}

// The Table 4.1 predicates over one annotation (DESIGN.md §6).
struct Classified {
  bool localized, success, failed, opponent, technical, s, plus, zero, minus, oppOut;
};

Classified classify(const Flags& f) {
  Classified c{};
  c.localized = !f.has("delocalized");
  c.success = f.has("moved") && f.has("balldirection");
  c.failed = !c.success;
  c.opponent = c.failed && f.has("pushed");
  c.technical = c.failed && !f.has("pushed");
  c.s = c.success && c.localized;
  const bool toOpp = f.has("ballToOppGoal") || f.has("oppgoal");
  const bool toOwn = f.has("ballToOwnGoal");
  c.plus = c.s && toOpp;
  c.minus = c.s && toOwn;
  c.zero = c.s && !toOpp && !toOwn;
  c.oppOut = c.s && f.has("oppOut");
  return c;
}

KickOutcome outcomeOf(const Classified& c) {
  if (c.failed) return KickOutcome::kFailed;
  if (!c.s) return KickOutcome::kDelocalized;
  if (c.minus) return KickOutcome::kMinusOne;
  if (c.plus) return KickOutcome::kPlusOne;
  return KickOutcome::kZero;
}

}  // namespace

core::Result<GroupBy> parseGroupBy(const std::string& text) {
  if (text == "tag") return GroupBy::kTag;
  if (text == "event") return GroupBy::kEvent;
  if (text == "robot") return GroupBy::kRobot;
  if (text == "annotator") return GroupBy::kAnnotator;
  return Error{"--group-by " + text + ": expected tag, event, robot or annotator"};
}

core::Result<ReportFormat> parseReportFormat(const std::string& text) {
  if (text == "md" || text == "markdown") return ReportFormat::kMarkdown;
  if (text == "csv") return ReportFormat::kCsv;
  if (text == "json") return ReportFormat::kJson;
  if (text == "html") return ReportFormat::kHtml;
  return Error{"--format " + text + ": expected md, csv, json or html"};
}

std::string toString(GroupBy g) {
  switch (g) {
    case GroupBy::kTag:
      return "tag";
    case GroupBy::kEvent:
      return "event";
    case GroupBy::kRobot:
      return "robot";
    case GroupBy::kAnnotator:
      return "annotator";
  }
  return "tag";
}

std::string toString(KickOutcome o) {
  switch (o) {
    case KickOutcome::kFailed:
      return "failed";
    case KickOutcome::kDelocalized:
      return "delocalized";
    case KickOutcome::kPlusOne:
      return "+1";
    case KickOutcome::kZero:
      return "0";
    case KickOutcome::kMinusOne:
      return "-1";
  }
  return "0";
}

core::Result<Report> buildReport(db::Database& db, const ReportOptions& options) {
  auto all = db.eventAnnotations();
  if (!all) return Error{all.error()};

  // Rows that count: labeled; one per event unless grouping by annotator.
  std::vector<const db::EventAnnotation*> counted;
  std::map<std::int64_t, std::vector<const db::EventAnnotation*>> byEvent;
  std::set<std::int64_t> turns;
  for (const auto& r : *all) {
    if (!labeled(r.annotation)) continue;
    // Table 4.1 is about kicks: a labeled turn is left out (and counted apart), so one key on a
    // turn never makes it a kick of the table (issue 24).
    if (r.event.action == "turn") {
      turns.insert(r.event.id);
      continue;
    }
    byEvent[r.event.id].push_back(&r);
  }
  for (const auto& [eventId, rows] : byEvent) {
    if (options.groupBy == GroupBy::kAnnotator) {
      counted.insert(counted.end(), rows.begin(), rows.end());
    } else if (!options.primaryAnnotator.empty()) {
      for (const auto* r : rows) {
        if (r->annotation.annotator == options.primaryAnnotator) counted.push_back(r);
      }
    } else {
      counted.push_back(rows.front());  // rows are ordered by annotator
    }
  }

  Report report;
  report.groupBy = options.groupBy;
  report.turnsLeftOut = static_cast<int>(turns.size());
  std::set<std::string> groupSet;
  for (const auto* r : counted) groupSet.insert(groupKey(*r, options.groupBy));
  report.groups.assign(groupSet.begin(), groupSet.end());
  std::map<std::string, std::size_t> groupIndex;
  for (std::size_t g = 0; g < report.groups.size(); ++g) groupIndex[report.groups[g]] = g;

  const std::size_t ng = report.groups.size();
  struct Counts {
    int n = 0, localized = 0, success = 0, failed = 0, opponent = 0, technical = 0, s = 0, plus = 0,
        zero = 0, minus = 0, oppOut = 0;
  };
  std::vector<Counts> counts(ng);
  for (const auto* r : counted) {
    const std::size_t g = groupIndex.at(groupKey(*r, options.groupBy));
    const Flags f{{r->annotation.labels.begin(), r->annotation.labels.end()}};
    const Classified c = classify(f);
    Counts& k = counts[g];
    ++k.n;
    k.localized += c.localized;
    k.success += c.success;
    k.failed += c.failed;
    k.opponent += c.opponent;
    k.technical += c.technical;
    k.s += c.s;
    k.plus += c.plus;
    k.zero += c.zero;
    k.minus += c.minus;
    k.oppOut += c.oppOut;
    report.kicks.push_back({report.groups[g], r->event.poseX, r->event.poseY, outcomeOf(c)});
  }

  // Which two groups the Fisher test compares.
  std::optional<std::size_t> ia, ib;
  if (!options.compareA.empty() || !options.compareB.empty()) {
    const auto a = groupIndex.find(options.compareA), b = groupIndex.find(options.compareB);
    if (a == groupIndex.end() || b == groupIndex.end() || a == b) {
      return Error{"report: --compare " + options.compareA + "," + options.compareB +
                   ": expected two different groups of the report"};
    }
    ia = a->second;
    ib = b->second;
  } else if (ng >= 2) {
    ia = 0;
    ib = 1;
  }
  if (ia) {
    report.compareA = report.groups[*ia];
    report.compareB = report.groups[*ib];
  }

  struct RowDef {
    const char* name;
    const char* base;
    int Counts::*count;
    int Counts::*baseCount;
  };
  const RowDef defs[] = {
      {"Total number of kicks", "", &Counts::n, nullptr},
      {"Robot was localized", "N", &Counts::localized, &Counts::n},
      {"Successful execution", "N", &Counts::success, &Counts::n},
      {"Failed execution", "N", &Counts::failed, &Counts::n},
      {"Failed: opponent interference", "F", &Counts::opponent, &Counts::failed},
      {"Failed: technical failure", "F", &Counts::technical, &Counts::failed},
      {"Successful execution + localized", "N", &Counts::s, &Counts::n},
      {"+1 (ball towards opponent goal or goal)", "S", &Counts::plus, &Counts::s},
      {"0 (no improvement)", "S", &Counts::zero, &Counts::s},
      {"-1 (ball towards own goal)", "S", &Counts::minus, &Counts::s},
      {"Out at opponent goal line", "S", &Counts::oppOut, &Counts::s},
  };
  for (const RowDef& d : defs) {
    ReportRow row;
    row.name = d.name;
    row.base = d.base;
    for (const Counts& k : counts) {
      ShareCell cell;
      cell.count = k.*d.count;
      cell.base = d.baseCount != nullptr ? k.*d.baseCount : k.n;
      cell.ci = wilsonInterval(cell.count, cell.base);
      row.cells.push_back(cell);
    }
    if (ia && d.baseCount != nullptr) {
      const ShareCell& a = row.cells[*ia];
      const ShareCell& b = row.cells[*ib];
      row.fisherP = fisherExactTwoSided(a.count, a.base - a.count, b.count, b.base - b.count);
    }
    report.rows.push_back(std::move(row));
  }

  // Annotator agreement over events with >= 2 labeled annotations.
  std::vector<std::string> keys;
  std::set<std::string> schemes;
  for (const auto& [id, rows] : byEvent) {
    for (const auto* r : rows) schemes.insert(r->annotation.scheme);
  }
  for (const std::string& name : schemes) {
    auto s = db.labelScheme(name);
    if (!s) return Error{s.error()};
    if (!s->has_value()) continue;
    for (const auto& l : (*s)->labels) {
      if (std::find(keys.begin(), keys.end(), l.key) == keys.end()) keys.push_back(l.key);
    }
  }
  std::set<std::string> raters;
  bool alwaysTwo = true;
  std::vector<const std::vector<const db::EventAnnotation*>*> multi;
  for (const auto& [id, rows] : byEvent) {
    if (rows.size() < 2) continue;
    multi.push_back(&rows);
    alwaysTwo = alwaysTwo && rows.size() == 2;
    for (const auto* r : rows) raters.insert(r->annotation.annotator);
  }
  const bool cohen = alwaysTwo && raters.size() == 2;
  for (const std::string& key : keys) {
    if (multi.empty()) break;
    LabelAgreement la;
    la.key = key;
    la.method = cohen ? "cohen" : "fleiss";
    std::vector<std::pair<bool, bool>> pairs;
    std::vector<std::pair<int, int>> items;
    for (const auto* rows : multi) {
      Disagreement d;
      for (const auto* r : *rows) {
        const bool on = std::find(r->annotation.labels.begin(), r->annotation.labels.end(), key) !=
                        r->annotation.labels.end();
        (on ? d.yes : d.no).push_back(r->annotation.annotator);
      }
      ++la.events;
      items.emplace_back(static_cast<int>(d.yes.size()), static_cast<int>(d.no.size()));
      if (cohen) {
        // Rater order fixed by name so "first" and "second" are the same people throughout.
        const auto& first = *raters.begin();
        const auto* r0 = (*rows)[0]->annotation.annotator == first ? (*rows)[0] : (*rows)[1];
        const auto* r1 = r0 == (*rows)[0] ? (*rows)[1] : (*rows)[0];
        auto has = [&](const db::EventAnnotation* r) {
          return std::find(r->annotation.labels.begin(), r->annotation.labels.end(), key) !=
                 r->annotation.labels.end();
        };
        pairs.emplace_back(has(r0), has(r1));
      }
      if (d.yes.empty() || d.no.empty()) {
        ++la.agreeing;
      } else {
        const auto& r = *(*rows).front();
        d.game = labels::gameKey(r.game.name, r.game.half);
        d.robot = r.robotLog.robotName.empty() ? r.robotLog.path : r.robotLog.robotName;
        d.beginFrame = r.event.beginFrame;
        d.key = key;
        report.disagreements.push_back(std::move(d));
      }
    }
    la.kappa = cohen ? cohensKappa(pairs) : fleissKappa(items);
    report.agreement.push_back(std::move(la));
  }

  // Logged vs replayed action, per group and parameter set.
  auto decisions = db.allReplayedDecisions();
  if (!decisions) return Error{decisions.error()};
  std::map<std::int64_t, std::vector<const db::ReplayedDecision*>> decisionsOf;
  for (const auto& d : *decisions) decisionsOf[d.eventId].push_back(&d);
  std::map<std::pair<std::string, std::string>, ShareCell> agree;
  for (const auto* r : counted) {
    const auto it = decisionsOf.find(r->event.id);
    if (it == decisionsOf.end()) continue;
    const std::string logged =
        r->event.loggedBestAction.empty() ? r->event.action : r->event.loggedBestAction;
    if (logged.empty()) continue;
    for (const auto* d : it->second) {
      ShareCell& c = agree[{groupKey(*r, options.groupBy), d->parameterSet}];
      ++c.base;
      c.count += d->chosenAction == logged ? 1 : 0;
    }
  }
  for (auto& [key, cell] : agree) {
    cell.ci = wilsonInterval(cell.count, cell.base);
    report.actions.push_back({key.first, key.second, cell});
  }
  if (!options.suggestionsVersus.empty()) {
    auto c = compareSuggestions(db, options.suggestionsVersus);
    if (!c) return Error{c.error()};
    report.suggestions = std::move(*c);
  }
  return report;
}

}  // namespace kicklab::report
