#include "kicklab/video/libav_log.h"

#include <algorithm>
#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <vector>

extern "C" {
#include <libavutil/log.h>
}

namespace kicklab::video {

struct LibavCapture::State {
  std::mutex mutex;
  std::int64_t count = 0;
  std::string first;
};

namespace {

constexpr size_t kMaxText = 160;  // of the first message, in the summary

std::atomic<int> gLevel{AV_LOG_ERROR};

// Every live capture in the order begun, for messages from threads without one of their own.
std::mutex gRegistryMutex;
std::vector<std::weak_ptr<LibavCapture::State>>& registry() {
  static std::vector<std::weak_ptr<LibavCapture::State>> captures;
  return captures;
}

// The innermost capture of this thread, and this thread's unfinished line (libav may log one
// line in several calls).
thread_local LibavCapture* tCurrent = nullptr;
thread_local std::shared_ptr<LibavCapture::State> tCurrentState;
thread_local std::string tPartial;

void deliver(const std::shared_ptr<LibavCapture::State>& to, std::string text) {
  std::lock_guard lock(to->mutex);
  if (to->count++ == 0) to->first = std::move(text);
}

std::string clean(std::string text) {
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r' || c == '\t'; }, ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  const auto start = text.find_first_not_of(' ');
  text = start == std::string::npos ? std::string() : text.substr(start);
  if (text.size() > kMaxText) text = text.substr(0, kMaxText) + "...";
  return text;
}

void callback(void* /*avcl*/, int level, const char* fmt, va_list vl) {
  if (level > gLevel.load(std::memory_order_relaxed)) return;
  char buf[512];
  std::vsnprintf(buf, sizeof buf, fmt, vl);
  tPartial += buf;
  if (tPartial.empty() || tPartial.back() != '\n') {
    if (tPartial.size() < 4 * kMaxText) return;  // a line in pieces: wait for its end
  }
  std::string text = clean(std::move(tPartial));
  tPartial.clear();
  if (text.empty()) return;
  std::shared_ptr<LibavCapture::State> to = tCurrentState;
  if (!to) {
    std::lock_guard lock(gRegistryMutex);
    auto& all = registry();
    for (auto it = all.rbegin(); it != all.rend() && !to; ++it) to = it->lock();
  }
  if (to) deliver(to, std::move(text));
}

void installCallback() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_callback(callback); });
}

}  // namespace

void setLibavLog(LibavLog level) {
  installCallback();
  switch (level) {
    case LibavLog::kQuiet:
      gLevel = AV_LOG_QUIET;
      break;
    case LibavLog::kErrors:
      gLevel = AV_LOG_ERROR;
      break;
    case LibavLog::kWarnings:
      gLevel = AV_LOG_WARNING;
      break;
    case LibavLog::kInfo:
      gLevel = AV_LOG_INFO;
      break;
  }
}

LibavCapture::LibavCapture() : state_(std::make_shared<State>()), outer_(tCurrent) {
  installCallback();
  {
    std::lock_guard lock(gRegistryMutex);
    auto& all = registry();
    all.erase(std::remove_if(all.begin(), all.end(), [](const auto& w) { return w.expired(); }),
              all.end());
    all.push_back(state_);
  }
  tCurrent = this;
  tCurrentState = state_;
}

LibavCapture::~LibavCapture() {
  // Captures on one thread end in reverse order of their beginning (they are scopes).
  tCurrent = outer_;
  tCurrentState = outer_ != nullptr ? outer_->state_ : nullptr;
  std::lock_guard lock(gRegistryMutex);
  auto& all = registry();
  all.erase(std::remove_if(all.begin(), all.end(),
                           [this](const auto& w) { return w.expired() || w.lock() == state_; }),
            all.end());
}

std::int64_t LibavCapture::count() const {
  std::lock_guard lock(state_->mutex);
  return state_->count;
}

std::string LibavCapture::summary() const {
  std::lock_guard lock(state_->mutex);
  if (state_->count == 0) return {};
  if (state_->count == 1) return "libav: '" + state_->first + "'";
  return "libav: " + std::to_string(state_->count) + " messages, first: '" + state_->first + "'";
}

void LibavCapture::clear() {
  std::lock_guard lock(state_->mutex);
  state_->count = 0;
  state_->first.clear();
}

}  // namespace kicklab::video
