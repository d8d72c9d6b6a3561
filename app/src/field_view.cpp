#include "field_view.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsItemGroup>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsView>
#include <QLabel>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace kicklab::app {

namespace {

constexpr double kScale = 100.0;  // scene units per metre

QPointF toScene(double x, double y) {
  return {x * kScale, -y * kScale};
}

// A marker per sample label: in play = dot, goal = diamond, out = cross, collision = square.
QGraphicsItem* sampleMarker(const SamplePoint& s, const QColor& color) {
  const QPointF c = toScene(s.x, s.y);
  const double r = 5.0;
  QPen pen(color.darker(130));
  pen.setWidthF(1.0);
  QGraphicsItem* item = nullptr;
  if (s.label == "GOALOPP" || s.label == "GOALOWN") {
    const QPolygonF diamond(QVector<QPointF>{{c.x(), c.y() - r * 1.4},
                                             {c.x() + r * 1.4, c.y()},
                                             {c.x(), c.y() + r * 1.4},
                                             {c.x() - r * 1.4, c.y()}});
    auto* p = new QGraphicsPolygonItem(diamond);
    p->setPen(pen);
    p->setBrush(s.label == "GOALOPP" ? color : QColor(Qt::red));
    item = p;
  } else if (s.label == "COLLISION") {
    auto* p = new QGraphicsRectItem(c.x() - r, c.y() - r, 2 * r, 2 * r);
    p->setPen(pen);
    p->setBrush(color);
    item = p;
  } else if (s.label == "INFIELD") {
    auto* p = new QGraphicsEllipseItem(c.x() - r, c.y() - r, 2 * r, 2 * r);
    p->setPen(pen);
    p->setBrush(color);
    item = p;
  } else {
    QPainterPath cross;
    cross.moveTo(c.x() - r, c.y() - r);
    cross.lineTo(c.x() + r, c.y() + r);
    cross.moveTo(c.x() - r, c.y() + r);
    cross.lineTo(c.x() + r, c.y() - r);
    auto* p = new QGraphicsPathItem(cross);
    QPen thick(color);
    thick.setWidthF(2.5);
    p->setPen(thick);
    item = p;
  }
  item->setData(0, FieldView::kSampleTag);
  item->setToolTip(QString::fromStdString(s.label));
  return item;
}

}  // namespace

QColor FieldView::actionColor(const std::string& action) {
  if (action == "kick_short") return {66, 135, 245};
  if (action == "kick_long") return {230, 60, 60};
  if (action == "sidekick_left") return {250, 200, 40};
  if (action == "sidekick_right") return {170, 80, 220};
  if (action == "turn") return {120, 120, 120};
  return {240, 240, 240};  // none
}

FieldView::FieldView(const core::FieldGeometry& field, QWidget* parent)
    : QWidget(parent), field_(field), scene_(new QGraphicsScene(this)) {
  view_ = new QGraphicsView(scene_, this);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setBackgroundBrush(QColor(40, 110, 50));
  view_->setFocusPolicy(Qt::NoFocus);
  view_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  view_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  view_->setDragMode(QGraphicsView::ScrollHandDrag);
  view_->viewport()->installEventFilter(this);
  legend_ = new QLabel(this);
  legend_->setTextFormat(Qt::RichText);
  legend_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  legend_->setWordWrap(false);  // a table: wrapping it re-lays the rich text out several times
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(view_, 1);
  layout->addWidget(legend_);
  drawField();
}

void FieldView::drawField() {
  const double xo = field_.xOpponentGoal, ys = field_.ySideline;
  const double border = 0.7;
  scene_->setSceneRect(
      QRectF(toScene(-xo - border, ys + border), toScene(xo + border, -ys - border)));
  QPen line(Qt::white);
  line.setWidthF(5.0);
  scene_->addRect(QRectF(toScene(-xo, ys), toScene(xo, -ys)), line);
  scene_->addLine(QLineF(toScene(0, ys), toScene(0, -ys)), line);
  const double r = 0.75;
  scene_->addEllipse(QRectF(toScene(-r, r), toScene(r, -r)), line);
  for (int side : {-1, 1}) {
    const double gx = side * xo;
    // Goal box behind the line: opponent goal at +x.
    QRectF goal(toScene(std::min(gx, gx + side * field_.goalDepth), field_.goalHalfWidth),
                toScene(std::max(gx, gx + side * field_.goalDepth), -field_.goalHalfWidth));
    QPen goalPen(side > 0 ? QColor(255, 230, 120) : QColor(150, 200, 255));
    goalPen.setWidthF(6.0);
    scene_->addRect(goal.normalized(), goalPen);
    QRectF penalty(toScene(gx - side * 0.6, 1.1), toScene(gx, -1.1));
    scene_->addRect(penalty.normalized(), line);
  }
  auto* label = scene_->addSimpleText(tr("opponent goal →"));
  label->setBrush(Qt::white);
  label->setPos(toScene(xo - 1.6, -ys - 0.15));
}

QGraphicsItem* FieldView::makeRobot(const core::Pose2D& pose, const QColor& color) {
  auto* group = new QGraphicsItemGroup;
  const double r = 0.15 * kScale;
  auto* body = new QGraphicsEllipseItem(-r, -r, 2 * r, 2 * r);
  body->setBrush(color);
  body->setPen(QPen(Qt::black, 2));
  auto* heading = new QGraphicsLineItem(0, 0, 2.2 * r, 0);
  heading->setPen(QPen(Qt::black, 4));
  group->addToGroup(body);
  group->addToGroup(heading);
  group->setPos(toScene(pose.translation.x(), pose.translation.y()));
  group->setRotation(-pose.rotation * 180.0 / M_PI);
  return group;
}

void FieldView::setEvent(const db::KickEvent* event, const EventDecision* decision) {
  for (auto* item : eventItems_) delete item;
  eventItems_.clear();
  if (event == nullptr) {
    legend_->setText(tr("no event"));
    return;
  }
  const auto add = [this](QGraphicsItem* item, double opacity = 1.0) {
    eventItems_.push_back(item);
    item->setOpacity(opacity);
    scene_->addItem(item);
  };
  QString rows;
  if (decision != nullptr) {
    for (const auto& a : decision->actions) {
      const QColor color = actionColor(a.action);
      const bool chosen = a.action == decision->chosen;
      for (const auto& s : a.samples) add(sampleMarker(s, color), chosen ? 1.0 : 0.35);
      rows += QStringLiteral(
                  "<tr><td style='background:%1'>&nbsp;&nbsp;</td><td>%2%3</td>"
                  "<td>%4</td><td>%5</td></tr>")
                  .arg(color.name(), chosen ? QStringLiteral("<b>") : QString(),
                       QString::fromStdString(a.action) + (chosen ? "</b>" : ""),
                       a.acceptable ? tr("ok") : tr("risky"))
                  .arg(a.samples.size());
    }
  }
  auto* robot = makeRobot({{event->poseX, event->poseY}, event->poseRot}, QColor(30, 144, 255));
  add(robot);
  const double br = field_.ballRadius * kScale * 1.6;
  auto* ball = new QGraphicsEllipseItem(QRectF(-br, -br, 2 * br, 2 * br));
  ball->setBrush(QColor(255, 140, 0));
  ball->setPen(QPen(Qt::black, 1.5));
  ball->setPos(toScene(event->ballX, event->ballY));
  add(ball);

  const QString logged =
      event->loggedBestAction.empty() ? tr("—") : QString::fromStdString(event->loggedBestAction);
  const QString replayed = decision ? QString::fromStdString(decision->chosen) : tr("—");
  legend_->setText(
      tr("<table><tr><td valign=top><table cellspacing=2>"
         "<tr><th></th><th>logged</th><th>replayed</th></tr>"
         "<tr><td>decision</td><td><b>%1</b></td><td><b>%2</b></td></tr>"
         "<tr><td>executed</td><td colspan=2>%3</td></tr></table>"
         "<p>samples: %4<br><small>● in play ◆ goal ✕ out ■ collision</small></p></td>"
         "<td width=16></td><td valign=top><table cellspacing=2>"
         "<tr><th></th><th>action</th><th></th><th>n</th></tr>%5</table></td></tr></table>")
          .arg(logged, replayed, QString::fromStdString(event->action),
               decision ? QString::fromStdString(decision->source) : tr("no decision"), rows));
}

void FieldView::setBelief(const std::optional<core::Pose2D>& robot,
                          const std::optional<core::Vec2>& ball) {
  delete beliefRobot_;
  beliefRobot_ = nullptr;
  delete beliefBall_;
  beliefBall_ = nullptr;
  if (robot) {
    beliefRobot_ = makeRobot(*robot, QColor(255, 255, 255));
    beliefRobot_->setOpacity(0.5);
    scene_->addItem(beliefRobot_);
  }
  if (ball) {
    const double br = field_.ballRadius * kScale * 1.3;
    auto* b = new QGraphicsEllipseItem(QRectF(-br, -br, 2 * br, 2 * br));
    b->setBrush(QColor(255, 200, 120));
    b->setPen(QPen(Qt::black, 1));
    b->setOpacity(0.6);
    b->setPos(toScene(ball->x(), ball->y()));
    beliefBall_ = b;
    scene_->addItem(beliefBall_);
  }
}

void FieldView::setShowOthers(bool on) {
  showOthers_ = on;
  if (!on) setOtherBeliefs({});
}

void FieldView::setOtherBeliefs(const std::vector<OtherBelief>& others) {
  for (auto* item : otherItems_) delete item;
  otherItems_.clear();
  if (!showOthers_) return;
  const QColor color(120, 220, 230);
  for (const auto& o : others) {
    auto* robot = makeRobot(o.robot, color);
    auto* number = new QGraphicsSimpleTextItem(QString::number(o.player), robot);
    QFont font = number->font();
    font.setPixelSize(22);  // scene units (cm): readable at the view's scale
    font.setBold(true);
    number->setFont(font);
    number->setBrush(Qt::black);
    // Centred on the body and upright against the group's rotation.
    number->setTransformOriginPoint(number->boundingRect().center());
    number->setPos(-number->boundingRect().center());
    number->setRotation(o.robot.rotation * 180.0 / M_PI);
    robot->setData(0, kOtherRobotTag);
    robot->setData(1, o.player);
    robot->setOpacity(0.8);
    robot->setToolTip(tr("#%1's belief").arg(o.player));
    scene_->addItem(robot);
    otherItems_.push_back(robot);
    if (!o.ball) continue;
    const double br = field_.ballRadius * kScale * 1.2;
    auto* ball = new QGraphicsEllipseItem(QRectF(-br, -br, 2 * br, 2 * br));
    ball->setBrush(color);
    ball->setPen(QPen(QColor(255, 140, 0), 2));
    ball->setPos(toScene(o.ball->x(), o.ball->y()));
    ball->setData(0, kOtherBallTag);
    ball->setData(1, o.player);
    ball->setToolTip(tr("ball as #%1 believes it").arg(o.player));
    scene_->addItem(ball);
    otherItems_.push_back(ball);
  }
}

int FieldView::sampleItemCount() const {
  return itemCount(kSampleTag);
}

int FieldView::itemCount(int tag) const {
  int n = 0;
  for (const auto* item : scene_->items())
    if (item->data(0).toInt() == tag) ++n;
  return n;
}

void FieldView::zoomAround(QPoint viewportPos, double factor) {
  const double z = std::clamp(zoom_ * factor, 1.0, 8.0);
  if (z == zoom_) return;
  const QPointF before = view_->mapToScene(viewportPos);
  view_->fitInView(scene_->sceneRect(), Qt::KeepAspectRatio);
  view_->scale(z, z);
  zoom_ = z;
  // Keep the scene point under the pointer where it was.
  view_->centerOn(before);
  const QPointF moved = view_->mapToScene(viewportPos) - before;
  view_->centerOn(before - moved);
}

void FieldView::zoomFit() {
  zoom_ = 1.0;
  view_->fitInView(scene_->sceneRect(), Qt::KeepAspectRatio);
}

bool FieldView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_->viewport()) {
    if (event->type() == QEvent::Wheel) {
      auto* wheel = static_cast<QWheelEvent*>(event);
      const double steps = wheel->angleDelta().y() / 120.0;
      if (steps != 0) zoomAround(wheel->position().toPoint(), std::pow(1.25, steps));
      return true;
    }
    if (event->type() == QEvent::MouseButtonDblClick) {
      zoomFit();
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

void FieldView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (zoom_ == 1.0) view_->fitInView(scene_->sceneRect(), Qt::KeepAspectRatio);
}

void FieldView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (zoom_ == 1.0) view_->fitInView(scene_->sceneRect(), Qt::KeepAspectRatio);
}

}  // namespace kicklab::app
