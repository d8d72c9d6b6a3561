#include "kicklab/pipeline/gc_choice.h"

#include "kicklab/log/gc_log.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

namespace kicklab::pipeline {

namespace {

struct Change {
  double time;
  std::string state;  ///< lower case: "ready", "set", "playing", "finished"
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool counts(const std::string& state) {
  return state == "ready" || state == "set" || state == "playing" || state == "finished";
}

// One robot log against one GameController log at the robot clock's best offset: the robot's
// changes matched by a change of the same kind, and the GameController's changes within the
// span the robot log covers that no robot change matches (a log of another game has them: its
// goals, timeouts and halves fall where this robot saw nothing). The best offset is the one
// with the most matched minus unmatched.
struct RobotFit {
  int matched = 0, unmatchedGc = 0;
};

RobotFit bestMatch(const std::vector<Change>& robot, const std::vector<Change>& gc, double begin,
                   double end) {
  RobotFit best;
  bool any = false;
  for (const Change& r : robot)
    for (const Change& g : gc) {
      if (r.state != g.state) continue;
      const double offset = r.time - g.time;
      RobotFit f;
      for (const Change& r2 : robot)
        for (const Change& g2 : gc)
          if (r2.state == g2.state && std::abs(r2.time - (g2.time + offset)) <= kGcFitTolerance) {
            ++f.matched;
            break;
          }
      for (const Change& g2 : gc) {
        const double at = g2.time + offset;
        if (at < begin - kGcFitTolerance || at > end + kGcFitTolerance) continue;
        bool seen = false;
        for (const Change& r2 : robot)
          seen = seen || (r2.state == g2.state && std::abs(r2.time - at) <= kGcFitTolerance);
        f.unmatchedGc += !seen;
      }
      if (!any || f.matched - f.unmatchedGc > best.matched - best.unmatchedGc) best = f;
      any = true;
    }
  return best;
}

// How well one GameController log fits the robot logs.
struct GcFit {
  int matched = 0;  ///< robot state changes with a GameController change of the same kind near
  int total = 0;    ///< robot state changes, plus the GameController's unmatched in their spans
  double share() const { return total == 0 ? 0.0 : static_cast<double>(matched) / total; }
};

std::string fitText(const GcFit& f) {
  return std::to_string(f.matched) + " of " + std::to_string(f.total) + " state changes paired";
}

// `gc`'s fit to `robots` (per robot log its moments, robot clock; only "state:…" ones count).
GcFit gcFit(const log::GcLog& gc, const std::vector<std::vector<LogMoment>>& robots) {
  std::vector<Change> gcChanges;
  for (const auto& e : gc.events)
    if (e.kind == log::GcEventKind::StateChange && counts(lower(e.state)))
      gcChanges.push_back({e.time, lower(e.state)});
  GcFit fit;
  for (const auto& moments : robots) {
    std::vector<Change> robot;
    for (const auto& m : moments)
      if (m.kind.rfind("state:", 0) == 0 && counts(lower(m.kind.substr(6))))
        robot.push_back({m.time, lower(m.kind.substr(6))});
    if (moments.empty()) continue;
    // The span the robot log covers: from its first to its last moment.
    double begin = moments.front().time, end = begin;
    for (const auto& m : moments) {
      begin = std::min(begin, m.time);
      end = std::max(end, m.time);
    }
    const RobotFit f = bestMatch(robot, gcChanges, begin, end);
    fit.matched += f.matched;
    fit.total += static_cast<int>(robot.size()) + f.unmatchedGc;
  }
  return fit;
}

struct Candidate {
  std::string storedPath;
  std::filesystem::path path;
  log::GcLog log;
};

}  // namespace

core::Result<GcLogChoice> chooseGcLog(
    db::Database& db, const db::Game& game, MediaLocator& media,
    const std::function<core::Result<std::vector<LogMoment>>(const db::RobotLog&)>& robotMoments,
    const std::function<void(const std::string&)>& report, const std::string& what) {
  std::vector<std::string> problems;
  const auto say = [&](const std::string& line) {
    problems.push_back(line);
    if (report) report(line);
  };
  auto files = db.gameFiles(game.id);
  if (!files) return core::Error{files.error()};
  std::vector<Candidate> candidates;
  for (const db::GameFile& f : *files) {
    if (f.kind != "gc_log") continue;
    auto local = media.locate(mediaRef(f));
    if (!local) {
      say(local.error() + " " + what);
      continue;
    }
    auto gc = log::readGcLog(*local);
    if (!gc) {
      say(gc.error() + " " + what);
      continue;
    }
    candidates.push_back({f.path, *local, std::move(*gc)});
  }
  if (candidates.empty()) return GcLogChoice{"", {}, "", problems};
  if (candidates.size() == 1)
    return GcLogChoice{candidates[0].storedPath, candidates[0].path, "", problems};

  auto logs = db.robotLogs(game.id);
  if (!logs) return core::Error{logs.error()};
  std::vector<std::vector<LogMoment>> robots;
  for (const db::RobotLog& l : *logs) {
    auto m = robotMoments(l);
    if (m) robots.push_back(std::move(*m));  // an unreadable log is said where it is used
  }
  std::vector<GcFit> fits;
  for (const auto& c : candidates) fits.push_back(gcFit(c.log, robots));
  std::size_t best = 0;
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    const double a = fits[i].share(), b = fits[best].share();
    const bool finer = candidates[i].log.format == log::GcLogFormat::GameController3Yaml &&
                       candidates[best].log.format != log::GcLogFormat::GameController3Yaml;
    if (a > b + 1e-9 || (std::abs(a - b) <= 1e-9 && finer)) best = i;
  }
  std::string others;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (i != best)
      others += "; " + candidates[i].storedPath + " left out (" + fitText(fits[i]) + ")";
  if (fits[best].share() < kMinGcFit) {
    GcLogChoice none;
    none.line = "game " + game.name + ": no GameController log fits the robot logs (best " +
                candidates[best].storedPath + ": " + fitText(fits[best]) + others +
                "): none used " + what;
    none.problems = problems;
    return none;
  }
  GcLogChoice chosen{candidates[best].storedPath, candidates[best].path, "", problems};
  chosen.line = "game " + game.name + ": " + chosen.storedPath + " fits the robot logs (" +
                fitText(fits[best]) + ")" + others;
  return chosen;
}

}  // namespace kicklab::pipeline
