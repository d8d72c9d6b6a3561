#include "watchdog.h"

#include "isolation.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <thread>

namespace kicklab::test {

namespace {

using Clock = std::chrono::steady_clock;

struct Watch {
  std::mutex mutex;
  std::string test;  ///< empty between tests
  Clock::time_point started;
  std::string waitingOn;
  std::chrono::seconds bound{120};
};

Watch& watch() {
  static Watch* w = new Watch;  // never destroyed: the thread may outlive static destruction
  return *w;
}

class Listener : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo& info) override {
    std::lock_guard lock(watch().mutex);
    watch().test = std::string(info.test_suite_name()) + "." + info.name();
    watch().started = Clock::now();
    watch().waitingOn.clear();
  }
  void OnTestEnd(const ::testing::TestInfo&) override {
    std::lock_guard lock(watch().mutex);
    watch().test.clear();
  }
};

// The children of this process (from /proc/<pid>/stat's fourth field), so that a kicklab, an Xvfb
// or a server a hung test started does not outlive it.
void killChildren() {
  const pid_t self = ::getpid();
  DIR* proc = ::opendir("/proc");
  if (proc == nullptr) return;
  while (const dirent* e = ::readdir(proc)) {
    char* end = nullptr;
    const long pid = std::strtol(e->d_name, &end, 10);
    if (end == e->d_name || *end != '\0' || pid == self) continue;
    std::ifstream stat("/proc/" + std::string(e->d_name) + "/stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    long parent = 0;
    if (std::sscanf(line.c_str() + close + 1, " %c %ld", &state, &parent) == 2 && parent == self)
      ::kill(static_cast<pid_t>(pid), SIGKILL);
  }
  ::closedir(proc);
}

[[noreturn]] void guard() {
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    std::string line;
    {
      std::lock_guard lock(watch().mutex);
      if (watch().test.empty()) continue;
      const auto elapsed =
          std::chrono::duration_cast<std::chrono::seconds>(Clock::now() - watch().started);
      if (elapsed <= watch().bound) continue;
      line = "watchdog: " + watch().test + " still running after " +
             std::to_string(elapsed.count()) + " s (bound " +
             std::to_string(watch().bound.count()) + " s; KICKLAB_TEST_BOUND_S); " +
             (watch().waitingOn.empty() ? "no dialog open" : watch().waitingOn) + "\n";
    }
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
    killChildren();
    removeIsolatedFolder();
    std::_Exit(1);
  }
}

}  // namespace

void installWatchdog(std::chrono::seconds defaultBound) {
  watch().bound = defaultBound;
  if (const char* s = std::getenv("KICKLAB_TEST_BOUND_S")) {
    char* end = nullptr;
    const long v = std::strtol(s, &end, 10);
    if (end != s && *end == '\0' && v > 0) watch().bound = std::chrono::seconds(v);
  }
  ::testing::UnitTest::GetInstance()->listeners().Append(new Listener);
  std::thread(guard).detach();
}

void setWaitingOn(std::string what) {
  std::lock_guard lock(watch().mutex);
  watch().waitingOn = std::move(what);
}

}  // namespace kicklab::test
