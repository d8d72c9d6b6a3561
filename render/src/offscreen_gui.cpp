#include "kicklab/render/offscreen_gui.h"

#include <sys/stat.h>
#include <unistd.h>

#include <QGuiApplication>
#include <cstdlib>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
// What Qt keeps until exit (offscreen_gui.h). Weak and exported: the media loader has the same.
extern "C" __attribute__((weak, visibility("default"))) const char* __lsan_default_suppressions() {
  return kicklab::render::kQtLeakSuppressions;
}
#endif

namespace kicklab::render {

void ensureOffscreenGui() {
  if (QGuiApplication::instance() != nullptr) return;
  if (std::getenv("QT_QPA_PLATFORM") == nullptr) setenv("QT_QPA_PLATFORM", "offscreen", 0);
  if (std::getenv("XDG_RUNTIME_DIR") == nullptr) {
    // Qt wants a private runtime folder; headless root shells often have none.
    const std::string dir = "/tmp/runtime-" + std::to_string(getuid());
    mkdir(dir.c_str(), 0700);
    setenv("XDG_RUNTIME_DIR", dir.c_str(), 0);
  }
  static int argc = 1;
  static char name[] = "replay";
  static char* argv[] = {name, nullptr};
  static const QGuiApplication* const app = new QGuiApplication(argc, argv);
  (void)app;
}

}  // namespace kicklab::render
