#pragma once
// Internal: one demuxer + decoder + scaler over one file, delivering exact frames by number.
// Not thread-safe; FrameReader owns one for the caller's thread and one for prefetching.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "av_handles.h"
#include "kicklab/video/frame_index.h"
#include "kicklab/video/video_frame.h"

namespace kicklab::video::detail {

struct DecodeStats {
  std::int64_t packetsSent = 0, badPackets = 0, framesConverted = 0, seeks = 0;
};

class FrameDecoder {
 public:
  /// `index` must outlive the decoder. threads: decoder threads (0 = libav chooses).
  static std::string open(const std::string& path, const FrameIndex& index, int threads,
                          std::unique_ptr<FrameDecoder>& out);
  /// open() of an input opened before (openInput), wherever it stands: the first decode seeks.
  static std::string adopt(InputContextPtr fmt, const std::string& path, const FrameIndex& index,
                           int threads, std::unique_ptr<FrameDecoder>& out);

  /// Decodes until frame `last` has come out, converting to RGB (outW x outH, 0 = native) and
  /// passing to `sink` every frame n in [first, last] with want(n). Continues from the current
  /// decoder state when that is cheaper than a seek. Non-reference frames before `first` are not
  /// decoded, frames before `first` are not converted. Returns "" or an error (frame `last`
  /// could not be produced).
  std::string decode(std::int64_t first, std::int64_t last, int outW, int outH,
                     const std::function<bool(std::int64_t)>& want,
                     const std::function<void(VideoFrame)>& sink);

  const DecodeStats& stats() const { return stats_; }
  void setSkipNonReference(bool skip) { skipNonReference_ = skip; }
  /// Gives a frame's pixels back for reuse once nobody else holds them (saves a large
  /// allocation and its page faults per frame).
  void recycle(std::shared_ptr<const std::vector<std::uint8_t>>&& pixels);

 private:
  FrameDecoder(const std::string& path, const FrameIndex& index) : path_(path), index_(index) {}
  std::int64_t numberOf(std::int64_t pts) const;
  /// Positions the demuxer on or before `keyframe` and resets the decoder; "" or an error.
  std::string seekTo(std::int64_t keyframe);
  VideoFrame convert(const AVFrame* frame, std::int64_t n, int outW, int outH);

  std::string path_;
  const FrameIndex& index_;
  InputContextPtr fmt_;
  CodecContextPtr codec_;
  PacketPtr packet_;
  FramePtr frame_;
  SwsPtr sws_;
  std::vector<std::shared_ptr<std::vector<std::uint8_t>>> pool_;
  int swsColorspace_ = -1, swsRange_ = -1;
  std::int64_t lastOut_ = -1;  // number of the last frame the decoder returned since the seek
  bool demuxEof_ = false, drained_ = true, skipNonReference_ = true;
  bool pending_ = false;  // packet_ holds the first packet after a seek, not yet sent
  DecodeStats stats_;
};

}  // namespace kicklab::video::detail
