#include "kicklab/log/log_summary.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "kicklab/log/log_analysis.h"

namespace kicklab::log {

namespace {

std::optional<std::uint32_t> timeOf(const LogReader& reader, const FrameRef& frame) {
  const auto info = reader.decode<FrameInfo>(frame);
  return info ? std::optional(info->timeMs) : std::nullopt;
}

std::string seconds(std::int64_t ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", static_cast<double>(ms) / 1000.0);
  return buf;
}

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

LogSummary summarizeLog(const LogReader& reader, const KickRules& rules) {
  const LogIndex& index = reader.index();
  LogSummary s;
  s.file = reader.file();
  s.fileSize = reader.fileSize();
  s.validBytes = index.validBytes();
  const auto& frames = index.frames();
  s.frameCount = frames.size();
  std::vector<RepresentationStats> stats(index.names().size());
  for (std::size_t i = 0; i < stats.size(); ++i) stats[i].name = index.names()[i];
  for (const FrameRef& f : frames) {
    for (const EntryRef& e : index.entries(f)) {
      auto& st = stats[e.name];
      st.minSize = st.count == 0 ? e.size : std::min(st.minSize, e.size);
      st.maxSize = std::max(st.maxSize, e.size);
      ++st.count;
      st.bytes += e.size;
    }
  }
  // Names of a dropped frame are interned but never counted.
  std::erase_if(stats, [](const RepresentationStats& st) { return st.count == 0; });
  s.representations = std::move(stats);
  if (!frames.empty()) {
    s.firstFrame = frames.front().number;
    s.lastFrame = frames.back().number;
    s.firstTimeMs = timeOf(reader, frames.front());
    s.lastTimeMs = timeOf(reader, frames.back());
    std::map<std::uint32_t, std::size_t> steps;
    for (std::size_t i = 1; i < frames.size(); ++i)
      ++steps[frames[i].number - frames[i - 1].number];
    if (!steps.empty()) {
      s.frameStep = std::max_element(steps.begin(), steps.end(), [](const auto& a, const auto& b) {
                      return a.second < b.second;
                    })->first;
    }
    for (std::size_t i = 1; i < frames.size(); ++i) {
      const std::uint32_t step = frames[i].number - frames[i - 1].number;
      if (step <= s.frameStep) continue;
      FrameGap g{frames[i - 1].number, frames[i].number, step / s.frameStep - 1, std::nullopt};
      const auto t0 = timeOf(reader, frames[i - 1]);
      const auto t1 = timeOf(reader, frames[i]);
      if (t0 && t1) g.durationMs = static_cast<std::int64_t>(*t1) - *t0;
      s.gaps.push_back(g);
    }
  }
  if (const auto id = index.nameId(kBehaviorStateCompleteName)) {
    for (const FrameRef& f : frames) s.behaviorCompletes += index.findEntry(f, *id) != nullptr;
  }
  LogAnalysis analysis = analyzeLog(reader, rules);
  s.behaviorFrames = analysis.states.size();
  if (analysis.model) {
    s.agents = analysis.model->definition().agents;
    s.options = analysis.model->definition().options;
  }
  for (const LoggedState& st : analysis.states)
    if (!st.gameState.empty() &&
        (s.gameStates.empty() || s.gameStates.back().state != st.gameState))
      s.gameStates.push_back({st.frame, st.timeMs, st.gameState});
  s.whistlesMs = heardWhistles(reader);
  s.events = std::move(analysis.events);
  s.problems = std::move(analysis.problems);
  return s;
}

std::string formatLogSummary(const LogSummary& s, std::size_t maxGaps) {
  std::ostringstream out;
  out << s.file << ": " << s.fileSize << " bytes";
  if (s.validBytes != s.fileSize) out << " (" << s.validBytes << " readable)";
  out << "\nframes: " << s.frameCount;
  if (s.frameCount > 0) {
    out << " (" << s.firstFrame << " .. " << s.lastFrame << ", step " << s.frameStep << ")";
  }
  out << "\n";
  if (s.firstTimeMs && s.lastTimeMs) {
    out << "time: " << *s.firstTimeMs << " .. " << *s.lastTimeMs << " ms ("
        << seconds(static_cast<std::int64_t>(*s.lastTimeMs) - *s.firstTimeMs) << ")\n";
  }
  out << "gaps: " << s.gaps.size() << "\n";
  for (std::size_t i = 0; i < s.gaps.size() && i < maxGaps; ++i) {
    const auto& g = s.gaps[i];
    out << "  after frame " << g.afterFrame << ": " << g.missingFrames << " frames missing";
    if (g.durationMs) out << " (" << seconds(*g.durationMs) << ")";
    out << "\n";
  }
  if (s.gaps.size() > maxGaps) out << "  ... " << s.gaps.size() - maxGaps << " more\n";
  out << "representations: " << s.representations.size() << "\n";
  for (const auto& r : s.representations) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-28s %8llu entries %12llu bytes  (%u..%u per entry)\n",
                  r.name.c_str(), static_cast<unsigned long long>(r.count),
                  static_cast<unsigned long long>(r.bytes), r.minSize, r.maxSize);
    out << line;
  }
  out << "behavior: " << s.behaviorFrames << " frames, " << s.behaviorCompletes
      << " BehaviorStateComplete\n";
  for (const auto& a : s.agents) out << "  agent " << a.name << " (root " << a.rootOption << ")\n";
  if (!s.options.empty()) {
    out << "  options (" << s.options.size() << "):";
    for (const auto& o : s.options) out << " " << o.name;
    out << "\n";
  }
  out << "game states: " << s.gameStates.size() << "\n";
  for (const auto& g : s.gameStates)
    out << "  " << g.state << "  frame " << g.frame << "  t " << g.timeMs << " ms\n";
  out << "whistles heard: " << s.whistlesMs.size() << "\n";
  out << "kick events: " << s.events.size() << "\n";
  for (const auto& e : s.events) {
    out << "  " << core::actionName(e.action) << "  frames " << e.beginFrame << ".." << e.endFrame
        << "  t " << e.beginTimeMs << ".." << e.endTimeMs << " ms  robot ("
        << fixed(e.robotPose.translation.x(), 2) << ", " << fixed(e.robotPose.translation.y(), 2)
        << ", " << fixed(core::radToDeg(e.robotPose.rotation), 0) << " deg)"
        << (e.poseValid ? "" : " invalid") << "  ball (" << fixed(e.ballField.x(), 2) << ", "
        << fixed(e.ballField.y(), 2) << ")  best "
        << (e.loggedBestAction ? core::actionName(*e.loggedBestAction) : "?") << "\n";
  }
  out << "problems: " << s.problems.size() << "\n";
  for (const auto& p : s.problems) out << "  " << p.message << "\n";
  return out.str();
}

std::string logSummaryJson(const LogSummary& s) {
  using nlohmann::json;
  json j;
  j["file"] = s.file;
  j["file_size"] = s.fileSize;
  j["valid_bytes"] = s.validBytes;
  j["frames"] = {{"count", s.frameCount},
                 {"first", s.firstFrame},
                 {"last", s.lastFrame},
                 {"step", s.frameStep}};
  j["time_ms"] = s.firstTimeMs && s.lastTimeMs
                     ? json{{"first", *s.firstTimeMs}, {"last", *s.lastTimeMs}}
                     : json(nullptr);
  json gaps = json::array();
  for (const auto& g : s.gaps) {
    gaps.push_back({{"after_frame", g.afterFrame},
                    {"before_frame", g.beforeFrame},
                    {"missing_frames", g.missingFrames},
                    {"duration_ms", g.durationMs ? json(*g.durationMs) : json(nullptr)}});
  }
  j["gaps"] = gaps;
  json reps = json::array();
  for (const auto& r : s.representations) {
    reps.push_back({{"name", r.name},
                    {"count", r.count},
                    {"bytes", r.bytes},
                    {"min_size", r.minSize},
                    {"max_size", r.maxSize}});
  }
  j["representations"] = reps;
  json agents = json::array();
  for (const auto& a : s.agents)
    agents.push_back({{"name", a.name}, {"root_option", a.rootOption}});
  json options = json::array();
  for (const auto& o : s.options) options.push_back({{"name", o.name}, {"states", o.states}});
  j["behavior"] = {{"frames", s.behaviorFrames},
                   {"completes", s.behaviorCompletes},
                   {"agents", agents},
                   {"options", options}};
  json events = json::array();
  for (const auto& e : s.events) {
    events.push_back(
        {{"action", core::actionName(e.action)},
         {"begin_frame", e.beginFrame},
         {"end_frame", e.endFrame},
         {"begin_ms", e.beginTimeMs},
         {"end_ms", e.endTimeMs},
         {"pose", e.hasPose ? json{{"x", e.robotPose.translation.x()},
                                   {"y", e.robotPose.translation.y()},
                                   {"r", e.robotPose.rotation}}
                            : json(nullptr)},
         {"pose_valid", e.poseValid},
         {"ball", {{"x", e.ballField.x()}, {"y", e.ballField.y()}}},
         {"ball_relative", {{"x", e.ballRelative.x()}, {"y", e.ballRelative.y()}}},
         {"best_action",
          e.loggedBestAction ? json(core::actionName(*e.loggedBestAction)) : json(nullptr)}});
  }
  j["kick_events"] = events;
  json states = json::array();
  for (const auto& g : s.gameStates)
    states.push_back({{"frame", g.frame}, {"time_ms", g.timeMs}, {"state", g.state}});
  j["game_states"] = states;
  j["whistles_ms"] = s.whistlesMs;
  json problems = json::array();
  for (const auto& p : s.problems) problems.push_back(p.message);
  j["problems"] = problems;
  return j.dump(2);
}

}  // namespace kicklab::log
