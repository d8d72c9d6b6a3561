#include "folder_reading.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>

#include "kicklab/base/content_hash.h"
#include "kicklab/base/parallel_for.h"
#include "kicklab/log/log_analysis.h"
#include "kicklab/media/media.h"

namespace kicklab::pipeline::detail {
namespace fs = std::filesystem;

namespace {

// The file's modification time in ns since the Unix epoch, from stat(2) (issue 14):
// fs::last_write_time counts from libstdc++'s file clock epoch, not the Unix one.
std::int64_t unixMtimeNs(const std::string& file, std::error_code& ec) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    ec.assign(errno, std::generic_category());
    return 0;
  }
  ec.clear();
  return static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec;
}

ReadLog readRobotLog(const fs::path& path, const log::KickRules& rules) {
  ReadLog out;
  auto reader = log::LogReader::open(
      path, [&](const log::LogProblem& p) { out.problems.push_back(p.message); });
  if (!reader) {
    out.error = reader.error();
    return out;
  }
  // Import stores the log's span and its events; the states in between are not kept.
  const log::LogAnalysis analysis = log::analyzeLog(
      *reader, rules, [&](const log::LogProblem& p) { out.problems.push_back(p.message); },
      log::KeepStates::kFirstAndLast);
  if (analysis.states.empty()) {
    out.error = path.string() + ": no readable behavior frame";
    return out;
  }
  db::RobotLog& record = out.record;
  record.path = fs::absolute(path).lexically_normal().string();
  // A log the reader read whole is hashed in memory: the file is read once (issue 28). A
  // larger one is read again through pread, so that only the pages analysis used stay mapped.
  if (reader->fileSize() <= log::LogReader::kInMemoryLimit) {
    record.contentHash = base::contentHash(reader->data());
  } else {
    auto hash = fileFingerprint(path);
    if (!hash) {
      out.error = hash.error();
      return out;
    }
    record.contentHash = *hash;
  }
  record.sizeBytes = static_cast<std::int64_t>(reader->fileSize());
  parseRobotFolder(path.parent_path().filename().string(), record.playerNumber, record.robotName);
  record.firstFrame = analysis.states.front().frame;
  record.lastFrame = analysis.states.back().frame;
  record.beginMs = analysis.states.front().timeMs;
  record.endMs = analysis.states.back().timeMs;
  out.events = analysis.events;
  out.frames = analysis.stateCount;
  return out;
}

ReadVideo readVideo(const fs::path& file) {
  ReadVideo out;
  // importGames() began loading the module; this waits for it.
  const auto loaded = media::load();
  if (!loaded) {
    out.check = core::Error{loaded.error()};
    return out;
  }
  out.check = (*loaded)->checkVideo(file.string());
  if (!*out.check) return out;
  std::error_code ec;
  out.sizeBytes = static_cast<std::int64_t>(fs::file_size(file, ec));
  const auto mtime = unixMtimeNs(file.string(), ec);
  if (ec) {
    out.error = file.string() + ": " + ec.message();
    return out;
  }
  out.mtimeNs = mtime;
  auto hash = fileFingerprint(file);
  if (!hash)
    out.error = hash.error();
  else
    out.hash = *hash;
  return out;
}

ReadGcLog readGcLog(const fs::path& gc) {
  ReadGcLog out;
  if (std::error_code ec; !fs::is_regular_file(gc, ec)) {
    out.error = gc.string() + ": " +
                (fs::exists(fs::symlink_status(gc, ec)) && !fs::exists(gc, ec)
                     ? std::string("dangling symbolic link")
                     : std::string("not a regular file"));
    return out;
  }
  std::error_code ec;
  const auto size = fs::file_size(gc, ec);
  auto hash = fileFingerprint(gc);
  if (ec || !hash) {
    out.error = ec ? gc.string() + ": " + ec.message() : hash.error();
    return out;
  }
  out.sizeBytes = static_cast<std::int64_t>(size);
  out.hash = *hash;
  return out;
}

}  // namespace

FolderReader::FolderReader(const std::vector<DiscoveredGame>& games, const log::KickRules& rules,
                           const ImportOptions& options)
    : logs_(games.size()), videos_(games.size()), gcLogs_(games.size()), left_(games.size(), 0) {
  const auto sizeOf = [](const fs::path& p) {
    std::error_code ec;
    const auto n = fs::file_size(p, ec);
    return ec ? std::uint64_t{0} : static_cast<std::uint64_t>(n);
  };
  for (std::size_t g = 0; g < games.size(); ++g) {
    const std::size_t first = items_.size();
    logs_[g].resize(games[g].robotLogs.size());
    gcLogs_[g].resize(games[g].gcLogs.size());
    for (std::size_t i = 0; i < games[g].robotLogs.size(); ++i)
      items_.push_back({0, g, i, games[g].robotLogs[i], sizeOf(games[g].robotLogs[i])});
    for (std::size_t i = 0; i < games[g].videos.size(); ++i)
      items_.push_back({1, g, i, games[g].videos[i], sizeOf(games[g].videos[i])});
    for (std::size_t i = 0; i < games[g].gcLogs.size(); ++i)
      items_.push_back({2, g, i, games[g].gcLogs[i], sizeOf(games[g].gcLogs[i])});
    std::stable_sort(items_.begin() + static_cast<std::ptrdiff_t>(first), items_.end(),
                     [](const Item& a, const Item& b) {
                       return a.kind != b.kind ? a.kind < b.kind : a.bytes > b.bytes;
                     });
    left_[g] = items_.size() - first;
  }
  thread_ = std::thread([this, &rules, &options] { read(rules, options); });
}

FolderReader::~FolderReader() {
  stop_ = true;
  thread_.join();
}

void FolderReader::read(const log::KickRules& rules, const ImportOptions& options) {
  ImportProgress progress;
  progress.totalFiles = static_cast<int>(items_.size());
  for (const Item& i : items_) progress.totalBytes += i.bytes;
  base::parallelFor(items_.size(), options.threads, [&](std::size_t k) {
    if (stop_) return;
    const Item& item = items_[k];
    ReadVideo video;
    if (item.kind == 0) logs_[item.game][item.index] = readRobotLog(item.path, rules);
    if (item.kind == 1) video = readVideo(item.path);
    if (item.kind == 2) gcLogs_[item.game][item.index] = readGcLog(item.path);
    const std::lock_guard<std::mutex> lock(mutex_);
    if (item.kind == 1) videos_[item.game].emplace(item.path.string(), std::move(video));
    if (options.progress) {
      ++progress.files;
      progress.bytes += item.bytes;
      options.progress(progress);
    }
    if (--left_[item.game] == 0) readGame_.notify_all();
  });
}

void FolderReader::waitFor(std::size_t g) {
  std::unique_lock<std::mutex> lock(mutex_);
  readGame_.wait(lock, [&] { return left_[g] == 0; });
}

const ReadVideo& FolderReader::video(std::size_t g, const std::string& path) const {
  return videos_[g].at(path);
}

}  // namespace kicklab::pipeline::detail
