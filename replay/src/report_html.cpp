// The HTML report: tables plus charts drawn with QPainter on QImage, embedded as base64 PNG.

#include <QBuffer>
#include <QByteArray>
#include <QColor>
#include <QFont>
#include <QGuiApplication>

#include <QImage>
#include <QPainter>
#include <QPen>
#include <QRectF>
#include <cstdio>
#include <optional>
#include "kicklab/replay/offscreen_gui.h"

#include "kicklab/core/field.h"
#include "kicklab/replay/report.h"

namespace kicklab::replay {

namespace {

const QColor kGroupColors[] = {QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),
                               QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194)};

QColor groupColor(std::size_t g) {
  return kGroupColors[g % std::size(kGroupColors)];
}

QColor outcomeColor(KickOutcome o) {
  switch (o) {
    case KickOutcome::kFailed:
      return QColor(230, 150, 30);
    case KickOutcome::kDelocalized:
      return QColor(60, 120, 230);
    case KickOutcome::kPlusOne:
      return QColor(20, 200, 60);
    case KickOutcome::kZero:
      return QColor(200, 200, 200);
    case KickOutcome::kMinusOne:
      return QColor(220, 30, 30);
  }
  return Qt::white;
}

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

std::string fixed2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::optional<std::string> toPngDataUri(const QImage& image) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  if (!buffer.open(QIODevice::WriteOnly) || !image.save(&buffer, "PNG")) return std::nullopt;
  return "data:image/png;base64," + bytes.toBase64().toStdString();
}

// Bars of every share row, one per group, with Wilson interval whiskers.
QImage barChart(const Report& r) {
  std::vector<const ReportRow*> rows;
  for (const auto& row : r.rows) {
    if (!row.base.empty()) rows.push_back(&row);
  }
  const int width = 1100, height = 520, left = 60, right = 20, top = 50, bottom = 130;
  QImage image(width, height, QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  QFont font = p.font();
  font.setPixelSize(12);
  p.setFont(font);
  const double plotW = width - left - right, plotH = height - top - bottom;
  auto yOf = [&](double percent) { return top + plotH * (1.0 - percent / 100.0); };
  p.setPen(QColor(220, 220, 220));
  for (int t = 0; t <= 100; t += 20) {
    p.drawLine(QPointF(left, yOf(t)), QPointF(width - right, yOf(t)));
  }
  p.setPen(Qt::black);
  for (int t = 0; t <= 100; t += 20) {
    p.drawText(QRectF(0, yOf(t) - 8, left - 8, 16), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(t) + " %");
  }
  p.drawLine(QPointF(left, top), QPointF(left, top + plotH));
  p.drawLine(QPointF(left, top + plotH), QPointF(width - right, top + plotH));
  const double slot = plotW / std::max<std::size_t>(1, rows.size());
  const std::size_t ng = std::max<std::size_t>(1, r.groups.size());
  const double barW = slot * 0.8 / ng;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double x0 = left + i * slot + slot * 0.1;
    for (std::size_t g = 0; g < r.groups.size(); ++g) {
      const ShareCell& c = rows[i]->cells[g];
      const double x = x0 + g * barW;
      p.fillRect(QRectF(x, yOf(c.percent()), barW * 0.9, top + plotH - yOf(c.percent())),
                 groupColor(g));
      // Whisker: the Wilson 95 % interval.
      const double xm = x + barW * 0.45;
      p.setPen(QPen(Qt::black, 1.5));
      p.drawLine(QPointF(xm, yOf(100 * c.ci.low)), QPointF(xm, yOf(100 * c.ci.high)));
      p.drawLine(QPointF(xm - 4, yOf(100 * c.ci.low)), QPointF(xm + 4, yOf(100 * c.ci.low)));
      p.drawLine(QPointF(xm - 4, yOf(100 * c.ci.high)), QPointF(xm + 4, yOf(100 * c.ci.high)));
    }
    p.setPen(Qt::black);
    p.drawText(QRectF(left + i * slot, top + plotH + 6, slot, bottom - 10),
               Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap,
               QString::fromStdString(rows[i]->name + " (of " + rows[i]->base + ")"));
  }
  double lx = left;
  for (std::size_t g = 0; g < r.groups.size(); ++g) {
    p.fillRect(QRectF(lx, 18, 14, 14), groupColor(g));
    p.setPen(Qt::black);
    p.drawText(QPointF(lx + 20, 30), QString::fromStdString(r.groups[g]));
    lx += 30 + 8.0 * static_cast<double>(r.groups[g].size()) + 20;
  }
  p.drawText(QPointF(lx + 20, 30), "whiskers: Wilson 95 % interval");
  return image;
}

// Robot positions at the kicks on the field, coloured by outcome; one map per group.
QImage fieldMap(const Report& r, const std::string& group) {
  const core::FieldGeometry field;  // SPL 2015 geometry (9 m × 6 m)
  const double scale = 70.0, border = 0.7;
  const double fw = 2 * (field.xOpponentGoal + border), fh = 2 * (field.ySideline + border);
  const int width = static_cast<int>(fw * scale), height = static_cast<int>(fh * scale) + 40;
  QImage image(width, height, QImage::Format_ARGB32);
  image.fill(QColor(40, 130, 50));
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  auto px = [&](double x, double y) { return QPointF((x + fw / 2) * scale, (fh / 2 - y) * scale); };
  p.setPen(QPen(Qt::white, 3));
  p.setBrush(Qt::NoBrush);
  p.drawRect(
      QRectF(px(-field.xOpponentGoal, field.ySideline), px(field.xOpponentGoal, -field.ySideline)));
  p.drawLine(px(0, field.ySideline), px(0, -field.ySideline));
  for (double side : {-1.0, 1.0}) {
    const double gx = side * field.xOpponentGoal;
    p.setPen(QPen(side > 0 ? QColor(255, 230, 0) : QColor(120, 200, 255), 4));
    p.drawRect(
        QRectF(px(gx, field.goalHalfWidth), px(gx + side * field.goalDepth, -field.goalHalfWidth))
            .normalized());
  }
  p.setPen(QPen(Qt::black, 1));
  for (const KickPoint& k : r.kicks) {
    if (k.group != group) continue;
    p.setBrush(outcomeColor(k.outcome));
    p.drawEllipse(px(k.x, k.y), 5.0, 5.0);
  }
  QFont font = p.font();
  font.setPixelSize(13);
  p.setFont(font);
  double lx = 10;
  const double ly = height - 28;
  p.setPen(Qt::white);
  p.drawText(QPointF(lx, ly + 12), QString::fromStdString(group + ":"));
  lx += 12 + 8.0 * static_cast<double>(group.size());
  for (KickOutcome o : {KickOutcome::kPlusOne, KickOutcome::kZero, KickOutcome::kMinusOne,
                        KickOutcome::kFailed, KickOutcome::kDelocalized}) {
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(outcomeColor(o));
    p.drawEllipse(QPointF(lx + 6, ly + 7), 6.0, 6.0);
    p.setPen(Qt::white);
    const std::string text = toString(o);
    p.drawText(QPointF(lx + 16, ly + 12), QString::fromStdString(text));
    lx += 30 + 8.0 * static_cast<double>(text.size());
  }
  p.drawText(QPointF(width - 260, ly + 12), "opponent goal (yellow) on the right");
  return image;
}

}  // namespace

core::Result<std::string> formatReportHtml(const Report& r) {
  ensureOffscreenGui();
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
        html += " (" + formatPercent(c.percent()) + " %) [" + fixed2(100 * c.ci.low) + ", " +
                fixed2(100 * c.ci.high) + "]";
      }
      html += "</td>";
    }
    if (fisher) html += "<td class=\"n\">" + (row.fisherP ? formatP(*row.fisherP) : "") + "</td>";
    html += "</tr>\n";
  }
  html += "</table>\n<p>Cells: count (percentage of the base) [Wilson 95 % interval, %].</p>\n";
  auto bars = toPngDataUri(barChart(r));
  if (!bars) return core::Error{"report: cannot encode the bar chart as PNG"};
  html += "<img alt=\"Table 4.1 shares with Wilson 95 % intervals\" src=\"" + *bars + "\">\n";
  html += "<h2>Kick positions</h2>\n";
  for (const auto& g : r.groups) {
    auto map = toPngDataUri(fieldMap(r, g));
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
  if (!r.actions.empty()) {
    html +=
        "<h2>Logged vs replayed action</h2>\n<table><tr><th>Group</th><th>Parameter set</th>"
        "<th>Agree</th><th>Events</th><th>% [95 % CI]</th></tr>\n";
    for (const auto& a : r.actions) {
      html += "<tr><td>" + escape(a.group) + "</td><td>" + escape(a.parameterSet) +
              "</td><td class=\"n\">" + std::to_string(a.agree.count) + "</td><td class=\"n\">" +
              std::to_string(a.agree.base) + "</td><td class=\"n\">" +
              formatPercent(a.agree.percent()) + " [" + fixed2(100 * a.agree.ci.low) + ", " +
              fixed2(100 * a.agree.ci.high) + "]</td></tr>\n";
    }
    html += "</table>\n";
  }
  html += "</body></html>\n";
  return html;
}

}  // namespace kicklab::replay
