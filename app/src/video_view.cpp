#include "video_view.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "event_list_model.h"
#include "video_controller.h"

namespace kicklab::app {

FrameWidget::FrameWidget(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

double FrameWidget::fitScale() const {
  if (image_.isNull()) return 1.0;
  return std::min(width() / static_cast<double>(image_.width()),
                  height() / static_cast<double>(image_.height()));
}

QRectF FrameWidget::target() const {
  if (image_.isNull()) return {};
  const double s = fitScale() * zoom_;
  const QPointF c = zoom_ == 1.0 ? QPointF(image_.width() / 2.0, image_.height() / 2.0) : center_;
  const QPointF topLeft = QPointF(width() / 2.0, height() / 2.0) - c * s;
  return {topLeft, QSizeF(image_.width() * s, image_.height() * s)};
}

void FrameWidget::clampCenter() {
  if (image_.isNull()) return;
  // Half the widget in frame pixels: the centre stays that far from the frame's edges (or at
  // the frame's centre along an axis where the zoomed frame is smaller than the widget).
  const double s = fitScale() * zoom_;
  const double hx = width() / 2.0 / s, hy = height() / 2.0 / s;
  const double w = image_.width(), h = image_.height();
  center_.setX(hx * 2 >= w ? w / 2 : std::clamp(center_.x(), hx, w - hx));
  center_.setY(hy * 2 >= h ? h / 2 : std::clamp(center_.y(), hy, h - hy));
}

void FrameWidget::zoomAround(QPointF at, double factor) {
  if (image_.isNull()) return;
  const QRectF t = target();
  const double s = fitScale() * zoom_;
  const QPointF q = (at - t.topLeft()) / s;  // the frame's point under `at`
  const double z = std::clamp(zoom_ * factor, 1.0, kMaxZoom);
  if (z == zoom_) return;
  if (zoom_ == 1.0) center_ = QPointF(image_.width() / 2.0, image_.height() / 2.0);
  zoom_ = z;
  const double s2 = fitScale() * zoom_;
  center_ = q + (QPointF(width() / 2.0, height() / 2.0) - at) / s2;
  clampCenter();
  update();
}

void FrameWidget::zoomFit() {
  zoom_ = 1.0;
  update();
}

void FrameWidget::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps != 0) zoomAround(event->position(), std::pow(1.25, steps));
  event->accept();
}

void FrameWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  zoomFit();
  event->accept();
}

void FrameWidget::mousePressEvent(QMouseEvent* event) {
  dragFrom_ = event->pos();
  dragCenter_ = center_;
  QWidget::mousePressEvent(event);
}

void FrameWidget::mouseMoveEvent(QMouseEvent* event) {
  // Dragging a zoomed frame moves it.
  if (zoom_ > 1.0 && (event->buttons() & Qt::LeftButton)) {
    center_ = dragCenter_ - QPointF(event->pos() - dragFrom_) / (fitScale() * zoom_);
    clampCenter();
    update();
  }
}

void FrameWidget::setFrame(const QImage& image, const QString& caption, qint64 number) {
  image_ = image;
  caption_ = caption;
  number_ = image.isNull() ? -1 : number;
  update();
}

void FrameWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::black);
  if (image_.isNull()) {
    p.setPen(Qt::lightGray);
    p.drawText(rect(), Qt::AlignCenter, caption_.isEmpty() ? tr("no video") : caption_);
    emit painted(number_);
    return;
  }
  const QRectF shown = target();
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(shown, image_);
  // The caption at the visible frame's top left corner, with the zoom when zoomed in.
  const QPoint corner = shown.toAlignedRect().intersected(rect()).topLeft();
  const QString caption =
      zoom_ > 1.0 ? caption_ + QStringLiteral("  ×%1").arg(zoom_, 0, 'f', 1) : caption_;
  p.setPen(Qt::white);
  const QRect box = p.fontMetrics().boundingRect(caption).adjusted(-4, -2, 4, 2);
  p.fillRect(box.translated(corner + QPoint(8, 8 - box.top())), QColor(0, 0, 0, 160));
  p.drawText(corner + QPoint(8, 8 - box.top() - 2), caption);
  emit painted(number_);
}

VideoView::VideoView(VideoController& controller, QWidget* parent)
    : QWidget(parent), controller_(controller), frame_(new FrameWidget(this)) {
  play_ = new QToolButton(this);
  play_->setText(tr("Play"));
  play_->setToolTip(tr("Play/pause (Space)"));
  play_->setFocusPolicy(Qt::NoFocus);
  // A list, not a spin box: a spin box's text field takes the hotkeys' letters and Ctrl+Z when
  // focused, and its one-decimal steps could not hold 0.25× (issue 13).
  speed_ = new QComboBox(this);
  for (double s : kPlaybackSpeeds) speed_->addItem(QStringLiteral("%1×").arg(s), s);
  speed_->setCurrentIndex(speed_->findData(controller.speed()));
  speed_->setToolTip(tr("Playback speed ([ slower, ] faster)"));
  speed_->setFocusPolicy(Qt::NoFocus);
  loop_ = new QCheckBox(tr("Loop event"), this);
  loop_->setChecked(controller.looping());
  loop_->setToolTip(tr("Loop the event window: begin − 1 s … end + 3 s (L)"));
  loop_->setFocusPolicy(Qt::NoFocus);
  position_ = new QLabel(this);
  // Its text changes with every frame: it must never widen the window (issue 24).
  position_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  position_->setMinimumWidth(1);

  auto* controls = new QHBoxLayout;
  controls->addWidget(play_);
  controls->addWidget(new QLabel(tr("Speed"), this));
  controls->addWidget(speed_);
  controls->addWidget(loop_);
  controls->addWidget(position_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(frame_, 1);
  layout->addLayout(controls);

  connect(play_, &QToolButton::clicked, &controller_, &VideoController::togglePlay);
  connect(&controller_, &VideoController::playingChanged, this,
          [this](bool playing) { play_->setText(playing ? tr("Pause") : tr("Play")); });
  connect(speed_, QOverload<int>::of(&QComboBox::activated), &controller_,
          [this](int i) { controller_.setSpeed(speed_->itemData(i).toDouble()); });
  connect(&controller_, &VideoController::speedChanged, this,
          [this](double s) { speed_->setCurrentIndex(speed_->findData(s)); });
  connect(loop_, &QCheckBox::toggled, &controller_, &VideoController::setLooping);
  connect(&controller_, &VideoController::loopingChanged, loop_, &QCheckBox::setChecked);
  connect(&controller_, &VideoController::frameShown, this, &VideoView::onFrame);
  connect(&controller_, &VideoController::failed, this,
          [this](const QString& m) { frame_->setFrame({}, m); });
}

void VideoView::zoomBy(double factor) {
  frame_->zoomAround(QPointF(frame_->width() / 2.0, frame_->height() / 2.0), factor);
}

void VideoView::zoomFit() {
  frame_->zoomFit();
}

const QImage& VideoView::image() const {
  return frame_->image();
}

void VideoView::setSyncNote(const QString& note) {
  syncNote_ = note;
}

void VideoView::onFrame(const ShownFrame& frame) {
  const QString caption = tr("frame %1  %2").arg(frame.number).arg(formatVideoTime(frame.time)) +
                          (syncNote_.isEmpty() ? QString() : QStringLiteral("  ") + syncNote_);
  frame_->setFrame(frame.image, caption, frame.number);
  position_->setText(tr("frame %1 · %2 s · decode %3 ms")
                         .arg(frame.number)
                         .arg(frame.time, 0, 'f', 3)
                         .arg(frame.decodeMs, 0, 'f', 1));
}

}  // namespace kicklab::app
