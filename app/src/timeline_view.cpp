#include "timeline_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "field_view.h"
#include "session.h"
#include "time_cursor.h"

namespace kicklab::app {

namespace {
constexpr int kRuler = 18;
constexpr int kLane = 26;
constexpr int kLabelWidth = 64;

QColor stateColor(const std::string& state) {
  if (state == "initial") return {70, 70, 70};
  if (state == "ready") return {60, 90, 140};
  if (state == "set") return {140, 120, 40};
  if (state == "playing") return {40, 95, 50};
  if (state == "finished") return {90, 40, 40};
  return {60, 60, 60};
}
}  // namespace

TimelineView::TimelineView(Session& session, TimeCursor& cursor, QWidget* parent)
    : QWidget(parent), session_(session), cursor_(cursor) {
  setMouseTracking(false);
  setMinimumHeight(sizeHint().height());
  connect(&cursor_, &TimeCursor::timeChanged, this, [this](double t) {
    follow(t);
    update();
  });
  connect(&session_, &Session::gameChanged, this, [this] {
    current_ = -1;
    setMinimumHeight(sizeHint().height());
    updateGeometry();
    update();
  });
  connect(&session_, &Session::syncChanged, this, qOverload<>(&QWidget::update));
  connect(&session_, &Session::eventLabelsChanged, this, qOverload<>(&QWidget::update));
}

QSize TimelineView::sizeHint() const {
  return {900, kRuler + kLane * std::max<int>(1, static_cast<int>(session_.logs().size())) + 4};
}

void TimelineView::setCurrentEvent(int event) {
  current_ = event;
  update();
}

void TimelineView::setChapterCuts(std::vector<double> seconds) {
  cuts_ = std::move(seconds);
  update();
}

void TimelineView::setDuration(double seconds) {
  duration_ = std::max(1.0, seconds);
  span_ = std::min(span_, duration_);
  if (span_ <= 0) span_ = duration_;
  clampView();
  update();
}

double TimelineView::xOf(double t) const {
  return kLabelWidth + (t - begin_) / span_ * (width() - kLabelWidth);
}

double TimelineView::timeOf(double x) const {
  return begin_ + (x - kLabelWidth) / std::max(1, width() - kLabelWidth) * span_;
}

void TimelineView::clampView() {
  span_ = std::clamp(span_, 1.0, std::max(1.0, duration_));
  begin_ = std::clamp(begin_, 0.0, std::max(0.0, duration_ - span_));
}

void TimelineView::follow(double t) {
  if (t < begin_ || t > begin_ + span_) {
    begin_ = t - span_ * 0.25;
    clampView();
  }
}

std::vector<WhistleTick> TimelineView::whistleTicks() const {
  std::vector<WhistleTick> ticks;
  const auto& logs = session_.logs();
  std::vector<double> video;
  for (int li = 0; li < static_cast<int>(logs.size()); ++li) {
    if (logs[li].track)
      for (std::int64_t ms : logs[li].track->whistlesMs)
        ticks.push_back({li, session_.videoTime(li, static_cast<double>(ms))});
    video.insert(video.end(), logs[li].syncWhistlesS.begin(), logs[li].syncWhistlesS.end());
  }
  std::sort(video.begin(), video.end());
  for (double t : video)
    if (ticks.empty() || ticks.back().lane != -1 || t - ticks.back().videoS >= 0.05)
      ticks.push_back({-1, t});
  return ticks;
}

QRect TimelineView::laneRect(int lane) const {
  return {0, kRuler + kLane * lane, width(), kLane};
}

int TimelineView::eventAt(const QPoint& pos) const {
  const int lane = (pos.y() - kRuler) / kLane;
  if (pos.y() < kRuler || lane < 0 || lane >= static_cast<int>(session_.logs().size())) return -1;
  for (int i = 0; i < static_cast<int>(session_.events().size()); ++i) {
    if (session_.events()[i].log != lane) continue;
    const double x0 = xOf(session_.eventVideoBegin(i));
    const double x1 = std::max(x0 + 4, xOf(session_.eventVideoEnd(i)));
    if (pos.x() >= x0 - 1 && pos.x() <= x1 + 1) return i;
  }
  return -1;
}

void TimelineView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(30, 30, 30));
  const int w = width();
  // Ruler: a tick every 1, 5, 10, 30 or 60 s depending on the zoom.
  p.setPen(Qt::lightGray);
  double step = 300.0;
  for (double s : {1.0, 5.0, 10.0, 30.0, 60.0})
    if ((w - kLabelWidth) / (span_ / s) >= 60) {
      step = s;
      break;
    }
  for (double t = std::ceil(begin_ / step) * step; t <= begin_ + span_; t += step) {
    const double x = xOf(t);
    p.drawLine(QPointF(x, kRuler - 5), QPointF(x, kRuler));
    const int sec = static_cast<int>(t + 0.5);
    p.drawText(QPointF(x + 2, kRuler - 6),
               QStringLiteral("%1:%2").arg(sec / 60).arg(sec % 60, 2, 10, QLatin1Char('0')));
  }
  // The video goes on in its next chapter file here: one clock, so only a mark.
  p.setPen(QPen(QColor(80, 160, 255), 2));
  for (double t : cuts_)
    if (t >= begin_ && t <= begin_ + span_) p.drawLine(QPointF(xOf(t), 0), QPointF(xOf(t), kRuler));
  const auto& logs = session_.logs();
  for (int li = 0; li < static_cast<int>(logs.size()); ++li) {
    const int y = kRuler + li * kLane;
    const QRect lane(kLabelWidth, y + 1, w - kLabelWidth, kLane - 2);
    p.fillRect(lane, QColor(45, 45, 45));
    if (logs[li].track) {
      for (const auto& band : logs[li].track->bands) {
        const double x0 = std::max<double>(
            kLabelWidth, xOf(session_.videoTime(li, static_cast<double>(band.beginMs))));
        const double x1 =
            std::min<double>(w, xOf(session_.videoTime(li, static_cast<double>(band.endMs))));
        if (x1 <= x0) continue;
        p.fillRect(QRectF(x0, y + 1, x1 - x0, kLane - 2), stateColor(band.state));
      }
    }
    p.setPen(Qt::white);
    p.drawText(QRect(2, y, kLabelWidth - 4, kLane), Qt::AlignVCenter | Qt::AlignLeft,
               tr("#%1%2").arg(logs[li].log.playerNumber).arg(logs[li].clock.synced ? "" : " ~"));
  }
  const QColor whistle(250, 220, 60);
  for (const WhistleTick& tick : whistleTicks()) {
    const double x = xOf(tick.videoS);
    if (x < kLabelWidth || x > w) continue;
    if (tick.lane < 0) {
      p.setPen(QPen(whistle, 1, Qt::DashLine));
      p.drawLine(QPointF(x, kRuler), QPointF(x, kRuler + kLane * static_cast<int>(logs.size())));
      p.setPen(Qt::NoPen);
      p.setBrush(whistle);
      p.drawPolygon(QPolygonF({QPointF(x - 4, 0), QPointF(x + 4, 0), QPointF(x, kRuler - 2)}));
      p.setBrush(Qt::NoBrush);
    } else {
      const int y = kRuler + tick.lane * kLane;
      p.setPen(QPen(whistle, 2));
      p.drawLine(QPointF(x, y + 1), QPointF(x, y + kLane - 1));
    }
  }
  for (int i = 0; i < static_cast<int>(session_.events().size()); ++i) {
    const auto& e = session_.events()[i];
    const double x0 = xOf(session_.eventVideoBegin(i));
    const double x1 = std::max(x0 + 4, xOf(session_.eventVideoEnd(i)));
    if (x1 < kLabelWidth || x0 > w) continue;
    const int y = kRuler + e.log * kLane;
    const QRectF block(std::max<double>(x0, kLabelWidth), y + 5,
                       x1 - std::max<double>(x0, kLabelWidth), kLane - 10);
    p.fillRect(block, FieldView::actionColor(e.event.action));
    if (e.labeled) p.fillRect(QRectF(block.left(), y + kLane - 7, block.width(), 3), Qt::white);
    if (i == current_) {
      p.setPen(QPen(Qt::white, 2));
      p.drawRect(block.adjusted(-2, -2, 2, 2));
    }
  }
  const double cx = xOf(cursor_.time());
  if (cx >= kLabelWidth && cx <= w) {
    p.setPen(QPen(QColor(255, 60, 60), 2));
    p.drawLine(QPointF(cx, 0), QPointF(cx, height()));
  }
}

void TimelineView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::RightButton) {
    dragX_ = event->pos().x();
    dragBegin_ = begin_;
    return;
  }
  if (event->button() != Qt::LeftButton || event->pos().x() < kLabelWidth) return;
  const int hit = eventAt(event->pos());
  if (hit >= 0) {
    emit eventClicked(hit);
    return;
  }
  cursor_.setTime(std::clamp(timeOf(event->pos().x()), 0.0, duration_));
}

void TimelineView::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::RightButton)) return;
  begin_ = dragBegin_ - (event->pos().x() - dragX_) * span_ / std::max(1, width() - kLabelWidth);
  clampView();
  update();
}

void TimelineView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0 + event->angleDelta().x() / 120.0;
  if (event->modifiers() & Qt::ShiftModifier || event->angleDelta().x() != 0) {
    begin_ -= steps * span_ * 0.1;
  } else {
    const double anchor = timeOf(event->position().x());
    const double factor = std::pow(0.8, steps);
    span_ *= factor;
    clampView();
    begin_ = anchor - (anchor - begin_) * factor;
  }
  clampView();
  update();
  event->accept();
}

}  // namespace kicklab::app
