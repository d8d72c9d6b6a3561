#include "annotation_model.h"

#include "database_watch.h"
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

bool AnnotationModel::writeLabels(std::int64_t eventId, const std::set<std::string>& labels,
                                  const QString& what) {
  if (beforeWrite_) beforeWrite_();
  const db::AnnotationRef ref{eventId, session_.annotator(), session_.scheme().name};
  auto stored = session_.db().annotation(eventId, session_.annotator());
  if (!stored) {
    writeFailed(eventId, tr("the labels (%1)").arg(what), stored.error());
    return false;
  }
  const std::string comment = stored->has_value() ? (*stored)->comment : std::string();
  if (auto s = session_.db().putAnnotation(ref, {labels.begin(), labels.end()}, comment); !s) {
    writeFailed(eventId, tr("the labels (%1)").arg(what), s.error());
    return false;
  }
  session_.refreshEvent(eventId);
  if (eventId == eventId_) {
    reload();
    emit changed();
  }
  emit saved(what);
  return true;
}

}  // namespace kicklab::app
