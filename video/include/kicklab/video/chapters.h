#pragma once
// Which video files are chapters of one recording (recording.h), and in which order.
//
// Rules, first match wins:
// 1. GoPro names (GoPro's published file naming; the extension is not looked at, case ignored):
//    HERO6 and later write "GH" (H.264) or "GX" (HEVC) + 2-digit chapter + 4-digit file number:
//    GH010042.MP4, GH020042.MP4, ... are chapters 1, 2, ... of take 0042. HD HERO2 to HERO5
//    write the first chapter as "GOPR" + file number and the following ones as "GP" + 2-digit
//    chapter + file number: GOPR0042.MP4, GP010042.MP4, GP020042.MP4.
// 2. Any other camera, by start time and duration: file B continues file A when both carry a
//    `creation_time` (container metadata, 1 s resolution), have the same codec, size and frame
//    rate, and B starts within 1 s (plus one frame) of A's start + A's duration. A take stopped
//    and restarted within a second would look the same; rename such files to keep them apart.
// 3. Everything else is a recording of its own.

#include <optional>
#include <string>
#include <vector>

namespace kicklab::video {

/// A GoPro chapter name taken apart: `take` identifies the recording (prefix + file number,
/// e.g. "GH0042", "GOPR0042"), `chapter` orders its files (GOPR… is 0, GP01… is 1; GH01… is 1).
struct GoProName {
  std::string take;
  int chapter = 0;
};

/// The GoPro chapter name of a file name or path (only the stem counts); nullopt when it is none.
std::optional<GoProName> goproName(const std::string& fileName);

/// What rule 2 compares, from probeVideo() (video_info.h).
struct ChapterCandidate {
  std::string path;
  std::optional<double> creationTime;  ///< s since the Unix epoch, as the file's tag says
  double durationSeconds = 0.0;
  std::string codec;
  int width = 0, height = 0;
  double frameRate = 0.0;
};

struct VideoInfo;
/// The ChapterCandidate of a probed file.
ChapterCandidate chapterCandidate(const VideoInfo& info);

/// Groups files into recordings by the rules above; each recording lists its chapters in order.
/// Recordings come in the order of their first file in `files`; no file is dropped. A file with
/// a GoPro name joins its take only when it is another chapter of it: the same chapter number
/// a second time (one chapter under two names), or another codec, size or frame rate than the
/// take's first chapter (where both were probed), makes it a recording of its own, with one
/// line in `notes` (if given) saying why.
std::vector<std::vector<std::string>> groupChapters(const std::vector<ChapterCandidate>& files,
                                                    std::vector<std::string>* notes = nullptr);

/// Probes every file (probeVideo; an unreadable one stays on its own unless a GoPro name joins
/// it) and groups them with groupChapters().
std::vector<std::vector<std::string>> findRecordings(const std::vector<std::string>& paths,
                                                     std::vector<std::string>* notes = nullptr);

}  // namespace kicklab::video
