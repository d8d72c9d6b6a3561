#include "label_commands.h"

#include <QObject>

#include "annotation_model.h"

namespace kicklab::app {

SetLabelCommand::SetLabelCommand(AnnotationModel& model, std::int64_t eventId, std::string key,
                                 bool on)
    : model_(model), eventId_(eventId), key_(std::move(key)), before_(!on), after_(on) {
  setText(QObject::tr("%1 %2").arg(QString::fromStdString(key_), on ? "on" : "off"));
}

void SetLabelCommand::redo() {
  if (!model_.writeLabel(eventId_, key_, after_)) setObsolete(true);
}

void SetLabelCommand::undo() {
  if (!model_.writeLabel(eventId_, key_, before_)) setObsolete(true);
}

bool SetLabelCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const SetLabelCommand*>(other);
  if (o->eventId_ != eventId_ || o->key_ != key_) return false;
  after_ = o->after_;
  if (after_ == before_) setObsolete(true);
  return true;
}

SetCommentCommand::SetCommentCommand(AnnotationModel& model, std::int64_t eventId,
                                     std::string before, std::string after)
    : model_(model), eventId_(eventId), before_(std::move(before)), after_(std::move(after)) {
  setText(QObject::tr("comment"));
}

void SetCommentCommand::redo() {
  if (!model_.writeComment(eventId_, after_)) setObsolete(true);
}

void SetCommentCommand::undo() {
  if (!model_.writeComment(eventId_, before_)) setObsolete(true);
}

bool SetCommentCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const SetCommentCommand*>(other);
  if (o->eventId_ != eventId_) return false;
  after_ = o->after_;
  if (after_ == before_) setObsolete(true);
  return true;
}

AcceptSuggestionsCommand::AcceptSuggestionsCommand(AnnotationModel& model, std::int64_t eventId,
                                                   std::set<std::string> before,
                                                   std::set<std::string> after)
    : model_(model), eventId_(eventId), before_(std::move(before)), after_(std::move(after)) {
  setText(QObject::tr("accept suggestions"));
}

void AcceptSuggestionsCommand::redo() {
  if (!model_.writeLabels(eventId_, after_, QObject::tr("suggestions accepted"))) setObsolete(true);
}

void AcceptSuggestionsCommand::undo() {
  if (!model_.writeLabels(eventId_, before_, QObject::tr("labels before accepting restored")))
    setObsolete(true);
}

}  // namespace kicklab::app
