// The laptop tests (issue 24) run on an X server of their own at an annotator's screen size
// (`--screen 1366x768`, default 1366x768) with a window manager (openbox), started before the
// QApplication, which uses them too: the windows the tests build in-process are framed, placed
// and constrained as the real kicklab process's are. Exit code 77 (ctest SKIP_RETURN_CODE) with
// a message when Xvfb, openbox or xdotool is missing.
#include <gtest/gtest.h>

#include <QApplication>
#include <QStandardPaths>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "dialog_watch.h"
#include "isolation.h"
#include "laptop_screen.h"
#include "watchdog.h"
#include "x_input.h"

int main(int argc, char** argv) {
  kicklab::test::isolateTestProcess();  // its own HOME, XDG folders, TMPDIR and working folder
  ::testing::InitGoogleTest(&argc, argv);
  std::string size = "1366x768";
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--screen") == 0) size = argv[i + 1];
  kicklab::app::test::laptopScreenSize() = size;
  kicklab::test::installWatchdog(std::chrono::seconds(180));
  constexpr int kSkip = 77;
  for (const char* tool : {"xdotool", "openbox", "xprop", "xwininfo"})
    if (QStandardPaths::findExecutable(tool).isEmpty()) {
      std::printf("SKIPPED: %s is not installed (scripts/setup installs it)\n", tool);
      return kSkip;
    }
  std::string why;
  auto server = kicklab::app::test::XServer::start(why, size);
  if (!server) {
    std::printf("SKIPPED: no X server can be started: %s (scripts/setup installs xvfb)\n",
                why.c_str());
    return kSkip;
  }
  ::setenv("DISPLAY", server->display().c_str(), 1);
  ::setenv("QT_QPA_PLATFORM", "xcb", 1);
  auto wm = kicklab::app::test::WindowManager::start(why);
  if (!wm) {
    std::printf("SKIPPED: no window manager: %s\n", why.c_str());
    return kSkip;
  }
  std::printf("laptop screen %s on Xvfb %s with openbox\n", size.c_str(),
              server->display().c_str());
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
  wm.reset();
  server.reset();
  kicklab::test::removeIsolatedFolder();
  std::fflush(nullptr);
  std::_Exit(rc);
}
