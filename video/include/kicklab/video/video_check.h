#pragma once
// Whether a file is a usable video, checked as an importer needs it: it opens as media, has a
// video stream with a decoder, every frame of it is known (so its frame count and duration are),
// and its first frame decodes. Every frame is known either from reading every packet, or, for an
// MP4/MOV file, from its complete sample table when that tells the same (video_check.cpp).

#include <cstdint>
#include <string>

#include "kicklab/video/chapters.h"
#include "kicklab/video/result.h"

namespace kicklab::video {

struct VideoCheck {
  std::int64_t frameCount = 0;   ///< frames, as the frame index (frame_index.h) counts them
  double durationSeconds = 0.0;  ///< frame 0 to the end of the last frame, s
  /// How the frames were counted: from the container's sample table (an MP4/MOV of H.264 or
  /// HEVC at a constant frame rate, its entries' bytes all in the file, spanning the announced
  /// duration), or by reading every packet.
  bool fromSampleTable = false;
  /// The video stream's (else the container's) duration as its header announces it, s; 0 when
  /// the header does not say.
  double announcedSeconds = 0.0;
  /// "" or one line for a file that is usable only in part, naming how much: a truncated file
  /// whose index ends more than max(0.1 s, 1 %) before the announced duration, e.g.
  /// "x.mp4: truncated video: 39 frames (1.56 s) usable of 4.00 s announced (libav: ...)".
  std::string warning;
  /// What chapter grouping compares (chapters.h, groupChapters), from the same probe.
  ChapterCandidate candidate;
};

/// Checks `path` (reads every packet of its video stream once, or for an MP4/MOV file whose
/// sample table is complete only the first ones; decodes the first frame).
/// Errors, one line naming the file and the cause, with what libav logged summarised: missing,
/// not a regular file, empty, not media, no video stream, no decoder, no packet, first frame
/// does not decode. Nothing libav logs meanwhile reaches stderr (libav_log.h).
Result<VideoCheck> checkVideo(const std::string& path);

}  // namespace kicklab::video
