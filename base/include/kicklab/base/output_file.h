#pragma once
// One way of writing an output file (issue 26): the whole text or nothing. A regular file (or a
// new one) is written to a temporary file beside it, every write, the sync and the close
// checked, then renamed over it, so that a full disk or a kill leaves the old file (or none),
// never a partial one (a kill between the two can leave the temporary file, named
// ".<name>.kicklab-XXXXXX", beside it). A device or a named pipe that exists (/dev/stdout,
// /dev/full, a FIFO a reader waits on) is written in place, every write checked. A folder is
// refused.

#include <filesystem>
#include <string_view>

#include "kicklab/base/result.h"

namespace kicklab::base {

/// Errors, one line: "<path>: cannot write (<reason>)" and nothing left behind but what was
/// there before.
Status writeOutputFile(const std::filesystem::path& path, std::string_view text);

}  // namespace kicklab::base
