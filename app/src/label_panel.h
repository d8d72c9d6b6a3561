#pragma once
// The label panel: the current event's header (robot, time, action, labeled by whom), the
// scheme's labels in their three groups as check boxes with their hotkeys, the comment, a
// visible saved state, filters (robot, action, labeled) and the event list with navigation
// buttons. Every edit is pushed as an undo command on the QUndoStack passed in; the commands
// write through to the database (label_commands.h).
// GUI thread only; all references must outlive the panel.

#include <QWidget>
#include <map>
#include <string>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QTableView;
class QUndoStack;

namespace kicklab::app {

class AnnotationModel;
class EventListModel;
class Session;

class LabelPanel : public QWidget {
  Q_OBJECT

 public:
  LabelPanel(Session& session, AnnotationModel& annotations, EventListModel& events,
             QUndoStack& undo, QWidget* parent = nullptr);

  /// The check box of a label key (null if the scheme has none).
  QCheckBox* box(const std::string& key) const;
  QLineEdit* commentEdit() const { return comment_; }
  QTableView* eventTable() const { return table_; }
  /// The saved-state line ("saved: balldirection on · 12:04:33" or the error).
  QString savedText() const;

 public slots:
  /// Toggles a label of the current event (what its hotkey does).
  void toggleLabel(const std::string& key);
  /// Stores the comment field when it differs from the stored comment.
  void commitComment();

 private:
  void rebuildBoxes();
  void rebuildFilters();
  void applyFilter();
  void updateHeader();
  void updateBoxes();

  Session& session_;
  AnnotationModel& annotations_;
  EventListModel& events_;
  QUndoStack& undo_;
  QLabel* header_;
  QWidget* boxesHost_;
  std::map<std::string, QCheckBox*> boxes_;
  QLineEdit* comment_;
  QLabel* saved_;
  QComboBox* robot_;
  QComboBox* action_;
  QComboBox* labeled_;
  QTableView* table_;
};

}  // namespace kicklab::app
