#include "kicklab/render/report_charts.h"

#include "qt_colour.h"

#include <QBuffer>
#include <QByteArray>
#include <QColor>
#include <QFont>
#include <QImage>
#include <QPainter>
#include <QPen>
#include <QRectF>
#include <algorithm>
#include <iterator>

#include "kicklab/core/field.h"
#include "kicklab/render/offscreen_gui.h"

namespace kicklab::render {
namespace {

const QColor kSeriesColors[] = {QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),
                                QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194)};

QColor seriesColor(std::size_t g) {
  return kSeriesColors[g % std::size(kSeriesColors)];
}

std::optional<std::string> toPng(const QImage& image) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  if (!buffer.open(QIODevice::WriteOnly) || !image.save(&buffer, "PNG")) return std::nullopt;
  return bytes.toStdString();
}

}  // namespace

std::optional<std::string> shareBarChartPng(const ShareBarChart& chart) {
  ensureOffscreenGui();
  const auto& rows = chart.categories;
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
  const std::size_t ng = std::max<std::size_t>(1, chart.series.size());
  const double barW = slot * 0.8 / ng;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double x0 = left + i * slot + slot * 0.1;
    for (std::size_t g = 0; g < chart.series.size() && g < rows[i].bars.size(); ++g) {
      const ShareBar& c = rows[i].bars[g];
      const double x = x0 + g * barW;
      p.fillRect(QRectF(x, yOf(c.percent), barW * 0.9, top + plotH - yOf(c.percent)),
                 seriesColor(g));
      const double xm = x + barW * 0.45;
      p.setPen(QPen(Qt::black, 1.5));
      p.drawLine(QPointF(xm, yOf(c.low)), QPointF(xm, yOf(c.high)));
      p.drawLine(QPointF(xm - 4, yOf(c.low)), QPointF(xm + 4, yOf(c.low)));
      p.drawLine(QPointF(xm - 4, yOf(c.high)), QPointF(xm + 4, yOf(c.high)));
    }
    p.setPen(Qt::black);
    p.drawText(QRectF(left + i * slot, top + plotH + 6, slot, bottom - 10),
               Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap,
               QString::fromStdString(rows[i].caption));
  }
  double lx = left;
  for (std::size_t g = 0; g < chart.series.size(); ++g) {
    p.fillRect(QRectF(lx, 18, 14, 14), seriesColor(g));
    p.setPen(Qt::black);
    p.drawText(QPointF(lx + 20, 30), QString::fromStdString(chart.series[g]));
    lx += 30 + 8.0 * static_cast<double>(chart.series[g].size()) + 20;
  }
  p.drawText(QPointF(lx + 20, 30), QString::fromStdString(chart.whiskerNote));
  p.end();
  return toPng(image);
}

std::optional<std::string> fieldDotsPng(const FieldDots& map) {
  ensureOffscreenGui();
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
  for (const Patch& d : map.dots) {
    p.setBrush(toQColor(d.colour));
    p.drawEllipse(px(d.x, d.y), 5.0, 5.0);
  }
  QFont font = p.font();
  font.setPixelSize(13);
  p.setFont(font);
  double lx = 10;
  const double ly = height - 28;
  p.setPen(Qt::white);
  p.drawText(QPointF(lx, ly + 12), QString::fromStdString(map.caption + ":"));
  lx += 12 + 8.0 * static_cast<double>(map.caption.size());
  for (const LegendEntry& e : map.legend) {
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(toQColor(e.colour));
    p.drawEllipse(QPointF(lx + 6, ly + 7), 6.0, 6.0);
    p.setPen(Qt::white);
    p.drawText(QPointF(lx + 16, ly + 12), QString::fromStdString(e.text));
    lx += 30 + 8.0 * static_cast<double>(e.text.size());
  }
  p.drawText(QPointF(width - 260, ly + 12), QString::fromStdString(map.note));
  p.end();
  return toPng(image);
}

}  // namespace kicklab::render
