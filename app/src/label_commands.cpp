#include "label_commands.h"

#include <QObject>

#include "annotation_model.h"

namespace kicklab::app {

SetLabelCommand::SetLabelCommand(AnnotationModel& model, std::int64_t eventId, std::string key,
                                 bool on)
    : model_(model), eventId_(eventId), key_(std::move(key)), before_(!on), after_(on) {
  setText(QObject::tr("%1 %2 · %3")
              .arg(QString::fromStdString(key_), on ? "on" : "off", model_.eventName(eventId_)));
}

void SetLabelCommand::redo() {
  model_.goTo(eventId_);
  if (!model_.writeLabel(eventId_, key_, after_)) return setObsolete(true);
  if (!first_) model_.announce(QObject::tr("redone: %1").arg(text()));
  first_ = false;
}

void SetLabelCommand::undo() {
  model_.goTo(eventId_);
  if (!model_.writeLabel(eventId_, key_, before_)) return setObsolete(true);
  model_.announce(QObject::tr("undone: %1").arg(text()));
}

bool SetLabelCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const SetLabelCommand*>(other);
  if (o->eventId_ != eventId_ || o->key_ != key_) return false;
  after_ = o->after_;
  setText(o->text());
  if (after_ == before_) setObsolete(true);
  return true;
}

SetCommentCommand::SetCommentCommand(AnnotationModel& model, std::int64_t eventId,
                                     std::string before, std::string after,
                                     std::optional<std::pair<LabelSnapshot, LabelSnapshot>> sheet)
    : model_(model),
      eventId_(eventId),
      before_(std::move(before)),
      after_(std::move(after)),
      sheet_(std::move(sheet)) {
  setText(QObject::tr("comment · %1").arg(model_.eventName(eventId_)));
}

void SetCommentCommand::redo() {
  model_.goTo(eventId_);
  if (sheet_ && !model_.writeSnapshot(eventId_, sheet_->second, QObject::tr("labels as shown")))
    return setObsolete(true);
  if (!model_.writeComment(eventId_, after_)) return setObsolete(true);
  if (!first_) model_.announce(QObject::tr("redone: %1").arg(text()));
  first_ = false;
}

void SetCommentCommand::undo() {
  model_.goTo(eventId_);
  if (!model_.writeComment(eventId_, before_)) return setObsolete(true);
  if (sheet_ && !model_.writeSnapshot(eventId_, sheet_->first, QObject::tr("undo of the comment")))
    return setObsolete(true);
  model_.announce(QObject::tr("undone: %1").arg(text()));
}

bool SetCommentCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const SetCommentCommand*>(other);
  if (o->eventId_ != eventId_ || o->sheet_) return false;
  after_ = o->after_;
  if (after_ == before_ && !sheet_) setObsolete(true);
  return true;
}

StoreSheetCommand::StoreSheetCommand(AnnotationModel& model, std::int64_t eventId,
                                     LabelSnapshot before, LabelSnapshot after, const QString& what,
                                     std::string mergeKey)
    : model_(model),
      eventId_(eventId),
      before_(std::move(before)),
      after_(std::move(after)),
      what_(what),
      mergeKey_(std::move(mergeKey)) {
  setText(QObject::tr("%1 · %2").arg(what_, model_.eventName(eventId_)));
}

void StoreSheetCommand::redo() {
  model_.goTo(eventId_);
  if (!model_.writeSnapshot(eventId_, after_, what_)) return setObsolete(true);
  if (!first_) model_.announce(QObject::tr("redone: %1").arg(text()));
  first_ = false;
}

void StoreSheetCommand::undo() {
  model_.goTo(eventId_);
  if (!model_.writeSnapshot(eventId_, before_, QObject::tr("undo of %1").arg(what_)))
    return setObsolete(true);
  model_.announce(QObject::tr("undone: %1").arg(text()));
}

bool StoreSheetCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const StoreSheetCommand*>(other);
  if (mergeKey_.empty() || o->eventId_ != eventId_ || o->mergeKey_ != mergeKey_) return false;
  after_ = o->after_;
  what_ = o->what_;
  setText(o->text());
  if (after_ == before_) setObsolete(true);
  return true;
}

}  // namespace kicklab::app
