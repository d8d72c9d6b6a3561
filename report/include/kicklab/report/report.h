#pragma once
// Label statistics report: the rows of thesis Table 4.1 (DESIGN.md §6) per group, with Wilson
// 95 % intervals and a two-sided Fisher exact test between two groups; inter-annotator agreement
// (Cohen's kappa for two annotators, Fleiss' kappa for more) with the disagreeing events; and
// agreement of the logged with the replayed action per group and parameter set.
//
// Counting: an event counts once one of its labels or its comment is set. When grouping by tag,
// event or robot, each event counts once with one annotation: the one of `primaryAnnotator` if
// given (events it did not label are left out), otherwise the alphabetically first annotator's.
// Grouping by annotator counts every annotation. Groups are sorted by name ("new" before "old").

#include <optional>
#include <string>
#include <vector>

#include "kicklab/core/result.h"
#include "kicklab/db/database.h"
#include "kicklab/report/stats.h"

namespace kicklab::report {

enum class GroupBy { kTag, kEvent, kRobot, kAnnotator };
enum class ReportFormat { kMarkdown, kCsv, kJson, kHtml };
core::Result<GroupBy> parseGroupBy(const std::string& text);
core::Result<ReportFormat> parseReportFormat(const std::string& text);
std::string toString(GroupBy g);

struct ReportOptions {
  GroupBy groupBy = GroupBy::kTag;
  std::string primaryAnnotator;  ///< empty: first annotator of each event
  /// The two groups the Fisher test compares; empty: the first two groups.
  std::string compareA, compareB;
};

/// k of base, its percentage and Wilson interval.
struct ShareCell {
  int count = 0;
  int base = 0;
  ProportionInterval ci;
  double percent() const { return base == 0 ? 0.0 : 100.0 * count / base; }
};

/// One row of Table 4.1: a cell per group.
struct ReportRow {
  std::string name;  ///< e.g. "Robot was localized"
  std::string base;  ///< "" for the total, else "N", "F" or "S"
  std::vector<ShareCell> cells;
  std::optional<double> fisherP;  ///< two-sided, between the compared groups
};

struct LabelAgreement {
  std::string key;
  int events = 0;      ///< events with >= 2 annotators
  int agreeing = 0;    ///< of them, where all annotators agree on this label
  std::string method;  ///< "cohen" or "fleiss"
  std::optional<double> kappa;
};

struct Disagreement {
  std::string game;  ///< "<game>-<half>"
  std::string robot;
  std::int64_t beginFrame = 0;
  std::string key;
  std::vector<std::string> yes, no;  ///< annotators
};

struct ActionAgreement {
  std::string group;
  std::string parameterSet;
  ShareCell agree;  ///< events whose replayed action equals the logged one
};

enum class KickOutcome { kFailed, kDelocalized, kPlusOne, kZero, kMinusOne };
std::string toString(KickOutcome o);

struct KickPoint {
  std::string group;
  double x = 0.0, y = 0.0;  ///< robot position at the kick (field, m)
  KickOutcome outcome = KickOutcome::kZero;
};

struct Report {
  GroupBy groupBy = GroupBy::kTag;
  std::vector<std::string> groups;
  std::string compareA, compareB;  ///< empty when fewer than two groups
  std::vector<ReportRow> rows;
  std::vector<LabelAgreement> agreement;
  std::vector<Disagreement> disagreements;
  std::vector<ActionAgreement> actions;
  std::vector<KickPoint> kicks;
};

core::Result<Report> buildReport(db::Database& db, const ReportOptions& options);

std::string formatReportMarkdown(const Report& report);
std::string formatReportCsv(const Report& report);
std::string formatReportJson(const Report& report);
/// One self-contained HTML file; charts are drawn with Qt (QPainter → PNG, embedded base64).
/// Creates an offscreen QGuiApplication (kept for the process) when none exists. Main thread only.
core::Result<std::string> formatReportHtml(const Report& report);
core::Result<std::string> formatReport(const Report& report, ReportFormat format);

/// "92.02": a percentage with two decimals.
std::string formatPercent(double percent);
/// p-values: 4 significant digits ("0.02956", "1.234e-05").
std::string formatP(double p);

}  // namespace kicklab::report
