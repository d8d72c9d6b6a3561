#include "kicklab/log/gc_log_summary.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

namespace kicklab::log {

namespace {

struct Listed {
  const GcEvent* event;
  bool undone;
};

// Events and undone events in the order the file has them (GC3: events only, in log order).
std::vector<Listed> inLogOrder(const GcLog& log) {
  std::vector<Listed> out;
  for (const GcEvent& e : log.events) out.push_back({&e, false});
  for (const GcEvent& e : log.undone) out.push_back({&e, true});
  std::stable_sort(out.begin(), out.end(), [](const Listed& a, const Listed& b) {
    if (a.event->line != b.event->line) return a.event->line < b.event->line;
    return a.event->time < b.event->time;
  });
  return out;
}

std::string team(const GcEvent& e) {
  if (e.side.empty() && e.colour.empty()) return "-";
  if (e.colour.empty()) return e.side;
  if (e.side.empty()) return e.colour;
  return e.side + " (" + e.colour + ")";
}

std::string what(const GcEvent& e) {
  switch (e.kind) {
    case GcEventKind::StateChange:
      return e.state;
    case GcEventKind::SetPlay:
      return e.setPlay;
    case GcEventKind::Penalty:
      return e.call;
    default:
      return "";
  }
}

}  // namespace

bool looksLikeGcLog(const std::filesystem::path& path) {
  // Opening a named pipe would block: only a regular file is looked into.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  char buf[64] = {};
  in.read(buf, sizeof buf);
  std::string head(buf, static_cast<std::size_t>(in.gcount()));
  if (head.rfind("\xEF\xBB\xBF", 0) == 0) head.erase(0, 3);
  int y, mo, d, h, mi, s, n = 0;
  if (std::sscanf(head.c_str(), "%4d.%2d.%2d-%2d.%2d.%2d: %n", &y, &mo, &d, &h, &mi, &s, &n) == 6 &&
      n > 0)
    return true;
  for (const char* p : {"---", "- ", "timestamp:", "%YAML", "#"})
    if (head.rfind(p, 0) == 0) return true;
  return false;
}

std::string formatGcLog(const GcLog& log, const std::string& file) {
  std::string out = file + ": " +
                    (log.format == GcLogFormat::JavaText ? "Java GameController text log"
                                                         : "GameController 3 log") +
                    ", " + std::to_string(log.events.size()) + " events";
  if (!log.undone.empty()) out += " (" + std::to_string(log.undone.size()) + " more undone)";
  out += "\n";
  for (const GcTeam& t : log.teams)
    out += "team " + t.side + ": " + t.name + " (" + t.colour + ")\n";
  char line[160];
  std::snprintf(line, sizeof line, "%9s %5s  %-8s %-14s %6s  %-18s %s\n", "time s", "line", "kind",
                "team", "player", "state/call/set", "message");
  out += line;
  for (const Listed& l : inLogOrder(log)) {
    const GcEvent& e = *l.event;
    std::snprintf(line, sizeof line, "%9.3f %5s  %-8s %-14s %6s  %-18s ", e.time,
                  e.line ? std::to_string(e.line).c_str() : "-",
                  std::string(gcEventKindName(e.kind)).c_str(), team(e).c_str(),
                  e.player ? std::to_string(e.player).c_str() : "", what(e).c_str());
    // A goal's detail is its side or colour alone; show it as the line said it.
    const std::string message = e.kind == GcEventKind::Goal
                                    ? "Goal for " + (e.colour.empty() ? e.detail : e.colour)
                                    : e.detail;
    out += line + message + (l.undone ? "  [undone]" : "") + "\n";
  }
  out += "problems: " + std::to_string(log.problems.size()) + "\n";
  for (const std::string& p : log.problems) out += "  " + p + "\n";
  return out;
}

std::string gcLogJson(const GcLog& log, const std::string& file) {
  nlohmann::json j;
  j["file"] = file;
  j["format"] = log.format == GcLogFormat::JavaText ? "java" : "gc3";
  j["teams"] = nlohmann::json::array();
  for (const GcTeam& t : log.teams)
    j["teams"].push_back({{"name", t.name}, {"colour", t.colour}, {"side", t.side}});
  j["events"] = nlohmann::json::array();
  for (const Listed& l : inLogOrder(log)) {
    const GcEvent& e = *l.event;
    j["events"].push_back({{"time", e.time},
                           {"line", e.line},
                           {"kind", std::string(gcEventKindName(e.kind))},
                           {"state", e.state},
                           {"side", e.side},
                           {"colour", e.colour},
                           {"player", e.player},
                           {"call", e.call},
                           {"set_play", e.setPlay},
                           {"detail", e.detail},
                           {"undone", l.undone}});
  }
  j["problems"] = log.problems;
  // Invalid UTF-8 from a file must not throw here: replaced, as the text output shows it.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace kicklab::log
