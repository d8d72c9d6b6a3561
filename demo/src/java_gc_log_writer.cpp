#include "java_gc_log_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <vector>

namespace kicklab::demo {
namespace {

using core::sim::GameState;
using core::sim::Team;

std::tm brokenDown(double wallClock) {
  const auto seconds = static_cast<std::time_t>(std::floor(wallClock));
  std::tm tm{};
  ::gmtime_r(&seconds, &tm);  // the value is local time already: no zone applied
  return tm;
}

// common/Log.java @ RoboCup2015 l.40: SimpleDateFormat("yyyy.M.dd-kk.mm.ss"), `kk` the hour
// 1-24 (midnight is 24 of the same date), the month without a leading zero.
std::string lineTime(double wallClock) {
  const std::tm tm = brokenDown(wallClock);
  char text[40];
  std::snprintf(text, sizeof text, "%d.%d.%02d-%02d.%02d.%02d", tm.tm_year + 1900, tm.tm_mon + 1,
                tm.tm_mday, tm.tm_hour == 0 ? 24 : tm.tm_hour, tm.tm_min, tm.tm_sec);
  return text;
}

// controller/GameController.java @ RoboCup2015 l.174-182: "log_" + SimpleDateFormat(
// "yyyy-MM-dd_HH-mm-ss-S") + ".txt", `S` the milliseconds without zero padding.
std::string fileName(double wallClock) {
  const std::tm tm = brokenDown(wallClock);
  const int millis = std::clamp(
      static_cast<int>(std::floor((wallClock - std::floor(wallClock)) * 1000.0)), 0, 999);
  char text[64];
  std::snprintf(text, sizeof text, "log_%04d-%02d-%02d_%02d-%02d-%02d-%d.txt", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, millis);
  return text;
}

// The message each state button writes (controller/action/ui/state/*.java @ RoboCup2015).
const char* stateLine(GameState s) {
  switch (s) {
    case GameState::Ready:
      return "Ready";
    case GameState::Set:
      return "Set";
    case GameState::Playing:
      return "Playing";
    case GameState::Finished:
      return "Finished";
    default:
      return nullptr;  // Initial: not written at Start
  }
}

struct Line {
  double gcTime;  ///< true time of the operator's entry
  std::string message;
};

}  // namespace

core::Result<JavaGcLogFile> writeJavaGcLog(const std::filesystem::path& folder,
                                           const core::sim::GameSimulator& game,
                                           const JavaGcLogClock& clock, const JavaGcLogTeam& home,
                                           const JavaGcLogTeam& away) {
  const auto colour = [&](Team t) { return t == Team::Home ? home.colour : away.colour; };
  const auto other = [](Team t) { return t == Team::Home ? Team::Away : Team::Home; };
  std::vector<Line> lines;
  // A goal is one button: `Goal for <colour>`, then the Ready it causes, in one second
  // (ui/Goal.java l.51 and common/Log.java l.115-123); the simulator enters that READY at the
  // goal's entry, so it is not written a second time below.
  std::vector<double> goalEntries;
  for (const auto& g : game.goals()) {
    lines.push_back({g.gcTime, "Goal for " + colour(g.scorer)});
    lines.push_back({g.gcTime, "Ready"});
    goalEntries.push_back(g.gcTime);
  }
  for (const auto& c : game.stateChanges()) {
    const char* message = stateLine(c.state);
    if (message == nullptr) continue;
    const bool byGoal =
        c.state == GameState::Ready && std::any_of(goalEntries.begin(), goalEntries.end(),
                                                   [&](double t) { return t == c.gcTime; });
    if (!byGoal) lines.push_back({c.gcTime, message});
  }
  // ui/Out.java l.44: `Out by <colour>` names the team that played the ball out, the other one
  // than the team the set play (of later rules) goes to.
  for (const auto& c : game.setPlays())
    if (c.entered) lines.push_back({c.gcTime, "Out by " + colour(other(c.team))});
  // ui/penalty/Pushing.java l.39: `Player Pushing <colour> <number>`; 2015 has no free kick.
  for (const auto& f : game.pushingFouls())
    if (f.entered)
      lines.push_back(
          {f.gcTime, "Player Pushing " + colour(f.offender) + " " + std::to_string(f.player)});
  // Ties keep the order above (a goal's two lines together, before what follows them).
  std::stable_sort(lines.begin(), lines.end(),
                   [](const Line& a, const Line& b) { return a.gcTime < b.gcTime - 1e-9; });

  const auto wall = [&](double gcTime) { return clock.wallClockStart + gcTime - clock.startTime; };
  JavaGcLogFile file;
  file.path = folder / fileName(clock.wallClockStart);
  file.zeroTime = clock.startTime - (clock.wallClockStart - std::floor(clock.wallClockStart));
  std::ofstream out(file.path, std::ios::binary);  // the program writes "\n" on every system
  const std::string start = lineTime(clock.wallClockStart);
  // controller/GameController.java @ RoboCup2015 l.184-195 (no version line: FORMAT.md §3).
  for (const std::string& header :
       {std::string("League = SPL"), std::string("Game type = round robin"),
        std::string("Auto color change = false"),
        std::string("Using broadcast address 255.255.255.255"),
        home.name + " (" + home.colour + ") vs " + away.name + " (" + away.colour + ")"})
    out << start << ": " << header << "\n";
  for (const Line& line : lines)
    out << lineTime(wall(std::max(line.gcTime, clock.startTime))) << ": " << line.message << "\n";
  out.close();
  if (!out) return core::Error{file.path.string() + ": cannot write the GameController log"};
  return file;
}

}  // namespace kicklab::demo
