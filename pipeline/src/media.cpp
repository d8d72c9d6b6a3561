#include "kicklab/pipeline/media.h"

#include <sys/stat.h>

#include <set>
#include <utility>

#include "kicklab/db/records.h"
#include "kicklab/pipeline/import.h"

namespace kicklab::pipeline {
namespace fs = std::filesystem;

MediaRef mediaRef(const db::VideoChapter& chapter) {
  return {chapter.path, chapter.sizeBytes, chapter.hash};
}
MediaRef mediaRef(const db::RobotLog& log) {
  return {log.path, log.sizeBytes, log.contentHash};
}
MediaRef mediaRef(const db::GameFile& file) {
  return {file.path, file.sizeBytes, file.contentHash};
}

core::Result<MediaLocator> MediaLocator::open(const fs::path& dir) {
  std::error_code ec;
  const auto status = fs::status(dir, ec);
  if (!fs::exists(status)) return core::Error{"--media " + dir.string() + ": no such folder"};
  if (!fs::is_directory(status)) return core::Error{"--media " + dir.string() + ": not a folder"};
  MediaLocator locator;
  locator.dir_ = dir;
  return locator;
}

core::Result<bool> MediaLocator::holds(const fs::path& file, const std::string& hash) {
  const auto key = std::make_pair(file, hash);
  if (auto it = verdicts_.find(key); it != verdicts_.end()) return it->second;
  auto same = base::sameContent(file, hash);
  if (!same) return core::Error{same.error()};
  verdicts_.emplace(key, *same);
  return *same;
}

void MediaLocator::listFolder() {
  listed_ = true;
  // Folders by device and inode: a symlinked folder is followed once, a link loop ends.
  std::set<std::pair<dev_t, ino_t>> seen;
  std::vector<fs::path> pending{dir_};
  while (!pending.empty()) {
    const fs::path folder = std::move(pending.back());
    pending.pop_back();
    struct stat st {};
    if (::stat(folder.c_str(), &st) != 0 || !seen.emplace(st.st_dev, st.st_ino).second) continue;
    std::error_code ec;
    for (fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::directory_iterator(); it.increment(ec)) {
      std::error_code kind;
      const auto status = it->status(kind);  // follows symlinks
      if (kind) continue;
      if (fs::is_directory(status)) {
        pending.push_back(it->path());
      } else if (fs::is_regular_file(status)) {
        const auto size = it->file_size(kind);
        if (!kind) bySize_.emplace(static_cast<std::int64_t>(size), it->path());
      }
    }
  }
}

core::Result<std::string> MediaLocator::locate(const MediaRef& ref) {
  const fs::path stored(ref.path);
  std::string storedProblem = "not at " + ref.path;
  {
    std::error_code ec;
    const bool isFile = fs::is_regular_file(stored, ec);
    const auto size = isFile ? fs::file_size(stored, ec) : 0;
    if (isFile && !ec) {
      if (ref.sizeBytes > 0 && static_cast<std::int64_t>(size) != ref.sizeBytes) {
        storedProblem = ref.path + " has " + std::to_string(size) + " bytes";
      } else if (ref.hash.empty()) {
        return ref.path;
      } else if (auto same = holds(stored, ref.hash); same && *same) {
        return ref.path;
      } else {
        storedProblem = ref.path + (same ? " has other content" : ": " + same.error());
      }
    }
  }
  const std::string name = stored.filename().string();
  const std::string what =
      name + " (" +
      (ref.sizeBytes > 0 ? std::to_string(ref.sizeBytes) + " bytes" : std::string("size unknown")) +
      (ref.hash.empty() ? "" : ", hash " + ref.hash) + ")";
  if (dir_.empty())
    return core::Error{what + ": " + storedProblem +
                       ", and no media folder given; copy the game folder to this machine and "
                       "give --media DIR"};
  if (ref.sizeBytes <= 0)
    return core::Error{what + ": " + storedProblem +
                       "; stored before schema v7 without its size, so it is not looked for "
                       "under " +
                       dir_.string() + "; re-import it from its new place"};
  if (!listed_) listFolder();
  const auto [begin, end] = bySize_.equal_range(ref.sizeBytes);
  // Same-named candidates first: in a copied game folder that is the one, hashed alone.
  std::vector<fs::path> candidates;
  for (auto it = begin; it != end; ++it)
    if (it->second.filename() == name) candidates.push_back(it->second);
  for (auto it = begin; it != end; ++it)
    if (it->second.filename() != name) candidates.push_back(it->second);
  for (const fs::path& candidate : candidates) {
    if (ref.hash.empty()) {
      if (candidate.filename() == name) return candidate.string();
      continue;
    }
    if (auto same = holds(candidate, ref.hash); same && *same) return candidate.string();
  }
  const std::string looked =
      candidates.empty()
          ? "no file of that size"
          : std::to_string(candidates.size()) + " file(s) of that size but " +
                (ref.hash.empty() ? std::string("another name") : std::string("other content"));
  return core::Error{what + ": " + storedProblem + ", and not found under " + dir_.string() + " (" +
                     looked + "); copy the game folder there or give --media"};
}

}  // namespace kicklab::pipeline
