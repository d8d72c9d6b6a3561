#include "x_input.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QProcess>
#include <cstdlib>

namespace kicklab::app::test {

std::optional<XServer> XServer::start(std::string& why, const std::string& size) {
  const std::string screen = size + "x24";
  int fds[2];
  if (::pipe(fds) != 0) {
    why = "pipe() failed";
    return std::nullopt;
  }
  const std::string fd = std::to_string(fds[1]);
  const pid_t pid = ::fork();
  if (pid < 0) {
    why = "fork() failed";
    return std::nullopt;
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // no Xvfb left over when a test binary is killed
    ::close(fds[0]);
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", screen.c_str(), "-nolisten",
             "tcp", "-noreset", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  // Xvfb writes its display number and a newline to the fd once it accepts connections.
  std::string number;
  pollfd p{fds[0], POLLIN, 0};
  while (number.find('\n') == std::string::npos && ::poll(&p, 1, 20000) > 0) {
    char buf[16];
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n <= 0) break;
    number.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (number.find('\n') == std::string::npos) {
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    why = WIFEXITED(status) && WEXITSTATUS(status) == 127
              ? "Xvfb is not installed"
              : "Xvfb did not start (exit status " + std::to_string(status) + ")";
    return std::nullopt;
  }
  number.pop_back();
  return XServer(pid, ":" + number);
}

XServer::XServer(XServer&& other) noexcept : pid_(other.pid_), display_(std::move(other.display_)) {
  other.pid_ = -1;
}

XServer::~XServer() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  ::waitpid(pid_, &status, 0);
}

std::optional<WindowManager> WindowManager::start(std::string& why) {
  const pid_t pid = ::fork();
  if (pid < 0) {
    why = "fork() failed";
    return std::nullopt;
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execlp("openbox", "openbox", "--sm-disable", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Managing once it has set the EWMH check window on the root window.
  for (int i = 0; i < 200; ++i) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      why = WIFEXITED(status) && WEXITSTATUS(status) == 127 ? "openbox is not installed"
                                                            : "openbox exited at start";
      return std::nullopt;
    }
    QProcess p;
    p.start("xprop", {"-root", "_NET_SUPPORTING_WM_CHECK"});
    if (p.waitForFinished(5000) && p.readAllStandardOutput().contains("window id"))
      return WindowManager(pid);
    ::usleep(50 * 1000);
  }
  ::kill(pid, SIGTERM);
  ::waitpid(pid, nullptr, 0);
  why = "openbox did not start managing the screen within 10 s (is xprop installed?)";
  return std::nullopt;
}

WindowManager::WindowManager(WindowManager&& other) noexcept : pid_(other.pid_) {
  other.pid_ = -1;
}

WindowManager::~WindowManager() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  ::waitpid(pid_, nullptr, 0);
}

QString xdotool(const QStringList& args, bool* ok) {
  QProcess p;
  p.start("xdotool", args);
  const bool done = p.waitForFinished(20000);
  const bool success = done && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
  if (ok != nullptr)
    *ok = success;
  else
    EXPECT_TRUE(success) << "xdotool " << args.join(' ').toStdString() << ": "
                         << p.readAllStandardError().toStdString();
  return QString::fromUtf8(p.readAllStandardOutput()).trimmed();
}

}  // namespace kicklab::app::test
