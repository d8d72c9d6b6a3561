#pragma once
// The game's kick events as a table (robot, video time, action, suggestions, labeled by),
// filtered by robot, action, labeled state and the state of their suggestions, and the current
// event with next/previous/next-unlabeled navigation over the filtered rows. "Labeled" is
// EventEntry::labeled: confirmed by this annotator (an annotation row), whether or not the event
// has suggestions. GUI thread only; the Session must outlive both.

#include <QAbstractTableModel>
#include <string>
#include <vector>

namespace kicklab::app {

class Session;

/// "m:ss.s" of a video time in seconds.
QString formatVideoTime(double seconds);

struct EventFilter {
  enum class Labeled { kAll, kLabeled, kUnlabeled };
  /// By EventEntry::suggestionState (label_suggestions.h): every event, those whose suggestions
  /// are uncertain, those whose suggestions are all certain, those without suggestions.
  enum class Suggested { kAll, kUncertain, kCertain, kNone };
  int player = 0;      ///< 0 = every robot
  std::string action;  ///< "" = every action (of those `turns` lets through)
  /// Turns ("turn" events) in the list: off by default, so navigation, "next unlabeled" and
  /// Return's advance visit kicks only (issue 24). An action filter of "turn" shows them.
  bool turns = false;
  Labeled labeled = Labeled::kAll;
  Suggested suggested = Suggested::kAll;
};

class EventListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  /// kSuggestions: "" without suggestions, "certain", or "N uncertain" (labels of the scheme not
  /// certain, label_suggestions.h).
  enum Column { kRobot, kTime, kAction, kSuggestions, kLabeled, kColumnCount };

  explicit EventListModel(Session& session, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;

  void setFilter(const EventFilter& filter);
  const EventFilter& filter() const { return filter_; }
  /// Session event index of a row / row of a session event (-1 when filtered out).
  int eventAt(int row) const;
  int rowOf(int event) const;

  /// The current event (session index, -1 = none).
  int current() const { return current_; }
  void setCurrent(int event);
  /// Moves to the next/previous row after the current one (the first row when none is
  /// current); false at the ends.
  bool next();
  bool previous();
  /// Moves to the next row after the current one that this annotator has not labeled,
  /// wrapping around once; false when there is none.
  bool nextUnlabeled();
  /// The same backwards.
  bool previousUnlabeled();

 signals:
  void currentChanged(int event);

 private:
  void rebuild();
  bool passes(int event) const;
  bool moveUnlabeled(int step);

  Session& session_;
  EventFilter filter_;
  std::vector<int> rows_;
  int current_ = -1;
};

}  // namespace kicklab::app
