#pragma once
// A real MainWindow on a fresh copy of the demo database, shown and active (offscreen), with
// its log tracks loaded and its first frame on screen.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QMenuBar>
#include <QTest>
#include <memory>

#include "demo_fixture.h"
#include "kicklab/db/database.h"
#include "main_window.h"
#include "workspace.h"

namespace kicklab::app::test {

/// Waits (processing events) until `done()` or `ms` pass; returns done().
template <typename F>
bool waitFor(F done, int ms = 10000) {
  QElapsedTimer t;
  t.start();
  while (!done() && t.elapsed() < ms) QTest::qWait(5);
  return done();
}

/// The menu bar action whose text (without its '&' mnemonic) is `text`; a failure when none.
inline QAction* menuAction(MainWindow& window, const QString& text) {
  for (auto* menu : window.menuBar()->findChildren<QMenu*>())
    for (auto* a : menu->actions())
      if (a->text().remove(QLatin1Char('&')) == text) return a;
  ADD_FAILURE() << "no menu action '" << text.toStdString() << "'";
  return nullptr;
}

class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dbPath_ = freshDemoCopy(::testing::UnitTest::GetInstance()->current_test_info()->name());
    prepareDatabase(dbPath_);
    if (HasFatalFailure()) return;
    WindowOptions o;
    o.annotator = "tester";
    window_ = std::make_unique<MainWindow>(o);
    window_->show();
    ASSERT_TRUE(window_->openDatabase(QString::fromStdString(dbPath_)))
        << window_->lastError().toStdString();
    QApplication::setActiveWindow(window_.get());
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    ASSERT_TRUE(waitFor([this] { return w().session().hasTracks(); }));
    ASSERT_TRUE(settle());
    ASSERT_GT(w().session().events().size(), 3u) << "the demo game has too few events";
  }
  void TearDown() override { window_.reset(); }
  /// Called on the fresh copy of the demo database before the window opens it.
  virtual void prepareDatabase(const std::string& /*path*/) {}

  Workspace& w() { return *window_->workspace(); }
  /// Waits until the newest frame request is on screen.
  bool settle() {
    return waitFor([this] {
      return w().video().isOpen() && w().video().settled() && !w().video().current().image.isNull();
    });
  }
  void key(Qt::Key k, Qt::KeyboardModifiers m = Qt::NoModifier) {
    QTest::keyClick(window_.get(), k, m);
  }
  /// A second connection to the database, as another process would see it.
  db::Database readBack() {
    auto db = db::Database::open(dbPath_);
    EXPECT_TRUE(db.ok());
    return std::move(*db);
  }
  std::vector<std::string> storedLabels(std::int64_t eventId) {
    auto db = readBack();
    auto a = db.annotation(eventId, "tester");
    EXPECT_TRUE(a.ok());
    return a.ok() && a->has_value() ? (*a)->labels : std::vector<std::string>{};
  }
  std::int64_t currentEventId() {
    return w().session().events().at(w().events().current()).event.id;
  }

  std::string dbPath_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace kicklab::app::test
