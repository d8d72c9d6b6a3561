#include "kicklab/suggest/rules_engine.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

namespace kicklab::suggest {
namespace {

using core::Vec2;
using db::SuggestedValue;

std::string fmt(const char* format, double a) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a);
  return buf;
}
std::string fmt2(const char* format, double a, double b) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

bool fresh(const Observation& o, const config::SuggestionRules& rules) {
  return o.hasBall && o.ballKnown && o.ballAge <= rules.freshBallAge;
}

/// The observation of `track` closest to `t` (nullptr when the track is empty or farther than
/// 0.2 s from t).
const Observation* at(const RobotTrack& track, double t) {
  const auto& c = track.cycles;
  auto it = std::lower_bound(c.begin(), c.end(), t,
                             [](const Observation& o, double v) { return o.time < v; });
  const Observation* best = nullptr;
  if (it != c.end()) best = &*it;
  if (it != c.begin() && (!best || t - std::prev(it)->time < best->time - t))
    best = &*std::prev(it);
  if (best && std::abs(best->time - t) > 0.2) return nullptr;
  return best;
}

template <typename Fn>
void forEachIn(const RobotTrack& track, double from, double to, Fn&& fn) {
  const auto& c = track.cycles;
  auto it = std::lower_bound(c.begin(), c.end(), from,
                             [](const Observation& o, double v) { return o.time < v; });
  for (; it != c.end() && it->time <= to; ++it) fn(*it);
}

/// A point that may be unknown (std::optional<Eigen> trips GCC's maybe-uninitialized).
struct Point {
  bool known = false;
  Vec2 p = Vec2::Zero();
  explicit operator bool() const { return known; }
  const Vec2& operator*() const { return p; }
  const Vec2* operator->() const { return &p; }
};

Point median(std::vector<Vec2> points) {
  if (points.empty()) return Point{};
  std::vector<double> xs, ys;
  for (const Vec2& p : points) {
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  const auto mid = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  return Point{true, Vec2(mid(xs), mid(ys))};
}

/// Median of `track`'s fresh ball observations in [from, to].
Point ballSeen(const RobotTrack& track, double from, double to,
               const config::SuggestionRules& rules) {
  std::vector<Vec2> seen;
  forEachIn(track, from, to, [&](const Observation& o) {
    if (fresh(o, rules)) seen.push_back(o.ball);
  });
  return median(std::move(seen));
}

struct Out {
  SuggestedValue value = SuggestedValue::kUnknown;
  double confidence = 0.0;
  std::string evidence;
};
Out yes(double c, std::string e) {
  return {SuggestedValue::kYes, c, std::move(e)};
}
Out no(double c, std::string e) {
  return {SuggestedValue::kNo, c, std::move(e)};
}
Out unknown(std::string e) {
  return {SuggestedValue::kUnknown, 0.0, std::move(e)};
}

/// Confidence of a judgement that `observers` robots' views support.
double byObservers(int observers) {
  return std::min(0.95, 0.7 + 0.1 * (observers - 1));
}

/// Everything the rules share for one kick.
struct Context {
  Context(const KickOnClock& k, const GameEvidence& e, const config::SuggestionRules& r,
          const core::FieldGeometry& f)
      : kick(k), ev(e), rules(r), field(f), kicker(e.robots.at(k.robot)) {}
  const KickOnClock& kick;
  const GameEvidence& ev;
  const config::SuggestionRules& rules;
  const core::FieldGeometry& field;
  const RobotTrack& kicker;
  double nextKick = 1e300;           ///< begin of the game's next kick event after this one
  double nextOwnKick = 1e300;        ///< begin of the kicker's own next kick event
  const GcMoment* result = nullptr;  ///< the first goal or set play in the result window
  /// The result's entry lies within its slack of the window's start or end (a Java log's whole
  /// seconds): whether it is this kick's result the log cannot tell.
  bool resultAtEdge = false;
  double settledBy = 0.0;  ///< end of the "ball lies" window
  int movedObservers = 0;
  Point displacement;  ///< where the ball came to lie: median over the robots that saw it
  int earlyObservers = 0;
  Point early;   ///< right after the kick (moved.early_*): what the kick itself did
  Point before;  ///< the ball before the kick (field): teammates, else kicker
  Point teammatesAtKick;
  int teammatesSeeing = 0;
  Point teammatesBefore;  ///< the teammates' ball before the kick (median)
  int teammatesBeforeSeeing = 0;
};

void gather(Context& c, const std::vector<KickOnClock>& kicks) {
  for (const KickOnClock& k : kicks) {
    if (k.eventId == c.kick.eventId || k.begin <= c.kick.begin) continue;
    if (k.begin > c.kick.end && k.begin < c.nextKick) c.nextKick = k.begin;
    if (k.robot == c.kick.robot && k.begin < c.nextOwnKick) c.nextOwnKick = k.begin;
  }
  const double windowEnd = std::min(c.kick.end + c.rules.gameController.windowS, c.nextKick);
  for (const GcMoment& m : c.ev.gameController) {
    if (m.time + m.slack < c.kick.begin) continue;
    if (m.time - m.slack > windowEnd) break;
    if (m.kind == GcMoment::Kind::kGoal ||
        (m.kind == GcMoment::Kind::kSetPlay && m.setPlay != "pushingFreeKick" &&
         m.setPlay != "kickOff" && m.setPlay != "penaltyKick")) {
      c.result = &m;
      c.resultAtEdge = m.time - m.slack < c.kick.begin || m.time + m.slack > windowEnd;
      break;
    }
  }
  c.settledBy = std::min(
      {c.kick.end + c.rules.moved.settleToS, c.nextKick, c.result ? c.result->time : 1e300});
  std::vector<Vec2> displacements, earlyDisplacements, teammatesBefore, teammatesNow;
  const double earlyBy = std::min(c.kick.end + c.rules.moved.earlyToS, c.settledBy);
  Point kickerBefore;
  for (std::size_t i = 0; i < c.ev.robots.size(); ++i) {
    const RobotTrack& r = c.ev.robots[i];
    const auto b = ballSeen(r, c.kick.begin - c.rules.beforeKickS, c.kick.begin, c.rules);
    const auto a = ballSeen(r, c.kick.end + c.rules.moved.settleFromS, c.settledBy, c.rules);
    if (b && a) displacements.push_back(*a - *b);
    const auto e = ballSeen(r, c.kick.end + c.rules.moved.earlyFromS, earlyBy, c.rules);
    if (b && e) earlyDisplacements.push_back(*e - *b);
    if (i == c.kick.robot) {
      kickerBefore = b;
      continue;
    }
    if (b) teammatesBefore.push_back(*b);
    const double w = c.rules.delocalized.windowS;
    if (auto n = ballSeen(r, c.kick.begin - w, c.kick.begin + w, c.rules))
      teammatesNow.push_back(*n);
  }
  c.movedObservers = static_cast<int>(displacements.size());
  c.displacement = median(displacements);
  c.earlyObservers = static_cast<int>(earlyDisplacements.size());
  c.early = median(earlyDisplacements);
  c.teammatesBefore = median(teammatesBefore);
  c.teammatesBeforeSeeing = static_cast<int>(teammatesBefore.size());
  c.before = teammatesBefore.empty() ? kickerBefore : c.teammatesBefore;
  c.teammatesSeeing = static_cast<int>(teammatesNow.size());
  c.teammatesAtKick = median(teammatesNow);
}

Out badView(const Context&) {
  return unknown("needs the video: the logs do not show what the camera saw");
}

Out noBall(const Context& c) {
  const Observation* o = at(c.kicker, c.kick.begin);
  if (!o || !o->hasBall) return unknown("the kicker's log has no ball at the kick");
  const auto& nb = c.rules.noBall;
  const double distance = o->hasPose ? (o->ball - o->pose.translation).norm() : 0.0;
  const bool near = fresh(*o, c.rules) && distance <= nb.nearM;
  const std::string seen =
      fmt2("the kicker saw the ball %.1f s before the kick, %.2f m away", o->ballAge, distance);
  if (near && o->ballAge <= nb.seenNowS) return no(0.9, seen);
  // An older view may be out of date (the ball rolled on while the kicker did not look): the
  // teammates' view of the ball before the kick against where the kicker believed it.
  if (c.teammatesBefore && o->ballKnown) {
    double d = (*c.teammatesBefore - o->ball).norm();
    // A kicker that saw the ball at its feet but is far off the teammates is delocalized.
    if (near && d >= c.rules.delocalized.disagreeM)
      return no(0.75, seen + fmt(", its teammates' ball %.1f m off: its pose is off", d));
    // Where the kicker's foot meets the ball, as its own pose puts it.
    std::string from = "where the kicker believed it";
    if (o->hasPose && o->poseValid) {
      const Vec2 spot = o->pose.translation +
                        nb.kickSpotM * Vec2(std::cos(o->pose.rotation), std::sin(o->pose.rotation));
      if (const double toSpot = (*c.teammatesBefore - spot).norm(); toSpot > d) {
        d = toSpot;
        from = "the kicker's kick spot";
      }
    }
    if (d >= nb.teammatesOffM)
      return yes(byObservers(c.teammatesBeforeSeeing),
                 fmt2("the kicker last saw the ball %.1f s before; its teammates saw it %.2f m "
                      "from ",
                      o->ballAge, d) +
                     from);
    if (d <= nb.teammatesOnM)
      return no(byObservers(c.teammatesBeforeSeeing) - 0.1,
                fmt("its teammates saw the ball at the kicker's feet (%.2f m off)", d));
  }
  if (near) return no(0.85, seen);
  if (!o->ballKnown || o->ballAge > c.rules.noBall.lostAge)
    return yes(0.75, o->ballKnown ? fmt("ball.time_since_last_seen %.1f s at the kick", o->ballAge)
                                  : std::string("ball.know_where_itis false at the kick"));
  return unknown(fmt("the kicker last saw the ball %.1f s before the kick", o->ballAge));
}

Out delocalized(const Context& c) {
  const Observation* o = at(c.kicker, c.kick.begin);
  if (!o || !o->hasPose) return unknown("the kicker's log has no pose at the kick");
  if (!o->poseValid) return yes(0.8, "robot_pose.is_valid false at the kick");
  const auto own =
      ballSeen(c.kicker, c.kick.begin - c.rules.delocalized.windowS, c.kick.begin + 0.1, c.rules);
  if (!own) return unknown("the kicker did not see the ball around the kick");
  if (!c.teammatesAtKick || c.teammatesSeeing < c.rules.delocalized.minTeammates)
    return unknown("no teammate saw the ball around the kick");
  const double d = (*own - *c.teammatesAtKick).norm();
  const std::string who =
      std::to_string(c.teammatesSeeing) + (c.teammatesSeeing == 1 ? " teammate" : " teammates");
  if (d >= c.rules.delocalized.disagreeM)
    return yes(byObservers(c.teammatesSeeing),
               fmt("the kicker's ball is %.1f m from where ", d) + who + " saw it");
  if (d <= c.rules.delocalized.agreeM)
    return no(byObservers(c.teammatesSeeing),
              fmt("the kicker's ball is %.2f m from where ", d) + who + " saw it");
  return unknown(
      fmt("the kicker's ball is %.2f m from the teammates' (between the thresholds)", d));
}

bool lying(const std::string& state) {
  return state.rfind("lying", 0) == 0;
}

Out fall(const Context& c) {
  bool logged = false;
  const Observation* fell = nullptr;
  // Until the kicker's next kick at the latest: a fall then is that kick's.
  const double until = std::min(c.kick.end + c.rules.fall.afterS, c.nextOwnKick);
  forEachIn(c.kicker, c.kick.begin, until, [&](const Observation& o) {
    if (o.fallDownState.empty()) return;
    logged = true;
    if (!fell && lying(o.fallDownState)) fell = &o;
  });
  if (!logged) return unknown("fall_down_state not logged");
  if (fell)
    return yes(0.95, "fall_down_state " + fell->fallDownState +
                         fmt(" %.1f s after the kick began", fell->time - c.kick.begin));
  return no(0.9, fmt("fall_down_state upright until %.1f s after the kick", until - c.kick.end));
}

Out nokick(const Context& c) {
  if (c.rules.nokick.kickMotions.empty())
    return unknown(
        "executed_motion.type cannot tell: NaoTH's kicks of 2015-2019 run as walk "
        "(step-control kicks); nokick.kick_motions lists none");
  bool logged = false;
  std::string kickMotion, other;
  forEachIn(c.kicker, c.kick.begin, c.kick.end, [&](const Observation& o) {
    if (o.executedMotion.empty()) return;
    logged = true;
    const auto& m = c.rules.nokick.kickMotions;
    if (std::find(m.begin(), m.end(), o.executedMotion) != m.end())
      kickMotion = o.executedMotion;
    else
      other = o.executedMotion;
  });
  if (!logged) return unknown("executed_motion.type not logged");
  if (!kickMotion.empty())
    return no(0.95, "executed_motion.type " + kickMotion + " during the kick");
  return yes(0.8, "executed_motion.type " + other + ", no kick motion during the kick");
}

Out moved(const Context& c, const Out& noBallOut) {
  // A kick cannot move a ball that is not at the kicker's feet; what moved it was someone else.
  if (noBallOut.value == SuggestedValue::kYes)
    return no(noBallOut.confidence - 0.05, "no ball at the kicker's feet: " + noBallOut.evidence);
  if (!c.early) return unknown("no robot saw the ball both before and right after the kick");
  const double d = c.early->norm();
  const std::string seen = fmt(" within %.1f s after the kick (", c.rules.moved.earlyToS) +
                           std::to_string(c.earlyObservers) +
                           (c.earlyObservers == 1 ? " robot saw it)" : " robots saw it)");
  if (d >= c.rules.moved.movedM)
    return yes(byObservers(c.earlyObservers), fmt("the ball moved %.2f m", d) + seen);
  if (d <= c.rules.moved.stillM)
    return no(byObservers(c.earlyObservers), fmt("the ball moved %.2f m", d) + seen);
  return unknown(fmt("the ball moved %.2f m", d) + seen + ", between the thresholds");
}

double intendedDirection(const Context& c) {
  const Observation* o = at(c.kicker, c.kick.begin);
  double a = o && o->hasPose ? o->pose.rotation : 0.0;
  if (c.kick.action == "sidekick_left") a += std::numbers::pi / 2;
  if (c.kick.action == "sidekick_right") a -= std::numbers::pi / 2;
  return a;
}

Out ballDirection(const Context& c, const Out& movedOut) {
  if (movedOut.value == SuggestedValue::kNo)
    return no(movedOut.confidence, "the ball did not move");
  if (movedOut.value == SuggestedValue::kUnknown) return unknown(movedOut.evidence);
  if (!c.displacement) return unknown("no robot saw where the ball came to lie");
  const Observation* o = at(c.kicker, c.kick.begin);
  if (!o || !o->hasPose) return unknown("the kicker's log has no pose at the kick");
  const Vec2& d = *c.displacement;
  const double off = std::abs(std::remainder(std::atan2(d.y(), d.x()) - intendedDirection(c),
                                             2 * std::numbers::pi)) *
                     180.0 / std::numbers::pi;
  if (off <= c.rules.direction.withinDeg)
    return yes(movedOut.confidence - 0.05,
               fmt("the ball went %.0f° off the kick's direction", off));
  if (off >= c.rules.direction.beyondDeg)
    return no(movedOut.confidence - 0.05, fmt("the ball went %.0f° off the kick's direction", off));
  return unknown(fmt("the ball went %.0f° off the kick's direction (between the thresholds)", off));
}

bool ownGoalFor(const Context& c, const GcMoment& m) {
  return !c.ev.ownSide.empty() && !m.side.empty() && m.side != c.ev.ownSide;
}

Out towardGoal(const Context& c, const Out& movedOut, bool opponent) {
  if (movedOut.value == SuggestedValue::kNo)
    return no(movedOut.confidence, "the ball did not move");
  if (c.result && c.result->kind == GcMoment::Kind::kGoal && !c.resultAtEdge) {
    const bool theirs = ownGoalFor(c, *c.result);
    if (opponent != theirs)
      return yes(0.9, std::string("GameController: goal") + (theirs ? " against us" : "") +
                          fmt(" %.1f s after the kick", c.result->time - c.kick.end));
  }
  if (movedOut.value == SuggestedValue::kUnknown) return unknown(movedOut.evidence);
  if (!c.before || !c.displacement) return unknown("no robot saw where the ball came to lie");
  const Vec2 goal(opponent ? c.field.xOpponentGoal : -c.field.xOpponentGoal, 0.0);
  const Vec2 after = *c.before + *c.displacement;
  const double closer = (*c.before - goal).norm() - (after - goal).norm();
  const std::string what = opponent ? "opponent" : "own";
  const auto& t = c.rules.towardGoal;
  if (closer >= t.closerM + t.marginM)
    return yes(byObservers(c.movedObservers) - 0.05,
               fmt("the ball ended %.2f m closer to the ", closer) + what + " goal");
  if (closer <= t.closerM - t.marginM)
    return no(byObservers(c.movedObservers) - 0.05,
              fmt("the ball ended %.2f m closer to the ", closer) + what + " goal");
  return unknown(fmt("the ball ended %.2f m closer to the ", closer) + what +
                 " goal (between the thresholds)");
}

std::string afterKick(const Context& c, const GcMoment& m) {
  return fmt(" %.1f s after the kick", m.time - c.kick.end);
}

std::string noOtherKick(const Context& c) {
  return c.nextKick < 1e299 ? fmt(", next kick %.1f s after", c.nextKick - c.kick.end)
                            : std::string(", no other kick between");
}

/// The answer when the result window's edge lies within the result's slack.
Out atTheEdge(const Context& c) {
  const GcMoment& m = *c.result;
  const std::string what = m.kind == GcMoment::Kind::kGoal ? "goal" : m.setPlay;
  return unknown("GameController: " + what + afterKick(c, m) +
                 fmt(", at the edge of the result window: the log's whole seconds (± %.2f s) "
                     "cannot tell whether it is this kick's result",
                     m.slack));
}

Out oppGoal(const Context& c) {
  if (!c.ev.hasGameController) return unknown("no GameController log");
  if (c.result && c.resultAtEdge) return atTheEdge(c);
  if (c.result && c.result->kind == GcMoment::Kind::kGoal) {
    if (ownGoalFor(c, *c.result))
      return no(0.9, "GameController: goal for the other team" + afterKick(c, *c.result));
    return yes(c.ev.ownSide.empty() ? 0.8 : 0.95,
               "GameController: goal" + (c.result->side.empty() ? "" : " for " + c.result->side) +
                   afterKick(c, *c.result) + noOtherKick(c));
  }
  if (c.result) return no(0.95, "GameController: " + c.result->setPlay + afterKick(c, *c.result));
  return no(0.9, fmt("GameController: no goal within %.0f s", c.rules.gameController.windowS) +
                     noOtherKick(c));
}

/// The time the ball, as the robots saw it (median per bin of rest_bin_s), lay still after the
/// kick and was then moved again before `until`; < 0 when it did not. A ball that came to rest
/// and went on later was set going by someone else: what follows is not this kick's result.
double restedThenMoved(const Context& c, double until) {
  const auto& g = c.rules.gameController;
  const double kBin = g.restBinS;
  Point previous, rest;
  double restAt = -1.0;
  for (double t = c.kick.end; t + kBin <= until; t += kBin) {
    std::vector<Vec2> seen;
    for (const RobotTrack& r : c.ev.robots)
      if (auto b = ballSeen(r, t, t + kBin, c.rules)) seen.push_back(*b);
    const Point now = median(seen);
    if (!now) continue;
    if (rest && (*now - *rest).norm() >= g.movedAgainM) return restAt;
    if (!rest && previous && (*now - *previous).norm() <= g.restM) {
      rest = now;
      restAt = t;
    }
    previous = now;
  }
  return -1.0;
}

/// Where the robots saw the ball in the 3 s before `time` (median over the robots), if any did.
Point ballLastSeen(const Context& c, double time) {
  std::vector<Vec2> seen;
  for (const RobotTrack& r : c.ev.robots)
    if (auto b = ballSeen(r, time - 3.0, time, c.rules)) seen.push_back(*b);
  return median(seen);
}

/// Which line the ball left the field over: "side", "own", "opp", or "" when not an out.
std::string outLine(const Context& c, std::string& evidence) {
  if (!c.ev.hasGameController) return "";
  if (!c.result || c.result->kind != GcMoment::Kind::kSetPlay) return "";
  const GcMoment& m = *c.result;
  const std::string team = m.side.empty()       ? ""
                           : m.setPlay == "out" ? " (ball to " + m.side + ")"
                                                : " for " + m.side;
  evidence = "GameController: " + m.setPlay + team + afterKick(c, m) + noOtherKick(c);
  if (const double rested = restedThenMoved(c, m.time); rested >= 0.0) {
    evidence +=
        fmt(": the ball lay still %.1f s after the kick and was moved again", rested - c.kick.end);
    return "later";
  }
  if (m.setPlay == "kickIn") return "side";
  if (m.setPlay == "out") {
    // The 2015 GameController's "Out by <colour>" does not say over which line: the line
    // nearest to where the robots last saw the ball.
    const Point last = ballLastSeen(c, m.time);
    if (!last) return "?";
    evidence += fmt(", ball last seen at x = %.1f", last->x()) + fmt(", y = %.1f m", last->y());
    const double toGroundLine = c.field.xOpponentGoal - std::abs(last->x());
    const double toSideLine = c.field.ySideline - std::abs(last->y());
    if (toSideLine <= toGroundLine) return "side";
    return last->x() > 0 ? "opp" : "own";
  }
  if (m.setPlay != "goalKick" && m.setPlay != "cornerKick") return "";
  // Over a ground line: which one from where the ball was last seen, else from who gets it.
  if (const Point last = ballLastSeen(c, m.time)) {
    evidence += fmt(", ball last seen at x = %.1f m", last->x());
    return last->x() > 0 ? "opp" : "own";
  }
  if (c.ev.ownSide.empty() || m.side.empty()) return "?";
  const bool forUs = m.side == c.ev.ownSide;
  // A goal kick for the defenders of that goal line, a corner kick for the attackers.
  return (m.setPlay == "goalKick") != forUs ? "opp" : "own";
}

Out outOver(const Context& c, const std::string& line, const std::string& which,
            const std::string& evidence) {
  if (!c.ev.hasGameController) return unknown("no GameController log");
  if (c.result && c.resultAtEdge) return atTheEdge(c);
  if (which == "?") return unknown(evidence + " (which ground line unknown)");
  if (which == line) return yes(0.9, evidence);
  if (which == "later") return no(0.8, evidence);
  if (!which.empty()) return no(0.9, evidence);
  if (c.result) return no(0.9, "GameController: goal" + afterKick(c, *c.result));
  return no(0.85, fmt("GameController: no set play within %.0f s", c.rules.gameController.windowS) +
                      noOtherKick(c));
}

Out pushed(const Context& c) {
  if (!c.ev.hasGameController) return unknown("no GameController log");
  const auto& g = c.rules.gameController;
  const double from = c.kick.begin - g.pushedBeforeS, to = c.kick.end + g.pushedAfterS;
  const GcMoment* atEdge = nullptr;  // a pushing entry the log's resolution puts on a window edge
  for (const GcMoment& m : c.ev.gameController) {
    if (m.time + m.slack < from) continue;
    if (m.time - m.slack > to) break;
    // GC3 calls a pushing foul "foul" (its free kick follows), older logs "pushing".
    const bool pushing = (m.kind == GcMoment::Kind::kPenalty &&
                          (m.call == "foul" || m.call.find("ushing") != std::string::npos)) ||
                         (m.kind == GcMoment::Kind::kSetPlay && m.setPlay == "pushingFreeKick");
    if (!pushing) continue;
    if (!c.ev.ownSide.empty() && !m.side.empty()) {
      // The penalized team pushed; a free kick goes to the pushed team.
      const bool against =
          m.kind == GcMoment::Kind::kPenalty ? m.side != c.ev.ownSide : m.side == c.ev.ownSide;
      if (!against) continue;
    }
    if (m.time - m.slack < from || m.time + m.slack > to) {
      if (!atEdge) atEdge = &m;
      continue;
    }
    return yes(0.85, "GameController: " +
                         (m.kind == GcMoment::Kind::kPenalty
                              ? "penalty " + m.call +
                                    (m.player ? " of player " + std::to_string(m.player) : "")
                              : m.setPlay) +
                         (m.side.empty() ? "" : " (" + m.side + ")") +
                         fmt(" %.1f s from the kick's start", m.time - c.kick.begin));
  }
  if (atEdge)
    return unknown(
        fmt2("GameController: a pushing penalty %.1f s from the kick's start, at "
             "the edge of the window: the log's whole seconds (± %.2f s) cannot "
             "tell whether it is around the kick",
             atEdge->time - c.kick.begin, atEdge->slack));
  return no(0.8, "GameController: no pushing penalty around the kick");
}

Out touch(const Context& c) {
  const auto early = ballSeen(c.kicker, c.kick.begin - 2.0, c.kick.begin - 1.0, c.rules);
  const auto late = ballSeen(c.kicker, c.kick.begin - 0.5, c.kick.begin, c.rules);
  if (!early || !late) return unknown("the kicker did not see the ball in the 2 s before the kick");
  const double d = (*late - *early).norm();
  if (d >= c.rules.touch.movingM)
    return yes(0.6, fmt("the ball moved %.2f m in the 2 s before the kick", d));
  return no(0.7, fmt("the ball moved %.2f m in the 2 s before the kick", d));
}

}  // namespace

void calibrate(db::Suggestion& g, const config::SuggestionCalibration& calibration) {
  if (calibration.empty() || g.value == db::SuggestedValue::kUnknown) return;
  const bool yes = g.value == db::SuggestedValue::kYes;
  const auto* e = calibration.find(g.key, yes, g.confidence);
  if (e == nullptr) return;  // never seen in the calibration data: the rule's own number
  if (e->confidence >= calibration.unknownBelow) {
    g.confidence = e->confidence;
    return;
  }
  char share[160];
  std::snprintf(share, sizeof share,
                "calibrated: '%s' here agreed %d of %d times (%.2f, below %.2f), so unknown; ",
                yes ? "yes" : "no", e->agreed, e->events, e->confidence, calibration.unknownBelow);
  g.value = db::SuggestedValue::kUnknown;
  g.confidence = 0.0;
  g.evidence = share + g.evidence;
}

const std::vector<std::string>& suggestedLabels() {
  return config::suggestionLabels();
}

std::vector<db::Suggestion> suggestLabels(const KickOnClock& kick,
                                          const std::vector<KickOnClock>& kicks,
                                          const GameEvidence& evidence,
                                          const config::SuggestionRules& rules,
                                          const core::FieldGeometry& field) {
  Context c(kick, evidence, rules, field);
  gather(c, kicks);
  const Out noBallOut = noBall(c);
  const Out movedOut = moved(c, noBallOut);
  std::string outEvidence;
  const std::string line = outLine(c, outEvidence);
  const Out toOpp = towardGoal(c, movedOut, true);
  // As an annotator labels: closer to the opponent goal wins over closer to the own goal.
  const Out toOwn = toOpp.value == SuggestedValue::kYes
                        ? no(toOpp.confidence, "the ball ended closer to the opponent goal")
                        : towardGoal(c, movedOut, false);
  const std::vector<std::pair<std::string, Out>> all = {
      {"badView", badView(c)},
      {"nokick", nokick(c)},
      {"delocalized", delocalized(c)},
      {"noBall", noBallOut},
      {"moved", movedOut},
      {"touch", touch(c)},
      {"pushed", pushed(c)},
      {"fall", fall(c)},
      {"balldirection", ballDirection(c, movedOut)},
      {"oppgoal", oppGoal(c)},
      {"sideOut", outOver(c, "side", line, outEvidence)},
      {"ownOut", outOver(c, "own", line, outEvidence)},
      {"oppOut", outOver(c, "opp", line, outEvidence)},
      {"ballToOwnGoal", toOwn},
      {"ballToOppGoal", toOpp},
  };
  const std::string by = rules.name + " v" + std::to_string(rules.version);
  std::vector<db::Suggestion> out;
  for (const auto& [key, o] : all) {
    db::Suggestion g{kick.eventId, key, o.value, std::clamp(o.confidence, 0.0, 1.0),
                     o.evidence,   by};
    calibrate(g, rules.calibration);
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace kicklab::suggest
