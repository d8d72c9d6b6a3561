#pragma once
// An abstract 2D SPL game half: two teams of five robots, 30 cycles/s, the real decision model of
// core/ for the strikers, imperfect perception, kicks that sometimes fail. Deterministic for a
// seed. Used by the demo generator (replay/) to write logs, video and ground truth.
//
// Frames and units: field coordinates of the home team (home attacks +x), metres, radians,
// seconds of "true" game time since the simulation started (t = 0 at INITIAL).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "kicklab/core/decision.h"

namespace kicklab::core::sim {

enum class GameState { Initial, Ready, Set, Playing, Finished };
std::string_view gameStateName(GameState s);  ///< "initial", "ready", "set", "playing", "finished"

enum class Team { Home, Away };

/// How wrong the robots' beliefs are.
struct PerceptionParams {
  double poseNoise = 0.04;                ///< m, per-cycle jitter of the believed position
  double rotationNoise = 0.03;            ///< rad, per-cycle jitter of the believed heading
  double biasWalk = 0.003;                ///< m per cycle, random walk of the slow pose bias
  double maxBias = 0.25;                  ///< m, the slow bias stays below this when localized
  double delocalizationsPerMinute = 0.6;  ///< rate of delocalization episodes per robot
  double delocalizedSeconds = 12.0;       ///< mean episode length
  double delocalizedOffset = 1.5;         ///< m, position error during an episode
  double ballNoise = 0.03;           ///< m, relative ball perception noise (per metre distance ×2)
  double ballViewRange = 4.5;        ///< m: farther balls are not seen
  double ballLossesPerMinute = 1.0;  ///< short periods without ball percepts
  double whistleHearing = 0.8;       ///< probability that a robot hears a whistle
  double whistleLatency = 0.05;      ///< s from the whistle's start to its detection
  double whistleJitter = 0.01;       ///< s, uniform extra detection latency
};

/// The GameController, its operator and how robots learn the game state (DESIGN.md §4, §7).
struct GameControllerParams {
  /// Robots detect whistles themselves (NaoTH from 2018: WhistlePercept); false as in 2015,
  /// when every state, PLAYING too, came from GameController packets.
  bool robotsHearWhistles = true;
  double packetInterval = 0.5;    ///< s between GameController broadcasts (2 Hz)
  double networkDelayMax = 0.01;  ///< s, uniform extra delay of a packet on the way
  /// s from the referee's whistle to the operator's click on PLAYING or goal (uniform).
  double operatorDelayMin = 0.3, operatorDelayMax = 1.0;
  /// Probability that the operator never enters a set play the referee called (a kick-in, goal
  /// kick or corner kick, or a foul): it is then missing from the GameController log.
  double operatorMissRate = 0.05;
  /// Probability that the referee calls an opponent's interference with a kick a pushing foul.
  double pushingCallRate = 0.5;
  /// s the penalized pusher stays off the field, at its own half's side line (GameController 3
  /// config/*/params.yaml: playerPushing 45 s).
  double pushingPenaltySeconds = 45.0;
};

/// How often kicks fail, and how.
struct KickFailureParams {
  double missRate = 0.10;          ///< the foot misses the ball
  double interferenceRange = 0.6;  ///< m: an opponent this close to the ball may interfere
  double interferenceRate = 0.5;   ///< probability of interference when one is that close
  double fallRate = 0.05;          ///< falls after a kick (×3 when pushed)
  double fallenSeconds = 4.0;
};

struct GameConfig {
  FieldGeometry field;
  DecisionParams home;         ///< decision preset of the home team (the logged team)
  DecisionParams away;         ///< decision preset of the opponent
  double playSeconds = 600.0;  ///< length of the half in PLAYING time (s)
  int cyclesPerSecond = 30;
  std::uint64_t seed = 1;
  double rollingResistance = 0.024;  ///< true carpet c_R for the rolling ball
  double walkSpeed = 0.2;            ///< m/s
  double turnSpeed = 1.0471975512;   ///< rad/s
  double initialSeconds = 3.0, readySeconds = 10.0, setSeconds = 4.0;
  double finishedSeconds = 3.0;       ///< the logs and the video go on this long after FINISHED
  double gameControllerDelay = 15.0;  ///< s: robots that miss the whistle learn PLAYING this late
                                      ///< (only when robots hear whistles: the delay rule)
  GameControllerParams gameController;
  PerceptionParams perception;
  KickFailureParams failures;
};

/// What the robot's behavior is doing (maps onto behavior options in the logs).
enum class Activity { Standing, Positioning, Approaching, Turning, Kicking, Fallen, Goalie };

/// One robot in one cycle.
struct RobotSnapshot {
  Team team = Team::Home;
  int number = 1;       ///< 1 = goalie
  Pose2D pose;          ///< true pose
  Pose2D believedPose;  ///< what the robot believes (field)
  bool poseValid = true;
  Vec2 believedBall = Vec2::Zero();  ///< believed ball (field)
  bool ballKnown = false;
  double ballAge = 0.0;                          ///< s since the ball was last seen
  GameState believedState = GameState::Initial;  ///< the game state the robot acts on
  Activity activity = Activity::Standing;
  ActionType kick = ActionType::None;        ///< when Kicking: which kick
  ActionType bestAction = ActionType::None;  ///< the last decision while attacking (turn → none)
  bool attacking = false;                    ///< striker close to the ball: the decision runs
  bool heardWhistle = false;                 ///< a whistle was detected this cycle
  /// Body contact this cycle: an opponent within two robot radii, or the push of a kick. What
  /// an arm collision detector could notice (the robot logs decide whether it does).
  bool contact = false;
};

struct CycleSnapshot {
  int cycle = 0;
  double time = 0.0;                     ///< s since INITIAL
  GameState state = GameState::Initial;  ///< the true (GameController/referee) state
  Vec2 ball = Vec2::Zero();              ///< true ball
  std::vector<RobotSnapshot> robots;     ///< home 1..5, then away 1..5
};

/// A kick of a home robot, with its true outcome and the labels a careful annotator would give.
struct KickRecord {
  int number = 0;
  int beginCycle = 0, endCycle = 0;  ///< both inclusive (the kick option's frames)
  ActionType action = ActionType::None;
  Pose2D believedPose, truePose;
  Vec2 believedBall = Vec2::Zero(), trueBall = Vec2::Zero(), ballAfter = Vec2::Zero();
  bool missed = false, pushed = false, fell = false, delocalized = false, noBall = false;
  bool goal = false, ownGoal = false;
  std::optional<SampleLabel> out;  ///< OPPOUT, OWNOUT, LEFTOUT or RIGHTOUT when it went out
  /// The 15 labels of the default scheme, by key (badView, nokick, ..., ballToOppGoal).
  std::vector<std::pair<std::string_view, bool>> labels(const FieldGeometry& field) const;
  bool moved() const;
  bool inDesiredDirection() const;
};

enum class WhistleKind { Playing, Goal, EndOfHalf };
struct Whistle {
  double time = 0.0;
  WhistleKind kind = WhistleKind::Playing;
};
struct StateChange {
  double time = 0.0;  ///< s, the referee's moment (the whistle for PLAYING)
  GameState state = GameState::Initial;
  double gcTime = 0.0;  ///< s, when the operator entered it in the GameController
};
struct Goal {
  double time = 0.0;  ///< s, the referee's goal whistle
  Team scorer = Team::Home;
  double gcTime = 0.0;  ///< s, when the operator entered the goal
};

/// The set plays the referee calls (GameController 3 names: types.rs SetPlay).
enum class SetPlayKind { KickIn, GoalKick, CornerKick, PushingFreeKick };
std::string_view setPlayName(SetPlayKind kind);  ///< "kickIn", "goalKick", ...

/// A set play after the ball left the field: for the team that did not touch it last (kick-in
/// after a side line, goal kick or corner kick after a goal line by who touched it).
struct SetPlayCall {
  double time = 0.0;       ///< s, when the ball crossed the line (the referee's call)
  double gcTime = 0.0;     ///< s, when the operator entered it (meaningless when !entered)
  bool entered = true;     ///< false: the operator missed it, the GameController log lacks it
  Team team = Team::Home;  ///< the team that executes it
  SetPlayKind kind = SetPlayKind::KickIn;
  SampleLabel out = SampleLabel::LeftOut;  ///< where the ball went out (home frame)
};

/// A pushing foul: the referee penalizes the opponent that interfered with a home kick, and the
/// kicking team gets a pushing free kick (GameController 3: penalize with call "foul").
struct PushingFoul {
  double time = 0.0;    ///< s, the push (the kick's contact)
  double gcTime = 0.0;  ///< s, when the operator entered the penalty
  bool entered = true;  ///< false: the operator missed it
  Team offender = Team::Away;
  int player = 0;  ///< the offender's number
  int kick = -1;   ///< index into kicks() of the pushed kick
};

class GameSimulator {
 public:
  explicit GameSimulator(GameConfig config);
  ~GameSimulator();
  GameSimulator(const GameSimulator&) = delete;
  GameSimulator& operator=(const GameSimulator&) = delete;

  /// Advances one cycle and describes it in `out`. Returns false once the half has been
  /// FINISHED for `finishedSeconds` (those cycles are still reported).
  bool step(CycleSnapshot& out);

  const GameConfig& config() const;
  /// Home kicks whose outcome is known so far (all of them after the last step).
  const std::vector<KickRecord>& kicks() const;
  const std::vector<Whistle>& whistles() const;
  const std::vector<StateChange>& stateChanges() const;
  const std::vector<Goal>& goals() const;
  /// Number of times the ball left the field.
  int outs() const;
  /// One per out, in time order (the referee calls each one).
  const std::vector<SetPlayCall>& setPlays() const;
  /// The pushes the referee called, in time order (not every interference is called).
  const std::vector<PushingFoul>& pushingFouls() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kicklab::core::sim
