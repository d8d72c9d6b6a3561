#pragma once
// Undoable label edits. Each redo/undo writes through AnnotationModel to the database at once.
// Commands name their event, so undoing after moving to another event changes the right one.
// Repeated toggles of one label of one event merge into one command (back to the start state
// makes it obsolete); consecutive comment edits of one event merge too. A failed write makes
// the command obsolete, so the stack never holds a change that is not in the database.

#include <QUndoCommand>
#include <cstdint>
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

}  // namespace kicklab::app
