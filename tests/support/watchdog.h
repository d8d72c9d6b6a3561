#pragma once
// No test waits forever (issue 23): a watchdog thread ends the binary when one test runs longer
// than its bound, after saying which test it was and what it was waiting on, so a hang costs
// seconds and names itself instead of running into ctest's time-out silently.

#include <chrono>
#include <string>

namespace kicklab::test {

/// Registers a GoogleTest listener and starts the watchdog thread. A test that runs longer than
/// the bound (KICKLAB_TEST_BOUND_S seconds if set, a positive integer; else `defaultBound`)
/// gets one line on stderr:
///   watchdog: Suite.Test still running after N s (bound N s; KICKLAB_TEST_BOUND_S); <state>
/// then every child process of this binary gets SIGKILL, its isolated folder (isolation.h) is
/// removed and the binary exits with status 1.
/// Call once from main after InitGoogleTest, before RUN_ALL_TESTS.
void installWatchdog(std::chrono::seconds defaultBound);

/// What the current test is waiting on (an open dialog, say), shown in the watchdog's line.
/// Thread-safe; an empty text clears it. Cleared at the start of every test.
void setWaitingOn(std::string what);

}  // namespace kicklab::test
