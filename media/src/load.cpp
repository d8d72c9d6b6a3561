#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>

#include "kicklab/base/beside_executable.h"
#include "kicklab/media/media.h"
#include "kicklab/render/offscreen_gui.h"
#include "module_entry.h"

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer asks the executable, not the module, for its suppressions: every program that
// can load the module gets them here (render/offscreen_gui.h says which and why). Weak and
// exported, as render's own hook for the programs that link Qt directly.
extern "C" __attribute__((weak, visibility("default"))) const char* __lsan_default_suppressions() {
  return kicklab::render::kQtLeakSuppressions;
}
#endif

namespace kicklab::media {
namespace fs = std::filesystem;

namespace {

constexpr const char* kModuleFile = "kicklab-media.so";

// Where the module is: $KICKLAB_MEDIA_MODULE, else lib/kicklab/ beside the executable
// (base::besideExecutable, as the data folder is found).
fs::path modulePath() {
  if (const char* env = std::getenv("KICKLAB_MEDIA_MODULE"); env != nullptr && *env != '\0')
    return env;
  return base::besideExecutable(fs::path("lib") / "kicklab" / kModuleFile, [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  });
}

base::Result<const Media*> open() {
  const fs::path path = modulePath();
  const std::string where = "the video and chart module " + path.string();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    return base::Error{"cannot load " + where + " (" + (why != nullptr ? why : "unknown") +
                       "); set KICKLAB_MEDIA_MODULE to the file"};
  }
  using Entry = const Media* (*)();
  auto* entry = reinterpret_cast<Entry>(dlsym(handle, kModuleEntry));
  if (entry == nullptr)
    return base::Error{"cannot load " + where + ": it is not KickLab's (no " +
                       std::string(kModuleEntry) + ")"};
  const Media* media = entry();
  if (media == nullptr || media->interfaceVersion() != kInterfaceVersion)
    return base::Error{"cannot load " + where + ": interface version " +
                       std::to_string(media != nullptr ? media->interfaceVersion() : 0) +
                       ", this program needs " + std::to_string(kInterfaceVersion) +
                       " (a module of another build)"};
  return media;
}

std::atomic<const Media*> provided{nullptr};

}  // namespace

void provide(const Media& media) {
  provided = &media;
}

base::Result<const Media*> load() {
  if (const Media* media = provided.load()) return media;
  static std::once_flag once;
  static std::optional<base::Result<const Media*>> result;
  std::call_once(once, [] { result.emplace(open()); });
  return *result;
}

base::Status loadInBackground() {
  std::error_code ec;
  if (provided.load() == nullptr && !fs::is_regular_file(modulePath(), ec)) {
    auto loaded = load();  // fails at once: nothing to map
    if (!loaded) return base::Error{loaded.error()};
    return base::Ok{};
  }
  // A static future: its destructor waits for the thread at exit.
  static std::future<void> pending = std::async(std::launch::async, [] { (void)load(); });
  return base::Ok{};
}

}  // namespace kicklab::media
