#pragma once
// Writing one RGB frame as an image file: binary PPM (P6) or PNG (libavcodec's PNG encoder).

#include <string>

#include "kicklab/video/result.h"
#include "kicklab/video/video_frame.h"

namespace kicklab::video {

/// Writes `frame` to `path`; the format follows the extension (.ppm or .png, any case).
/// Errors: unknown extension, empty frame, file not writable, encoder failure.
Status writeImage(const VideoFrame& frame, const std::string& path);

}  // namespace kicklab::video
