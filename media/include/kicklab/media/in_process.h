#pragma once
// The Media of media.h over this program's own kicklab_video and kicklab_render, for a program
// that links FFmpeg and Qt anyway (the app): media::provide(inProcessMedia()) before the first
// media::load() keeps one copy of the video library, and of libav's log state, in the process.
// The module kicklab-media.so is this same code behind its entry point.

#include "kicklab/media/media.h"

namespace kicklab::media {

/// The one in-process Media (lives as long as the program).
const Media& inProcessMedia();

}  // namespace kicklab::media
