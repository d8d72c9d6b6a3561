#include "kicklab/log/log_analysis.h"

namespace kicklab::log {

std::size_t forEachBehaviorFrame(const LogReader& reader, const BehaviorVisitor& visit,
                                 const ProblemSink& onProblem) {
  const LogIndex& index = reader.index();
  const auto completeId = index.nameId(kBehaviorStateCompleteName);
  const auto sparseId = index.nameId(kBehaviorStateSparseName);
  const auto frameInfoId = index.nameId(FrameInfo::kName);
  if (!sparseId) return 0;
  // The same cause frame after frame (a damaged Complete leaves every Sparse without a model)
  // is reported once, then summarised when it stops.
  struct Repeat {
    std::string cause;
    std::uint32_t first = 0, last = 0;
    std::size_t count = 0;
    std::uint64_t offset = 0;
  } repeat;
  const auto flushRepeat = [&] {
    if (repeat.count > 1 && onProblem)
      onProblem(LogProblem{repeat.offset, repeat.last,
                           reader.file() + ": frames " + std::to_string(repeat.first) + " to " +
                               std::to_string(repeat.last) + ": " +
                               std::to_string(repeat.count - 1) +
                               " more frames skipped for the same reason (" + repeat.cause + ")"});
    repeat = Repeat{};
  };
  const auto report = [&](const EntryRef& e, const FrameRef& f, const std::string& cause) {
    if (cause == repeat.cause) {
      ++repeat.count;
      repeat.last = f.number;
      return;
    }
    flushRepeat();
    repeat = Repeat{cause, f.number, f.number, 1, e.offset()};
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
    flushRepeat();
    visit(frame, behavior);
    ++visited;
  }
  flushRepeat();
  return visited;
}

LogAnalysis analyzeLog(const LogReader& reader, const KickRules& rules,
                       const ProblemSink& onProblem, KeepStates keep) {
  LogAnalysis analysis;
  analysis.problems = reader.index().problems();
  const ProblemSink collect = [&](const LogProblem& p) {
    analysis.problems.push_back(p);
    if (onProblem) onProblem(p);
  };
  const LogIndex& index = reader.index();
  if (keep == KeepStates::kEvery)
    analysis.states.reserve(index.frames().size());  // one state per frame at most
  const auto ballId = index.nameId(BallModel::kName);
  const auto poseId = index.nameId(RobotPose::kName);
  const BehaviorModel* boundModel = nullptr;
  std::optional<LoggedStateExtractor> extractor;
  std::optional<KickClassifier> classifier;
  KickEventBuilder events;
  const FrameRef* previous = nullptr;
  // A state is built in full only where it is kept or begins an event (issue 28: most frames
  // only extend or end one). The last frame is kept aside until the next one, so that its state
  // can be built once it is known to be the last.
  struct Pending {
    bool waiting = false;
    BehaviorFrame behavior;
    std::optional<BallModel> ball;
    std::optional<RobotPose> pose;
  } pending;
  const auto keepState = [&](LoggedState state) {
    if (keep == KeepStates::kEvery || analysis.states.size() < 2)
      analysis.states.push_back(std::move(state));
    else
      analysis.states.back() = std::move(state);
  };
  forEachBehaviorFrame(
      reader,
      [&](const FrameRef& frame, BehaviorFrame& behavior) {
        if (behavior.model.get() != boundModel) {
          boundModel = behavior.model.get();
          extractor.emplace(*boundModel);
          classifier.emplace(rules, *boundModel);
          analysis.model = behavior.model;
          if (const auto missing = extractor->missingSymbols(); !missing.empty()) {
            std::string list;
            for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
            const auto entries = index.entries(frame);
            const EntryRef& at = entries.front();
            collect(LogProblem{at.offset(), frame.number,
                               reader.describe(at, frame,
                                               "the behavior has no symbol " + list +
                                                   "; what depends on it is unknown")});
          }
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
        const auto action = classifier->classify(behavior);
        ++analysis.stateCount;
        if (keep == KeepStates::kEvery || analysis.states.empty() || events.startsEvent(action)) {
          LoggedState state =
              extractor->extract(behavior, ball ? &*ball : nullptr, pose ? &*pose : nullptr);
          events.add(state, action);
          keepState(std::move(state));
          pending.waiting = false;
          return;
        }
        events.add(frame.number, behavior.timeMs, action);
        std::swap(pending.behavior, behavior);
        pending.ball = std::move(ball);
        pending.pose = std::move(pose);
        pending.waiting = true;
      },
      collect);
  // The extractor is bound to the model of the last frame visited: the pending one.
  if (pending.waiting)
    keepState(extractor->extract(pending.behavior, pending.ball ? &*pending.ball : nullptr,
                                 pending.pose ? &*pending.pose : nullptr));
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
