#pragma once
// Decoding a video's audio to mono float PCM at a chosen sample rate.

#include <string>
#include <vector>

#include "kicklab/video/recording.h"
#include "kicklab/video/result.h"

namespace kicklab::video {

struct AudioTrack {
  int sampleRate = 0;  ///< Hz
  /// Video time (s from the first video frame, see frame_index.h) of samples[0]. Files without
  /// video count from the audio's own first sample (0).
  double startTime = 0.0;
  std::vector<float> samples;  ///< mono (channels averaged), nominally in [-1, 1]

  double durationSeconds() const {
    return sampleRate > 0 ? static_cast<double>(samples.size()) / sampleRate : 0.0;
  }
};

/// Decodes the best audio stream of `path`, downmixed to mono and resampled to `sampleRate` Hz.
/// Damaged packets are skipped (the samples after them keep their place only approximately: the
/// track is treated as continuous). Errors: missing/unreadable file, no audio stream, no decoder,
/// bad rate.
Result<AudioTrack> decodeAudioMono(const std::string& path, int sampleRate);

/// The audio of every chapter of `recording` as one track on its joined clock (recording.h):
/// each chapter's samples are placed at the chapter's start + its own audio start, so a sound
/// running over a cut stays continuous. Where a chapter's audio runs past the next chapter's
/// start the next chapter wins; a gap between them is filled with silence. Errors: as above,
/// naming the chapter's file.
Result<AudioTrack> decodeAudioMono(const Recording& recording, int sampleRate);

}  // namespace kicklab::video
