#pragma once
// Log ↔ video synchronisation (DESIGN.md §7): t_video = (1 + drift) · t_log + offset, found from
// anchors — pairs of a moment in the robot log and the same moment in the video.
// Times in seconds: log time since the robot started, video time since the first frame.

#include <string>
#include <vector>

#include "kicklab/core/result.h"

namespace kicklab::pipeline {

/// One moment in a robot log, as import finds it.
struct LogMoment {
  double time = 0.0;  ///< s, robot clock
  std::string kind;   ///< "whistle", "state:ready", "state:set", "state:playing", ...
};

/// One moment in the video timeline: a whistle heard in its audio, or a GameController event
/// already mapped onto the video clock.
struct VideoMoment {
  double time = 0.0;  ///< s, video clock
  std::string kind;   ///< "whistle", "gc:ready", "gc:playing", "gc:goal", "video-start"
  double strength = 1.0;
};

struct SyncAnchor {
  double logTime = 0.0;
  double videoTime = 0.0;
  std::string kind;       ///< e.g. "whistle", "gc:ready~state:ready", "manual"
  double weight = 1.0;    ///< stronger anchors weigh more in the fit
  double residual = 0.0;  ///< s, videoTime − model(logTime) after the fit
  bool used = true;       ///< false when rejected as an outlier
};

struct SyncResult {
  double offset = 0.0;  ///< s
  double drift = 0.0;   ///< dimensionless (1e-6 = 1 ppm)
  std::string method;   ///< "auto", "manual", "video-start"
  double rms = 0.0;     ///< s, weighted RMS residual of the used anchors
  /// s, how far the mapping may be off (1 sigma, or half the feasible range): whistle pairs
  /// from their residuals; GameController states from the packet interval and the
  /// GameController's own placement on the video.
  double uncertainty = 0.0;
  std::string basis;  ///< one line: what the fit rests on ("4 whistles", "9 game-state changes")
  std::vector<SyncAnchor> anchors;

  double toVideo(double logTime) const { return (1.0 + drift) * logTime + offset; }
  double toLog(double videoTime) const { return (videoTime - offset) / (1.0 + drift); }
};

/// Robust weighted fit of `anchors`: one anchor fixes the offset (drift 0), two or more with
/// enough time between them fix both. Anchors farther than `rejectSeconds` (and 4 × the median
/// residual) from the model are marked unused and refitted without. Error when nothing is left.
core::Result<SyncResult> fitSync(std::vector<SyncAnchor> anchors, double rejectSeconds = 0.15);

/// Automatic anchors for one robot log: whistles heard by the robot are paired with whistles in
/// the video, game-state changes with GameController events (on the video clock) of the same
/// state. The pairing uses the offset that most pairs agree on (voting within `tolerance` s for
/// whistles, `packetInterval` + 0.6 s for states). `whistleLatency` (s) is subtracted from
/// robot whistle detections. Video start is the weakest anchor: it pairs the robot's first
/// READY with video time 0 when nothing else matches. When whistles pair, they alone are
/// fitted and the other anchors are returned unused with their residuals.
///
/// Without whistles (2015 logs) the game-state changes make the fit. A robot learns a state
/// from the first GameController packet after the entry, so each change comes 0 to
/// `packetInterval` s after its GameController moment: the offset is the middle of the range
/// every change allows (fitPacketDelayed).
core::Result<SyncResult> autoSync(const std::vector<LogMoment>& log,
                                  const std::vector<VideoMoment>& video,
                                  double whistleLatency = 0.05, double tolerance = 0.4,
                                  double packetInterval = 0.5);

/// Fit for anchors whose log moment comes 0..`packetInterval` s (video clock) after the anchor's
/// videoTime: drift 0 (a robot clock's tens of ppm stay inside the interval over a half), offset
/// in the middle of the range all used anchors allow; uncertainty = half that range, with the
/// effect of a 40 ppm drift over the anchors' span added. Anchors more than 0.15 s outside the
/// range are rejected. The anchors' videoTime is returned moved by packetInterval/2 (the
/// expected arrival).
core::Result<SyncResult> fitPacketDelayed(std::vector<SyncAnchor> anchors, double packetInterval);

}  // namespace kicklab::pipeline
