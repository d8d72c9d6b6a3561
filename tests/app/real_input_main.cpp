// The real-input tests (issue 13) run on an X server of their own: Xvfb is started before the
// QApplication, which uses it too (xcb), so the reference window the tests measure is laid out
// on the same screen, with the same fonts, as the kicklab process they drive. Exit code 77
// (ctest SKIP_RETURN_CODE) with a message when no X server can be started here.
#include <gtest/gtest.h>

#include <QApplication>
#include <QStandardPaths>
#include <cstdio>
#include <cstdlib>

#include "dialog_watch.h"
#include "isolation.h"
#include "watchdog.h"
#include "x_input.h"

int main(int argc, char** argv) {
  kicklab::test::isolateTestProcess();  // its own HOME, XDG folders, TMPDIR and working folder
  ::testing::InitGoogleTest(&argc, argv);
  kicklab::test::installWatchdog(std::chrono::seconds(180));
  constexpr int kSkip = 77;
  if (QStandardPaths::findExecutable("xdotool").isEmpty()) {
    std::printf("SKIPPED: xdotool is not installed (scripts/setup installs it)\n");
    return kSkip;
  }
  std::string why;
  auto server = kicklab::app::test::XServer::start(why);
  if (!server) {
    std::printf("SKIPPED: no X server can be started: %s (scripts/setup installs xvfb)\n",
                why.c_str());
    return kSkip;
  }
  ::setenv("DISPLAY", server->display().c_str(), 1);
  ::setenv("QT_QPA_PLATFORM", "xcb", 1);
  // The reference window's settings: none, as for a first start of kicklab (the isolated
  // XDG_CONFIG_HOME is empty).
  std::printf("real input on Xvfb %s\n", server->display().c_str());
  int rc = 0;
  {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("KickLab");
    QApplication::setApplicationName("kicklab");
    kicklab::app::test::watchDialogs(std::chrono::seconds(20));
    rc = RUN_ALL_TESTS();
  }
  // Ends without the exit-time leak check: under ASan it reports 128 bytes allocated from
  // generated code on the xcb platform (an anonymous executable mapping: no module, so
  // lsan.supp cannot name it). The app's objects are leak-checked in app_tests (offscreen).
  server.reset();
  kicklab::test::removeIsolatedFolder();
  std::fflush(nullptr);
  std::_Exit(rc);
}
