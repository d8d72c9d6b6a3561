#include "log_track.h"

#include <algorithm>

#include "kicklab/config/presets.h"
#include "kicklab/log/kick_rules.h"
#include "kicklab/log/log_analysis.h"
#include "kicklab/log/log_reader.h"

namespace kicklab::app {

const TrackSample* LogTrack::at(std::int64_t timeMs) const {
  if (samples.empty()) return nullptr;
  auto it = std::upper_bound(samples.begin(), samples.end(), timeMs,
                             [](std::int64_t t, const TrackSample& s) { return t < s.timeMs; });
  if (it == samples.begin()) return &samples.front();
  return &*std::prev(it);
}

core::Result<LogTrack> loadLogTrack(const std::filesystem::path& path) {
  auto reader = log::LogReader::open(path);
  if (!reader) return core::Error{reader.error()};
  auto rules = log::KickRules::load(config::dataDir() / "kick_rules.json");
  const log::KickRules table = rules ? *rules : log::KickRules::naoth2015();
  const log::LogAnalysis analysis = log::analyzeLog(*reader, table);
  LogTrack track;
  track.samples.reserve(analysis.states.size());
  for (const auto& s : analysis.states) {
    TrackSample t;
    t.timeMs = s.timeMs;
    t.robot = s.robotPose;
    t.ballKnown = s.hasBall && s.ballKnown;
    t.ball = s.ballField;
    track.samples.push_back(t);
    if (s.gameState.empty()) continue;
    if (s.gameState == "ready" && !track.firstReadyMs) track.firstReadyMs = s.timeMs;
    if (track.bands.empty() || track.bands.back().state != s.gameState)
      track.bands.push_back({s.timeMs, s.timeMs, s.gameState});
    track.bands.back().endMs = s.timeMs;
  }
  // Bands end where the next one begins, so the timeline shows no gaps.
  for (std::size_t i = 0; i + 1 < track.bands.size(); ++i)
    track.bands[i].endMs = track.bands[i + 1].beginMs;
  for (std::uint32_t ms : log::heardWhistles(*reader)) track.whistlesMs.push_back(ms);
  std::stable_sort(track.samples.begin(), track.samples.end(),
                   [](const TrackSample& a, const TrackSample& b) { return a.timeMs < b.timeMs; });
  return track;
}

}  // namespace kicklab::app
