#include "kicklab/render/charts.h"

#include <QFont>
#include <QGuiApplication>

#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include "kicklab/render/offscreen_gui.h"
#include "qt_colour.h"

namespace kicklab::render {
namespace {

// A perceptually ordered blue → white → red ramp for t in [0, 1].
QColor ramp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const auto mix = [](double a, double b, double u) { return int(std::lround(a + (b - a) * u)); };
  if (t < 0.5) {
    const double u = t / 0.5;
    return QColor(mix(33, 247, u), mix(102, 247, u), mix(172, 247, u));
  }
  const double u = (t - 0.5) / 0.5;
  return QColor(mix(247, 178, u), mix(247, 24, u), mix(247, 43, u));
}

// Maps field metres to image pixels for one panel.
struct FieldView {
  double originX, originY, scale, margin;
  const core::FieldGeometry* field;
  QPointF toPixel(double x, double y) const {
    return {originX + (x + field->xOpponentGoal + margin) * scale,
            originY + (field->ySideline + margin - y) * scale};
  }
  double width() const { return 2 * (field->xOpponentGoal + margin) * scale; }
  double height() const { return 2 * (field->ySideline + margin) * scale; }
};

void drawFieldLines(QPainter& p, const FieldView& v) {
  const core::FieldGeometry& f = *v.field;
  p.setPen(QPen(QColor(40, 40, 40), 2));
  p.setBrush(Qt::NoBrush);
  p.drawRect(
      QRectF(v.toPixel(-f.xOpponentGoal, f.ySideline), v.toPixel(f.xOpponentGoal, -f.ySideline)));
  p.drawLine(v.toPixel(0, f.ySideline), v.toPixel(0, -f.ySideline));
  const double r = 0.75 * v.scale;
  p.drawEllipse(v.toPixel(0, 0), r, r);
  for (double s : {1.0, -1.0}) {
    const double x0 = s * f.xOpponentGoal, x1 = s * (f.xOpponentGoal + f.goalDepth);
    QPainterPath goal;
    goal.moveTo(v.toPixel(x0, f.goalHalfWidth));
    goal.lineTo(v.toPixel(x1, f.goalHalfWidth));
    goal.lineTo(v.toPixel(x1, -f.goalHalfWidth));
    goal.lineTo(v.toPixel(x0, -f.goalHalfWidth));
    p.setPen(QPen(s > 0 ? QColor(200, 160, 0) : QColor(60, 60, 200), 3));
    p.drawPath(goal);
  }
}

core::Status save(const QImage& image, const std::filesystem::path& png) {
  std::error_code ec;
  if (png.has_parent_path()) std::filesystem::create_directories(png.parent_path(), ec);
  if (!image.save(QString::fromStdString(png.string()), "PNG"))
    return core::Error{png.string() + ": cannot write PNG"};
  return core::Ok{};
}

}  // namespace

core::Status saveFieldHeatmap(const std::filesystem::path& png, const std::string& title,
                              const core::FieldGeometry& field, const FieldGrid& grid, double lo,
                              double hi) {
  ensureOffscreenGui();
  const FieldView v{20, 50, 80, 0.7, &field};
  QImage image(int(v.width()) + 140, int(v.height()) + 70, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  const double span = hi > lo ? hi - lo : 1.0;
  for (int iy = 0; iy < grid.ny; ++iy)
    for (int ix = 0; ix < grid.nx; ++ix) {
      const double value = grid.values[size_t(iy) * grid.nx + ix];
      if (!std::isfinite(value)) continue;
      const double x = grid.x0 + ix * grid.step, y = grid.y0 + iy * grid.step;
      const QPointF a = v.toPixel(x - grid.step / 2, y + grid.step / 2);
      const QPointF b = v.toPixel(x + grid.step / 2, y - grid.step / 2);
      p.fillRect(QRectF(a, b).adjusted(0, 0, 0.6, 0.6), ramp((value - lo) / span));
    }
  drawFieldLines(p, v);
  p.setPen(Qt::black);
  p.setFont(QFont("DejaVu Sans", 14));
  p.drawText(QPointF(20, 30), QString::fromStdString(title));
  // Colour bar.
  const double bx = v.originX + v.width() + 40, top = v.originY, h = v.height();
  for (int i = 0; i < int(h); ++i) p.fillRect(QRectF(bx, top + i, 24, 1), ramp(1.0 - i / h));
  p.setPen(QPen(Qt::black, 1));
  p.drawRect(QRectF(bx, top, 24, h));
  p.setFont(QFont("DejaVu Sans", 10));
  p.drawText(QPointF(bx - 4, top - 6), QString::number(hi, 'g', 3));
  p.drawText(QPointF(bx - 4, top + h + 16), QString::number(lo, 'g', 3));
  p.end();
  return save(image, png);
}

core::Status savePatchMaps(const std::filesystem::path& png, const std::string& title,
                           const core::FieldGeometry& field, const std::vector<PatchPanel>& panels,
                           double patchSize, const std::vector<LegendEntry>& legend) {
  ensureOffscreenGui();
  const double scale = 50, margin = 0.5;
  const FieldView proto{0, 0, scale, margin, &field};
  const int panelW = int(proto.width()) + 20;
  QImage image(int(panels.size()) * panelW + 20, int(proto.height()) + 120, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  p.setFont(QFont("DejaVu Sans", 14));
  p.setPen(Qt::black);
  p.drawText(QPointF(20, 28), QString::fromStdString(title));
  for (size_t k = 0; k < panels.size(); ++k) {
    const FieldView v{20.0 + double(k) * panelW, 70, scale, margin, &field};
    for (const Patch& patch : panels[k].patches) {
      const QPointF a = v.toPixel(patch.x - patchSize / 2, patch.y + patchSize / 2);
      const QPointF b = v.toPixel(patch.x + patchSize / 2, patch.y - patchSize / 2);
      p.fillRect(QRectF(a, b).adjusted(1, 1, -1, -1), toQColor(patch.colour));
    }
    drawFieldLines(p, v);
    p.setPen(Qt::black);
    p.setFont(QFont("DejaVu Sans", 12));
    p.drawText(QPointF(v.originX, 60), QString::fromStdString(panels[k].caption));
    // Start heading arrow in the panel's corner.
    const QPointF c(v.originX + v.width() - 30, 50);
    const double h = core::degToRad(panels[k].headingDeg);
    p.setPen(QPen(Qt::black, 2));
    p.drawLine(c, c + QPointF(18 * std::cos(h), -18 * std::sin(h)));
    p.drawEllipse(c, 4, 4);
  }
  double lx = 20;
  const double ly = 70 + proto.height() + 30;
  p.setFont(QFont("DejaVu Sans", 11));
  for (const LegendEntry& e : legend) {
    p.fillRect(QRectF(lx, ly - 12, 16, 16), toQColor(e.colour));
    p.setPen(Qt::black);
    p.drawText(QPointF(lx + 22, ly + 2), QString::fromStdString(e.text));
    lx += 30 + 8.0 * double(e.text.size());
  }
  p.end();
  return save(image, png);
}

core::Status saveLineChart(const std::filesystem::path& png, const std::string& title,
                           const std::string& xLabel, const std::string& yLabel,
                           const std::vector<double>& xs, const std::vector<double>& ys,
                           bool logX) {
  ensureOffscreenGui();
  if (xs.empty() || xs.size() != ys.size()) return core::Error{png.string() + ": no data to plot"};
  const int w = 800, h = 500, left = 100, right = 30, top = 50, bottom = 70;
  QImage image(w, h, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  const auto fx = [&](double x) { return logX ? std::log10(x) : x; };
  const double x0 = fx(xs.front()), x1 = fx(xs.back());
  const double yMax = std::max(1.0, *std::max_element(ys.begin(), ys.end()) * 1.1);
  const auto px = [&](double x) {
    return left + (fx(x) - x0) / (x1 > x0 ? x1 - x0 : 1) * (w - left - right);
  };
  const auto py = [&](double y) { return h - bottom - y / yMax * (h - top - bottom); };
  p.setPen(QPen(Qt::black, 1));
  p.drawLine(QPointF(left, h - bottom), QPointF(w - right, h - bottom));
  p.drawLine(QPointF(left, top), QPointF(left, h - bottom));
  p.setFont(QFont("DejaVu Sans", 10));
  for (double x : xs) {
    p.drawLine(QPointF(px(x), h - bottom), QPointF(px(x), h - bottom + 5));
    p.drawText(QPointF(px(x) - 10, h - bottom + 20), QString::number(x));
  }
  for (int i = 0; i <= 5; ++i) {
    const double y = yMax * i / 5;
    p.setPen(QPen(QColor(220, 220, 220), 1));
    p.drawLine(QPointF(left, py(y)), QPointF(w - right, py(y)));
    p.setPen(Qt::black);
    p.drawText(QPointF(left - 40, py(y) + 4), QString::number(std::lround(y)));
  }
  p.setPen(QPen(QColor(33, 102, 172), 2));
  for (size_t i = 1; i < xs.size(); ++i)
    p.drawLine(QPointF(px(xs[i - 1]), py(ys[i - 1])), QPointF(px(xs[i]), py(ys[i])));
  p.setBrush(QColor(33, 102, 172));
  for (size_t i = 0; i < xs.size(); ++i) {
    p.drawEllipse(QPointF(px(xs[i]), py(ys[i])), 4, 4);
    p.drawText(QPointF(px(xs[i]) + 6, py(ys[i]) - 6), QString::number(ys[i]));
  }
  p.setPen(Qt::black);
  p.setFont(QFont("DejaVu Sans", 13));
  p.drawText(QPointF(left, 30), QString::fromStdString(title));
  p.setFont(QFont("DejaVu Sans", 11));
  p.drawText(QPointF(w / 2 - 60, h - 20), QString::fromStdString(xLabel));
  p.save();
  p.translate(22, h / 2 + 60);
  p.rotate(-90);
  p.drawText(QPointF(0, 0), QString::fromStdString(yLabel));
  p.restore();
  p.end();
  return save(image, png);
}

}  // namespace kicklab::render
