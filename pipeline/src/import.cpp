#include "kicklab/pipeline/import.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>

#include "folder_reading.h"
#include "kicklab/base/content_hash.h"
#include "kicklab/config/kick_rules_file.h"
#include "kicklab/config/presets.h"
#include "kicklab/db/database.h"
#include "kicklab/db/transaction.h"
#include "kicklab/media/media.h"
#include "kicklab/pipeline/label_archive.h"

namespace kicklab::pipeline {
namespace fs = std::filesystem;

namespace {

bool hasExtension(const fs::path& p, std::initializer_list<const char*> exts) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::any_of(exts.begin(), exts.end(), [&](const char* x) { return e == x; });
}

// Camera files as they come: MP4/MOV (action cameras, phones), MKV, AVI, and MPEG-TS as AVCHD
// camcorders write it (.mts, .m2ts).
bool isVideo(const fs::path& p) {
  return hasExtension(p, {".mp4", ".mov", ".mkv", ".avi", ".mts", ".m2ts", ".ts"});
}

// Every entry that is not a folder (regular files, but also dangling symlinks, FIFOs, devices),
// and a folder named game.log: what looks like a log, video or GameController log is listed
// whatever its kind, so that the import reports one that cannot be read instead of skipping it
// without a word.
std::vector<fs::path> sortedFiles(const fs::path& dir, bool recursive) {
  std::vector<fs::path> out;
  std::error_code ec;
  const auto take = [&out](const fs::directory_entry& e) {
    std::error_code kind;
    if (!e.is_directory(kind) || e.path().filename() == "game.log") out.push_back(e.path());
  };
  if (recursive) {
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
         it.increment(ec)) {
      take(*it);
      if (it->path().filename() == "game.log") it.disable_recursion_pending();
    }
  } else {
    for (const auto& e : fs::directory_iterator(dir, ec)) take(e);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The half from a name ending in "half1", "h2", "_1", "-2" or just "1".
int halfFromName(const std::string& name) {
  if (name.empty()) return 0;
  const char last = name.back();
  if (last != '1' && last != '2') return 0;
  if (name.size() >= 2 && std::isdigit(static_cast<unsigned char>(name[name.size() - 2]))) return 0;
  const std::string before = name.substr(0, name.size() - 1);
  std::string lower;
  for (char c : before) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool marked = lower.empty() || lower.ends_with("half") || lower.ends_with("h") ||
                      lower.ends_with("_") || lower.ends_with("-");
  return marked ? last - '0' : 0;
}

// The competition from a token like "RC15" or "GO17" (two capitals and two digits).
std::string eventFromName(const std::string& name) {
  static const char* const kEvents[] = {"RC", "GO", "IO", "EO", "RO"};
  for (size_t i = 0; i + 4 <= name.size(); ++i) {
    const bool startsToken = i == 0 || !std::isalnum(static_cast<unsigned char>(name[i - 1]));
    const bool endsToken =
        i + 4 == name.size() || !std::isalnum(static_cast<unsigned char>(name[i + 4]));
    if (!startsToken || !endsToken) continue;
    if (!std::isdigit(static_cast<unsigned char>(name[i + 2])) ||
        !std::isdigit(static_cast<unsigned char>(name[i + 3])))
      continue;
    for (const char* e : kEvents)
      if (name.compare(i, 2, e) == 0) return name.substr(i, 4);
  }
  return "";
}

// The archive layout: <game>/game_logs/<robot>/game.log, <game>/videos, <game>/gc_logs.
std::optional<DiscoveredGame> archiveGame(const fs::path& game) {
  std::error_code ec;
  if (!fs::is_directory(game / "game_logs", ec)) return std::nullopt;
  DiscoveredGame g;
  g.name = game.filename().string();
  g.half = halfFromName(g.name);
  for (const auto& f : sortedFiles(game / "game_logs", true))
    if (f.filename() == "game.log") g.robotLogs.push_back(f);
  for (const auto& f : sortedFiles(game / "videos", false))
    if (isVideo(f)) g.videos.push_back(f);
  for (const auto& f : sortedFiles(game / "gc_logs", false))
    if (hasExtension(f, {".yaml", ".yml", ".txt", ".log"})) g.gcLogs.push_back(f);
  return g;
}

std::vector<fs::path> sortedFolders(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory(ec)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The labeling-tool layout: log/<game>/<half>.mp4 and log/<game>/<half>/<robotlog>/game.log.
// A half is a subfolder of `game` with robot folders holding game.log, named like a half
// ("half1", "h2", ...) or with a video of its name next to it. No halves: not such a game.
std::vector<DiscoveredGame> labelingToolGames(const fs::path& game) {
  std::vector<DiscoveredGame> out;
  const auto files = sortedFiles(game, false);
  for (const auto& h : sortedFolders(game)) {
    DiscoveredGame g;
    const std::string halfName = h.filename().string();
    for (const auto& f : files)
      if (f.stem() == halfName && isVideo(f)) g.videos.push_back(f);
    g.half = halfFromName(halfName);
    if (g.half == 0 && g.videos.empty()) continue;
    std::error_code ec;
    if (fs::is_directory(h / "game_logs", ec)) return {};  // a folder of archive-layout games
    for (const auto& robot : sortedFolders(h))
      for (const auto& f : sortedFiles(robot, true))
        if (f.filename() == "game.log") g.robotLogs.push_back(f);
    if (g.robotLogs.empty()) continue;
    // As the labeling tool names them: the game folder, and the half from its folder's name.
    g.name = g.half != 0 ? game.filename().string() : game.filename().string() + "_" + halfName;
    out.push_back(std::move(g));
  }
  return out;
}

// Depth-first below `dir`: a folder that is a game (either layout) is not searched further.
void findGames(const fs::path& dir, int depthLeft, std::vector<DiscoveredGame>& out) {
  if (auto g = archiveGame(dir)) {
    out.push_back(std::move(*g));
    return;
  }
  auto halves = labelingToolGames(dir);
  if (!halves.empty()) {
    for (auto& g : halves) out.push_back(std::move(g));
    return;
  }
  if (depthLeft == 0) return;
  for (const auto& child : sortedFolders(dir)) findGames(child, depthLeft - 1, out);
}

}  // namespace

core::Result<std::vector<DiscoveredGame>> discoverGames(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return core::Error{dir.string() + ": not a folder"};
  std::vector<DiscoveredGame> games;
  // A game, a folder of games, or the labeling tool's root above log/<game>. Game names come
  // from folder names, so "half1/" and "." name their folder, not "" or ".".
  fs::path folder = fs::absolute(dir, ec).lexically_normal();
  if (ec) folder = dir;
  if (!folder.has_filename() && folder.has_parent_path()) folder = folder.parent_path();
  findGames(folder, 3, games);
  if (games.empty())
    return core::Error{dir.string() +
                       ": no game found (expected <game>/game_logs/<robot>/game.log or "
                       "log/<game>/<half>/<robot>/game.log)"};
  return games;
}

void parseRobotFolder(const std::string& folder, int& number, std::string& robotName) {
  number = 0;
  robotName.clear();
  // "<player>_<number>_<NaoXXXX>_<stamp>": the first field of one or two digits between '_'.
  std::vector<std::string> fields;
  size_t start = 0;
  for (size_t i = 0; i <= folder.size(); ++i)
    if (i == folder.size() || folder[i] == '_') {
      fields.push_back(folder.substr(start, i - start));
      start = i + 1;
    }
  for (size_t i = 1; i + 1 < fields.size() && number == 0; ++i) {
    const std::string& f = fields[i];
    if (!f.empty() && f.size() <= 2 &&
        std::all_of(f.begin(), f.end(), [](unsigned char c) { return std::isdigit(c); }))
      number = std::stoi(f);
  }
  for (const std::string& f : fields) {
    if (f.size() > 3 && (f.compare(0, 3, "Nao") == 0 || f.compare(0, 3, "nao") == 0) &&
        std::all_of(f.begin() + 3, f.end(), [](unsigned char c) { return std::isdigit(c); })) {
      robotName = f;
      break;
    }
  }
}

core::Result<std::string> fileFingerprint(const fs::path& path) {
  auto h = base::contentHash(path);
  if (!h) return core::Error{h.error()};
  return *h;
}

namespace {

// Stores one robot log read before in one savepoint of the import; problems go to `summary`,
// nothing half-done stays.
core::Status storeRobotLog(const fs::path& path, detail::ReadLog read, std::int64_t gameId,
                           db::Database& db, const ImportOptions& options, ImportSummary& summary) {
  for (auto& p : read.problems) {
    if (options.report) options.report(p);
    summary.problems.push_back(p);
  }
  if (!read.error.empty()) return core::Error{read.error};
  read.record.gameId = gameId;
  auto tx = db.begin();
  if (!tx) return core::Error{tx.error()};
  auto logId = db.upsertRobotLog(read.record);
  if (!logId) return core::Error{logId.error()};
  for (const log::KickEvent& e : read.events) {
    db::KickEvent k;
    k.robotLogId = *logId;
    k.beginFrame = e.beginFrame;
    k.endFrame = e.endFrame;
    k.beginMs = e.beginTimeMs;
    k.endMs = e.endTimeMs;
    k.action = std::string(core::actionName(e.action));
    k.loggedBestAction =
        e.loggedBestAction ? std::string(core::actionName(*e.loggedBestAction)) : "";
    k.poseX = e.robotPose.translation.x();
    k.poseY = e.robotPose.translation.y();
    k.poseRot = e.robotPose.rotation;
    k.ballX = e.ballField.x();
    k.ballY = e.ballField.y();
    if (auto id = db.upsertKickEvent(k); !id) return core::Error{id.error()};
    ++summary.events;
    if (e.action != core::ActionType::Turn) ++summary.kicks;
  }
  if (auto s = tx->commit(); !s) return core::Error{s.error()};
  ++summary.robotLogs;
  if (options.report)
    options.report(path.string() + ": " + std::to_string(read.frames) + " frames, " +
                   std::to_string(read.events.size()) + " events");
  return core::Ok{};
}

}  // namespace

core::Result<ImportSummary> importGames(const fs::path& dir, db::Database& db,
                                        const ImportOptions& options) {
  auto games = discoverGames(dir);
  if (!games) return core::Error{games.error()};
  auto rules = config::loadKickRules();
  if (!rules) return core::Error{rules.error()};
  // Videos are checked by the media module: without it nothing is imported, rather than games
  // that would look as if they had no video. It is loaded while the robot logs are read (the
  // videos are read after them); a missing module file stops the import at once.
  std::size_t videoCount = 0;
  for (const auto& g : *games) videoCount += g.videos.size();
  const auto needed = [&](const std::string& error) {
    return core::Error{error + " (needed for the " + std::to_string(videoCount) + " videos of " +
                       dir.string() + ")"};
  };
  if (videoCount > 0)
    if (auto started = media::loadInBackground(); !started) return needed(started.error());
  // What is said of the stored games waits until every file is read, so that it does not break
  // into the reading's progress bar (and comes as it did when reading came first); also when the
  // import fails half way. Without a progress display (the app) it is said at once.
  struct HeldLines {
    const ImportOptions& options;
    std::vector<std::string> lines;
    ~HeldLines() {
      for (const std::string& line : lines) options.report(line);
    }
  } held{options, {}};
  ImportOptions storing = options;
  if (options.report && options.progress)
    storing.report = [&held](const std::string& line) { held.lines.push_back(line); };
  // Declared after `held`: the reading has stopped before the held lines are said.
  detail::FolderReader read(*games, *rules, options);
  // A module that is there but does not load stops the import before anything is stored or said
  // (its loading overlaps the reading of the first logs).
  if (videoCount > 0)
    if (auto loaded = media::load(); !loaded) return needed(loaded.error());

  // The whole import is one transaction (each robot log a savepoint of it, so a skipped log
  // leaves nothing behind): an interrupted or failed import stores nothing.
  auto tx = db.begin();
  if (!tx) return core::Error{tx.error()};
  ImportSummary summary;
  const auto skip = [&](const std::string& problem) {
    ++summary.skipped;
    summary.problems.push_back(problem);
    if (storing.report) storing.report(problem + " (skipped)");
  };
  for (std::size_t gi = 0; gi < games->size(); ++gi) {
    const DiscoveredGame& g = (*games)[gi];
    read.waitFor(gi);
    db::Game game;
    game.name = g.name;
    game.half = g.half;
    game.event = options.event.empty() ? eventFromName(g.name) : options.event;
    game.groupTag = options.group;
    auto gameId = db.upsertGame(game);
    if (!gameId) return core::Error{gameId.error()};
    ++summary.games;
    // Chapter files of one camera take are one video (video/chapters.h: GoPro names, or
    // creation time + duration).
    // Only a usable video is stored: it opens, is indexed and its first frame decodes
    // (video_check.h). An unusable one is skipped and named; a truncated one that still plays
    // in part is stored with a problem naming how much of it is usable.
    std::vector<video::ChapterCandidate> files;
    for (const fs::path& v : g.videos) {
      const auto& check = *read.video(gi, v.string()).check;
      if (!check) {
        skip(check.error());
        continue;
      }
      if (!check->warning.empty()) {
        summary.problems.push_back(check->warning);
        if (storing.report) storing.report(check->warning);
      }
      files.push_back(check->candidate);
    }
    std::vector<std::string> chapterNotes;
    // Every file here passed its check (which probed it), so the module is loaded.
    const auto recordings = files.empty() ? std::vector<std::vector<std::string>>{}
                                          : (*media::load())->groupChapters(files, &chapterNotes);
    for (const std::string& note : chapterNotes) {
      summary.problems.push_back(note);
      if (storing.report) storing.report(note);
    }
    if (storing.report) {
      std::string line = "game " + g.name + ": " + std::to_string(g.robotLogs.size()) +
                         " robot logs, " + std::to_string(recordings.size()) + " videos";
      for (const auto& r : recordings)
        if (r.size() > 1)
          line += ", " + fs::path(r.front()).filename().string() + " in " +
                  std::to_string(r.size()) + " chapters";
      storing.report(line);
    }
    for (const auto& chapters : recordings) {
      // A chapter not copied off the card shifts the clock of every later one: say so.
      int expected = -1;
      for (const std::string& file : chapters) {
        const auto name = (*media::load())->goproName(file);
        if (!name) break;
        if (expected < 0) expected = name->take.rfind("GOPR", 0) == 0 ? 0 : 1;
        if (name->chapter != expected) {
          const std::string problem = file + ": GoPro chapter " + std::to_string(expected) +
                                      " of this take is missing; " +
                                      "video times from here on are early by its length";
          summary.problems.push_back(problem);
          if (storing.report) storing.report(problem);
        }
        expected = name->chapter + 1;
      }
      db::Video video;
      video.gameId = *gameId;
      bool readable = true;
      for (const std::string& file : chapters) {
        const detail::ReadVideo& r = read.video(gi, file);
        if (!r.error.empty()) {
          skip(r.error);
          readable = false;
          break;
        }
        db::VideoChapter c;
        c.path = fs::absolute(file).lexically_normal().string();
        c.sizeBytes = r.sizeBytes;
        c.mtimeNs = r.mtimeNs;
        c.hash = r.hash;
        video.chapters.push_back(std::move(c));
      }
      if (!readable) continue;
      video.path = video.chapters.front().path;
      video.sizeBytes = video.chapters.front().sizeBytes;
      video.mtimeNs = video.chapters.front().mtimeNs;
      video.hash = video.chapters.front().hash;
      if (auto id = db.upsertVideo(video); !id) return core::Error{id.error()};
      ++summary.videos;
    }
    for (std::size_t i = 0; i < g.gcLogs.size(); ++i) {
      const fs::path& gc = g.gcLogs[i];
      const detail::ReadGcLog& r = read.gcLog(gi, i);
      if (!r.error.empty()) {
        skip(r.error);
        continue;
      }
      // Size and hash (schema v7) let another machine find its own copy (media.h).
      if (auto id =
              db.upsertGameFile({0, *gameId, "gc_log", fs::absolute(gc).lexically_normal().string(),
                                 r.sizeBytes, r.hash});
          !id)
        return core::Error{id.error()};
      ++summary.gcLogs;
    }
    for (std::size_t i = 0; i < g.robotLogs.size(); ++i)
      if (auto s = storeRobotLog(g.robotLogs[i], std::move(read.robotLog(gi, i)), *gameId, db,
                                 storing, summary);
          !s)
        skip(s.error());
    // Labels of this half imported from the labeling tool's archive before its logs: onto the
    // logs' own events now (label_archive.h).
    auto joined = joinLabelArchive(db, *gameId);
    if (!joined) return core::Error{joined.error()};
    for (const std::string& line : *joined)
      if (storing.report) storing.report(line);
  }
  if (auto s = tx->commit(); !s) return core::Error{s.error()};
  return summary;
}

}  // namespace kicklab::pipeline
