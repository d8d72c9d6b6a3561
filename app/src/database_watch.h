#pragma once
// Watches the open database for other annotators' changes (live collaboration, issue 17) and for
// the server going away and coming back.
//
// Contracts
// - start() calls db::Database::watchChanges(). From then on othersChanged() is polled when the
//   change socket (PostgreSQL's connection) becomes readable — a NOTIFY arrives, or the server
//   closed the connection — and every kPollMs on a timer: SQLite has no socket (PRAGMA
//   data_version is compared), and on PostgreSQL the timer is what re-establishes a lost
//   connection (the db layer reconnects on the next call outside a transaction).
// - changed() when othersChanged() says something was committed (on PostgreSQL also the
//   session's own commits, so receivers compare what they read with what they hold), and after a
//   reconnect (notifications may have been missed meanwhile).
// - lost(message) once when the database cannot be reached (a poll failed, or a caller reported a
//   failed write through noteConnectionLost()); reconnected() once at the first poll that works
//   again afterwards, before changed(). While lost, the socket is not watched (a closed socket
//   stays readable); the timer keeps trying.
// - Never writes to the database. GUI thread only; the Database must outlive the watch.

#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>

#include "kicklab/core/result.h"

class QSocketNotifier;

namespace kicklab::db {
class Database;
}

namespace kicklab::app {

class DatabaseWatch : public QObject {
  Q_OBJECT

 public:
  /// How often othersChanged() is polled (ms): the "within a second" of issue 17 for SQLite and
  /// the retry interval while a server is away.
  static constexpr int kPollMs = 500;

  explicit DatabaseWatch(db::Database& db, QObject* parent = nullptr);
  ~DatabaseWatch() override;

  /// Starts watching; an error (e.g. LISTEN failed) leaves the watch stopped.
  core::Status start();
  /// The database could not be reached at the last poll or write.
  bool isLost() const { return lost_; }
  /// A write failed because the connection is gone: lost() now (unless already lost), and the
  /// next working poll says reconnected().
  void noteConnectionLost(const QString& message);
  /// Polls once now (what the timer and the socket do).
  void poll();

 signals:
  void changed();
  void lost(const QString& message);
  void reconnected();

 private:
  void watchSocket();

  db::Database& db_;
  QTimer timer_;
  std::unique_ptr<QSocketNotifier> socket_;
  bool lost_ = false;
  bool polling_ = false;
};

/// True when `error` (a db:: error line) says the server connection is gone.
bool isConnectionLost(const std::string& error);

}  // namespace kicklab::app
