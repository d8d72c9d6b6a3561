#pragma once
// The label panel: the current event's header (robot, time, action, labeled by whom, its
// suggestions), the scheme's labels in their three groups as check boxes with their hotkeys, the
// comment, a visible saved state, filters (robot, action, labeled, suggestions) and the event
// list with navigation buttons and "Accept suggestions". Every edit is pushed as an undo command
// on the QUndoStack passed in; the commands write through to the database (label_commands.h).
//
// Suggestions (issue 16): once the annotator has confirmed the event (AnnotationModel::
// confirmed()), the boxes show the person's labels as plain check boxes. Before that, a label
// with a suggestion shows the suggested value instead, distinctly: italic and tinted (blue when
// certain, orange when unknown or below kCertainConfidence), checked for yes, unchecked for no,
// partially checked for unknown, with "yes 0.93" / "no 0.88" / "unknown" on a second line;
// the box's dynamic property "suggestion" is "yes", "no" or "unknown" then, "" otherwise. The
// tooltip has the label's text and, with a suggestion, "suggested: yes (0.93)", the evidence and
// the rule set, whether confirmed or not.
// GUI thread only; all references must outlive the panel.

#include <QWidget>
#include <map>
#include <string>

#include "kicklab/db/records.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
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
  /// The "Accept suggestions" button.
  QPushButton* acceptButton() const { return accept_; }

 signals:
  /// One line for the window's status bar about what acceptSuggestions() did; `problem` when
  /// it failed.
  void status(const QString& text, bool problem);

 public slots:
  /// Toggles a label of the current event (what its hotkey does): sets it when the annotator's
  /// stored labels do not have it, else clears it; suggestions do not count.
  void toggleLabel(const std::string& key);
  /// Accepts the current event's suggestions as the annotator's labels (label_suggestions.h
  /// acceptedLabels): one AcceptSuggestionsCommand (one putAnnotation, one undo step), then the
  /// next event of the list (as ↓ does). Nothing to accept (no event, no suggestions): nothing
  /// changes and status() says so; labels that already are the accepted set: no write, but it
  /// moves on. False when nothing was accepted.
  bool acceptSuggestions();
  /// Stores the comment field when it differs from the stored comment.
  void commitComment();

 private:
  void rebuildBoxes();
  void rebuildFilters();
  void applyFilter();
  void updateHeader();
  void updateBoxes();
  /// The current event's suggestion of `key` (null when none or no current event).
  const db::Suggestion* suggestion(const std::string& key) const;

  Session& session_;
  AnnotationModel& annotations_;
  EventListModel& events_;
  QUndoStack& undo_;
  QLabel* header_;
  QWidget* boxesHost_;
  std::map<std::string, QCheckBox*> boxes_;
  std::map<std::string, QString> boxText_;  ///< "[Q] badView" per key
  QLineEdit* comment_;
  QLabel* saved_;
  QComboBox* robot_;
  QComboBox* action_;
  QComboBox* labeled_;
  QComboBox* suggested_;
  QPushButton* accept_;
  QTableView* table_;
};

}  // namespace kicklab::app
