// Report as Markdown, CSV and JSON.

#include <cstdio>
#include <nlohmann/json.hpp>

#include "kicklab/report/report.h"

namespace kicklab::report {

namespace {

std::string cellText(const ReportRow& row, const ShareCell& c) {
  if (row.base.empty()) return std::to_string(c.count);
  return std::to_string(c.count) + " (" + formatPercent(c.percent()) + " %) [" +
         formatFixed2(100 * c.ci.low) + ", " + formatFixed2(100 * c.ci.high) + "]";
}

std::string baseNote(const ReportRow& row) {
  return row.base.empty() ? "N" : "share of " + row.base;
}

std::string kappaText(const std::optional<double>& k) {
  if (!k) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", *k);
  return buf;
}

std::string csvQuote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string optionalPercent(const std::optional<double>& v) {
  return v ? formatPercent(100 * *v) : "n/a";
}

std::string eceText(const std::optional<double>& v) {
  if (!v) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", *v);
  return buf;
}

// "0.90-1.00"
std::string binText(const ReliabilityBin& b) {
  return formatFixed2(b.from) + "-" + formatFixed2(b.to);
}

std::string suggestionsMarkdown(const SuggestionComparison& c) {
  std::string out = "\n## Suggestions (auto) against " + c.annotator + "\n\n" +
                    std::to_string(c.events) + " events; labels " + c.annotator +
                    " set: " + std::to_string(c.labelsSet) +
                    "; label changes left after accepting the "
                    "suggestions: " +
                    std::to_string(c.changesAfterAccept) +
                    ".\n\n"
                    "| Label | Events | Unknown | Agreement % | Precision % | Recall % | Kappa | "
                    "ECE |\n"
                    "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const SuggestionAgreement& a : c.labels) {
    out += "| " + a.key + " | " + std::to_string(a.events) + " | " + std::to_string(a.unknown) +
           " | " + optionalPercent(a.agreement()) + " | " + optionalPercent(a.precision()) + " | " +
           optionalPercent(a.recall()) + " | " + kappaText(a.kappa) + " | " +
           eceText(calibrationError(a.reliability)) + " |\n";
  }
  out += "\nReliability: do suggestions of confidence c agree with " + c.annotator +
         " c of the time? Expected calibration error (ECE) over all labels: " +
         eceText(calibrationError(c.reliability)) +
         ".\n\n| Label | Confidence | Suggestions | Mean confidence | Agreeing % |\n"
         "|---|---|---:|---:|---:|\n";
  const auto rows = [&](const std::string& label, const std::vector<ReliabilityBin>& bins) {
    for (const ReliabilityBin& b : bins) {
      if (b.suggestions == 0) continue;
      out += "| " + label + " | " + binText(b) + " | " + std::to_string(b.suggestions) + " | " +
             formatFixed2(*b.meanConfidence()) + " | " + optionalPercent(b.share()) + " |\n";
    }
  };
  for (const SuggestionAgreement& a : c.labels) rows(a.key, a.reliability);
  rows("all", c.reliability);
  if (!c.disagreements.empty()) {
    out += "\nDisagreements:\n\n| Game | Robot | Begin frame | Label | Suggested | " + c.annotator +
           " | Evidence |\n|---|---|---:|---|---|---|---|\n";
    for (const SuggestionDisagreement& d : c.disagreements) {
      out += "| " + d.game + " | " + d.robot + " | " + std::to_string(d.beginFrame) + " | " +
             d.key + " | " + (d.suggested ? "yes" : "no") + " (" + formatFixed2(d.confidence) +
             ") | " + (d.suggested ? "no" : "yes") + " | " + d.evidence + " |\n";
    }
  }
  return out;
}

}  // namespace

std::string formatFixed2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string formatPercent(double percent) {
  return formatFixed2(percent);
}

std::string formatP(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, p >= 1e-4 ? "%.4g" : "%.3e", p);
  return buf;
}

std::string formatReportMarkdown(const Report& r) {
  std::string out = "# Kick label report\n\nGrouped by " + toString(r.groupBy) + ": " +
                    join(r.groups) + ".\n\n## Table 4.1\n\n| Row | Base |";
  for (const auto& g : r.groups) out += " " + g + " |";
  const bool fisher = !r.compareA.empty();
  if (fisher) out += " p (Fisher, " + r.compareA + " vs " + r.compareB + ") |";
  out += "\n|---|---|";
  for (std::size_t g = 0; g < r.groups.size(); ++g) out += "---:|";
  if (fisher) out += "---:|";
  out += "\n";
  for (const ReportRow& row : r.rows) {
    out += "| " + row.name + " | " + baseNote(row) + " |";
    for (const ShareCell& c : row.cells) out += " " + cellText(row, c) + " |";
    if (fisher) out += " " + (row.fisherP ? formatP(*row.fisherP) : std::string()) + " |";
    out += "\n";
  }
  out += "\nCells: count (percentage of the base) [Wilson 95 % interval, %].\n";
  if (r.turnsLeftOut > 0)
    out += "Turns are not kicks: " + std::to_string(r.turnsLeftOut) +
           " labeled turn event(s) left out.\n";
  if (!r.agreement.empty()) {
    out +=
        "\n## Annotator agreement\n\n| Label | Events (≥2 annotators) | Agreeing | Kappa |\n"
        "|---|---:|---:|---:|\n";
    for (const auto& a : r.agreement) {
      out += "| " + a.key + " | " + std::to_string(a.events) + " | " + std::to_string(a.agreeing) +
             " | " + kappaText(a.kappa) + " (" + a.method + ") |\n";
    }
    if (!r.disagreements.empty()) {
      out +=
          "\nDisagreements:\n\n| Game | Robot | Begin frame | Label | Yes | No |\n"
          "|---|---|---:|---|---|---|\n";
      for (const auto& d : r.disagreements) {
        out += "| " + d.game + " | " + d.robot + " | " + std::to_string(d.beginFrame) + " | " +
               d.key + " | " + join(d.yes) + " | " + join(d.no) + " |\n";
      }
    }
  }
  if (r.suggestions) out += suggestionsMarkdown(*r.suggestions);
  if (!r.actions.empty()) {
    out +=
        "\n## Logged vs replayed action\n\n| Group | Parameter set | Agree | Events | % "
        "[95 % CI] |\n|---|---|---:|---:|---:|\n";
    for (const auto& a : r.actions) {
      out += "| " + a.group + " | " + a.parameterSet + " | " + std::to_string(a.agree.count) +
             " | " + std::to_string(a.agree.base) + " | " + formatPercent(a.agree.percent()) +
             " [" + formatFixed2(100 * a.agree.ci.low) + ", " +
             formatFixed2(100 * a.agree.ci.high) + "] |\n";
    }
  }
  return out;
}

std::string formatReportCsv(const Report& r) {
  std::string out = "section,row,base,group,count,base_count,percent,ci_low,ci_high,fisher_p\n";
  for (const ReportRow& row : r.rows) {
    for (std::size_t g = 0; g < r.groups.size(); ++g) {
      const ShareCell& c = row.cells[g];
      out += "table41," + csvQuote(row.name) + "," + (row.base.empty() ? "" : row.base) + "," +
             csvQuote(r.groups[g]) + "," + std::to_string(c.count) + "," + std::to_string(c.base) +
             "," + formatPercent(c.percent()) + "," + formatFixed2(100 * c.ci.low) + "," +
             formatFixed2(100 * c.ci.high) + "," + (row.fisherP ? formatP(*row.fisherP) : "") +
             "\n";
    }
  }
  for (const auto& a : r.agreement) {
    out += "agreement," + csvQuote(a.key) + "," + a.method + ",," + std::to_string(a.agreeing) +
           "," + std::to_string(a.events) + ",,,," + kappaText(a.kappa) + "\n";
  }
  if (r.suggestions) {
    for (const SuggestionAgreement& a : r.suggestions->labels) {
      out += "suggestions," + csvQuote(a.key) + "," + csvQuote(r.suggestions->annotator) + ",," +
             std::to_string(a.truePositive + a.trueNegative) + "," + std::to_string(a.decided()) +
             "," + optionalPercent(a.agreement()) + ",,," + kappaText(a.kappa) + "\n";
    }
    const auto rows = [&](const std::string& label, const std::vector<ReliabilityBin>& bins) {
      for (const ReliabilityBin& b : bins) {
        if (b.suggestions == 0) continue;
        out += "reliability," + csvQuote(label) + "," + binText(b) + "," +
               csvQuote(r.suggestions->annotator) + "," + std::to_string(b.agreed) + "," +
               std::to_string(b.suggestions) + "," + optionalPercent(b.share()) + ",,,\n";
      }
      out += "calibration_error," + csvQuote(label) + ",," + csvQuote(r.suggestions->annotator) +
             ",,,," + eceText(calibrationError(bins)) + ",,\n";
    };
    for (const SuggestionAgreement& a : r.suggestions->labels) rows(a.key, a.reliability);
    rows("all", r.suggestions->reliability);
  }
  for (const auto& a : r.actions) {
    out += "actions," + csvQuote(a.parameterSet) + ",," + csvQuote(a.group) + "," +
           std::to_string(a.agree.count) + "," + std::to_string(a.agree.base) + "," +
           formatPercent(a.agree.percent()) + "," + formatFixed2(100 * a.agree.ci.low) + "," +
           formatFixed2(100 * a.agree.ci.high) + ",\n";
  }
  return out;
}

std::string formatReportJson(const Report& r) {
  using nlohmann::json;
  auto cellJson = [](const ShareCell& c) {
    return json{{"count", c.count},
                {"base", c.base},
                {"percent", c.percent()},
                {"ci95", {c.ci.low, c.ci.high}}};
  };
  json rows = json::array();
  for (const ReportRow& row : r.rows) {
    json cells = json::object();
    for (std::size_t g = 0; g < r.groups.size(); ++g) cells[r.groups[g]] = cellJson(row.cells[g]);
    json j{{"row", row.name}, {"base", row.base.empty() ? "total" : row.base}, {"groups", cells}};
    if (row.fisherP) j["fisher_p"] = *row.fisherP;
    rows.push_back(j);
  }
  json agreement = json::array();
  for (const auto& a : r.agreement) {
    agreement.push_back({{"label", a.key},
                         {"events", a.events},
                         {"agreeing", a.agreeing},
                         {"method", a.method},
                         {"kappa", a.kappa ? json(*a.kappa) : json(nullptr)}});
  }
  json disagreements = json::array();
  for (const auto& d : r.disagreements) {
    disagreements.push_back({{"game", d.game},
                             {"robot", d.robot},
                             {"begin_frame", d.beginFrame},
                             {"label", d.key},
                             {"yes", d.yes},
                             {"no", d.no}});
  }
  json actions = json::array();
  for (const auto& a : r.actions) {
    actions.push_back(
        {{"group", a.group}, {"parameter_set", a.parameterSet}, {"agree", cellJson(a.agree)}});
  }
  json j{{"group_by", toString(r.groupBy)},
         {"groups", r.groups},
         {"table41", rows},
         {"agreement", agreement},
         {"disagreements", disagreements},
         {"action_agreement", actions}};
  j["turns_left_out"] = r.turnsLeftOut;
  if (!r.compareA.empty()) j["compared"] = {r.compareA, r.compareB};
  if (r.suggestions) {
    const auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
    const auto reliability = [&](const std::vector<ReliabilityBin>& bins) {
      json out = json::array();
      for (const ReliabilityBin& b : bins)
        out.push_back({{"from", b.from},
                       {"to", b.to},
                       {"suggestions", b.suggestions},
                       {"agreed", b.agreed},
                       {"mean_confidence", opt(b.meanConfidence())},
                       {"share_agreeing", opt(b.share())}});
      return out;
    };
    json labels = json::array();
    for (const SuggestionAgreement& a : r.suggestions->labels) {
      labels.push_back({{"label", a.key},
                        {"events", a.events},
                        {"unknown", a.unknown},
                        {"true_positive", a.truePositive},
                        {"false_positive", a.falsePositive},
                        {"false_negative", a.falseNegative},
                        {"true_negative", a.trueNegative},
                        {"agreement", opt(a.agreement())},
                        {"precision", opt(a.precision())},
                        {"recall", opt(a.recall())},
                        {"kappa", opt(a.kappa)},
                        {"calibration_error", opt(calibrationError(a.reliability))},
                        {"reliability", reliability(a.reliability)}});
    }
    json disagreeing = json::array();
    for (const SuggestionDisagreement& d : r.suggestions->disagreements) {
      disagreeing.push_back({{"game", d.game},
                             {"robot", d.robot},
                             {"begin_frame", d.beginFrame},
                             {"label", d.key},
                             {"suggested", d.suggested},
                             {"confidence", d.confidence},
                             {"evidence", d.evidence}});
    }
    j["suggestions"] = {{"annotator", r.suggestions->annotator},
                        {"events", r.suggestions->events},
                        {"labels_set", r.suggestions->labelsSet},
                        {"changes_after_accept", r.suggestions->changesAfterAccept},
                        {"labels", labels},
                        {"calibration_error", opt(calibrationError(r.suggestions->reliability))},
                        {"reliability", reliability(r.suggestions->reliability)},
                        {"disagreements", disagreeing}};
  }
  return j.dump(2) + "\n";
}

core::Result<std::string> formatReport(const Report& report, ReportFormat format) {
  switch (format) {
    case ReportFormat::kMarkdown:
      return formatReportMarkdown(report);
    case ReportFormat::kCsv:
      return formatReportCsv(report);
    case ReportFormat::kJson:
      return formatReportJson(report);
    case ReportFormat::kHtml:
      return formatReportHtml(report);
  }
  return core::Error{"report: unknown format"};
}

}  // namespace kicklab::report
