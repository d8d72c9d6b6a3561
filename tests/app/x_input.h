#pragma once
// Real X input for the app's tests (issue 13): an Xvfb server of the test binary's own and
// xdotool, which sends key and button events through the XTEST extension. They take the path a
// real keyboard and mouse take — X server, the window that has the X input focus, Qt's xcb
// platform, Qt's shortcut map and the focused widget — unlike QTest events, which are sent
// straight to a widget object past the focus widget.

#include <sys/types.h>

#include <QString>
#include <QStringList>
#include <optional>
#include <string>

namespace kicklab::app::test {

/// An Xvfb server on a display of its own (Xvfb picks a free one: -displayfd), stopped by the
/// destructor. Start it before the QApplication when the tests' own Qt should use it.
class XServer {
 public:
  /// The running server with one screen of `size` ("1920x1080"), or nothing with the reason in
  /// `why` (Xvfb missing or failing).
  static std::optional<XServer> start(std::string& why, const std::string& size = "1920x1080");
  XServer(XServer&& other) noexcept;
  XServer& operator=(XServer&&) = delete;
  ~XServer();
  /// ":N"
  const std::string& display() const { return display_; }

 private:
  XServer(pid_t pid, std::string display) : pid_(pid), display_(std::move(display)) {}
  pid_t pid_ = -1;
  std::string display_;
};

/// A window manager (Debian's openbox) on $DISPLAY, as an annotator's desktop has one: it frames,
/// places and activates windows and keeps them inside the screen. Stopped by the destructor
/// (and killed with the test binary).
class WindowManager {
 public:
  /// Running and managing the screen (_NET_SUPPORTING_WM_CHECK set), or nothing with `why`.
  static std::optional<WindowManager> start(std::string& why);
  WindowManager(WindowManager&& other) noexcept;
  WindowManager& operator=(WindowManager&&) = delete;
  ~WindowManager();

 private:
  explicit WindowManager(pid_t pid) : pid_(pid) {}
  pid_t pid_ = -1;
};

/// Runs `xdotool ARGS` on $DISPLAY; its standard output, trimmed. `ok` (when given) says whether
/// it exited 0; without `ok` a non-zero exit is a test failure.
QString xdotool(const QStringList& args, bool* ok = nullptr);

}  // namespace kicklab::app::test
