// kicklab-media.so's entry point (module_entry.h): the in-process Media of this module's own copy
// of kicklab_video and kicklab_render. Every other symbol of KickLab's in the module is hidden.

#include "kicklab/media/in_process.h"
#include "kicklab/video/libav_log.h"
#include "module_entry.h"

extern "C" __attribute__((visibility("default"))) const kicklab::media::Media*
kicklab_media_module() {
  static const kicklab::media::Media* const media = [] {
    // libav reports through our own error values; its own chatter stays off the terminal.
    kicklab::video::setLibavLog(kicklab::video::LibavLog::kErrors);
    return &kicklab::media::inProcessMedia();
  }();
  return media;
}
