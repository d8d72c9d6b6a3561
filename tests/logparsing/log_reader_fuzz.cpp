// libFuzzer target: any bytes as a game.log must index, reconstruct and summarize without a
// crash, hang or unbounded allocation. Built with -DKICKLAB_FUZZ=ON and clang; run e.g.
//   build-fuzz/tests/logparsing/kicklab_log_reader_fuzz -max_total_time=60 -max_len=4096

#include <cstddef>
#include <cstdint>
#include <string>

#include "kicklab/log/log_analysis.h"
#include "kicklab/log/log_summary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kicklab::log;
  const auto reader =
      LogReader::fromBuffer("fuzz.log", std::string(reinterpret_cast<const char*>(data), size));
  for (const FrameRef& frame : reader.index().frames()) {
    (void)reader.decode<FrameInfo>(frame);
    (void)reader.decode<BallModel>(frame);
    (void)reader.decode<RobotPose>(frame);
    (void)reader.decode<WhistlePercept>(frame);
  }
  const LogSummary summary = summarizeLog(reader, KickRules::naoth2015());
  (void)formatLogSummary(summary);
  return 0;
}
