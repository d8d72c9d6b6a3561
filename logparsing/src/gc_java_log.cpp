// The Java GameController's text log, as tags RoboCup2015 (a6853f246) and RoboCup2022
// (4f7bd7dc9) of RoboCup-SPL/GameController write it; every line kind, its source file and its
// quirks are in tests/logparsing/data/java-gc/FORMAT.md, which the fixtures beside it (logs
// the real program wrote) exercise.

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string_view>

#include "gc_text.h"
#include "kicklab/log/gc_log.h"

namespace kicklab::log {
using core::Error;

namespace {

using gc_text::trim;

// src/data/SPL.java: teamColorName (2015: the first four).
constexpr std::array<std::string_view, 10> kColours = {
    "Blue", "Red", "Yellow", "Black", "White", "Green", "Orange", "Purple", "Brown", "Gray"};

bool isColour(std::string_view word) {
  for (auto c : kColours)
    if (c == word) return true;
  return false;
}

bool startsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// One line as written: its number in the file, its second and its message.
struct Line {
  std::size_t number = 0;
  double wall = 0.0;
  std::string message;
};

// Lines the program writes with Log.toFile only (common/Log.java): the header's settings and
// the file-only notes. They are neither events nor timeline states.
bool isFileOnly(std::string_view m) {
  for (std::string_view p :
       {"League = ", "Game type = ", "Auto color change = ", "Using broadcast address ",
        "Listening on address ", "Competition phase = ", "Competition type = ", "Testmode = ",
        "Coach Message Team ", "Message Budget Exceeded by ", "Shutdown GameController"})
    if (startsWith(m, p)) return true;
  // The 2022 version line, "GC2 1.6" (Log.init).
  return startsWith(m, "GC2 ") && m.size() > 4 && std::isdigit(static_cast<unsigned char>(m[4]));
}

// "<name> (<Colour>) vs <name> (<Colour>)": the header line naming the teams.
std::optional<std::array<GcTeam, 2>> teamsLine(const std::string& m) {
  const auto vs = m.find(") vs ");
  if (vs == std::string::npos || m.empty() || m.back() != ')') return std::nullopt;
  const auto open0 = m.rfind(" (", vs);
  const auto open1 = m.rfind(" (");
  if (open0 == std::string::npos || open1 == std::string::npos || open1 <= vs) return std::nullopt;
  std::array<GcTeam, 2> t;
  t[0] = {m.substr(0, open0), m.substr(open0 + 2, vs - open0 - 2), "home"};
  t[1] = {m.substr(vs + 5, open1 - vs - 5), m.substr(open1 + 2, m.size() - open1 - 3), "away"};
  if (!isColour(t[0].colour) || !isColour(t[1].colour) || t[0].name.empty() || t[1].name.empty())
    return std::nullopt;
  return t;
}

// The messages the program queues with Log.setNextMessage: it writes them, then the message of
// the action that follows (Ready, Initial, Finished), and both are one timeline state.
bool queuesTheNextLine(std::string_view m, std::string_view next) {
  const bool stateNext = next == "Ready" || next == "Initial" || next == "Finished" ||
                         next == "2nd Half" || next == "Set" || next == "Playing";
  if (!stateNext) return false;
  for (std::string_view p :
       {"Goal for ", "Timeout ", "End of Timeout ", "Referee Timeout", "End of Referee Timeout",
        "Global Game Stuck, Kickoff ", "Dropped Ball", "Penalty Kick for "})
    if (startsWith(m, p)) return true;
  // Pushing in the dynamic ball handling challenge ends the game (ui/penalty/Pushing.java @
  // RoboCup2022).
  return startsWith(m, "Player Pushing ") && next == "Finished";
}

struct Penalty {
  std::string_view text;
  std::string_view call;
  bool player;  ///< followed by a player number
};

// The penalty lines of both versions (src/controller/action/ui/penalty/*.java), with the name
// GC3 gives the same rule where it has one.
constexpr std::array<Penalty, 13> kPenalties = {{
    {"Player Pushing ", "pushing", true},
    {"Teammate Pushing  ", "teammatePushing", true},  // two spaces, as TeammatePushing.java
    {"Leaving the Field ", "leavingTheField", true},
    {"Inactive Player ", "fallenInactive", true},
    {"Local Game Stuck ", "localGameStuck", true},
    {"Illegal Defender ", "illegalDefender", true},
    {"Illegal Position ", "illegalPosition", true},
    {"Illegal Motion in Set ", "motionInSet", true},
    {"Kickoff Goal ", "kickoffGoal", true},
    {"Illegal Ball Contact ", "illegalBallContact", true},
    {"Request for PickUp ", "requestForPickUp", true},
    {"Coach Motion ", "coachMotion", false},
    {"Manually Penalised ", "manual", true},
}};

struct SetPlayLine {
  std::string_view text;
  std::string_view setPlay;
};

constexpr std::array<SetPlayLine, 5> kSetPlays = {{
    {"Kick In for ", "kickIn"},
    {"Goal Kick for ", "goalKick"},
    {"Corner Kick for ", "cornerKick"},
    {"Pushing Free Kick for ", "pushingFreeKick"},
    {"Penalty Kick for ", "penaltyKick"},
}};

class JavaReader {
 public:
  JavaReader(GcLog& log, std::string source) : log_(log), source_(std::move(source)) {}

  void problem(std::size_t line, const std::string& cause) {
    log_.problems.push_back(source_ + ": line " + std::to_string(line) + ": " + cause);
  }

  std::string sideOf(const std::string& colour) const {
    for (const GcTeam& t : log_.teams)
      if (t.colour == colour) return t.side;
    return {};
  }

  // "<Colour>" or "<Colour> <n>" at the end of a message; false (and a problem) when not.
  bool colourAndPlayer(const Line& l, std::string_view rest, bool withPlayer, GcEvent& ev) {
    const std::string r = trim(std::string(rest));
    const auto space = r.find(' ');
    ev.colour = r.substr(0, space);
    bool ok = isColour(ev.colour) && (withPlayer == (space != std::string::npos));
    if (ok && withPlayer) {
      int n = 0, used = 0;
      ok = std::sscanf(r.c_str() + space + 1, "%d%n", &n, &used) == 1 &&
           space + 1 + static_cast<std::size_t>(used) == r.size() && n >= 1 && n <= 20;
      ev.player = n;
    }
    if (!ok) {
      problem(l.number, "'" + l.message + "': expected " +
                            (withPlayer ? "a team colour and a player number" : "a team colour") +
                            " at the end");
      ev.colour.clear();
      ev.player = 0;
      return false;
    }
    ev.side = sideOf(ev.colour);
    return true;
  }

  GcEvent event(const Line& l) {
    GcEvent ev;
    ev.time = l.wall - first_;
    ev.wallClock = l.wall;
    ev.line = l.number;
    ev.detail = l.message;
    const std::string& m = l.message;
    if (gc_text::isState(gc_text::upper(m))) {
      ev.kind = GcEventKind::StateChange;
      ev.state = gc_text::upper(m);
      return ev;
    }
    if (startsWith(m, "Goal for ")) {
      ev.kind = GcEventKind::Goal;
      if (colourAndPlayer(l, std::string_view(m).substr(9), false, ev))
        ev.detail = gc_text::lower(ev.colour);
      else
        ev.kind = GcEventKind::Action;
      return ev;
    }
    for (const SetPlayLine& s : kSetPlays) {
      if (!startsWith(m, s.text)) continue;
      ev.kind = GcEventKind::SetPlay;
      ev.setPlay = s.setPlay;
      if (!colourAndPlayer(l, std::string_view(m).substr(s.text.size()), false, ev))
        ev.kind = GcEventKind::Action;
      return ev;
    }
    if (startsWith(m, "Out by ")) {
      ev.kind = GcEventKind::SetPlay;
      ev.setPlay = "out";
      if (colourAndPlayer(l, std::string_view(m).substr(7), false, ev)) {
        // The team that played the ball out is named; the event is the other one's, who gets
        // the ball (its colour too, when the header names both).
        for (const GcTeam& t : log_.teams)
          if (t.colour != ev.colour) {
            ev.side = t.side;
            ev.colour = t.colour;
            break;
          }
      } else {
        ev.kind = GcEventKind::Action;
      }
      return ev;
    }
    for (const Penalty& p : kPenalties) {
      if (!startsWith(m, p.text)) continue;
      ev.kind = GcEventKind::Penalty;
      ev.call = p.call;
      if (!colourAndPlayer(l, std::string_view(m).substr(p.text.size()), p.player, ev))
        ev.kind = GcEventKind::Action;
      return ev;
    }
    // Everything else (Unpenalised, substitutions, kickoff, timeouts, "... Complete", halves,
    // clock buttons) is an action; a colour it ends with is kept.
    ev.kind = GcEventKind::Action;
    const auto last = m.rfind(' ');
    if (last != std::string::npos) {
      const std::string word = m.substr(last + 1);
      const auto before = m.rfind(' ', last - 1);
      const std::string prev =
          before == std::string::npos || last == 0 ? "" : m.substr(before + 1, last - before - 1);
      if (isColour(word)) {
        ev.colour = word;
      } else if (isColour(prev) && !word.empty() &&
                 std::isdigit(static_cast<unsigned char>(word[0]))) {
        ev.colour = prev;
      }
      ev.side = sideOf(ev.colour);
    }
    return ev;
  }

  void read(const std::string& text) {
    std::vector<Line> lines;
    std::istringstream in(text);
    std::string raw;
    std::size_t number = 0;
    while (std::getline(in, raw)) {
      ++number;
      if (trim(raw).empty()) continue;
      int y, mo, d, h, mi, s, n = 0;
      if (std::sscanf(raw.c_str(), "%4d.%2d.%2d-%2d.%2d.%2d: %n", &y, &mo, &d, &h, &mi, &s, &n) !=
              6 ||
          n == 0) {
        problem(number, "not 'yyyy.M.dd-kk.mm.ss: message'");
        continue;
      }
      if (!gc_text::validDate(y, mo, d, h, mi, s)) {
        problem(number, "invalid date");
        continue;
      }
      if (h == 24) h = 0;  // Java's "kk" counts hours 1..24; 24 is midnight
      lines.push_back({number, gc_text::epochSeconds(y, mo, d, h, mi, s),
                       trim(raw.substr(static_cast<std::size_t>(n)))});
    }
    if (lines.empty()) return;
    first_ = lines.front().wall;
    log_.startWallClock = first_;

    // The program's timeline (common/Log.java: one state per Log.state call), so that an undo
    // takes back exactly what the program took back.
    std::vector<State> timeline;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const Line& l = lines[i];
      if (isFileOnly(l.message)) continue;
      if (log_.teams.empty() && timeline.empty()) {
        if (auto t = teamsLine(l.message)) {
          log_.teams.assign(t->begin(), t->end());
          timeline.push_back({l.message, {}, false});
          continue;
        }
      }
      if (startsWith(l.message, "Undo ")) {
        undo(l, timeline);
        continue;
      }
      State state{l.message, {event(l)}, true};
      if (i + 1 < lines.size() && lines[i + 1].wall == l.wall &&
          queuesTheNextLine(l.message, lines[i + 1].message)) {
        ++i;
        state.events.push_back(event(lines[i]));
      }
      timeline.push_back(std::move(state));
    }
    for (State& s : timeline)
      for (GcEvent& e : s.events) log_.events.push_back(std::move(e));
    std::stable_sort(log_.undone.begin(), log_.undone.end(),
                     [](const GcEvent& a, const GcEvent& b) { return a.line < b.line; });
  }

 private:
  // One state of the program's timeline: what one Log.state call wrote.
  struct State {
    std::string message;  ///< the timeline's message: the state's first line
    std::vector<GcEvent> events;
    bool undoable = true;
  };

  // "Undo <N> States to <message>" (ui/Undo.java): the last N states go; the one left on top
  // should carry <message>.
  void undo(const Line& l, std::vector<State>& timeline) {
    int n = 0, used = 0;
    const std::string& m = l.message;
    if (std::sscanf(m.c_str(), "Undo %d States to %n", &n, &used) != 1 || used == 0 || n < 1) {
      problem(l.number, "'" + m + "': not 'Undo <N> States to <message>'; ignored");
      return;
    }
    const std::string target = m.substr(static_cast<std::size_t>(used));
    int taken = 0;
    while (taken < n && !timeline.empty() && timeline.back().undoable) {
      for (GcEvent& e : timeline.back().events) log_.undone.push_back(std::move(e));
      timeline.pop_back();
      ++taken;
    }
    if (taken < n) {
      problem(l.number, "'" + m + "': only " + std::to_string(taken) +
                            " state(s) before it can be undone; those are");
    } else if (timeline.empty() || timeline.back().message != target) {
      problem(l.number, "'" + m + "': the state before is '" +
                            (timeline.empty() ? std::string() : timeline.back().message) +
                            "'; undone all the same");
    }
  }

  GcLog& log_;
  std::string source_;
  double first_ = 0.0;
};

}  // namespace

core::Result<GcLog> parseJavaGcLog(const std::string& content, const std::string& source) {
  GcLog log;
  log.format = GcLogFormat::JavaText;
  JavaReader reader(log, source);
  reader.read(gc_text::withoutBom(content));
  if (!log.startWallClock)
    return Error{source + ": no line of the form 'yyyy.M.dd-kk.mm.ss: message'"};
  return log;
}

}  // namespace kicklab::log
