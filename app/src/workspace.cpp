#include "workspace.h"

#include <QCryptographicHash>
#include <QSettings>

#include "field_view.h"
#include "kicklab/config/defaults.h"
#include "kicklab/config/presets.h"
#include "label_panel.h"
#include "sync_panel.h"
#include "timeline_view.h"
#include "video_view.h"

namespace kicklab::app {

Workspace::Workspace(std::unique_ptr<Session> session, const std::string& preset, QObject* parent)
    : QObject(parent),
      session_(std::move(session)),
      annotations_(*session_),
      events_(*session_),
      video_(cursor_),
      watch_(session_->db()) {
  if (auto p = config::loadPreset(preset))
    params_ = std::move(*p);
  else
    problems_ << QString::fromStdString(p.error());
  if (auto f = config::loadField(config::kDefaultField))
    field_ = std::move(*f);
  else
    problems_ << QString::fromStdString(f.error());

  videoView_ = new VideoView(video_);
  labelPanel_ = new LabelPanel(*session_, annotations_, events_, undo_);
  fieldView_ = new FieldView(field_);
  timeline_ = new TimelineView(*session_, cursor_);
  timelineArea_ = new QScrollArea;
  timelineArea_->setWidget(timeline_);
  timelineArea_->setWidgetResizable(true);
  timelineArea_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  timelineArea_->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  timelineArea_->setFrameShape(QFrame::NoFrame);
  // Two lanes at least; the dock may be taller, never taller than all lanes need.
  timelineArea_->setMinimumHeight(timeline_->laneRect(2).top() + 2);
  syncPanel_ = new SyncPanel(*session_, cursor_);

  connect(&events_, &EventListModel::currentChanged, this, &Workspace::onCurrentEvent);
  connect(&cursor_, &TimeCursor::timeChanged, this, &Workspace::onCursor);
  connect(timeline_, &TimelineView::eventClicked, &events_, &EventListModel::setCurrent);
  connect(&video_, &VideoController::sourceOpened, this, [this] {
    const video::Recording& recording = video_.source().recording;
    timeline_->setDuration(recording.durationSeconds());
    std::vector<double> cuts;
    for (int c = 1; c < recording.chapterCount(); ++c)
      cuts.push_back(recording.chapters()[static_cast<size_t>(c)].startSeconds);
    timeline_->setChapterCuts(std::move(cuts));
    prefetchAround(events_.current());
  });
  connect(&video_, &VideoController::failed, this, &Workspace::problem);
  connect(session_.get(), &Session::syncChanged, this, [this] {
    if (!video_.playing()) seekToCurrentEvent();
    prefetchAround(events_.current());
  });
  // The beliefs at the cursor need the tracks, which come in after the first cursor move.
  connect(session_.get(), &Session::tracksLoaded, this, [this] { onCursor(cursor_.time()); });
  connect(session_.get(), &Session::gameChanged, this, [this] {
    undo_.clear();
    if (!session_->videoPath().empty()) video_.open(videoChapters());
    if (!session_->videoProblem().empty())
      emit problem(QString::fromStdString(session_->videoProblem()));
    startAtRememberedEvent();
  });

  connect(&annotations_, &AnnotationModel::failed, this, &Workspace::problem);
  annotations_.setBeforeWrite([this] {
    if (watch_.isLost()) watch_.poll();
  });
  connect(&annotations_, &AnnotationModel::connectionLost, &watch_,
          &DatabaseWatch::noteConnectionLost);
  connect(&watch_, &DatabaseWatch::changed, this, &Workspace::refreshLabels);
  connect(&watch_, &DatabaseWatch::lost, this, [this](const QString& error) {
    emit problem(tr("Server connection lost (%1); reconnecting…").arg(error));
  });
  connect(&watch_, &DatabaseWatch::reconnected, this, [this] {
    emit reconnected(tr("Reconnected to %1").arg(QString::fromStdString(session_->dbPath())));
  });
  if (auto s = watch_.start(); !s)
    problems_
        << tr("other annotators' changes will not show: %1").arg(QString::fromStdString(s.error()));

  if (!session_->videoProblem().empty())
    problems_ << QString::fromStdString(session_->videoProblem());
  else if (session_->videoPath().empty())
    problems_ << tr("this game has no video");
  else
    video_.open(videoChapters());
  annotations_.setGoTo([this](std::int64_t id) {
    if (const int i = session_->eventIndex(id); i >= 0) events_.setCurrent(i);
  });
  connect(&events_, &EventListModel::currentChanged, this, [this](int event) {
    if (event >= 0 && event < static_cast<int>(session_->events().size()))
      QSettings().setValue(positionKey(),
                           QVariant::fromValue<qlonglong>(session_->events()[event].event.id));
  });
  startAtRememberedEvent();
}

QString Workspace::positionKey() const {
  const int g = session_->gameIndex();
  const QString game =
      g < 0 ? QString()
            : QStringLiteral("%1 half %2")
                  .arg(QString::fromStdString(session_->games()[static_cast<std::size_t>(g)].name))
                  .arg(session_->games()[static_cast<std::size_t>(g)].half);
  // QSettings keys: '/' separates groups, so the database path is hashed into the key.
  const QByteArray where =
      QCryptographicHash::hash(QByteArray::fromStdString(session_->dbPath() + '\n') +
                                   game.toUtf8() + '\n' +
                                   QByteArray::fromStdString(session_->annotator()),
                               QCryptographicHash::Sha1)
          .toHex()
          .left(16);
  return QStringLiteral("position/") + QString::fromLatin1(where);
}

void Workspace::startAtRememberedEvent() {
  const qlonglong id = QSettings().value(positionKey(), 0).toLongLong();
  const int i = id > 0 ? session_->eventIndex(id) : -1;
  if (i >= 0)
    events_.setCurrent(i);
  else
    events_.next();
}

QStringList Workspace::videoChapters() const {
  QStringList files;
  for (const std::string& c : session_->videoChapters()) files << QString::fromStdString(c);
  return files;
}

Workspace::~Workspace() {
  // Views hold references to the models below: they go first.
  delete videoView_.data();
  delete labelPanel_.data();
  delete fieldView_.data();
  delete timelineArea_.data();  // with the timeline in it
  delete syncPanel_.data();
}

VideoView* Workspace::videoView() const {
  return videoView_;
}
LabelPanel* Workspace::labelPanel() const {
  return labelPanel_;
}
FieldView* Workspace::fieldView() const {
  return fieldView_;
}
TimelineView* Workspace::timeline() const {
  return timeline_;
}
QScrollArea* Workspace::timelineArea() const {
  return timelineArea_;
}
SyncPanel* Workspace::syncPanel() const {
  return syncPanel_;
}

void Workspace::onCurrentEvent(int event) {
  labelPanel_->commitComment();
  const bool valid = event >= 0 && event < static_cast<int>(session_->events().size());
  annotations_.showEvent(valid ? session_->events()[event].event.id : 0);
  timeline_->setCurrentEvent(event);
  if (event >= 0 && event < static_cast<int>(session_->events().size())) {
    const QRect lane = timeline_->laneRect(session_->events()[event].log);
    timelineArea_->ensureVisible(0, lane.center().y(), 0, lane.height() / 2 + 2);
  }
  decision_.reset();
  if (!valid) {
    fieldView_->setEvent(nullptr, nullptr);
    return;
  }
  const auto& e = session_->events()[event];
  if (params_) {
    auto d = eventDecision(session_->db(), e.event, *params_, field_);
    if (d)
      decision_ = std::move(*d);
    else
      emit problem(QString::fromStdString(d.error()));
  }
  fieldView_->setEvent(&e.event, decision_ ? &*decision_ : nullptr);
  seekToCurrentEvent();
  prefetchAround(event);
}

void Workspace::refreshLabels() {
  auto changed = session_->refreshLabels();
  if (!changed) {
    if (isConnectionLost(changed.error()))
      watch_.noteConnectionLost(QString::fromStdString(changed.error()));
    else
      emit problem(QString::fromStdString(changed.error()));
    return;
  }
  if (changed->empty()) return;
  annotations_.refresh();
  emit labelsRefreshed(QList<int>(changed->begin(), changed->end()));
}

void Workspace::seekToCurrentEvent() {
  const int event = events_.current();
  if (event < 0 || event >= static_cast<int>(session_->events().size())) return;
  const double begin = session_->eventVideoBegin(event);
  video_.setLoopWindow(begin - 1.0, session_->eventVideoEnd(event) + 3.0);
  const auto& clock = session_->logs()[session_->events()[event].log].clock;
  videoView_->setSyncNote(clock.synced ? QString() : tr("[unsynced]"));
  video_.pause();
  cursor_.setTime(begin);
}

void Workspace::setShowOtherRobots(bool on) {
  fieldView_->setShowOthers(on);
  onCursor(cursor_.time());
}

void Workspace::onCursor(double t) {
  const int event = events_.current();
  const int current = event >= 0 && event < static_cast<int>(session_->events().size())
                          ? session_->events()[event].log
                          : -1;
  const auto& logs = session_->logs();
  std::optional<core::Pose2D> robot;
  std::optional<core::Vec2> ball;
  std::vector<OtherBelief> others;
  for (int log = 0; log < static_cast<int>(logs.size()); ++log) {
    if (log != current && !fieldView_->showsOthers()) continue;
    const auto& track = logs[log].track;
    if (!track || track->samples.empty()) continue;
    const auto ms = static_cast<std::int64_t>(session_->logTime(log, t));
    if (log != current && (ms < track->samples.front().timeMs || ms > track->samples.back().timeMs))
      continue;  // that robot's log does not cover this moment
    const TrackSample* s = track->at(ms);
    const auto believedBall = s->ballKnown ? std::optional<core::Vec2>(s->ball) : std::nullopt;
    if (log == current) {
      robot = s->robot;
      ball = believedBall;
    } else {
      others.push_back({logs[log].log.playerNumber, s->robot, believedBall});
    }
  }
  fieldView_->setBelief(robot, ball);
  fieldView_->setOtherBeliefs(others);
}

void Workspace::prefetchAround(int event) {
  if (event < 0 || !video_.isOpen()) return;
  // The likely next jumps first: next, next unlabeled, previous, then the loop start.
  QVector<double> times;
  const int row = events_.rowOf(event);
  for (int r : {row + 1, row + 2, row - 1}) {
    const int e = events_.eventAt(r);
    if (e >= 0) times << session_->eventVideoBegin(e);
  }
  for (int k = 1; row >= 0 && k < events_.rowCount(); ++k) {
    const int e = events_.eventAt((row + k) % events_.rowCount());
    if (e >= 0 && !session_->events()[e].labeled) {
      times << session_->eventVideoBegin(e);
      break;
    }
  }
  times << session_->eventVideoBegin(event) - 1.0;
  video_.prefetch(times);
}

}  // namespace kicklab::app
