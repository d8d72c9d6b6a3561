#pragma once
// What a file holds, as a hash (issue 26): imports store it so that a later command, here or on
// another machine, takes a file for the stored one only when every byte is the same.

#include <filesystem>
#include <string>
#include <string_view>

#include "kicklab/base/result.h"

namespace kicklab::base {

/// XXH3-128 of every byte of the regular file `path`, as 32 lower-case hex digits (schema v7
/// rows written since issue 26). Reads the file once, sequentially (about the speed of `cat`).
/// Errors: "<path>: cannot open file (<reason>)", "<path>: not a regular file",
/// "<path>: read failed (<reason>)".
Result<std::string> contentHash(const std::filesystem::path& path);

/// The same hash of bytes already in memory (e.g. a mapped file): contentHash(path) of a file
/// holding exactly `bytes`.
std::string contentHash(std::string_view bytes);

/// The fingerprint rows stored before issue 26 hold (16 hex digits): FNV-1a of the size, the
/// first MiB and the last MiB. Only for recognising a file against such a row: a same-size edit
/// between those MiBs escapes it.
Result<std::string> sampledFingerprint(const std::filesystem::path& path);

/// Whether `path` holds what `stored` says: a 32-digit contentHash, or (rows from before
/// issue 26) a 16-digit sampledFingerprint. Errors: as those functions'.
Result<bool> sameContent(const std::filesystem::path& path, const std::string& stored);

}  // namespace kicklab::base
