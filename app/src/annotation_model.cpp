#include "annotation_model.h"

#include "database_watch.h"
#include "event_list_model.h"
#include "session.h"

namespace kicklab::app {

AnnotationModel::AnnotationModel(Session& session, QObject* parent)
    : QObject(parent), session_(session) {}

void AnnotationModel::showEvent(std::int64_t eventId) {
  eventId_ = eventId;
  reload();
  emit changed();
}

void AnnotationModel::refresh() {
  const bool confirmed = confirmed_;
  const std::set<std::string> labels = labels_;
  const std::string comment = comment_;
  reload();
  if (confirmed != confirmed_ || labels != labels_ || comment != comment_) emit changed();
}

void AnnotationModel::reload() {
  labels_.clear();
  comment_.clear();
  confirmed_ = false;
  if (eventId_ == 0) return;
  auto a = session_.db().annotation(eventId_, session_.annotator());
  if (!a) {
    emit failed(QString::fromStdString(a.error()));
    return;
  }
  if (!a->has_value()) return;
  confirmed_ = true;
  labels_.insert((*a)->labels.begin(), (*a)->labels.end());
  comment_ = (*a)->comment;
}

void AnnotationModel::writeFailed(std::int64_t eventId, const QString& change,
                                  const std::string& error) {
  const QString line = QString::fromStdString(error);
  if (isConnectionLost(error)) {
    emit connectionLost(line);
    emit failed(tr("Server connection lost — the change to %1 of event %2 was NOT saved; "
                   "reconnecting…")
                    .arg(change)
                    .arg(session_.eventIndex(eventId) + 1));
  } else {
    emit failed(line);
  }
}

bool AnnotationModel::writeLabel(std::int64_t eventId, const std::string& key, bool on) {
  if (beforeWrite_) beforeWrite_();
  const db::AnnotationRef ref{eventId, session_.annotator(), session_.scheme().name};
  if (auto s = session_.db().setLabel(ref, key, on); !s) {
    writeFailed(eventId, QString::fromStdString(key), s.error());
    return false;
  }
  session_.refreshEvent(eventId);
  if (eventId == eventId_) {
    reload();
    emit changed();
  }
  emit saved(QString::fromStdString(key + (on ? " on" : " off")));
  return true;
}

bool AnnotationModel::writeComment(std::int64_t eventId, const std::string& comment) {
  if (beforeWrite_) beforeWrite_();
  const db::AnnotationRef ref{eventId, session_.annotator(), session_.scheme().name};
  if (auto s = session_.db().setComment(ref, comment); !s) {
    writeFailed(eventId, tr("the comment"), s.error());
    return false;
  }
  session_.refreshEvent(eventId);
  if (eventId == eventId_) {
    reload();
    emit changed();
  }
  emit saved(QStringLiteral("comment"));
  return true;
}

QString AnnotationModel::eventName(std::int64_t eventId) const {
  const int i = session_.eventIndex(eventId);
  if (i < 0) return tr("event id %1").arg(eventId);
  const auto& e = session_.events()[static_cast<std::size_t>(i)];
  return tr("event %1 (#%2, %3)")
      .arg(i + 1)
      .arg(session_.logs()[static_cast<std::size_t>(e.log)].log.playerNumber)
      .arg(formatVideoTime(session_.eventVideoBegin(i)));
}

LabelSnapshot AnnotationModel::snapshot() const {
  LabelSnapshot s;
  if (eventId_ == 0) return s;
  if (confirmed_) s.labels = labels_;
  if (auto it = drafts_.find(eventId_);
      it != drafts_.end() && confirmed_ && it->second.second == labels_)
    s.draft = it->second.first;
  return s;
}

LabelSheet AnnotationModel::sheet() const {
  const int i = session_.eventIndex(eventId_);
  static const std::vector<db::Suggestion> kNone;
  return LabelSheet(session_.scheme(), snapshot(),
                    i < 0 ? kNone : session_.events()[static_cast<std::size_t>(i)].suggestions);
}

bool AnnotationModel::writeSnapshot(std::int64_t eventId, const LabelSnapshot& snapshot,
                                    const QString& what) {
  if (beforeWrite_) beforeWrite_();
  const db::AnnotationRef ref{eventId, session_.annotator(), session_.scheme().name};
  auto stored = session_.db().annotation(eventId, session_.annotator());
  if (!stored) {
    writeFailed(eventId, what, stored.error());
    return false;
  }
  const std::string comment = stored->has_value() ? (*stored)->comment : std::string();
  core::Status s = core::Ok{};
  if (snapshot.labels)
    s = session_.db().putAnnotation(ref, {snapshot.labels->begin(), snapshot.labels->end()},
                                    comment);
  else if (!comment.empty())
    s = session_.db().putAnnotation(ref, {}, comment);
  else
    s = session_.db().removeAnnotation(ref);
  if (!s) {
    writeFailed(eventId, what, s.error());
    return false;
  }
  if (snapshot.draft && snapshot.labels)
    drafts_[eventId] = {*snapshot.draft, *snapshot.labels};
  else
    drafts_.erase(eventId);
  session_.refreshEvent(eventId);
  if (eventId == eventId_) {
    reload();
    emit changed();
  }
  emit saved(what);
  return true;
}

}  // namespace kicklab::app
