#include "database_watch.h"

#include <QSocketNotifier>

#include "kicklab/db/database.h"

namespace kicklab::app {

bool isConnectionLost(const std::string& error) {
  // The db layer's wording for a broken PostgreSQL connection (db/src/pg_connection.cpp).
  return error.find("connection to the server lost") != std::string::npos;
}

DatabaseWatch::DatabaseWatch(db::Database& db, QObject* parent) : QObject(parent), db_(db) {
  timer_.setInterval(kPollMs);
  connect(&timer_, &QTimer::timeout, this, &DatabaseWatch::poll);
}

DatabaseWatch::~DatabaseWatch() = default;

core::Status DatabaseWatch::start() {
  if (auto s = db_.watchChanges(); !s) return core::Error{s.error()};
  watchSocket();
  timer_.start();
  return core::Ok{};
}

void DatabaseWatch::watchSocket() {
  const int fd = db_.changeSocket();
  if (socket_ && socket_->socket() == fd) return;
  socket_.reset();
  if (fd < 0) return;
  socket_ = std::make_unique<QSocketNotifier>(fd, QSocketNotifier::Read);
  connect(socket_.get(), &QSocketNotifier::activated, this, &DatabaseWatch::poll);
}

void DatabaseWatch::noteConnectionLost(const QString& message) {
  socket_.reset();
  if (lost_) return;
  lost_ = true;
  emit lost(message);
}

void DatabaseWatch::poll() {
  if (polling_) return;  // a receiver of changed() may spin the event loop
  polling_ = true;
  auto changes = db_.othersChanged();
  if (!changes) {
    noteConnectionLost(QString::fromStdString(changes.error()));
    polling_ = false;
    return;
  }
  // A reconnect may have opened a new socket; after a loss the old notifier is gone.
  watchSocket();
  const bool back = lost_;
  lost_ = false;
  if (back) emit reconnected();
  if (*changes || back) emit changed();
  polling_ = false;
}

}  // namespace kicklab::app
