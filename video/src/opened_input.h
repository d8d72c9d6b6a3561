#pragma once
// Internal: what probeVideo() and buildFrameIndex() read, from an input opened once (openInput),
// so that checkVideo() opens a file once for both.

#include <string>

#include "av_handles.h"
#include "kicklab/video/frame_index.h"
#include "kicklab/video/video_info.h"

namespace kicklab::video::detail {

/// probeVideo() of the opened `fmt` (nothing read beyond what opening read).
Result<VideoInfo> describeInput(AVFormatContext* fmt, const std::string& path);

/// buildFrameIndex() of the opened `fmt`: reads every packet of its video stream from where the
/// input stands (just opened: the start), and leaves the other streams discarded. With
/// `maxPackets` >= 0, stops after that many video packets (the index of the first frames only).
Result<FrameIndex> indexInput(AVFormatContext* fmt, const std::string& path,
                              std::int64_t maxPackets = -1);

}  // namespace kicklab::video::detail
