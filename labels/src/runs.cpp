// The runs of a robot log as the labeling tool cuts them (its mainExportKicks.py, 2016).

#include "kicklab/config/kick_rules_file.h"
#include "kicklab/labels/io.h"
#include "kicklab/log/log_analysis.h"
#include "kicklab/log/log_reader.h"

namespace kicklab::labels {

core::Result<std::vector<LogRun>> logRuns(const std::filesystem::path& gameLog) {
  auto rules = config::loadKickRules();
  if (!rules) return core::Error{rules.error()};
  auto reader = log::LogReader::open(gameLog);
  if (!reader) return core::Error{reader.error()};
  const log::LogAnalysis analysis = log::analyzeLog(*reader, *rules);
  if (analysis.states.empty())
    return core::Error{gameLog.string() + ": no readable behavior frame"};

  std::vector<LogRun> runs;
  std::size_t next = 0;         // the first event not yet passed
  std::ptrdiff_t current = -2;  // the run's event index, -1 = between events
  for (const log::LoggedState& s : analysis.states) {
    while (next < analysis.events.size() && analysis.events[next].endFrame < s.frame) ++next;
    const bool inEvent =
        next < analysis.events.size() && analysis.events[next].beginFrame <= s.frame;
    const std::ptrdiff_t key = inEvent ? static_cast<std::ptrdiff_t>(next) : -1;
    if (key == current) continue;
    current = key;
    // The tool ends a run where the next one begins.
    if (!runs.empty()) runs.back().interval.end = toolSeconds(s.timeMs);
    LogRun run;
    run.firstFrame = s.frame;
    LabeledInterval& i = run.interval;
    i.type = inEvent ? toolTypeOfAction(std::string(core::actionName(analysis.events[next].action)))
                     : "none";
    i.begin = i.end = toolSeconds(s.timeMs);
    // mainExportKicks.py writes the symbols robot_pose.* and ball.position.field.* (mm, and
    // rotation * pi / 180) of the run's first frame.
    i.poseX = s.robotPose.translation.x() * 1000.0;
    i.poseY = s.robotPose.translation.y() * 1000.0;
    i.poseR = s.robotPose.rotation;
    i.ballX = s.ballField.x() * 1000.0;
    i.ballY = s.ballField.y() * 1000.0;
    runs.push_back(std::move(run));
  }
  runs.back().interval.end = toolSeconds(analysis.states.back().timeMs);
  return runs;
}

}  // namespace kicklab::labels
