#pragma once
// One open database: the Session and everything that works on it — the time cursor, the undo
// stack, the annotation and event models, the video controller — and the views, wired so that
// the current event drives the cursor (event begin), the loop window (begin − 1 s … end + 3 s),
// the field view's decision and the prefetch of the next events, and the cursor drives the video
// (through the session's clocks) and the field view's beliefs (the event's robot, and optionally
// every other robot of the game at the same video time).
//
// The views are created without a parent for the main window to place; the Workspace deletes
// them before its models. GUI thread only.

#include <QObject>
#include <QPointer>
#include <QScrollArea>
#include <QStringList>
#include <QUndoStack>
#include <memory>
#include <optional>
#include <string>

#include "annotation_model.h"
#include "database_watch.h"
#include "event_list_model.h"
#include "kicklab/core/decision.h"
#include "kicklab/core/field.h"
#include "sample_decision.h"
#include "session.h"
#include "time_cursor.h"
#include "video_controller.h"

namespace kicklab::app {

class FieldView;
class LabelPanel;
class SyncPanel;
class TimelineView;
class VideoView;

class Workspace : public QObject {
  Q_OBJECT

 public:
  /// `preset`: the decision preset whose stored (or simulated) samples the field view shows.
  Workspace(std::unique_ptr<Session> session, const std::string& preset, QObject* parent = nullptr);
  ~Workspace() override;

  Session& session() { return *session_; }
  TimeCursor& cursor() { return cursor_; }
  QUndoStack& undoStack() { return undo_; }
  AnnotationModel& annotations() { return annotations_; }
  EventListModel& events() { return events_; }
  VideoController& video() { return video_; }
  /// Other sessions' changes and the server connection (database_watch.h), started by the
  /// constructor: their label changes show in the event list, the label panel and the timeline
  /// within DatabaseWatch::kPollMs (SQLite) or at once (PostgreSQL), never writing anything.
  DatabaseWatch& watch() { return watch_; }

  VideoView* videoView() const;
  LabelPanel* labelPanel() const;
  FieldView* fieldView() const;
  TimelineView* timeline() const;
  /// The timeline in a vertical scroll area (lanes of a fixed height; the current event's lane
  /// is scrolled into view): what the window docks.
  QScrollArea* timelineArea() const;
  SyncPanel* syncPanel() const;

  /// The decision the field view shows for the current event (empty when none).
  const std::optional<EventDecision>& decision() const { return decision_; }
  /// One-line problems (missing video, preset, log) for the status bar.
  const QStringList& problems() const { return problems_; }

 public slots:
  /// Seeks the cursor to the current event's begin (e.g. after a sync change).
  void seekToCurrentEvent();
  /// Shows or hides the other robots' beliefs in the field view.
  void setShowOtherRobots(bool on);

 signals:
  void problem(const QString& message);
  /// Another session's changes were read in: the events (session indices) whose annotations or
  /// suggestions changed.
  void labelsRefreshed(const QList<int>& events);
  /// The database can be reached again after problem() said the connection was lost.
  void reconnected(const QString& message);

 private:
  /// The session's video files (its chapters in order) for the player.
  QStringList videoChapters() const;
  void onCurrentEvent(int event);
  /// Per database, game and annotator: the event last shown (QSettings "position/…"), so coming
  /// back to a game starts where the annotator left it; the first event of the list without.
  QString positionKey() const;
  void startAtRememberedEvent();
  void onCursor(double t);
  void prefetchAround(int event);
  /// Reads other sessions' changes into the session and the models (DatabaseWatch::changed).
  void refreshLabels();

  std::unique_ptr<Session> session_;
  TimeCursor cursor_;
  QUndoStack undo_;
  AnnotationModel annotations_;
  EventListModel events_;
  VideoController video_;
  DatabaseWatch watch_;
  std::optional<core::DecisionParams> params_;
  core::FieldGeometry field_;
  std::optional<EventDecision> decision_;
  QStringList problems_;

  QPointer<VideoView> videoView_;
  QPointer<LabelPanel> labelPanel_;
  QPointer<FieldView> fieldView_;
  QPointer<TimelineView> timeline_;
  QPointer<QScrollArea> timelineArea_;
  QPointer<SyncPanel> syncPanel_;
};

}  // namespace kicklab::app
