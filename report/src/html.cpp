// The HTML report: tables plus the charts of render/ (report_charts.h, drawn in the module of
// media.h), embedded as base64 PNG.

#include <cstddef>
#include <cstdio>
#include <optional>

#include "kicklab/base/base64.h"
#include "kicklab/media/media.h"
#include "kicklab/render/report_charts.h"
#include "kicklab/report/report.h"

namespace kicklab::report {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::optional<std::string> dataUri(const std::optional<std::string>& png) {
  if (!png) return std::nullopt;
  return "data:image/png;base64," + base::base64(*png);
}

render::Rgb outcomeColour(KickOutcome o) {
  switch (o) {
    case KickOutcome::kFailed:
      return {230, 150, 30};
    case KickOutcome::kDelocalized:
      return {60, 120, 230};
    case KickOutcome::kPlusOne:
      return {20, 200, 60};
    case KickOutcome::kZero:
      return {200, 200, 200};
    case KickOutcome::kMinusOne:
      return {220, 30, 30};
  }
  return {255, 255, 255};
}

// Bars of every share row, one per group, with Wilson interval whiskers.
render::ShareBarChart barChart(const Report& r) {
  render::ShareBarChart chart;
  chart.series = r.groups;
  chart.whiskerNote = "whiskers: Wilson 95 % interval";
  for (const auto& row : r.rows) {
    if (row.base.empty()) continue;
    render::ShareCategory category{row.name + " (of " + row.base + ")", {}};
    for (std::size_t g = 0; g < r.groups.size(); ++g) {
      const ShareCell& c = row.cells[g];
      category.bars.push_back({c.percent(), 100 * c.ci.low, 100 * c.ci.high});
    }
    chart.categories.push_back(std::move(category));
  }
  return chart;
}

// Robot positions at the kicks on the field, coloured by outcome; one map per group.
render::FieldDots fieldMap(const Report& r, const std::string& group) {
  render::FieldDots map;
  map.caption = group;
  map.note = "opponent goal (yellow) on the right";
  for (const KickPoint& k : r.kicks)
    if (k.group == group) map.dots.push_back({k.x, k.y, outcomeColour(k.outcome)});
  for (KickOutcome o : {KickOutcome::kPlusOne, KickOutcome::kZero, KickOutcome::kMinusOne,
                        KickOutcome::kFailed, KickOutcome::kDelocalized})
    map.legend.push_back({outcomeColour(o), toString(o)});
  return map;
}

std::string share(const std::optional<double>& v) {
  return v ? formatPercent(100 * *v) : "n/a";
}

// How far the suggestions agree with one person, per label, and where they differ.
std::string suggestionsHtml(const SuggestionComparison& c) {
  std::string html = "<h2>Suggestions (auto) against " + escape(c.annotator) + "</h2>\n<p>" +
                     std::to_string(c.events) + " events; labels " + escape(c.annotator) +
                     " set: " + std::to_string(c.labelsSet) +
                     "; label changes left after accepting the suggestions: " +
                     std::to_string(c.changesAfterAccept) +
                     ".</p>\n<table><tr><th>Label</th><th>Events</th><th>Unknown</th><th>"
                     "Agreement %</th><th>Precision %</th><th>Recall %</th><th>Kappa</th>"
                     "<th>ECE</th></tr>\n";
  const auto three = [](const std::optional<double>& v) {
    char t[32] = "n/a";
    if (v) std::snprintf(t, sizeof t, "%.3f", *v);
    return std::string(t);
  };
  for (const SuggestionAgreement& a : c.labels) {
    html += "<tr><td>" + escape(a.key) + "</td><td class=\"n\">" + std::to_string(a.events) +
            "</td><td class=\"n\">" + std::to_string(a.unknown) + "</td><td class=\"n\">" +
            share(a.agreement()) + "</td><td class=\"n\">" + share(a.precision()) +
            "</td><td class=\"n\">" + share(a.recall()) + "</td><td class=\"n\">" + three(a.kappa) +
            "</td><td class=\"n\">" + three(calibrationError(a.reliability)) + "</td></tr>\n";
  }
  html += "</table>\n<p>Reliability: do suggestions of confidence c agree with " +
          escape(c.annotator) + " c of the time? Expected calibration error over all labels: " +
          three(calibrationError(c.reliability)) +
          ".</p>\n<table><tr><th>Label</th><th>Confidence</th><th>Suggestions</th><th>Mean "
          "confidence</th><th>Agreeing %</th></tr>\n";
  const auto rows = [&](const std::string& label, const std::vector<ReliabilityBin>& bins) {
    for (const ReliabilityBin& b : bins) {
      if (b.suggestions == 0) continue;
      html += "<tr><td>" + escape(label) + "</td><td>" + formatFixed2(b.from) + "-" +
              formatFixed2(b.to) + "</td><td class=\"n\">" + std::to_string(b.suggestions) +
              "</td><td class=\"n\">" + formatFixed2(*b.meanConfidence()) +
              "</td><td class=\"n\">" + share(b.share()) + "</td></tr>\n";
    }
  };
  for (const SuggestionAgreement& a : c.labels) rows(a.key, a.reliability);
  rows("all", c.reliability);
  html += "</table>\n";
  if (c.disagreements.empty()) return html;
  html +=
      "<table><tr><th>Game</th><th>Robot</th><th>Begin frame</th><th>Label</th><th>Suggested"
      "</th><th>" +
      escape(c.annotator) + "</th><th>Evidence</th></tr>\n";
  for (const SuggestionDisagreement& d : c.disagreements) {
    html += "<tr><td>" + escape(d.game) + "</td><td>" + escape(d.robot) + "</td><td class=\"n\">" +
            std::to_string(d.beginFrame) + "</td><td>" + escape(d.key) + "</td><td>" +
            (d.suggested ? "yes" : "no") + " (" + formatFixed2(d.confidence) + ")</td><td>" +
            (d.suggested ? "no" : "yes") + "</td><td>" + escape(d.evidence) + "</td></tr>\n";
  }
  return html + "</table>\n";
}

}  // namespace

core::Result<std::string> formatReportHtml(const Report& r) {
  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Kick label report</title>\n"
      "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin:1em "
      "0}td,th{border:1px solid #bbb;padding:4px 8px}td.n{text-align:right}th{background:#eee}"
      "</style></head><body>\n<h1>Kick label report</h1>\n<p>Grouped by " +
      toString(r.groupBy) + ".</p>\n<h2>Table 4.1</h2>\n<table><tr><th>Row</th><th>Base</th>";
  for (const auto& g : r.groups) html += "<th>" + escape(g) + "</th>";
  const bool fisher = !r.compareA.empty();
  if (fisher) html += "<th>p (Fisher, " + escape(r.compareA + " vs " + r.compareB) + ")</th>";
  html += "</tr>\n";
  for (const ReportRow& row : r.rows) {
    html += "<tr><td>" + escape(row.name) + "</td><td>" +
            (row.base.empty() ? "N" : "share of " + row.base) + "</td>";
    for (const ShareCell& c : row.cells) {
      html += "<td class=\"n\">" + std::to_string(c.count);
      if (!row.base.empty()) {
        html += " (" + formatPercent(c.percent()) + " %) [" + formatFixed2(100 * c.ci.low) + ", " +
                formatFixed2(100 * c.ci.high) + "]";
      }
      html += "</td>";
    }
    if (fisher) html += "<td class=\"n\">" + (row.fisherP ? formatP(*row.fisherP) : "") + "</td>";
    html += "</tr>\n";
  }
  html += "</table>\n<p>Cells: count (percentage of the base) [Wilson 95 % interval, %].</p>\n";
  // The charts are drawn by the video and chart module, loaded only for HTML (media.h).
  auto loaded = media::load();
  if (!loaded) return core::Error{"cannot draw the charts: " + loaded.error()};
  const media::Media& charts = **loaded;
  auto bars = dataUri(charts.shareBarChartPng(barChart(r)));
  if (!bars) return core::Error{"report: cannot encode the bar chart as PNG"};
  html += "<img alt=\"Table 4.1 shares with Wilson 95 % intervals\" src=\"" + *bars + "\">\n";
  html += "<h2>Kick positions</h2>\n";
  for (const auto& g : r.groups) {
    auto map = dataUri(charts.fieldDotsPng(fieldMap(r, g)));
    if (!map) return core::Error{"report: cannot encode the field map as PNG"};
    html += "<h3>" + escape(g) + "</h3>\n<img alt=\"kick positions of " + escape(g) + "\" src=\"" +
            *map + "\">\n";
  }
  if (!r.agreement.empty()) {
    html +=
        "<h2>Annotator agreement</h2>\n<table><tr><th>Label</th><th>Events</th><th>Agreeing"
        "</th><th>Kappa</th></tr>\n";
    for (const auto& a : r.agreement) {
      char k[32] = "n/a";
      if (a.kappa) std::snprintf(k, sizeof k, "%.3f", *a.kappa);
      html += "<tr><td>" + escape(a.key) + "</td><td class=\"n\">" + std::to_string(a.events) +
              "</td><td class=\"n\">" + std::to_string(a.agreeing) + "</td><td class=\"n\">" + k +
              " (" + a.method + ")</td></tr>\n";
    }
    html += "</table>\n";
    if (!r.disagreements.empty()) {
      html +=
          "<table><tr><th>Game</th><th>Robot</th><th>Begin frame</th><th>Label</th><th>Yes"
          "</th><th>No</th></tr>\n";
      for (const auto& d : r.disagreements) {
        std::string yes, no;
        for (const auto& a : d.yes) yes += (yes.empty() ? "" : ", ") + a;
        for (const auto& a : d.no) no += (no.empty() ? "" : ", ") + a;
        html += "<tr><td>" + escape(d.game) + "</td><td>" + escape(d.robot) +
                "</td><td class=\"n\">" + std::to_string(d.beginFrame) + "</td><td>" +
                escape(d.key) + "</td><td>" + escape(yes) + "</td><td>" + escape(no) +
                "</td></tr>\n";
      }
      html += "</table>\n";
    }
  }
  if (r.suggestions) html += suggestionsHtml(*r.suggestions);
  if (!r.actions.empty()) {
    html +=
        "<h2>Logged vs replayed action</h2>\n<table><tr><th>Group</th><th>Parameter set</th>"
        "<th>Agree</th><th>Events</th><th>% [95 % CI]</th></tr>\n";
    for (const auto& a : r.actions) {
      html += "<tr><td>" + escape(a.group) + "</td><td>" + escape(a.parameterSet) +
              "</td><td class=\"n\">" + std::to_string(a.agree.count) + "</td><td class=\"n\">" +
              std::to_string(a.agree.base) + "</td><td class=\"n\">" +
              formatPercent(a.agree.percent()) + " [" + formatFixed2(100 * a.agree.ci.low) + ", " +
              formatFixed2(100 * a.agree.ci.high) + "]</td></tr>\n";
    }
    html += "</table>\n";
  }
  html += "</body></html>\n";
  return html;
}

}  // namespace kicklab::report
