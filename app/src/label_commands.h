#pragma once
// Undoable label edits. Each redo/undo writes through AnnotationModel to the database at once.
// Commands name their event, so undoing after moving to another event changes the right one.
// Repeated toggles of one label of one event merge into one command (back to the start state
// makes it obsolete); consecutive comment edits of one event merge too. A failed write makes
// the command obsolete, so the stack never holds a change that is not in the database.

#include <QUndoCommand>
#include <cstdint>
#include <set>
#include <string>

namespace kicklab::app {

class AnnotationModel;

class SetLabelCommand : public QUndoCommand {
 public:
  SetLabelCommand(AnnotationModel& model, std::int64_t eventId, std::string key, bool on);
  void redo() override;
  void undo() override;
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AnnotationModel& model_;
  std::int64_t eventId_;
  std::string key_;
  bool before_, after_;
};

class SetCommentCommand : public QUndoCommand {
 public:
  SetCommentCommand(AnnotationModel& model, std::int64_t eventId, std::string before,
                    std::string after);
  void redo() override;
  void undo() override;
  int id() const override { return 2; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AnnotationModel& model_;
  std::int64_t eventId_;
  std::string before_, after_;
};

/// Accepting an event's suggestions (issue 16): the annotator's label set before and after, each
/// written with one AnnotationModel::writeLabels (one putAnnotation, one transaction). One undo
/// step; never merges. Undo restores the label set before; the annotation row stays, so an event
/// confirmed by accepting stays confirmed (with the labels it had before, none if it had none).
class AcceptSuggestionsCommand : public QUndoCommand {
 public:
  AcceptSuggestionsCommand(AnnotationModel& model, std::int64_t eventId,
                           std::set<std::string> before, std::set<std::string> after);
  void redo() override;
  void undo() override;

 private:
  AnnotationModel& model_;
  std::int64_t eventId_;
  std::set<std::string> before_, after_;
};

}  // namespace kicklab::app
