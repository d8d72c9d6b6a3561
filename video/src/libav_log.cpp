#include "kicklab/video/libav_log.h"

extern "C" {
#include <libavutil/log.h>
}

namespace kicklab::video {

void setLibavLog(LibavLog level) {
  switch (level) {
    case LibavLog::kQuiet:
      av_log_set_level(AV_LOG_QUIET);
      break;
    case LibavLog::kErrors:
      av_log_set_level(AV_LOG_ERROR);
      break;
    case LibavLog::kWarnings:
      av_log_set_level(AV_LOG_WARNING);
      break;
    case LibavLog::kInfo:
      av_log_set_level(AV_LOG_INFO);
      break;
  }
}

}  // namespace kicklab::video
