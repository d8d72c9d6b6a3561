#include "video_view.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QToolButton>
#include <QVBoxLayout>

#include "event_list_model.h"
#include "video_controller.h"

namespace kicklab::app {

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
  const QSize size = image_.size().scaled(this->size(), Qt::KeepAspectRatio);
  const QRect target(QPoint((width() - size.width()) / 2, (height() - size.height()) / 2), size);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(target, image_);
  p.setPen(Qt::white);
  const QRect box = p.fontMetrics().boundingRect(caption_).adjusted(-4, -2, 4, 2);
  p.fillRect(box.translated(target.topLeft() + QPoint(8, 8 - box.top())), QColor(0, 0, 0, 160));
  p.drawText(target.topLeft() + QPoint(8, 8 - box.top() - 2), caption_);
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
  position_->setMinimumWidth(260);

  auto* controls = new QHBoxLayout;
  controls->addWidget(play_);
  controls->addWidget(new QLabel(tr("Speed"), this));
  controls->addWidget(speed_);
  controls->addWidget(loop_);
  controls->addStretch();
  controls->addWidget(position_);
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
