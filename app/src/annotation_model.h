#pragma once
// The annotator's labels and comment of the current event, written through to the database:
// every change is committed (with its audit row) before writeLabel/writeComment return, so a
// crash or kill right after never loses it. Edits come from the undo commands in
// label_commands.h, never from views directly.
//
// Errors (database busy, constraint): the change is not applied, failed() carries one line. A
// lost server connection: "Server connection lost — the change to KEY of event N was NOT saved;
// reconnecting…" and connectionLost().
// GUI thread only; the Session must outlive the model.

#include <QObject>
#include <QString>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "label_sheet.h"

namespace kicklab::app {

class Session;

class AnnotationModel : public QObject {
  Q_OBJECT

 public:
  explicit AnnotationModel(Session& session, QObject* parent = nullptr);
  /// Called before every write: the Workspace re-establishes a lost server connection there
  /// (DatabaseWatch::poll), so the first change after the server is back is saved even before the
  /// watch's timer noticed (the db layer does not retry on a connection whose reconnect failed).
  void setBeforeWrite(std::function<void()> beforeWrite) { beforeWrite_ = std::move(beforeWrite); }
  /// How the window shows an event (the undo commands go to the event they change).
  void setGoTo(std::function<void(std::int64_t)> goTo) { goTo_ = std::move(goTo); }
  void goTo(std::int64_t eventId) {
    if (goTo_ && eventId != eventId_) goTo_(eventId);
  }
  /// "event 3 (#4, 0:15.1)": how messages and undo texts name an event of the session.
  QString eventName(std::int64_t eventId) const;
  /// One line for the status bar about an undo or redo (announced()).
  void announce(const QString& text) { emit announced(text); }

  /// Loads the annotator's annotation of `eventId` (0 = none).
  void showEvent(std::int64_t eventId);
  /// Re-reads the current event's annotation (another session changed the database); emits
  /// changed() only when the labels, the comment or the confirmed state differ. Only reads.
  void refresh();
  std::int64_t eventId() const { return eventId_; }
  /// The annotator has an annotation of the current event (a database row, even with no label
  /// set): its labels are the person's. Before that the label panel shows the suggestions.
  bool confirmed() const { return confirmed_; }
  bool isSet(const std::string& key) const { return labels_.count(key) != 0; }
  const std::set<std::string>& labels() const { return labels_; }
  const std::string& comment() const { return comment_; }
  /// The current event's stored labels and this session's draft of it (label_sheet.h).
  LabelSnapshot snapshot() const;
  /// Forgets every draft (another annotator's name: the drafts were the old name's).
  void clearDrafts() { drafts_.clear(); }
  /// What the label panel shows for the current event.
  LabelSheet sheet() const;

  /// Sets or clears a label of any event of the session; true when stored.
  bool writeLabel(std::int64_t eventId, const std::string& key, bool on);
  bool writeComment(std::int64_t eventId, const std::string& comment);
  /// Makes event `eventId` what `snapshot` says: its labels (keeping the stored comment) with one
  /// putAnnotation, or no annotation (removeAnnotation; a stored comment stays, with no label),
  /// and its draft. True when stored; on failure nothing changes (the draft neither).
  bool writeSnapshot(std::int64_t eventId, const LabelSnapshot& snapshot, const QString& what);

 signals:
  /// The current event's labels or comment changed.
  void changed();
  /// A change was stored; `what` says which ("balldirection on", "comment").
  void saved(const QString& what);
  /// An undo or redo happened: "undone: fall on · event 3 (#4, 0:15.1)".
  void announced(const QString& text);
  void failed(const QString& message);
  /// A write failed because the server connection is gone (failed() has said which change was
  /// not saved); `error` is the database's line.
  void connectionLost(const QString& error);

 private:
  void reload();
  /// A write of `change` to event `eventId` failed with `error`: failed() (and connectionLost())
  /// with one line; the model keeps what is stored
  /// (the label panel shows that; a comment field keeps its text for another try).
  void writeFailed(std::int64_t eventId, const QString& change, const std::string& error);

  Session& session_;
  std::int64_t eventId_ = 0;
  bool confirmed_ = false;
  std::set<std::string> labels_;
  std::string comment_;
  std::function<void()> beforeWrite_;
  std::function<void(std::int64_t)> goTo_;
  /// Drafts of this session by event id (label_sheet.h), each with the labels it stored; an
  /// event confirmed has none. A draft whose stored labels another session changed since is
  /// void (the panel then shows what is stored, confirmed).
  std::map<std::int64_t, std::pair<LabelDraft, std::set<std::string>>> drafts_;
};

}  // namespace kicklab::app
