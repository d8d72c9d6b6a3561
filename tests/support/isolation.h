#pragma once
// Every test binary runs in a world of its own: an empty HOME, XDG folders, TMPDIR and working
// directory, made fresh at start and removed at exit, so no test sees the settings, caches,
// recent files, X display or current folder of the machine or of an earlier run (issue 23).

#include <filesystem>

namespace kicklab::test {

/// Makes a new private folder (mkdtemp under the caller's TMPDIR, else /tmp) with home/,
/// config/, data/, cache/, runtime/ (mode 0700), tmp/ and work/; points HOME, XDG_CONFIG_HOME,
/// XDG_DATA_HOME, XDG_CACHE_HOME, XDG_RUNTIME_DIR and TMPDIR at them; unsets DISPLAY,
/// WAYLAND_DISPLAY, XAUTHORITY and SESSION_MANAGER (tests that want an X server start their
/// own); and changes the working directory to work/. The folder is removed at normal exit
/// unless KICKLAB_KEEP_TEST_DIRS is set. Call once, first thing in main, before any thread.
/// Returns the folder; exits 1 with a message when it cannot be made.
std::filesystem::path isolateTestProcess();

/// Removes the folder of isolateTestProcess now (for an exit that skips atexit: the watchdog's);
/// nothing when there is none or KICKLAB_KEEP_TEST_DIRS is set.
void removeIsolatedFolder();

}  // namespace kicklab::test
