// The main of every plain test binary (kicklab_add_test): an isolated process (isolation.h)
// with a watchdog on every test (watchdog.h), then GoogleTest.
#include <gtest/gtest.h>

#include "isolation.h"
#include "watchdog.h"

int main(int argc, char** argv) {
  kicklab::test::isolateTestProcess();
  ::testing::InitGoogleTest(&argc, argv);
  kicklab::test::installWatchdog(std::chrono::seconds(120));
  return RUN_ALL_TESTS();
}
