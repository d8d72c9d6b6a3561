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
  /// Not empty: compare the label suggestions (annotator "auto", `replay suggest`) with this
  /// annotator's labels (SuggestionComparison).
  std::string suggestionsVersus;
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

/// The decided suggestions of one label whose confidence lies in [from, to) (the last bin
/// takes 1.0 too), and how many of them the person's label agreed with.
struct ReliabilityBin {
  double from = 0.0, to = 0.0;
  int suggestions = 0;
  int agreed = 0;
  double confidenceSum = 0.0;
  std::optional<double> meanConfidence() const;
  std::optional<double> share() const;  ///< agreed / suggestions
};

/// The bins of a reliability table: [0, 0.5), [0.5, 0.6), ..., [0.9, 1.0].
std::vector<ReliabilityBin> reliabilityBins();

/// Expected calibration error of `bins`: the suggestions' weighted mean of |share agreeing −
/// mean confidence| per bin; nullopt without suggestions.
std::optional<double> calibrationError(const std::vector<ReliabilityBin>& bins);

/// How far the suggestions agree with one person on one label, over the events the person
/// labeled. Counts compare decided suggestions (yes/no) with the person's label; `unknown`
/// counts the events the suggestion left to the person.
struct SuggestionAgreement {
  std::string key;
  int events = 0;
  int unknown = 0;
  int truePositive = 0, falsePositive = 0, falseNegative = 0, trueNegative = 0;
  int decided() const { return truePositive + falsePositive + falseNegative + trueNegative; }
  std::optional<double> agreement() const;  ///< (TP + TN) / decided
  std::optional<double> precision() const;  ///< TP / (TP + FP)
  std::optional<double> recall() const;     ///< TP / (TP + FN)
  std::optional<double> kappa;              ///< Cohen's, over the decided events
  /// The decided suggestions by confidence: does a confidence c agree c of the time?
  std::vector<ReliabilityBin> reliability = reliabilityBins();
};

/// One label where the suggestion and the person differ.
struct SuggestionDisagreement {
  std::string game;  ///< "<game>-<half>"
  std::string robot;
  std::int64_t beginFrame = 0;
  std::string key;
  bool suggested = false;  ///< the suggestion's value (yes = true)
  double confidence = 0.0;
  std::string evidence;
};

struct SuggestionComparison {
  std::string annotator;
  int events = 0;  ///< events the annotator labeled
  /// Labels the annotator set on those events (what labeling without suggestions takes), and
  /// the label changes still needed after accepting every event's suggestions (a decided
  /// suggestion that differs, or an unknown one the person set).
  int labelsSet = 0, changesAfterAccept = 0;
  std::vector<SuggestionAgreement> labels;
  std::vector<SuggestionDisagreement> disagreements;
  /// Every label's decided suggestions together, by confidence.
  std::vector<ReliabilityBin> reliability = reliabilityBins();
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
  std::optional<SuggestionComparison> suggestions;
  /// Labeled turn events (action "turn"): not kicks, left out of every row.
  int turnsLeftOut = 0;
};

core::Result<Report> buildReport(db::Database& db, const ReportOptions& options);
/// The suggestions against `annotator`'s labels; error when the annotator labeled nothing.
core::Result<SuggestionComparison> compareSuggestions(db::Database& db,
                                                      const std::string& annotator);

std::string formatReportMarkdown(const Report& report);
std::string formatReportCsv(const Report& report);
std::string formatReportJson(const Report& report);
/// One self-contained HTML file; charts are drawn with Qt (QPainter → PNG, embedded base64).
/// Creates an offscreen QGuiApplication (kept for the process) when none exists. Main thread only.
core::Result<std::string> formatReportHtml(const Report& report);
core::Result<std::string> formatReport(const Report& report, ReportFormat format);

/// "0.43": two decimals.
std::string formatFixed2(double v);
/// "92.02": a percentage with two decimals.
std::string formatPercent(double percent);
/// p-values: 4 significant digits ("0.02956", "1.234e-05").
std::string formatP(double p);

}  // namespace kicklab::report
