#pragma once
// The one symbol kicklab-media.so exports: `const Media* kicklab_media_module()` (extern "C"),
// returning the module's Media for the process's lifetime.

namespace kicklab::media {

inline constexpr const char* kModuleEntry = "kicklab_media_module";

}  // namespace kicklab::media
