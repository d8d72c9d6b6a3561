#include "kicklab/log/log_analysis.h"

namespace kicklab::log {

std::size_t forEachBehaviorFrame(const LogReader& reader, const BehaviorVisitor& visit,
                                 const ProblemSink& onProblem) {
  const LogIndex& index = reader.index();
  const auto completeId = index.nameId(kBehaviorStateCompleteName);
  const auto sparseId = index.nameId(kBehaviorStateSparseName);
  const auto frameInfoId = index.nameId(FrameInfo::kName);
  if (!sparseId) return 0;
  const auto report = [&](const EntryRef& e, const FrameRef& f, const std::string& cause) {
    if (onProblem) onProblem(LogProblem{e.offset(), f.number, reader.describe(e, f, cause)});
  };
  BehaviorReconstructor reconstructor;
  BehaviorFrame behavior;
  std::size_t visited = 0;
  for (const FrameRef& frame : index.frames()) {
    const EntryRef* complete = nullptr;
    const EntryRef* sparse = nullptr;
    const EntryRef* info = nullptr;
    for (const EntryRef& e : index.entries(frame)) {
      if (completeId && e.name == *completeId) complete = &e;
      if (e.name == *sparseId) sparse = &e;
      if (frameInfoId && e.name == *frameInfoId) info = &e;
    }
    if (complete != nullptr) {
      if (auto s = reconstructor.applyComplete(reader.payload(*complete)); !s) {
        report(*complete, frame, s.error() + "; keeping the previous behavior model");
      }
    }
    if (sparse == nullptr) continue;
    if (info == nullptr) {
      report(*sparse, frame, "frame has no FrameInfo; frame skipped");
      continue;
    }
    const auto frameInfo = decodeFrameInfo(reader.payload(*info));
    if (!frameInfo) {
      report(*info, frame, frameInfo.error() + "; frame skipped");
      continue;
    }
    if (auto s = reconstructor.reconstruct(reader.payload(*sparse), behavior); !s) {
      report(*sparse, frame, s.error() + "; frame skipped");
      continue;
    }
    behavior.frameNumber = frame.number;
    behavior.timeMs = frameInfo->timeMs;
    visit(frame, behavior);
    ++visited;
  }
  return visited;
}

LogAnalysis analyzeLog(const LogReader& reader, const KickRules& rules,
                       const ProblemSink& onProblem) {
  LogAnalysis analysis;
  analysis.problems = reader.index().problems();
  const ProblemSink collect = [&](const LogProblem& p) {
    analysis.problems.push_back(p);
    if (onProblem) onProblem(p);
  };
  const LogIndex& index = reader.index();
  const auto ballId = index.nameId(BallModel::kName);
  const auto poseId = index.nameId(RobotPose::kName);
  const BehaviorModel* boundModel = nullptr;
  std::optional<LoggedStateExtractor> extractor;
  std::optional<KickClassifier> classifier;
  KickEventBuilder events;
  const FrameRef* previous = nullptr;
  forEachBehaviorFrame(
      reader,
      [&](const FrameRef& frame, const BehaviorFrame& behavior) {
        if (behavior.model.get() != boundModel) {
          boundModel = behavior.model.get();
          extractor.emplace(*boundModel);
          classifier.emplace(rules, *boundModel);
          analysis.model = behavior.model;
        }
        // A skipped frame in between breaks "consecutive".
        if (previous != nullptr && &frame != previous + 1) events.interrupt();
        previous = &frame;
        std::optional<BallModel> ball;
        std::optional<RobotPose> pose;
        if (const EntryRef* e = ballId ? index.findEntry(frame, *ballId) : nullptr) {
          auto b = decodeBallModel(reader.payload(*e));
          if (b) {
            ball = *b;
          } else {
            collect(LogProblem{e->offset(), frame.number, reader.describe(*e, frame, b.error())});
          }
        }
        if (const EntryRef* e = poseId ? index.findEntry(frame, *poseId) : nullptr) {
          auto p = decodeRobotPose(reader.payload(*e));
          if (p) {
            pose = *p;
          } else {
            collect(LogProblem{e->offset(), frame.number, reader.describe(*e, frame, p.error())});
          }
        }
        LoggedState state =
            extractor->extract(behavior, ball ? &*ball : nullptr, pose ? &*pose : nullptr);
        events.add(state, classifier->classify(behavior));
        analysis.states.push_back(std::move(state));
      },
      collect);
  analysis.events = events.finish();
  return analysis;
}

std::vector<std::uint32_t> heardWhistles(const LogReader& reader) {
  std::vector<std::uint32_t> out;
  const LogIndex& index = reader.index();
  const auto whistleId = index.nameId(WhistlePercept::kName);
  if (!whistleId) return out;
  bool inWhistle = false;
  for (const FrameRef& frame : index.frames()) {
    bool heard = false;
    if (const EntryRef* e = index.findEntry(frame, *whistleId)) {
      auto w = decodeWhistlePercept(reader.payload(*e));
      heard = w && w->whistleDetected;
    }
    if (heard && !inWhistle)
      if (auto info = reader.decode<FrameInfo>(frame)) out.push_back(info->timeMs);
    inWhistle = heard;
  }
  return out;
}

}  // namespace kicklab::log
