#pragma once
// One home robot's game.log in the demo: its clock (boot time, drift, cycle phase), the NaoTH
// behavior definition it logs, and the per-cycle frames written through logparsing.

#include <filesystem>
#include <optional>
#include <string>

#include "kicklab/core/result.h"
#include "kicklab/core/rng.h"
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

/// Besides the behavior's view (pose, ball, game state, best action), each frame carries the
/// body evidence as the robot code of `style` logged it (naoth_conventions.h):
/// - `fall_down_state`: lying_on_front/back from 4–7 cycles after a fall (BodyStateProvider
///   averages 10 inertial readings) until the stand-up motion raises the torso 1.5–2.5 s later,
///   upright otherwise; in 15 % of the falls a side state shows for a cycle first, in 5 % the
///   state flickers back to upright for two cycles while lying.
/// - `executed_motion.type`: "walk" while walking and kicking (the striker's kicks are
///   step-control kicks of the walk), "stand" while standing, "stand_up_from_front/back" from
///   the cycle after the fall shows until the robot stands again.
/// - collisions: 2015 `collision.colliding` (registered, never true, as on RC15 robots); 2019
///   `body.collision.arm.left/right`, true for 3 cycles (100 ms) when the detector notices a
///   contact (60 % of the contact episodes), and about once a minute without one.
class RobotLog {
 public:
  /// `noiseSeed`: the robot's own stream for the body evidence (deterministic per seed).
  static core::Result<RobotLog> create(const std::filesystem::path& path, RobotClock clock,
                                       log::LogStyle style, std::uint64_t noiseSeed);
  RobotLog(RobotLog&&) noexcept;
  RobotLog& operator=(RobotLog&&) noexcept;
  ~RobotLog();

  /// Writes the frame of simulation cycle `cycle` at true time `time` for robot `r`.
  core::Status write(int cycle, double time, const core::sim::RobotSnapshot& r);
  core::Status close();
  const RobotClock& clock() const { return clock_; }

 private:
  RobotLog(std::unique_ptr<log::LogWriter> out, RobotClock clock, log::LogStyle style,
           std::uint64_t noiseSeed);
  void bodyEvidence(int cycle, const core::sim::RobotSnapshot& r, log::FrameRecord& f);
  std::unique_ptr<log::LogWriter> out_;
  std::unique_ptr<log::BehaviorLogWriter> behavior_;
  RobotClock clock_;
  log::LogStyle style_;
  bool wasInitial_ = false;
  core::sim::Activity lastActivity_ = core::sim::Activity::Standing;
  std::int64_t activitySinceMs_ = 0;

  // The body evidence's own state (bodyEvidence()).
  core::Rng noise_;
  struct Fall {
    int startCycle = 0;
    int shownCycle = 0;    // first cycle with a lying state
    int uprightCycle = 0;  // first cycle upright again (the torso raised)
    bool front = true;
    bool sidePrelude = false;
    int flickerCycle = -1;  // two cycles upright from here, or -1
  };
  std::optional<Fall> fall_;
  bool standingUp_ = false;
  bool wasInContact_ = false;
  int armCollisionFrom_ = -1, armCollisionUntil_ = -1;  // cycles, [from, until)
  bool leftArm_ = true;
  std::string lastMotion_ = "stand";
};

}  // namespace kicklab::demo
