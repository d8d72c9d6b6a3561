// The app tests need one QApplication for the whole binary (offscreen unless told otherwise).
// The process is isolated (tests/support/isolation.h: its own HOME, XDG folders, TMPDIR and
// working directory, so settings start empty and Qt's file dialogs remember nothing of another
// run), every test has a watchdog (a hang names the test and the dialog that was open), and a
// dialog left unanswered for 20 s fails the test and is closed.
#include <gtest/gtest.h>

#include <QApplication>

#include "dialog_watch.h"
#include "isolation.h"
#include "watchdog.h"

int main(int argc, char** argv) {
  kicklab::test::isolateTestProcess();
  ::testing::InitGoogleTest(&argc, argv);
  kicklab::test::installWatchdog(std::chrono::seconds(120));
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QApplication::setOrganizationName("KickLabTest");
  QApplication::setApplicationName("kicklab-test");
  kicklab::app::test::watchDialogs(std::chrono::seconds(20));
  return RUN_ALL_TESTS();
}
