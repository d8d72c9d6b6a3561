// Not a test of the app: the tests that app_watchdog_test runs in a child process to see the
// watchdog and the dialog watch at work (tests/support/watchdog.h, dialog_watch.h). Each one
// fails or hangs on purpose; they run only when KICKLAB_WATCHDOG_PROBE is set.
#include <gtest/gtest.h>

#include <QMessageBox>
#include <QProcess>
#include <cstdlib>

namespace kicklab::app::test {
namespace {

bool probing() {
  return std::getenv("KICKLAB_WATCHDOG_PROBE") != nullptr;
}

// Starts a child that would outlive the test, then waits forever on a dialog nobody answers.
TEST(Probe, HangsWithADialogOpen) {
  if (!probing()) GTEST_SKIP() << "a probe for app_watchdog_test";
  QProcess child;
  child.start("sleep", {"611"});
  ASSERT_TRUE(child.waitForStarted());
  QMessageBox box(QMessageBox::Question, "Probe", "waiting for an answer");
  box.exec();  // returns only if the dialog watch closes it, which its bound here prevents
}

// A dialog nobody answers: the dialog watch fails the test and closes the dialog.
TEST(Probe, LeavesADialogUnanswered) {
  if (!probing()) GTEST_SKIP() << "a probe for app_watchdog_test";
  QMessageBox box(QMessageBox::Question, "Probe", "nobody answers this");
  box.exec();
  SUCCEED() << "the dialog was closed";
}

}  // namespace
}  // namespace kicklab::app::test
