#pragma once
// Undoable label edits. Each redo/undo writes through AnnotationModel to the database at once.
// Commands name their event, so undoing after moving to another event changes the right one.
// Repeated toggles of one label of one event merge into one command (back to the start state
// makes it obsolete); consecutive comment edits of one event merge too. A failed write makes
// the command obsolete, so the stack never holds a change that is not in the database.
// Undo and redo first go to the command's event (AnnotationModel::goTo), so what changes is on
// screen, and announce what they did naming the event (issue 24); the text of each command
// (the Edit menu's "Undo …") names it too: "fall on · event 3 (#4, 0:15.1)".

#include <QUndoCommand>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "label_sheet.h"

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
  bool first_ = true;
};

/// A comment edit. On an event without an annotation a comment makes one: `sheet` then holds
/// the label snapshots before and after (what the boxes show, stored as a draft, label_sheet.h),
/// written before the comment on redo and after it on undo, so undo leaves no annotation.
class SetCommentCommand : public QUndoCommand {
 public:
  SetCommentCommand(AnnotationModel& model, std::int64_t eventId, std::string before,
                    std::string after,
                    std::optional<std::pair<LabelSnapshot, LabelSnapshot>> sheet = std::nullopt);
  void redo() override;
  void undo() override;
  int id() const override { return 2; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AnnotationModel& model_;
  std::int64_t eventId_;
  std::string before_, after_;
  std::optional<std::pair<LabelSnapshot, LabelSnapshot>> sheet_;
  bool first_ = true;
};

/// A change of an event that is not confirmed (issue 24, label_sheet.h): a toggle that stores the
/// whole sheet as a draft, or Return storing what is shown and confirming. Each direction is one
/// AnnotationModel::writeSnapshot (one transaction). Undo of the first change of an event goes
/// back to no annotation at all. Toggles of one label of one event merge (`mergeKey` not empty).
class StoreSheetCommand : public QUndoCommand {
 public:
  StoreSheetCommand(AnnotationModel& model, std::int64_t eventId, LabelSnapshot before,
                    LabelSnapshot after, const QString& what, std::string mergeKey = {});
  void redo() override;
  void undo() override;
  int id() const override { return 3; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AnnotationModel& model_;
  std::int64_t eventId_;
  LabelSnapshot before_, after_;
  QString what_;
  std::string mergeKey_;
  bool first_ = true;
};

}  // namespace kicklab::app
