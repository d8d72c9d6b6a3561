#include "kicklab/log/gc_log.h"

#include "gc_text.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace kicklab::log {
using core::Error;
using namespace gc_text;

namespace {

// One GC3 entry: a chunk of lines that starts with "- " (sequence item) or "---" (document).
struct Chunk {
  std::size_t line = 0;  // 1-based line of its first line
  std::string text;
};

std::vector<Chunk> splitEntries(const std::string& text) {
  std::vector<Chunk> chunks;
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const bool starts = line.rfind("- ", 0) == 0 || line == "-" || line.rfind("---", 0) == 0;
    // A document starts after its "---" line; report lines of the content.
    if (starts || chunks.empty())
      chunks.push_back({line.rfind("---", 0) == 0 ? number + 1 : number, {}});
    if (line.rfind("---", 0) == 0) continue;
    chunks.back().text += line;
    chunks.back().text += '\n';
  }
  return chunks;
}

// A GC3 `Option<...>` field: absent and `null` are both none.
std::string optionalScalar(const YAML::Node& args, const char* key) {
  if (!args || !args.IsMap()) return {};
  const YAML::Node v = args[key];
  if (!v || v.IsNull()) return {};
  return v.as<std::string>();
}

// The side that is not `side` (GC3 `-self.side`).
std::string otherSide(const std::string& side) {
  if (side == "home") return "away";
  if (side == "away") return "home";
  return {};
}

std::optional<double> timestampOf(const YAML::Node& node) {
  const YAML::Node ts = node["timestamp"];
  if (!ts || !ts.IsMap() || !ts["secs"]) return std::nullopt;
  const double secs = ts["secs"].as<double>();
  const double nanos = ts["nanos"] ? ts["nanos"].as<double>() : 0.0;
  return secs + nanos * 1e-9;
}

}  // namespace

std::string_view gcEventKindName(GcEventKind kind) {
  switch (kind) {
    case GcEventKind::StateChange:
      return "state";
    case GcEventKind::Goal:
      return "goal";
    case GcEventKind::Whistle:
      return "whistle";
    case GcEventKind::Action:
      return "action";
    case GcEventKind::SetPlay:
      return "set play";
    case GcEventKind::Penalty:
      return "penalty";
  }
  return "?";
}

double gcLogResolution(GcLogFormat format) {
  return format == GcLogFormat::JavaText ? 1.0 : 0.0;
}

std::optional<double> parseRfc3339(const std::string& text) {
  int y, mo, d, h, mi, s, n = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2d%*1[Tt ]%2d:%2d:%2d%n", &y, &mo, &d, &h, &mi, &s, &n) !=
          6 ||
      n == 0 || !validDate(y, mo, d, h, mi, s) || h == 24) {
    return std::nullopt;
  }
  double t = epochSeconds(y, mo, d, h, mi, s);
  std::size_t i = static_cast<std::size_t>(n);
  if (i < text.size() && text[i] == '.') {
    double scale = 0.1;
    for (++i; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i) {
      t += (text[i] - '0') * scale;
      scale /= 10;
    }
  }
  if (i < text.size() && (text[i] == 'Z' || text[i] == 'z'))
    return i + 1 == text.size() ? std::optional(t) : std::nullopt;
  int oh = 0, om = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-') &&
      std::sscanf(text.c_str() + i + 1, "%2d:%2d", &oh, &om) == 2 && oh < 24 && om < 60) {
    const double offset = oh * 3600.0 + om * 60.0;
    return text[i] == '+' ? t - offset : t + offset;
  }
  return std::nullopt;
}

core::Result<GcLog> parseGc3Log(const std::string& content, const std::string& source) {
  const std::string text = withoutBom(content);
  GcLog log;
  log.format = GcLogFormat::GameController3Yaml;
  std::optional<std::string> lastState;
  std::size_t entries = 0;
  const auto problem = [&](std::size_t line, const std::string& cause) {
    log.problems.push_back(source + ": line " + std::to_string(line) + ": " + cause);
  };
  for (const Chunk& chunk : splitEntries(text)) {
    if (trim(chunk.text).empty()) continue;
    YAML::Node node;
    try {
      node = YAML::Load(chunk.text);
    } catch (const YAML::Exception& e) {
      // yaml-cpp's mark is 0-based and relative to the entry's text.
      log.problems.push_back(
          source + ": line " +
          std::to_string(chunk.line + static_cast<std::size_t>(std::max(0, e.mark.line))) +
          ", column " + std::to_string(std::max(0, e.mark.column) + 1) +
          ": cannot parse entry (YAML syntax error): " + e.msg);
      continue;
    }
    if (node.IsSequence() && node.size() == 1) node = node[0];
    if (!node.IsMap() || !node["entry"]) {
      problem(chunk.line, "not a GameController 3 entry (no 'entry')");
      continue;
    }
    try {
      const auto time = timestampOf(node);
      if (!time) {
        problem(chunk.line, "entry without timestamp {secs, nanos}");
        continue;
      }
      ++entries;
      const YAML::Node entry = node["entry"];
      const std::string tag = entry.Tag();
      GcEvent ev;
      ev.time = *time;
      if (log.startWallClock) ev.wallClock = *log.startWallClock + ev.time;
      if (tag == "!metadata") {
        if (entry["timestamp"]) {
          const auto wall = parseRfc3339(entry["timestamp"].as<std::string>());
          if (!wall) {
            problem(chunk.line, "metadata timestamp is not RFC 3339");
          } else {
            log.startWallClock = *wall - *time;
            // Events before the metadata get the wall clock too.
            for (auto& e : log.events) e.wallClock = *log.startWallClock + e.time;
          }
        }
        continue;
      }
      if (tag == "!gameState") {
        if (!entry["state"]) continue;
        const std::string state = upper(entry["state"].as<std::string>());
        if (lastState && *lastState == state) continue;
        lastState = state;
        ev.kind = GcEventKind::StateChange;
        ev.state = state;
        log.events.push_back(ev);
        continue;
      }
      if (tag == "!action") {
        const YAML::Node action = entry["action"];
        if (!action || !action["type"]) {
          problem(chunk.line, "action without type");
          continue;
        }
        const std::string type = action["type"].as<std::string>();
        const YAML::Node args = action["args"];
        if (type == "goal") {
          ev.kind = GcEventKind::Goal;
          ev.side = optionalScalar(args, "side");
          ev.detail = ev.side;
        } else if (type == "startSetPlay") {
          ev.kind = GcEventKind::SetPlay;
          ev.detail = type;
          ev.side = optionalScalar(args, "side");
          ev.setPlay = optionalScalar(args, "setPlay");
          if (ev.setPlay.empty()) {
            problem(chunk.line, "startSetPlay without setPlay");
            continue;
          }
        } else if (type == "penalize") {
          ev.kind = GcEventKind::Penalty;
          ev.detail = type;
          ev.side = optionalScalar(args, "side");
          ev.call = optionalScalar(args, "call");
          if (ev.side.empty() || ev.call.empty()) {
            problem(chunk.line, "penalize without side or call");
            continue;
          }
          const std::string player = optionalScalar(args, "player");
          if (!player.empty()) {
            const int n = args["player"].as<int>();
            if (n < 1 || n > 20) {
              problem(chunk.line, "penalize: player " + player + " is not 1..20");
              continue;
            }
            ev.player = n;
          }
          log.events.push_back(ev);
          // penalize.rs starts these set plays itself, for the other side.
          const std::string setPlay = ev.call == "foul"          ? "pushingFreeKick"
                                      : ev.call == "penaltyKick" ? "penaltyKick"
                                                                 : "";
          if (setPlay.empty()) continue;
          GcEvent started = ev;
          started.kind = GcEventKind::SetPlay;
          started.side = otherSide(ev.side);
          started.setPlay = setPlay;
          started.player = 0;
          started.call.clear();
          log.events.push_back(std::move(started));
          continue;
        } else if (type == "freeSetPlay") {
          ev.kind = GcEventKind::Whistle;
          ev.detail = type;
        } else {
          ev.kind = GcEventKind::Action;
          ev.detail = type;
        }
        log.events.push_back(ev);
        continue;
      }
      // statusMessage, teamMessage, monitorRequest, end and future kinds carry no game event.
    } catch (const YAML::Exception& e) {
      problem(chunk.line, "unexpected entry content: " + e.msg);
    }
  }
  if (entries == 0) {
    // The first problem names the place; without one the text held no entry at all.
    if (log.problems.empty()) return Error{source + ": no GameController 3 entry found"};
    return Error{log.problems.front() + " (no GameController 3 entry read)"};
  }
  return log;
}

core::Result<GcLog> readGcLog(const std::filesystem::path& path) {
  // A named pipe would block the open, a device never end: only regular files are read.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec) return Error{path.string() + ": cannot open file: " + ec.message()};
  if (!std::filesystem::is_regular_file(st)) return Error{path.string() + ": not a regular file"};
  constexpr std::uintmax_t kMaxGcLogBytes = 256u << 20;
  if (std::filesystem::file_size(path, ec) > kMaxGcLogBytes)
    return Error{path.string() + ": larger than 256 MiB; not a GameController log"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open file"};
  std::ostringstream text;
  text << in.rdbuf();
  const std::string content = withoutBom(text.str());
  // Java logs start every line with a digit; GC3 logs with "- " or "---" or "timestamp:".
  const auto firstChar = content.find_first_not_of(" \t\r\n");
  if (firstChar != std::string::npos &&
      std::isdigit(static_cast<unsigned char>(content[firstChar]))) {
    return parseJavaGcLog(content, path.string());
  }
  return parseGc3Log(content, path.string());
}

}  // namespace kicklab::log
