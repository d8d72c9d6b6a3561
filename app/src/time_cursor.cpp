#include "time_cursor.h"

#include <algorithm>

namespace kicklab::app {

void TimeCursor::setTime(double seconds) {
  seconds = std::max(0.0, seconds);
  if (seconds == time_) return;
  time_ = seconds;
  emit timeChanged(time_);
}

}  // namespace kicklab::app
