#include "kicklab/render/field_renderer.h"

#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "field_camera.h"

namespace kicklab::render {
namespace {

using core::Vec2;
using Eigen::Vector3d;

constexpr double kRobotHeight = 0.58;
constexpr double kRobotWidth = 0.30;
constexpr double kGoalHeight = 0.8;

}  // namespace

struct FieldRenderer::State {
  core::FieldGeometry field;
  FieldCamera camera;
  QImage background;
  QImage frame;
};

FieldRenderer::FieldRenderer(const core::FieldGeometry& field, int width, int height)
    : state_(std::make_unique<State>(State{field, FieldCamera::standard(width, height),
                                           QImage(width, height, QImage::Format_RGB888),
                                           QImage(width, height, QImage::Format_RGB888)})) {
  drawBackground();
}

FieldRenderer::~FieldRenderer() = default;

void FieldRenderer::drawBackground() {
  state_->background.fill(QColor(60, 60, 66));
  QPainter p(&state_->background);
  p.setRenderHint(QPainter::Antialiasing);
  const auto pt = [&](double x, double y, double z = 0.0) {
    double u = 0, v = 0;
    state_->camera.project(Vector3d(x, y, z), u, v);
    return QPointF(u, v);
  };
  const double X = state_->field.xOpponentGoal, Y = state_->field.ySideline, border = 0.7;
  QPolygonF carpet;
  carpet << pt(-X - border, -Y - border) << pt(X + border, -Y - border)
         << pt(X + border, Y + border) << pt(-X - border, Y + border);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(34, 120, 48));
  p.drawPolygon(carpet);

  QPen line(QColor(235, 235, 235));
  line.setWidthF(2.5);
  p.setPen(line);
  p.setBrush(Qt::NoBrush);
  const auto segment = [&](double x0, double y0, double x1, double y1) {
    p.drawLine(pt(x0, y0), pt(x1, y1));
  };
  segment(-X, -Y, X, -Y);
  segment(X, -Y, X, Y);
  segment(X, Y, -X, Y);
  segment(-X, Y, -X, -Y);
  segment(0, -Y, 0, Y);
  for (const double s : {-1.0, 1.0}) {  // penalty areas 0.6 m deep, 2.2 m wide
    segment(s * X, -1.1, s * (X - 0.6), -1.1);
    segment(s * (X - 0.6), -1.1, s * (X - 0.6), 1.1);
    segment(s * (X - 0.6), 1.1, s * X, 1.1);
  }
  QPolygonF circle;
  for (int i = 0; i <= 48; ++i) {
    const double a = 2 * std::numbers::pi * i / 48;
    circle << pt(0.75 * std::cos(a), 0.75 * std::sin(a));
  }
  p.drawPolyline(circle);

  QPen goal(QColor(250, 250, 250));
  goal.setWidthF(4.0);
  p.setPen(goal);
  for (const double s : {-1.0, 1.0}) {
    const double x = s * X, xb = s * (X + state_->field.goalDepth), w = state_->field.goalHalfWidth;
    p.drawLine(pt(x, -w), pt(x, -w, kGoalHeight));
    p.drawLine(pt(x, w), pt(x, w, kGoalHeight));
    p.drawLine(pt(x, -w, kGoalHeight), pt(x, w, kGoalHeight));
    QPen net(QColor(200, 200, 200, 160));
    net.setWidthF(1.2);
    p.setPen(net);
    p.drawLine(pt(xb, -w), pt(xb, w));
    p.drawLine(pt(x, -w, kGoalHeight), pt(xb, -w));
    p.drawLine(pt(x, w, kGoalHeight), pt(xb, w));
    p.drawLine(pt(x, -w), pt(xb, -w));
    p.drawLine(pt(x, w), pt(xb, w));
    p.setPen(goal);
  }
}

RgbFrame FieldRenderer::render(const core::sim::CycleSnapshot& cycle) {
  state_->frame = state_->background.copy();
  QPainter p(&state_->frame);
  p.setRenderHint(QPainter::Antialiasing);

  struct Item {
    double depth;
    int robot;  // -1 = ball
  };
  std::vector<Item> items;
  items.push_back({state_->camera.depth(Vector3d(cycle.ball.x(), cycle.ball.y(), 0)), -1});
  for (size_t i = 0; i < cycle.robots.size(); ++i) {
    const Vec2& t = cycle.robots[i].pose.translation;
    items.push_back({state_->camera.depth(Vector3d(t.x(), t.y(), 0)), static_cast<int>(i)});
  }
  std::sort(items.begin(), items.end(),
            [](const Item& a, const Item& b) { return a.depth > b.depth; });

  QFont font = p.font();
  for (const Item& item : items) {
    if (item.robot < 0) {
      double u = 0, v = 0;
      if (!state_->camera.project(
              Vector3d(cycle.ball.x(), cycle.ball.y(), state_->field.ballRadius), u, v))
        continue;
      const double r =
          std::max(2.5, state_->camera.focal() * state_->field.ballRadius / item.depth);
      p.setPen(QPen(Qt::black, 1.0));
      p.setBrush(QColor(250, 250, 250));
      p.drawEllipse(QPointF(u, v), r, r);
      continue;
    }
    const auto& robot = cycle.robots[item.robot];
    const Vec2& t = robot.pose.translation;
    const bool fallen = robot.activity == core::sim::Activity::Fallen;
    double ub = 0, vb = 0, ut = 0, vt = 0;
    if (!state_->camera.project(Vector3d(t.x(), t.y(), 0), ub, vb) ||
        !state_->camera.project(Vector3d(t.x(), t.y(), fallen ? 0.15 : kRobotHeight), ut, vt))
      continue;
    const double halfWidth =
        state_->camera.focal() * (fallen ? kRobotHeight : kRobotWidth) / 2 / item.depth;
    const QColor team =
        robot.team == core::sim::Team::Home ? QColor(40, 90, 230) : QColor(225, 40, 40);
    const QRectF body(ub - halfWidth, vt, 2 * halfWidth, vb - vt);
    p.setPen(QPen(QColor(20, 20, 20), 1.0));
    p.setBrush(QColor(215, 215, 220));
    p.drawRoundedRect(body, halfWidth * 0.5, halfWidth * 0.5);
    // Jersey: the middle third in team colour, with the number.
    const QRectF jersey(body.left(), body.top() + body.height() * 0.3, body.width(),
                        body.height() * 0.4);
    p.setBrush(team);
    p.drawRect(jersey);
    font.setPixelSize(std::max(8, static_cast<int>(jersey.height() * 0.8)));
    font.setBold(true);
    p.setFont(font);
    p.setPen(Qt::white);
    p.drawText(jersey, Qt::AlignCenter, QString::number(robot.number));
  }
  p.end();
  const QImage& f = state_->frame;
  return RgbFrame{f.constBits(), f.width(), f.height(), static_cast<int>(f.bytesPerLine())};
}

}  // namespace kicklab::render
