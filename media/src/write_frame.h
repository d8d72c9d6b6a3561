#pragma once
// `replay frame`'s work inside the module: find the recording, read the frame, write the image.

#include "kicklab/media/media.h"

namespace kicklab::media {

FrameOutcome writeFrame(const FrameRequest& request);

}  // namespace kicklab::media
