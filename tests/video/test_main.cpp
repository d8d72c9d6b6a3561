// The video tests' main: libav stays quiet (errors are asserted as values, not read from stderr).

#include <gtest/gtest.h>

#include "kicklab/video/libav_log.h"

namespace {

struct QuietLibav : ::testing::Environment {
  void SetUp() override { kicklab::video::setLibavLog(kicklab::video::LibavLog::kQuiet); }
};
const auto* const kQuiet = ::testing::AddGlobalTestEnvironment(new QuietLibav);

}  // namespace
