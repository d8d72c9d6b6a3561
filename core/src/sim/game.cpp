#include "kicklab/core/sim/game.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "kicklab/core/ball.h"

namespace kicklab::core::sim {
namespace {

constexpr double kBallOffset = 0.18;        // m: ball in front of the robot's feet when kicking
constexpr double kRobotRadius = 0.15;       // m: a robot as an obstacle for the rolling ball
constexpr double kKickSeconds = 0.8;        // duration of a kick motion
constexpr double kContactSeconds = 0.3;     // foot meets the ball this long after the kick starts
constexpr double kAttackRange = 1.0;        // m: the decision runs when the ball is this close
constexpr double kOutPlacementDelay = 1.0;  // s until the referee places an out ball
constexpr int kMaxTurnsBeforeKick = 3;

// Team frame: each team attacks +x in its own frame; the away frame is the home frame rotated by π.
Vec2 toTeam(const Vec2& p, Team t) {
  return t == Team::Home ? p : Vec2(-p);
}
Pose2D toTeam(const Pose2D& p, Team t) {
  return t == Team::Home ? p
                         : Pose2D{-p.translation, normalizeAngle(p.rotation + std::numbers::pi)};
}
Vec2 fromTeam(const Vec2& p, Team t) {
  return toTeam(p, t);
}
Pose2D fromTeam(const Pose2D& p, Team t) {
  return toTeam(p, t);
}

Vec2 clampStep(const Vec2& v, double maxLength) {
  const double n = v.norm();
  return n <= maxLength || n < 1e-12 ? v : Vec2(v * (maxLength / n));
}

struct PendingState {
  double at;
  GameState state;
  bool viaWhistle;
};

struct Robot {
  Team team = Team::Home;
  int number = 1;
  Pose2D pose;
  Vec2 bias = Vec2::Zero();
  double rotationBias = 0.0;
  double delocalizedUntil = -1.0;
  Vec2 delocalizedOffset = Vec2::Zero();
  double delocalizedRotation = 0.0;
  Pose2D believedPose;
  Vec2 believedBall = Vec2::Zero();
  double lastSeen = -1e9;
  double ballLostUntil = -1.0;
  GameState believedState = GameState::Initial;
  std::vector<PendingState> pending;
  bool heardWhistle = false;
  std::vector<double> whistleDetections;  // true times at which queued whistles are detected
  Activity activity = Activity::Standing;
  ActionType kick = ActionType::None;
  ActionType bestAction = ActionType::None;
  ActionType lastDecision = ActionType::Turn;
  double lastTurnAngle = 0.0;
  bool attacking = false;
  double contactUntil = -1.0;    // a push on this robot is felt until then
  double penalizedUntil = -1.0;  // off the field for a pushing foul until then
  double activityStart = 0.0, activityUntil = 0.0;
  bool kickApplied = false;
  double turnRemaining = 0.0;
  int turnsInARow = 0;
  int pendingKick = -1;  // index into kicks_ (home) while the outcome is open
};

}  // namespace

struct GameSimulator::Impl {
  GameConfig cfg;
  Rng rng;
  Rng gcRng;       // the operator and the network: their own stream, so the play stays the same
  Rng refereeRng;  // which fouls are called, which calls the operator misses: the same reason
  double packetPhase = 0.0;
  StrategicPotential potential;
  double dt;
  int cycle = 0;
  GameState state = GameState::Initial;
  double stateSince = 0.0;
  double playElapsed = 0.0;
  Team kickoff = Team::Home;
  Vec2 ball = Vec2::Zero();
  Vec2 ballVelocity = Vec2::Zero();
  Team lastTouch = Team::Home;
  double outSince = -1.0;
  SampleLabel outLabel = SampleLabel::Infield;
  std::vector<Robot> robots;
  std::vector<KickRecord> kicks;
  std::vector<double> kickOpenSince;  // per kick: start time, negative once closed
  std::vector<Whistle> whistles;
  std::vector<StateChange> changes;
  std::vector<Goal> goals;
  int outs = 0;
  std::vector<SetPlayCall> setPlays;
  std::vector<PushingFoul> fouls;
  bool finishedReported = false;

  explicit Impl(GameConfig c)
      : cfg(std::move(c)),
        rng(cfg.seed),
        gcRng(Rng::deriveSeed(cfg.seed, 0x6C)),
        refereeRng(Rng::deriveSeed(cfg.seed, 0x5EF)),
        potential(cfg.field),
        dt(1.0 / cfg.cyclesPerSecond) {
    packetPhase = gcRng.uniform(0.0, cfg.gameController.packetInterval);
    for (Team t : {Team::Home, Team::Away})
      for (int n = 1; n <= 5; ++n) {
        Robot r;
        r.team = t;
        r.number = n;
        r.pose = fromTeam(readyPose(n, t == kickoff), t);
        r.pose.translation.y() += (n % 2 == 0 ? 0.3 : -0.3);
        r.believedPose = r.pose;
        robots.push_back(r);
      }
    changes.push_back({0.0, GameState::Initial, 0.0});
  }

  // When a robot receives a state entered at `gcTime`: with the first broadcast after it.
  double packetArrival(double gcTime) {
    const auto& gc = cfg.gameController;
    const double k = std::ceil((gcTime - packetPhase) / gc.packetInterval);
    return packetPhase + k * gc.packetInterval + gcRng.uniform(0.0, gc.networkDelayMax);
  }

  double operatorDelay() {
    const auto& gc = cfg.gameController;
    return gcRng.uniform(gc.operatorDelayMin, gc.operatorDelayMax);
  }

  double now() const { return cycle * dt; }

  static Pose2D readyPose(int number, bool kickingOff) {
    switch (number) {
      case 1:
        return {{-4.3, 0.0}, 0.0};
      case 2:
        return {{-3.0, 1.0}, 0.0};
      case 3:
        return {{-3.0, -1.0}, 0.0};
      case 4:
        return {{-1.5, 1.6}, 0.0};
      default:
        return {{kickingOff ? -0.25 : -1.1, 0.0}, 0.0};
    }
  }

  // ---------------------------------------------------------------- game flow
  // `enteredAt`: when the operator's entry that causes the change was made, if another entry
  // causes it (a goal's entry sets READY in both GameControllers: GC3 goal.rs, Java Goal.java).
  void changeState(GameState s, std::optional<double> enteredAt = std::nullopt) {
    state = s;
    stateSince = now();
    const bool whistle = s == GameState::Playing;
    // The operator enters what the referee whistles (PLAYING, the end of the half) after it.
    const bool whistled = whistle || s == GameState::Finished;
    const double gcTime = enteredAt ? *enteredAt : whistled ? now() + operatorDelay() : now();
    changes.push_back({now(), s, gcTime});
    if (whistle) whistles.push_back({now(), WhistleKind::Playing});
    const bool hearing = cfg.gameController.robotsHearWhistles;
    if (s == GameState::Finished) {
      whistles.push_back({now(), WhistleKind::EndOfHalf});  // the referee ends the half
      for (Robot& r : robots)
        if (rng.uniform() < cfg.perception.whistleHearing && hearing)
          r.whistleDetections.push_back(now() + whistleLatency());
    }
    for (Robot& r : robots) {
      if (whistle && hearing) {
        if (rng.uniform() < cfg.perception.whistleHearing)
          r.pending.push_back({now() + whistleLatency(), s, true});
        else
          r.pending.push_back({packetArrival(gcTime + cfg.gameControllerDelay), s, false});
      } else {
        r.pending.push_back({packetArrival(gcTime), s, false});
      }
    }
    if (s == GameState::Set) {
      ball = Vec2::Zero();
      ballVelocity = Vec2::Zero();
      outSince = -1.0;
      for (Robot& r : robots) {
        if (now() < r.penalizedUntil) continue;  // still off the field
        r.pose = fromTeam(readyPose(r.number, r.team == kickoff), r.team);
        r.activity = Activity::Standing;
      }
    }
  }

  void goalWhistle(Team scorer) {
    goals.push_back({now(), scorer, now() + operatorDelay()});
    whistles.push_back({now(), WhistleKind::Goal});
    for (Robot& r : robots)
      if (rng.uniform() < cfg.perception.whistleHearing && cfg.gameController.robotsHearWhistles)
        r.whistleDetections.push_back(now() + whistleLatency());
  }

  // The detector needs a few audio windows: the configured latency plus up to one cycle.
  double whistleLatency() {
    return cfg.perception.whistleLatency + rng.uniform(0.0, cfg.perception.whistleJitter);
  }

  void advanceGameFlow() {
    const double inState = now() - stateSince;
    switch (state) {
      case GameState::Initial:
        if (inState >= cfg.initialSeconds) changeState(GameState::Ready);
        break;
      case GameState::Ready:
        if (inState >= cfg.readySeconds) changeState(GameState::Set);
        break;
      case GameState::Set:
        if (inState >= cfg.setSeconds) changeState(GameState::Playing);
        break;
      case GameState::Playing:
        playElapsed += dt;
        if (playElapsed >= cfg.playSeconds) changeState(GameState::Finished);
        break;
      case GameState::Finished:
        break;
    }
  }

  // ---------------------------------------------------------------- ball
  void moveBall() {
    if (state != GameState::Playing) return;
    if (outSince >= 0.0) {
      if (now() - outSince >= kOutPlacementDelay) placeOutBall();
      return;
    }
    const double speed = ballVelocity.norm();
    if (speed <= 0.0) return;
    const double decel = cfg.rollingResistance * kGravity * dt;
    const double newSpeed = std::max(0.0, speed - decel);
    const Vec2 target = ball + ballVelocity * (0.5 * (speed + newSpeed) / speed * dt);
    std::vector<Circle> obstacles;
    for (const Robot& r : robots)
      if ((r.pose.translation - ball).norm() > kRobotRadius + cfg.field.ballRadius + 0.02)
        obstacles.push_back({r.pose.translation, kRobotRadius});
    const ClippedTrajectory t = clipTrajectory(ball, target, cfg.field, obstacles);
    ball = t.end;
    ballVelocity =
        t.contact == Contact::None ? Vec2(ballVelocity * (newSpeed / speed)) : Vec2::Zero();
    const SampleLabel where = classifyPosition(ball, cfg.field);
    if (where == SampleLabel::GoalOpp || where == SampleLabel::GoalOwn) {
      const Team scorer = where == SampleLabel::GoalOpp ? Team::Home : Team::Away;
      closeKicks(where);
      goalWhistle(scorer);
      kickoff = scorer == Team::Home ? Team::Away : Team::Home;
      ballVelocity = Vec2::Zero();
      changeState(GameState::Ready, goals.back().gcTime);
    } else if (where != SampleLabel::Infield) {
      ++outs;
      outSince = now();
      outLabel = where;
      callSetPlay(where);
      ballVelocity = Vec2::Zero();
      closeKicks(where);
    }
  }

  // The referee's call after an out; the operator enters it a reaction time later, or misses it.
  void callSetPlay(SampleLabel where) {
    const Team other = lastTouch == Team::Home ? Team::Away : Team::Home;
    SetPlayCall c;
    c.time = now();
    c.out = where;
    c.team = other;
    if (where == SampleLabel::LeftOut || where == SampleLabel::RightOut) {
      c.kind = SetPlayKind::KickIn;
    } else {
      // OppOut: past the away team's goal line (+x). The defending team touched it last: a
      // corner kick for the attackers; else a goal kick for the defenders.
      const Team defending = where == SampleLabel::OppOut ? Team::Away : Team::Home;
      c.kind = lastTouch == defending ? SetPlayKind::CornerKick : SetPlayKind::GoalKick;
    }
    c.entered = refereeRng.uniform() >= cfg.gameController.operatorMissRate;
    c.gcTime = now() + refereeDelay();
    setPlays.push_back(c);
  }

  double refereeDelay() {
    const auto& gc = cfg.gameController;
    return refereeRng.uniform(gc.operatorDelayMin, gc.operatorDelayMax);
  }

  void placeOutBall() {
    // Deterministic placement: 1 m back towards the own goal of the team that touched it last.
    const double back = lastTouch == Team::Home ? -1.0 : 1.0;
    const double x = std::clamp(ball.x() + back, -3.5, 3.5);
    const double y = std::clamp(ball.y(), -(cfg.field.ySideline - 0.4), cfg.field.ySideline - 0.4);
    ball = {x, y};
    outSince = -1.0;
  }

  // ---------------------------------------------------------------- perception
  void perceive(Robot& r) {
    const PerceptionParams& p = cfg.perception;
    const double t = now();
    const double perCycle = dt / 60.0;
    if (r.delocalizedUntil < t && rng.uniform() < p.delocalizationsPerMinute * perCycle) {
      r.delocalizedUntil = t + p.delocalizedSeconds * rng.uniform(0.5, 1.5);
      const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
      r.delocalizedOffset = p.delocalizedOffset * Vec2(std::cos(a), std::sin(a));
      r.delocalizedRotation = rng.uniform(-0.8, 0.8);
    }
    r.bias += Vec2(rng.normal(0.0, p.biasWalk), rng.normal(0.0, p.biasWalk));
    r.bias = clampStep(r.bias, p.maxBias);
    r.rotationBias = std::clamp(r.rotationBias + rng.normal(0.0, p.biasWalk), -0.1, 0.1);
    Pose2D belief = r.pose;
    belief.translation += r.bias + Vec2(rng.normal(0, p.poseNoise), rng.normal(0, p.poseNoise));
    belief.rotation += r.rotationBias + rng.normal(0, p.rotationNoise);
    if (r.delocalizedUntil >= t) {
      belief.translation += r.delocalizedOffset;
      belief.rotation += r.delocalizedRotation;
    }
    belief.rotation = normalizeAngle(belief.rotation);
    r.believedPose = belief;

    if (r.ballLostUntil < t && rng.uniform() < p.ballLossesPerMinute * perCycle)
      r.ballLostUntil = t + rng.uniform(0.5, 3.0);
    const Vec2 rel = r.pose.toLocal(ball);
    const bool visible = rel.norm() < p.ballViewRange && r.ballLostUntil < t &&
                         r.activity != Activity::Fallen &&
                         std::abs(std::atan2(rel.y(), rel.x())) < degToRad(100);
    if (visible) {
      const double sigma = p.ballNoise * (1.0 + rel.norm());
      const Vec2 seen = rel + Vec2(rng.normal(0, sigma), rng.normal(0, sigma));
      r.believedBall = r.believedPose.toGlobal(seen);
      r.lastSeen = t;
    }
  }

  bool ballKnown(const Robot& r) const { return now() - r.lastSeen < 3.0; }

  void updateBelievedState(Robot& r) {
    r.heardWhistle = false;
    std::erase_if(r.whistleDetections, [&](double at) {
      const bool due = at <= now() + 1e-9;
      r.heardWhistle |= due;
      return due;
    });
    auto it = r.pending.begin();
    while (it != r.pending.end()) {
      if (it->at <= now() + 1e-9) {
        if (it->state != GameState::Playing || r.believedState != GameState::Playing)
          r.believedState = it->state;
        r.heardWhistle |= it->viaWhistle;
        it = r.pending.erase(it);
      } else {
        ++it;
      }
    }
    // A robot that already plays drops the GameController's delayed PLAYING.
    if (r.believedState == GameState::Playing)
      std::erase_if(r.pending, [](const PendingState& s) { return s.state == GameState::Playing; });
  }

  // ---------------------------------------------------------------- motion
  void walkTowards(Robot& r, const Vec2& target, double heading) {
    const Vec2 step = clampStep(target - r.pose.translation, cfg.walkSpeed * dt);
    r.pose.translation += step;
    const double dh = normalizeAngle(heading - r.pose.rotation);
    r.pose.rotation =
        normalizeAngle(r.pose.rotation + std::clamp(dh, -cfg.turnSpeed * dt, cfg.turnSpeed * dt));
    r.activity = Activity::Positioning;
  }

  int striker(Team team) const {
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < robots.size(); ++i) {
      const Robot& r = robots[i];
      if (r.team != team || r.number == 1 || r.activity == Activity::Fallen ||
          now() < r.penalizedUntil)
        continue;
      double d = (r.pose.translation - ball).norm();
      if (r.attacking || r.activity == Activity::Kicking || r.activity == Activity::Turning)
        d -= 0.5;  // hysteresis: the current striker keeps the ball
      if (d < bestDistance) {
        bestDistance = d;
        best = static_cast<int>(i);
      }
    }
    return best;
  }

  void positionSupporter(Robot& r) {
    const Vec2 b = toTeam(ball, r.team);
    Vec2 target;
    switch (r.number) {
      case 1:
        target = {-4.3, std::clamp(b.y() * 0.3, -0.5, 0.5)};
        break;
      case 2:
        target = {std::clamp(b.x() - 2.0, -3.8, 0.0), b.y() * 0.5};
        break;
      case 3:
        target = {std::clamp(b.x() - 1.0, -3.0, 3.5), b.y() > 0 ? b.y() - 1.5 : b.y() + 1.5};
        break;
      case 4:
        target = {std::clamp(b.x() + 1.0, -2.0, 3.8), std::clamp(-b.y() * 0.5, -2.5, 2.5)};
        break;
      default:
        target = {std::clamp(b.x() - 0.5, -3.5, 2.0), b.y() > 0 ? -1.0 : 1.0};
        break;
    }
    if ((target - b).norm() < 0.6) target = b + 0.6 * (target - b).normalized();
    const Vec2 t = fromTeam(target, r.team);
    const Vec2 toBall = ball - r.pose.translation;
    walkTowards(r, t, std::atan2(toBall.y(), toBall.x()));
    if ((t - r.pose.translation).norm() < 0.05) r.activity = Activity::Standing;
    if (r.number == 1) r.activity = Activity::Goalie;
  }

  const DecisionParams& paramsOf(const Robot& r) const {
    return r.team == Team::Home ? cfg.home : cfg.away;
  }

  Decision decideFor(const Robot& r) {
    WorldState s;
    s.robot = toTeam(r.believedPose, r.team);
    s.ball = toTeam(r.believedBall, r.team);
    return decide(s, cfg.field, paramsOf(r), potential, rng);
  }

  void attack(Robot& r) {
    if (!ballKnown(r)) {
      r.attacking = false;
      r.activity = Activity::Approaching;
      r.pose.rotation = normalizeAngle(r.pose.rotation + cfg.turnSpeed * dt);  // search
      return;
    }
    const Vec2 rel = r.believedPose.toLocal(r.believedBall);
    r.attacking = rel.norm() < kAttackRange;
    if (r.activity == Activity::Turning) {
      const double step = std::clamp(r.turnRemaining, -cfg.turnSpeed * dt, cfg.turnSpeed * dt);
      const Vec2 pivot = r.pose.toGlobal(rel);
      const Vec2 arm = r.pose.translation - pivot;
      const double c = std::cos(step), s = std::sin(step);
      r.pose.translation = pivot + Vec2(c * arm.x() - s * arm.y(), s * arm.x() + c * arm.y());
      r.pose.rotation = normalizeAngle(r.pose.rotation + step);
      r.turnRemaining -= step;
      if (std::abs(r.turnRemaining) < 1e-6) r.activity = Activity::Approaching;
      return;
    }
    ActionType decision = ActionType::Turn;
    double turnAngle = 0.0;
    const Decision* made = nullptr;
    Decision d;
    if (r.attacking) {
      d = decideFor(r);
      made = &d;
      decision = d.action;
      turnAngle = d.turnAngle;
      r.bestAction = decision == ActionType::Turn ? ActionType::None : decision;
    }
    const Vec2 offset = rel - Vec2(kBallOffset, 0.0);
    const double bearing = std::atan2(rel.y(), rel.x());
    r.activity = Activity::Approaching;
    if (offset.norm() > 0.04 || std::abs(bearing) > degToRad(10)) {
      const Vec2 step = clampStep(offset, cfg.walkSpeed * dt);
      r.pose.translation = r.pose.toGlobal(step);
      r.pose.rotation = normalizeAngle(
          r.pose.rotation + std::clamp(bearing, -cfg.turnSpeed * dt, cfg.turnSpeed * dt));
      return;
    }
    if (made == nullptr) return;
    if (decision == ActionType::Turn && std::abs(turnAngle) >= degToRad(10) &&
        r.turnsInARow < kMaxTurnsBeforeKick) {
      r.activity = Activity::Turning;
      r.turnRemaining = turnAngle;
      ++r.turnsInARow;
      return;
    }
    if (decision == ActionType::Turn) decision = fallbackKick(*made, paramsOf(r));
    startKick(r, decision);
  }

  static ActionType fallbackKick(const Decision& d, const DecisionParams& params) {
    // The behavior never dithers forever: the acceptable kick with the best value, else the first.
    const ActionEvaluation* best = nullptr;
    for (const auto& ev : d.evaluations)
      if (ev.type != ActionType::None && ev.acceptable &&
          (best == nullptr || ev.meanPotential < best->meanPotential))
        best = &ev;
    return best != nullptr ? best->type : params.kicks.front().type;
  }

  void startKick(Robot& r, ActionType kick) {
    r.activity = Activity::Kicking;
    r.kick = kick;
    r.bestAction = kick;
    r.activityStart = now();
    r.activityUntil = now() + kKickSeconds;
    r.kickApplied = false;
    r.turnsInARow = 0;
    if (r.team != Team::Home) return;
    closeAllKicks();
    KickRecord k;
    k.number = r.number;
    k.beginCycle = cycle;
    k.endCycle = cycle + static_cast<int>(std::lround(kKickSeconds / dt)) - 1;
    k.action = kick;
    k.believedPose = r.believedPose;
    k.truePose = r.pose;
    k.believedBall = r.believedBall;
    k.trueBall = ball;
    k.ballAfter = ball;
    const Vec2 poseError = r.believedPose.translation - r.pose.translation;
    k.delocalized = poseError.norm() > 0.5 ||
                    std::abs(normalizeAngle(r.believedPose.rotation - r.pose.rotation)) > 0.5;
    k.noBall = (r.pose.toLocal(ball) - Vec2(kBallOffset, 0.0)).norm() > 0.25;
    r.pendingKick = static_cast<int>(kicks.size());
    kicks.push_back(k);
    kickOpenSince.push_back(now());
  }

  void executeKick(Robot& r) {
    r.kickApplied = true;
    const KickFailureParams& f = cfg.failures;
    const Vec2 rel = r.pose.toLocal(ball);
    const bool reachable = (rel - Vec2(kBallOffset, 0.0)).norm() < 0.12;
    const bool missed = !reachable || rng.uniform() < f.missRate;
    bool pushed = false;
    Robot* pusher = nullptr;  // the nearest opponent in range
    for (Robot& o : robots)
      if (o.team != r.team && (o.pose.translation - ball).norm() < f.interferenceRange) {
        pushed = true;
        if (pusher == nullptr ||
            (o.pose.translation - ball).norm() < (pusher->pose.translation - ball).norm())
          pusher = &o;
      }
    pushed = pushed && rng.uniform() < f.interferenceRate;
    if (pushed) r.contactUntil = now() + 0.2;
    if (pushed && r.team == Team::Home && r.pendingKick >= 0 &&
        refereeRng.uniform() < cfg.gameController.pushingCallRate) {
      PushingFoul foul;
      foul.time = now();
      foul.offender = pusher->team;
      foul.player = pusher->number;
      foul.kick = r.pendingKick;
      foul.entered = refereeRng.uniform() >= cfg.gameController.operatorMissRate;
      foul.gcTime = now() + refereeDelay();
      fouls.push_back(foul);
      // The assistant referee takes the robot off, to the side line of its own half.
      pusher->penalizedUntil = now() + cfg.gameController.pushingPenaltySeconds;
      pusher->pose = fromTeam(Pose2D{{-1.5, -(cfg.field.ySideline + 0.3)}, std::numbers::pi / 2},
                              pusher->team);
      pusher->activity = Activity::Standing;
      pusher->attacking = false;
    }
    const bool fell = rng.uniform() < f.fallRate * (pushed ? 3.0 : 1.0);
    if (!missed) {
      const KickAction* model = nullptr;
      for (const KickAction& k : paramsOf(r).kicks)
        if (k.type == r.kick) model = &k;
      if (model != nullptr) {
        double speed = std::max(0.0, rng.normal(model->speed, model->speedStd));
        double direction = r.pose.rotation + rng.normal(model->angle, model->angleStd);
        if (pushed) {
          speed *= rng.uniform(0.2, 0.7);
          direction += rng.normal(0.0, 0.8);
        }
        ballVelocity = speed * Vec2(std::cos(direction), std::sin(direction));
        lastTouch = r.team;
      }
    }
    if (fell) {
      r.activityUntil = now() + f.fallenSeconds;
      r.activity = Activity::Fallen;
    }
    if (r.pendingKick >= 0) {
      KickRecord& k = kicks[r.pendingKick];
      k.missed = missed;
      k.pushed = pushed;
      k.fell = fell;
    }
  }

  // ---------------------------------------------------------------- kick outcomes
  void closeKick(size_t i, std::optional<SampleLabel> event) {
    if (kickOpenSince[i] < 0) return;
    KickRecord& k = kicks[i];
    k.ballAfter = ball;
    if (event == SampleLabel::GoalOpp) k.goal = true;
    if (event == SampleLabel::GoalOwn) k.ownGoal = true;
    if (event && *event != SampleLabel::GoalOpp && *event != SampleLabel::GoalOwn) k.out = event;
    kickOpenSince[i] = -1.0;
    for (Robot& r : robots)
      if (r.pendingKick == static_cast<int>(i)) r.pendingKick = -1;
  }
  void closeKicks(SampleLabel event) {
    for (size_t i = 0; i < kicks.size(); ++i) closeKick(i, event);
  }
  void closeAllKicks() {
    for (size_t i = 0; i < kicks.size(); ++i) closeKick(i, std::nullopt);
  }
  void closeSettledKicks() {
    for (size_t i = 0; i < kicks.size(); ++i) {
      if (kickOpenSince[i] < 0) continue;
      const double age = now() - kickOpenSince[i];
      const bool settled = age > kContactSeconds + 0.3 && ballVelocity.norm() < 1e-9;
      if (settled || age > 8.0 || state != GameState::Playing) closeKick(i, std::nullopt);
    }
  }

  // ---------------------------------------------------------------- per cycle
  void behave(Robot& r, int homeStriker, int awayStriker, int index) {
    r.attacking = false;
    if (now() < r.penalizedUntil) {
      r.activity = Activity::Standing;
      return;
    }
    switch (r.believedState) {
      case GameState::Initial:
      case GameState::Set:
      case GameState::Finished:
        r.activity = Activity::Standing;
        return;
      case GameState::Ready: {
        const Pose2D target = fromTeam(readyPose(r.number, r.team == kickoff), r.team);
        walkTowards(r, target.translation, target.rotation);
        return;
      }
      case GameState::Playing:
        break;
    }
    if (r.activity == Activity::Fallen) {
      if (now() >= r.activityUntil) r.activity = Activity::Standing;
      return;
    }
    if (r.activity == Activity::Kicking) {
      if (!r.kickApplied && now() - r.activityStart >= kContactSeconds) executeKick(r);
      if (r.activity == Activity::Kicking && now() >= r.activityUntil)
        r.activity = Activity::Approaching;
      return;
    }
    if (outSince >= 0.0 || state != GameState::Playing) {
      r.activity = Activity::Standing;
      return;
    }
    const bool isStriker = index == (r.team == Team::Home ? homeStriker : awayStriker);
    const bool goalieClears = r.number == 1 && (r.pose.translation - ball).norm() < 1.0 &&
                              toTeam(ball, r.team).x() < -3.2;
    if (isStriker || goalieClears) {
      attack(r);
    } else {
      positionSupporter(r);
    }
  }

  bool step(CycleSnapshot& out) {
    if (finishedReported) return false;
    if (cycle > 0) advanceGameFlow();
    moveBall();
    closeSettledKicks();
    const int homeStriker = striker(Team::Home), awayStriker = striker(Team::Away);
    for (size_t i = 0; i < robots.size(); ++i) {
      Robot& r = robots[i];
      updateBelievedState(r);
      perceive(r);
      behave(r, homeStriker, awayStriker, static_cast<int>(i));
    }
    out.cycle = cycle;
    out.time = now();
    out.state = state;
    out.ball = ball;
    out.robots.resize(robots.size());
    for (size_t i = 0; i < robots.size(); ++i) {
      const Robot& r = robots[i];
      RobotSnapshot& s = out.robots[i];
      s.team = r.team;
      s.number = r.number;
      s.pose = r.pose;
      s.believedPose = r.believedPose;
      s.poseValid = r.activity != Activity::Fallen;
      s.believedBall = r.believedBall;
      s.ballKnown = ballKnown(r);
      s.ballAge = std::max(0.0, now() - r.lastSeen);
      s.believedState = r.believedState;
      s.activity = r.activity;
      s.kick = r.activity == Activity::Kicking ? r.kick : ActionType::None;
      s.bestAction = r.bestAction;
      s.attacking =
          r.attacking || r.activity == Activity::Kicking || r.activity == Activity::Turning;
      s.heardWhistle = r.heardWhistle;
      s.contact = now() < r.contactUntil;
      for (const Robot& o : robots)
        if (o.team != r.team && (o.pose.translation - r.pose.translation).norm() < 2 * kRobotRadius)
          s.contact = true;
    }
    if (state == GameState::Finished) {
      closeAllKicks();
      finishedReported = now() - stateSince >= cfg.finishedSeconds;
    }
    ++cycle;
    return true;
  }
};

GameSimulator::GameSimulator(GameConfig config)
    : impl_(std::make_unique<Impl>(std::move(config))) {}
GameSimulator::~GameSimulator() = default;
bool GameSimulator::step(CycleSnapshot& out) {
  return impl_->step(out);
}
const GameConfig& GameSimulator::config() const {
  return impl_->cfg;
}
const std::vector<KickRecord>& GameSimulator::kicks() const {
  return impl_->kicks;
}
const std::vector<Whistle>& GameSimulator::whistles() const {
  return impl_->whistles;
}
const std::vector<StateChange>& GameSimulator::stateChanges() const {
  return impl_->changes;
}
const std::vector<Goal>& GameSimulator::goals() const {
  return impl_->goals;
}
int GameSimulator::outs() const {
  return impl_->outs;
}
const std::vector<SetPlayCall>& GameSimulator::setPlays() const {
  return impl_->setPlays;
}
const std::vector<PushingFoul>& GameSimulator::pushingFouls() const {
  return impl_->fouls;
}

}  // namespace kicklab::core::sim
