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
  if (eventId_ == 0) return;
  auto a = session_.db().annotation(eventId_, session_.annotator());
  if (!a) {
    emit failed(QString::fromStdString(a.error()));
    return;
  }
  if (!a->has_value()) return;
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

}  // namespace kicklab::app
