#pragma once
// The label panel: the current event's header (robot, time, action, labeled by whom, the
// annotator's progress over the kicks of the game, what Return will do), the scheme's labels in
// their three groups as check boxes with their hotkeys, the comment and a saved-state line, and
// the navigation buttons. The event list with its filters is a second widget (eventList()), which
// the window docks apart. Every edit is pushed as an undo command on the QUndoStack passed in;
// the commands write through to the database (label_commands.h).
//
// What the boxes show is the current event's LabelSheet (label_sheet.h; issue 24): a suggested
// value is italic and tinted (blue when certain, orange when unknown or below
// kCertainConfidence), checked for yes, unchecked for no, partially checked for unknown, with
// "yes 0.93" / "no 0.88" / "unknown" on its second line; a label the annotator toggled in a draft
// is underlined with "yours" there; a confirmed label is plain. The box's dynamic property
// "suggestion" is "yes", "no" or "unknown" while it shows a suggestion, "" otherwise; "source" is
// "suggested", "touched", "stored" or "none". Every box has two lines whatever it shows, so the
// panel keeps its height and width from event to event. The tooltip has the label's text and, with
// a suggestion, "suggested: yes (0.93)", the evidence and the rule set. GUI thread only; all
// references must outlive the panel.

#include <QPointer>
#include <QString>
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
  ~LabelPanel() override;

  /// The check box of a label key (null if the scheme has none).
  QCheckBox* box(const std::string& key) const;
  QLineEdit* commentEdit() const { return comment_; }
  QTableView* eventTable() const { return table_; }
  /// The saved-state line ("saved: balldirection on · 12:04:33" or the error).
  QString savedText() const;
  /// Who labels, as the header shows it ("annotator: ann"); `warning` (e.g. a default name) in
  /// orange after it.
  void setAnnotatorNote(const QString& name, const QString& warning);
  /// The "Store as shown (Return)" button.
  QPushButton* confirmButton() const { return confirm_; }
  /// The filters, the annotator's progress and the event table, for a dock of their own.
  QWidget* eventList() const { return eventList_; }
  /// The annotator as the header names them, with the warning after it when there is one
  /// ("anna", "root · the login name: set yours in Settings ▸ Annotator…").
  QString annotatorText() const {
    return annotatorWarning_.isEmpty() ? annotatorName_
                                       : annotatorName_ + QStringLiteral(" · ") + annotatorWarning_;
  }
  /// The header's progress line: "37 of 90 kicks labeled by you · 12 uncertain suggestions left".
  QString progressText() const;
  /// What Return will do on the current event, in words (LabelSheet::returnText).
  QString returnText() const;

 signals:
  /// One line for the window's status bar about what confirmShown() did; `problem` when it
  /// failed.
  void status(const QString& text, bool problem);

 public slots:
  /// Toggles a label of the current event (what its hotkey and a click do), flipping what the
  /// box shows (LabelSheet::afterToggle): on a confirmed event one SetLabelCommand, otherwise a
  /// StoreSheetCommand that stores the whole sheet as a draft.
  void toggleLabel(const std::string& key);
  /// Return (LabelSheet::afterReturn): stores exactly what the panel shows and confirms the
  /// event (one StoreSheetCommand, one undo step) unless it is confirmed already, then moves to
  /// the next event of the list (as ↓ does). False when there is no event or the write failed.
  bool confirmShown();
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
  QLabel* progress_;
  QLabel* next_;  ///< what Return will do
  QString annotatorName_, annotatorWarning_;
  QWidget* boxesHost_;
  std::map<std::string, QCheckBox*> boxes_;
  std::map<std::string, QString> boxText_;  ///< "[Q] badView" per key
  QLineEdit* comment_;
  QLabel* saved_;
  QComboBox* robot_;
  QComboBox* action_;
  QComboBox* labeled_;
  QComboBox* suggested_;
  QPushButton* confirm_;
  QPointer<QWidget> eventList_;
  QTableView* table_;
};

}  // namespace kicklab::app
