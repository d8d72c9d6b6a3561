#include "annotation_model.h"

#include "session.h"

namespace kicklab::app {

AnnotationModel::AnnotationModel(Session& session, QObject* parent)
    : QObject(parent), session_(session) {}

void AnnotationModel::showEvent(std::int64_t eventId) {
  eventId_ = eventId;
  reload();
  emit changed();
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

bool AnnotationModel::writeLabel(std::int64_t eventId, const std::string& key, bool on) {
  const db::AnnotationRef ref{eventId, session_.annotator(), session_.scheme().name};
  if (auto s = session_.db().setLabel(ref, key, on); !s) {
    emit failed(QString::fromStdString(s.error()));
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
  const db::AnnotationRef ref{eventId, session_.annotator(), session_.scheme().name};
  if (auto s = session_.db().setComment(ref, comment); !s) {
    emit failed(QString::fromStdString(s.error()));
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
  const db::AnnotationRef ref{eventId, session_.annotator(), session_.scheme().name};
  auto stored = session_.db().annotation(eventId, session_.annotator());
  if (!stored) {
    emit failed(QString::fromStdString(stored.error()));
    return false;
  }
  const std::string comment = stored->has_value() ? (*stored)->comment : std::string();
  if (auto s = session_.db().putAnnotation(ref, {labels.begin(), labels.end()}, comment); !s) {
    emit failed(QString::fromStdString(s.error()));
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
