#include "kicklab/video/chapters.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "kicklab/video/video_info.h"

namespace kicklab::video {

namespace {

bool digits(const std::string& s, size_t from, size_t count) {
  if (from + count > s.size()) return false;
  return std::all_of(s.begin() + static_cast<std::ptrdiff_t>(from),
                     s.begin() + static_cast<std::ptrdiff_t>(from + count),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

// Rule 2: b starts where a ends (creation_time has whole seconds: up to 1 s either way).
bool continues(const ChapterCandidate& a, const ChapterCandidate& b) {
  if (!a.creationTime || !b.creationTime || a.durationSeconds <= 0.0) return false;
  if (a.codec != b.codec || a.width != b.width || a.height != b.height) return false;
  if (std::abs(a.frameRate - b.frameRate) > 1e-3 * std::max(a.frameRate, 1.0)) return false;
  const double frame = a.frameRate > 0.0 ? 1.0 / a.frameRate : 0.0;
  const double gap = *b.creationTime - (*a.creationTime + a.durationSeconds);
  return std::abs(gap) <= 1.0 + frame;
}

// Both probed (a codec) and in the same picture format.
bool sameFormat(const ChapterCandidate& a, const ChapterCandidate& b) {
  if (a.codec.empty() || b.codec.empty()) return true;
  return a.codec == b.codec && a.width == b.width && a.height == b.height &&
         std::abs(a.frameRate - b.frameRate) <= 1e-3 * std::max(a.frameRate, 1.0);
}

std::string format(const ChapterCandidate& c) {
  char fps[32];
  std::snprintf(fps, sizeof fps, "%.5g", c.frameRate);
  return c.codec + " " + std::to_string(c.width) + "x" + std::to_string(c.height) + " at " + fps +
         " fps";
}

}  // namespace

std::optional<GoProName> goproName(const std::string& fileName) {
  std::string stem = std::filesystem::path(fileName).stem().string();
  if (stem.size() != 8) return std::nullopt;
  for (char& c : stem) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (stem.compare(0, 4, "GOPR") == 0 && digits(stem, 4, 4)) return GoProName{stem, 0};
  // GP + chapter + file number continues GOPR + file number.
  if (stem.compare(0, 2, "GP") == 0 && digits(stem, 2, 6)) {
    const int chapter = std::stoi(stem.substr(2, 2));
    if (chapter >= 1) return GoProName{"GOPR" + stem.substr(4), chapter};
  }
  if ((stem.compare(0, 2, "GH") == 0 || stem.compare(0, 2, "GX") == 0) && digits(stem, 2, 6)) {
    const int chapter = std::stoi(stem.substr(2, 2));
    if (chapter >= 1) return GoProName{stem.substr(0, 2) + stem.substr(4), chapter};
  }
  return std::nullopt;
}

std::vector<std::vector<std::string>> groupChapters(const std::vector<ChapterCandidate>& files,
                                                    std::vector<std::string>* notes) {
  // Each recording as the input positions of its chapters, in chapter order.
  std::vector<std::vector<size_t>> recordings;
  std::map<std::string, std::vector<std::pair<int, size_t>>> takes;
  std::vector<size_t> others;
  for (size_t i = 0; i < files.size(); ++i) {
    if (auto g = goproName(files[i].path))
      takes[g->take].push_back({g->chapter, i});
    else
      others.push_back(i);
  }
  const auto note = [&](const std::string& line) {
    if (notes != nullptr) notes->push_back(line);
  };
  for (auto& [take, chapters] : takes) {
    std::sort(chapters.begin(), chapters.end());
    std::vector<size_t> r;
    int last = -1;
    for (const auto& [chapter, i] : chapters) {
      const ChapterCandidate& file = files[i];
      // A file named like a chapter of the take joins it only when it is one: not the same
      // chapter again (under a second name), and in the take's format where both were probed.
      if (chapter == last) {
        note(file.path + ": GoPro chapter " + std::to_string(chapter) + " of take " + take +
             " again (as " + files[r.back()].path + "); kept as a video of its own");
        recordings.push_back({i});
        continue;
      }
      if (!r.empty() && !sameFormat(files[r.front()], file)) {
        note(file.path + ": named as GoPro chapter " + std::to_string(chapter) + " of take " +
             take + ", but " + format(file) + ", not " + format(files[r.front()]) + " as " +
             files[r.front()].path + "; kept as a video of its own");
        recordings.push_back({i});
        continue;
      }
      r.push_back(i);
      last = chapter;
    }
    recordings.push_back(std::move(r));
  }
  std::vector<size_t> timed, untimed;
  for (size_t i : others) (files[i].creationTime ? timed : untimed).push_back(i);
  std::stable_sort(timed.begin(), timed.end(), [&](size_t a, size_t b) {
    return *files[a].creationTime < *files[b].creationTime;
  });
  std::vector<std::vector<size_t>> chains;
  for (size_t i : timed) {
    auto it = std::find_if(chains.begin(), chains.end(), [&](const std::vector<size_t>& c) {
      return continues(files[c.back()], files[i]);
    });
    if (it != chains.end())
      it->push_back(i);
    else
      chains.push_back({i});
  }
  for (auto& c : chains) recordings.push_back(std::move(c));
  for (size_t i : untimed) recordings.push_back({i});
  std::sort(recordings.begin(), recordings.end(),
            [](const std::vector<size_t>& a, const std::vector<size_t>& b) {
              return *std::min_element(a.begin(), a.end()) < *std::min_element(b.begin(), b.end());
            });
  std::vector<std::vector<std::string>> out;
  for (const auto& r : recordings) {
    std::vector<std::string> paths;
    for (size_t i : r) paths.push_back(files[i].path);
    out.push_back(std::move(paths));
  }
  return out;
}

ChapterCandidate chapterCandidate(const VideoInfo& info) {
  ChapterCandidate c;
  c.path = info.path;
  c.creationTime = info.creationTime;
  c.durationSeconds = info.durationSeconds;
  c.width = info.width;
  c.height = info.height;
  c.frameRate = info.frameRate;
  if (info.videoStream >= 0) c.codec = info.streams[static_cast<size_t>(info.videoStream)].codec;
  return c;
}

std::vector<std::vector<std::string>> findRecordings(const std::vector<std::string>& paths,
                                                     std::vector<std::string>* notes) {
  std::vector<ChapterCandidate> files;
  for (const std::string& p : paths) {
    ChapterCandidate c;
    c.path = p;
    if (auto info = probeVideo(p)) c = chapterCandidate(*info);
    files.push_back(std::move(c));
  }
  return groupChapters(files, notes);
}

}  // namespace kicklab::video
