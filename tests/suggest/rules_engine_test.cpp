// The suggestion rules on hand-built evidence: each label's yes, no and unknown from what the
// logs and the GameController log carry, and the clock pairing of robot and GameController.

#include "kicklab/suggest/rules_engine.h"

#include <gtest/gtest.h>

#include <map>

#include "game_clock.h"

namespace kicklab::suggest {
namespace {

using db::SuggestedValue;

// A robot standing at `at` facing +x, seeing the ball at `ball` every cycle from t0 to t1.
RobotTrack robot(int player, core::Vec2 at, core::Vec2 ball, double t0 = 0.0, double t1 = 20.0) {
  RobotTrack r;
  r.player = player;
  for (double t = t0; t <= t1 + 1e-9; t += 1.0 / 30) {
    Observation o;
    o.time = t;
    o.hasPose = true;
    o.pose = {at, 0.0};
    o.poseValid = true;
    o.hasBall = true;
    o.ballKnown = true;
    o.ballAge = 0.0;
    o.ball = ball;
    o.fallDownState = "upright";
    o.executedMotion = "walk";
    r.cycles.push_back(o);
  }
  return r;
}

// The ball rolls from `from` to `to` between `t0` and `t0 + 0.5` s in every robot's view.
void roll(GameEvidence& ev, core::Vec2 from, core::Vec2 to, double t0) {
  for (RobotTrack& r : ev.robots)
    for (Observation& o : r.cycles) {
      const double f = std::clamp((o.time - t0) / 0.5, 0.0, 1.0);
      o.ball = from + f * (to - from);
    }
}

struct Fixture {
  GameEvidence ev;
  KickOnClock kick{1, 0, 10.0, 10.8, "kick_short"};
  config::SuggestionRules rules;
  core::FieldGeometry field;
  Fixture() {
    ev.robots.push_back(robot(1, {0.0, 0.0}, {0.2, 0.0}));
    ev.robots.push_back(robot(2, {-2.0, 1.0}, {0.2, 0.0}));
    ev.robots.push_back(robot(3, {-1.0, -2.0}, {0.2, 0.0}));
    ev.hasGameController = true;
    ev.ownSide = "home";
  }
  std::map<std::string, db::Suggestion> run() const {
    std::map<std::string, db::Suggestion> out;
    for (auto& g : suggestLabels(kick, {kick}, ev, rules, field)) out[g.key] = g;
    return out;
  }
};

TEST(SuggestionRules, EveryLabelOfTheSchemeOnceWithItsRuleSet) {
  Fixture f;
  const auto s = suggestLabels(f.kick, {f.kick}, f.ev, f.rules, f.field);
  ASSERT_EQ(s.size(), 15u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].key, suggestedLabels()[i]);
    EXPECT_EQ(s[i].eventId, 1);
    EXPECT_EQ(s[i].rules, "default v1");
    EXPECT_GE(s[i].confidence, 0.0);
    EXPECT_LE(s[i].confidence, 1.0);
    EXPECT_FALSE(s[i].evidence.empty()) << s[i].key;
  }
  EXPECT_EQ(f.run().at("badView").value, SuggestedValue::kUnknown);
}

TEST(SuggestionRules, AKickThatMovesTheBallTowardTheGoal) {
  Fixture f;
  roll(f.ev, {0.2, 0.0}, {2.2, 0.1}, 10.5);
  const auto s = f.run();
  EXPECT_EQ(s.at("moved").value, SuggestedValue::kYes) << s.at("moved").evidence;
  EXPECT_EQ(s.at("balldirection").value, SuggestedValue::kYes) << s.at("balldirection").evidence;
  EXPECT_EQ(s.at("ballToOppGoal").value, SuggestedValue::kYes);
  EXPECT_EQ(s.at("ballToOwnGoal").value, SuggestedValue::kNo);
  EXPECT_EQ(s.at("noBall").value, SuggestedValue::kNo);
  EXPECT_EQ(s.at("delocalized").value, SuggestedValue::kNo);
  EXPECT_EQ(s.at("fall").value, SuggestedValue::kNo);
  EXPECT_EQ(s.at("oppgoal").value, SuggestedValue::kNo);
  EXPECT_EQ(s.at("sideOut").value, SuggestedValue::kNo);
  EXPECT_EQ(s.at("pushed").value, SuggestedValue::kNo);
  EXPECT_NE(s.at("moved").evidence.find("3 robots saw it"), std::string::npos);
}

TEST(SuggestionRules, ASidekickThatMissesTheBall) {
  Fixture f;
  f.kick.action = "sidekick_left";
  const auto s = f.run();
  EXPECT_EQ(s.at("moved").value, SuggestedValue::kNo);
  EXPECT_EQ(s.at("balldirection").value, SuggestedValue::kNo);
  EXPECT_EQ(s.at("ballToOppGoal").value, SuggestedValue::kNo);
  // A sidekick to the left that sends the ball forward is off its direction.
  Fixture g;
  g.kick.action = "sidekick_left";
  roll(g.ev, {0.2, 0.0}, {2.2, 0.0}, 10.5);
  EXPECT_EQ(g.run().at("balldirection").value, SuggestedValue::kNo);
  roll(g.ev, {0.2, 0.0}, {0.2, 2.0}, 10.5);
  EXPECT_EQ(g.run().at("balldirection").value, SuggestedValue::kYes);
}

TEST(SuggestionRules, GoalsAndSetPlaysOfTheGameController) {
  Fixture f;
  roll(f.ev, {0.2, 0.0}, {4.6, 0.3}, 10.5);
  f.ev.gameController = {{13.2, GcMoment::Kind::kGoal, "home", "", "", 0, "", 0.0}};
  auto s = f.run();
  EXPECT_EQ(s.at("oppgoal").value, SuggestedValue::kYes);
  EXPECT_NE(s.at("oppgoal").evidence.find("GameController: goal for home 2.4 s after the kick"),
            std::string::npos)
      << s.at("oppgoal").evidence;
  EXPECT_EQ(s.at("ballToOppGoal").value, SuggestedValue::kYes);
  // A goal of the other side is not ours.
  f.ev.gameController[0].side = "away";
  EXPECT_EQ(f.run().at("oppgoal").value, SuggestedValue::kNo) << f.run().at("oppgoal").evidence;
  // A later kick between: the goal is that kick's.
  Fixture g;
  g.ev.gameController = {{13.2, GcMoment::Kind::kGoal, "home", "", "", 0, "", 0.0}};
  const KickOnClock next{2, 1, 12.0, 12.8, "kick_short"};
  auto t = suggestLabels(g.kick, {g.kick, next}, g.ev, g.rules, g.field);
  EXPECT_EQ(t[9].key, "oppgoal");
  EXPECT_EQ(t[9].value, SuggestedValue::kNo);
  // A kick-in: over the side line; a goal kick after the ball was last seen at x > 0: the
  // opponent's ground line.
  Fixture h;
  roll(h.ev, {0.2, 0.0}, {1.0, 3.2}, 10.5);
  h.ev.gameController = {{14.0, GcMoment::Kind::kSetPlay, "away", "kickIn", "", 0, "", 0.0}};
  s = h.run();
  EXPECT_EQ(s.at("sideOut").value, SuggestedValue::kYes) << s.at("sideOut").evidence;
  EXPECT_EQ(s.at("oppOut").value, SuggestedValue::kNo);
  Fixture k;
  roll(k.ev, {0.2, 0.0}, {4.6, 1.5}, 10.5);
  k.ev.gameController = {{14.0, GcMoment::Kind::kSetPlay, "away", "goalKick", "", 0, "", 0.0}};
  s = k.run();
  EXPECT_EQ(s.at("oppOut").value, SuggestedValue::kYes) << s.at("oppOut").evidence;
  EXPECT_EQ(s.at("ownOut").value, SuggestedValue::kNo);
  EXPECT_EQ(s.at("sideOut").value, SuggestedValue::kNo);
  // Without a GameController log these are left to the person.
  k.ev.hasGameController = false;
  k.ev.gameController.clear();
  s = k.run();
  for (const char* key : {"oppgoal", "sideOut", "ownOut", "oppOut", "pushed"})
    EXPECT_EQ(s.at(key).value, SuggestedValue::kUnknown) << key;
}

TEST(SuggestionRules, PushingFoulsOfTheOtherTeamAroundTheKick) {
  Fixture f;
  f.ev.gameController = {
      {11.0, GcMoment::Kind::kPenalty, "away", "", "foul", 3, "", 0.0},
      {11.0, GcMoment::Kind::kSetPlay, "home", "pushingFreeKick", "", 0, "", 0.0}};
  auto s = f.run();
  EXPECT_EQ(s.at("pushed").value, SuggestedValue::kYes);
  EXPECT_NE(s.at("pushed").evidence.find("penalty foul of player 3 (away)"), std::string::npos)
      << s.at("pushed").evidence;
  // Our own player penalized is no push against us; long after the kick neither.
  f.ev.gameController = {{11.0, GcMoment::Kind::kPenalty, "home", "", "foul", 2, "", 0.0}};
  EXPECT_EQ(f.run().at("pushed").value, SuggestedValue::kNo);
  f.ev.gameController = {{30.0, GcMoment::Kind::kPenalty, "away", "", "foul", 3, "", 0.0}};
  EXPECT_EQ(f.run().at("pushed").value, SuggestedValue::kNo);
}

// Issue 25: a Java log's whole seconds (slack 0.65 s): an entry that its slack puts on both
// sides of a window's edge gives unknown, never a confident yes or no; inside or outside by
// more than the slack it is decided as before.
TEST(SuggestionRules, AnEntryWithinItsSlackOfAWindowEdgeIsUnknown) {
  Fixture f;  // kick 10.0-10.8 s; pushed window 9.0-13.8 s; result window to 20.8 s
  const double slack = 0.65;
  f.ev.gameController = {{11.0, GcMoment::Kind::kPenalty, "away", "", "pushing", 3, "", slack}};
  EXPECT_EQ(f.run().at("pushed").value, SuggestedValue::kYes) << f.run().at("pushed").evidence;
  f.ev.gameController[0].time = 13.5;
  auto s = f.run();
  EXPECT_EQ(s.at("pushed").value, SuggestedValue::kUnknown) << s.at("pushed").evidence;
  EXPECT_NE(s.at("pushed").evidence.find("cannot tell whether it is around the kick"),
            std::string::npos)
      << s.at("pushed").evidence;
  f.ev.gameController[0].slack = 0.0;  // the same time in a GameController 3 log: inside
  EXPECT_EQ(f.run().at("pushed").value, SuggestedValue::kYes);
  f.ev.gameController = {{8.2, GcMoment::Kind::kPenalty, "away", "", "pushing", 3, "", slack}};
  EXPECT_EQ(f.run().at("pushed").value, SuggestedValue::kNo) << f.run().at("pushed").evidence;

  Fixture h;
  roll(h.ev, {0.2, 0.0}, {1.0, 3.2}, 10.5);
  h.ev.gameController = {{14.0, GcMoment::Kind::kSetPlay, "away", "kickIn", "", 0, "", slack}};
  EXPECT_EQ(h.run().at("sideOut").value, SuggestedValue::kYes) << h.run().at("sideOut").evidence;
  h.ev.gameController[0].time = 20.5;
  s = h.run();
  for (const char* key : {"sideOut", "ownOut", "oppOut", "oppgoal"}) {
    EXPECT_EQ(s.at(key).value, SuggestedValue::kUnknown) << key << ": " << s.at(key).evidence;
    EXPECT_NE(s.at(key).evidence.find("at the edge of the result window"), std::string::npos)
        << s.at(key).evidence;
  }
  h.ev.gameController[0].time = 21.6;  // after the window by more than the slack
  EXPECT_EQ(h.run().at("sideOut").value, SuggestedValue::kNo) << h.run().at("sideOut").evidence;
}

TEST(SuggestionRules, FallNoBallAndDelocalizedFromTheKickersSymbols) {
  Fixture f;
  for (Observation& o : f.ev.robots[0].cycles)
    if (o.time > 11.5 && o.time < 14) o.fallDownState = "lying_on_front";
  auto s = f.run();
  EXPECT_EQ(s.at("fall").value, SuggestedValue::kYes);
  EXPECT_NE(s.at("fall").evidence.find("lying_on_front"), std::string::npos);
  for (Observation& o : f.ev.robots[0].cycles) o.fallDownState.clear();
  EXPECT_EQ(f.run().at("fall").value, SuggestedValue::kUnknown);

  Fixture g;  // the kicker has not seen the ball for 3 s
  for (Observation& o : g.ev.robots[0].cycles) {
    o.ballKnown = o.time < 7;
    o.ballAge = std::max(0.0, o.time - 7);
  }
  s = g.run();
  EXPECT_EQ(s.at("noBall").value, SuggestedValue::kYes) << s.at("noBall").evidence;
  EXPECT_EQ(s.at("delocalized").value, SuggestedValue::kUnknown);

  Fixture h;  // the kicker sees the ball 2 m from where its teammates see it
  for (Observation& o : h.ev.robots[0].cycles) o.ball = {2.2, 0.0};
  s = h.run();
  EXPECT_EQ(s.at("delocalized").value, SuggestedValue::kYes) << s.at("delocalized").evidence;
  EXPECT_NE(s.at("delocalized").evidence.find("2 teammates"), std::string::npos);
  for (Observation& o : h.ev.robots[0].cycles) o.poseValid = false;
  EXPECT_NE(h.run().at("delocalized").evidence.find("robot_pose.is_valid false"),
            std::string::npos);
}

// Issue 16: a kicker's view of the ball that is some cycles old is checked against its
// teammates' ball before the kick; no ball at the feet means the kick did not move it.
TEST(SuggestionRules, AnOldViewOfTheBallAgainstTheTeammates) {
  Fixture f;  // the kicker last saw the ball 0.4 s ago at its feet; it rolled on 0.6 m
  for (Observation& o : f.ev.robots[0].cycles) o.ballAge = 0.4;
  for (std::size_t i = 1; i < f.ev.robots.size(); ++i)
    for (Observation& o : f.ev.robots[i].cycles) o.ball = {0.8, 0.0};
  auto s = f.run();
  EXPECT_EQ(s.at("noBall").value, SuggestedValue::kYes) << s.at("noBall").evidence;
  EXPECT_NE(s.at("noBall").evidence.find("its teammates saw it 0.62 m from the kicker's kick spot"),
            std::string::npos)
      << s.at("noBall").evidence;
  EXPECT_EQ(s.at("moved").value, SuggestedValue::kNo);
  EXPECT_EQ(s.at("moved").evidence.rfind("no ball at the kicker's feet", 0), 0u)
      << s.at("moved").evidence;
  EXPECT_EQ(s.at("balldirection").value, SuggestedValue::kNo);
  // Teammates that see the ball where the kicker believed it: it is at the feet.
  for (std::size_t i = 1; i < f.ev.robots.size(); ++i)
    for (Observation& o : f.ev.robots[i].cycles) o.ball = {0.25, 0.0};
  EXPECT_EQ(f.run().at("noBall").value, SuggestedValue::kNo) << f.run().at("noBall").evidence;
  // Between teammates_on_m and teammates_off_m the kicker's own (fresh) view decides.
  for (std::size_t i = 1; i < f.ev.robots.size(); ++i)
    for (Observation& o : f.ev.robots[i].cycles) o.ball = {0.5, 0.0};
  EXPECT_EQ(f.run().at("noBall").value, SuggestedValue::kNo);
  f.rules.noBall.teammatesOffM = 0.25;
  EXPECT_EQ(f.run().at("noBall").value, SuggestedValue::kYes);
  // Seen this very cycle: the kicker's own view alone.
  f.rules.noBall.seenNowS = 0.5;
  EXPECT_EQ(f.run().at("noBall").value, SuggestedValue::kNo);

  Fixture g;  // saw the ball at its feet 0.3 s ago, but 2 m off its teammates: delocalized
  for (Observation& o : g.ev.robots[0].cycles) {
    o.pose.translation = {2.0, 0.0};
    o.ball = {2.2, 0.0};
    o.ballAge = 0.3;
  }
  s = g.run();
  EXPECT_EQ(s.at("noBall").value, SuggestedValue::kNo) << s.at("noBall").evidence;
  EXPECT_NE(s.at("noBall").evidence.find("its pose is off"), std::string::npos);
  EXPECT_EQ(s.at("delocalized").value, SuggestedValue::kYes);

  Fixture h;  // the teammates' ball is at the kicker's believed ball but not at its kick spot
  for (Observation& o : h.ev.robots[0].cycles) {
    o.ball = {0.0, 0.7};
    o.ballAge = 0.4;
  }
  for (std::size_t i = 1; i < h.ev.robots.size(); ++i)
    for (Observation& o : h.ev.robots[i].cycles) o.ball = {0.0, 0.7};
  EXPECT_EQ(h.run().at("noBall").value, SuggestedValue::kYes) << h.run().at("noBall").evidence;
}

// Issue 16: an out after the ball came to rest and was set going again is not this kick's.
TEST(SuggestionRules, AnOutAfterTheBallLayStillIsSomeoneElses) {
  Fixture f;
  roll(f.ev, {0.2, 0.0}, {1.0, 2.0}, 10.5);  // comes to rest at 11.0
  for (RobotTrack& r : f.ev.robots)
    for (Observation& o : r.cycles)
      if (o.time >= 14.0) o.ball = {1.5, 3.2};  // someone kicks it out at 14 s
  f.ev.gameController = {{16.0, GcMoment::Kind::kSetPlay, "away", "kickIn", "", 0, "", 0.0}};
  auto s = f.run();
  EXPECT_EQ(s.at("sideOut").value, SuggestedValue::kNo) << s.at("sideOut").evidence;
  EXPECT_NE(s.at("sideOut").evidence.find("lay still"), std::string::npos);
  // Straight out from the kick: its result.
  Fixture g;
  roll(g.ev, {0.2, 0.0}, {1.0, 3.2}, 10.5);
  g.ev.gameController = {{16.0, GcMoment::Kind::kSetPlay, "away", "kickIn", "", 0, "", 0.0}};
  EXPECT_EQ(g.run().at("sideOut").value, SuggestedValue::kYes) << g.run().at("sideOut").evidence;
}

// Issue 16: touch has its own threshold, not moved's.
TEST(SuggestionRules, TouchFromTheBallRollingBeforeTheKick) {
  Fixture f;
  roll(f.ev, {-0.05, 0.0}, {0.2, 0.0}, 8.5);  // 0.25 m in the 2 s before the kick
  EXPECT_EQ(f.run().at("touch").value, SuggestedValue::kNo) << f.run().at("touch").evidence;
  f.rules.touch.movingM = 0.2;
  EXPECT_EQ(f.run().at("touch").value, SuggestedValue::kYes);
}

TEST(SuggestionRules, ThresholdsComeFromTheRules) {
  Fixture f;
  f.rules.moved.stillM = 0.15;
  f.rules.moved.movedM = 0.35;
  roll(f.ev, {0.2, 0.0}, {0.45, 0.0}, 10.5);  // 0.25 m: between still_m and moved_m
  EXPECT_EQ(f.run().at("moved").value, SuggestedValue::kUnknown);
  f.rules.moved.movedM = 0.2;
  EXPECT_EQ(f.run().at("moved").value, SuggestedValue::kYes);
  f.rules.moved.movedM = 0.5;
  f.rules.moved.stillM = 0.3;
  EXPECT_EQ(f.run().at("moved").value, SuggestedValue::kNo);
}

TEST(SuggestionRules, NoKickOnlyWhereTheRulesNameKickMotions) {
  Fixture f;  // NaoTH's kicks run as walk: executed_motion.type cannot tell
  EXPECT_EQ(f.run().at("nokick").value, SuggestedValue::kUnknown);
  f.rules.nokick.kickMotions = {"kick"};
  EXPECT_EQ(f.run().at("nokick").value, SuggestedValue::kYes);
  for (Observation& o : f.ev.robots[0].cycles)
    if (o.time > 10.2 && o.time < 10.6) o.executedMotion = "kick";
  EXPECT_EQ(f.run().at("nokick").value, SuggestedValue::kNo);
}

TEST(GameClock, PairsStateChangesDespiteThePacketLag) {
  using detail::StateChange;
  // GameController entries at 10, 55, 60, 400 s; the robot (clock 1000 s ahead) learns each
  // 0.1..0.4 s later.
  const std::vector<StateChange> gc = {
      {10, "ready"}, {55, "set"}, {60, "playing"}, {400, "finished"}};
  const std::vector<StateChange> robot = {
      {1010.3, "ready"}, {1055.1, "set"}, {1060.4, "playing"}, {1400.2, "finished"}};
  auto fit = detail::fitGameClock(robot, gc);
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->pairs, 4);
  EXPECT_NEAR(fit->offset, -1000.0, 0.2);
  EXPECT_FALSE(detail::fitGameClock({{5, "ready"}}, gc));
  EXPECT_FALSE(detail::fitGameClock(robot, {}));
}

}  // namespace
}  // namespace kicklab::suggest
