#pragma once
// One home robot's game.log in the demo: its clock (boot time, drift, cycle phase), the NaoTH
// behavior definition it logs, and the per-cycle frames written through logparsing.

#include <filesystem>
#include <optional>
#include <string>

#include "kicklab/core/result.h"
#include "kicklab/core/sim/game.h"
#include "kicklab/log/behavior_writer.h"
#include "kicklab/log/naoth_conventions.h"

namespace kicklab::demo {

/// The robot's clock against the simulation's true time (s).
struct RobotClock {
  double bootTime = 0.0;        ///< true time at which the robot clock read 0 (negative: before)
  double drift = 0.0;           ///< robot seconds per true second − 1
  double phase = 0.0;           ///< s: the robot's cycle runs this much after the simulation cycle
  std::uint32_t frameBase = 0;  ///< frame number at simulation cycle 0

  double logSeconds(double trueTime) const { return (trueTime + phase - bootTime) * (1 + drift); }
  std::uint32_t logMs(double trueTime) const;
  /// The mapping t_video = (1 + d) t_log + o for a video that starts at true time `videoStart`.
  double videoDrift() const { return 1.0 / (1.0 + drift) - 1.0; }
  double videoOffset(double videoStart) const { return bootTime - videoStart; }
};

/// The option tree, enumerations and symbols the demo behavior logs, named and numbered as the
/// robot code of `style` did (naoth_conventions.h).
log::BehaviorDefinition demoBehavior(log::LogStyle style);

class RobotLog {
 public:
  static core::Result<RobotLog> create(const std::filesystem::path& path, RobotClock clock,
                                       log::LogStyle style);
  RobotLog(RobotLog&&) noexcept;
  RobotLog& operator=(RobotLog&&) noexcept;
  ~RobotLog();

  /// Writes the frame of simulation cycle `cycle` at true time `time` for robot `r`.
  core::Status write(int cycle, double time, const core::sim::RobotSnapshot& r);
  core::Status close();
  const RobotClock& clock() const { return clock_; }

 private:
  RobotLog(std::unique_ptr<log::LogWriter> out, RobotClock clock, log::LogStyle style);
  std::unique_ptr<log::LogWriter> out_;
  std::unique_ptr<log::BehaviorLogWriter> behavior_;
  RobotClock clock_;
  log::LogStyle style_;
  bool wasInitial_ = false;
  core::sim::Activity lastActivity_ = core::sim::Activity::Standing;
  std::int64_t activitySinceMs_ = 0;
};

}  // namespace kicklab::demo
