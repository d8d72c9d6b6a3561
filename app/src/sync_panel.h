#pragma once
// The sync panel: each robot log's clock mapping (method, offset, drift, residual; "unsynced"
// when no SyncResult is stored) and manual sync points: pick a logged game-state change (or the
// log time at the cursor) and mark the video frame on screen as the same moment. One point fixes
// the offset, two or more also the drift (pipeline::fitSync); stored with method "manual" through
// db::Database::addSyncResult, after which every view follows the new mapping.
// GUI thread only.

#include <QWidget>
#include <utility>
#include <vector>

class QComboBox;
class QLabel;
class QTableWidget;

namespace kicklab::app {

class Session;
class TimeCursor;

class SyncPanel : public QWidget {
  Q_OBJECT

 public:
  SyncPanel(Session& session, TimeCursor& cursor, QWidget* parent = nullptr);

  /// Adds a point for the selected log: (log time of the chosen moment, cursor video time).
  void markPoint();
  /// Adds a point for the selected log: (logSeconds, cursor video time).
  void markPoint(double logSeconds);
  /// Fits and stores the points; false (message shown) when there are none or storing fails.
  bool storeManualSync();
  /// Selects a log row.
  void selectLog(int log);
  int pointCount() const { return static_cast<int>(points_.size()); }

 private:
  void refresh();
  void refreshMoments();
  int selectedLog() const;

  Session& session_;
  TimeCursor& cursor_;
  QTableWidget* table_;
  QComboBox* moment_;
  QLabel* status_;
  std::vector<std::pair<double, double>> points_;  ///< (log s, video s)
  int pointsLog_ = -1;
};

}  // namespace kicklab::app
