#pragma once
// The open database and the game being labeled: its robot logs with their clock mappings, its
// kick events with their labeled state, its video and the label scheme. The one source of
// domain data for every view; views never query the database themselves.
//
// Clocks: t_video_ms = (1 + drift) · t_log_ms + offset_ms (DESIGN.md §7). A log with a stored
// SyncResult uses the newest one. Without one the log is "unsynced" and the video is assumed to
// start at the log's first READY (known once its LogTrack is loaded; until then at the log's
// first frame).
//
// Thread-safety: GUI thread only. Log tracks are read on a background thread started by
// selectGame(); tracksLoaded() is emitted on the GUI thread when they are in. The destructor
// waits for that thread.

#include <QObject>
#include <QThread>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kicklab/core/result.h"
#include "kicklab/db/database.h"
#include "label_suggestions.h"
#include "log_track.h"

namespace kicklab::app {

struct LogClock {
  double offsetMs = 0.0;
  double drift = 0.0;
  double residualMs = 0.0;
  bool synced = false;  ///< from a stored SyncResult
  std::string method;   ///< the SyncResult's method, or how the unsynced mapping was made

  /// Video time (s from frame 0) of log time `logMs`.
  double toVideo(double logMs) const { return ((1.0 + drift) * logMs + offsetMs) / 1000.0; }
  /// Log time (ms) of video time `videoS`.
  double toLog(double videoS) const { return (videoS * 1000.0 - offsetMs) / (1.0 + drift); }
};

struct LogEntry {
  db::RobotLog log;
  LogClock clock;
  /// Video times (s) of the whistles in the video's audio that the stored SyncResult paired with
  /// this robot's (its "whistle" anchors); empty without one.
  std::vector<double> syncWhistlesS;
  std::shared_ptr<const LogTrack> track;  ///< null until loaded (or when unreadable)
  std::string trackError;  ///< why it is unreadable: also a log not found (pipeline/media.h)
};

struct EventEntry {
  db::KickEvent event;
  int log = 0;  ///< index into Session::logs()
  /// Confirmed by this annotator: they have an annotation of the event (a row in the database,
  /// also one whose labels were all cleared or that accepted "no" for every label). Suggestions
  /// never make an event labeled; "next unlabeled" means not confirmed by this person.
  bool labeled = false;
  std::vector<std::string> annotators;  ///< everyone with an annotation of the event
  /// Everyone's annotations of the event as last read (to see what a refresh changed).
  std::vector<db::Annotation> annotations;
  /// `replay suggest`'s suggestions for the scheme's labels, in scheme order (label_suggestions.h;
  /// keys of other schemes left out); empty when there are none. Read when the game is selected.
  std::vector<db::Suggestion> suggestions;
  SuggestionState suggestionState = SuggestionState::kNone;
};

class Session : public QObject {
  Q_OBJECT

 public:
  /// Opens (or creates) the database, makes sure `scheme` is stored and selects the first game.
  /// Errors: the database cannot be opened, the scheme is unknown.
  /// `mediaDir`: where this machine keeps its copy of the game folders (pipeline/media.h);
  /// "" = media at their stored paths only.
  static core::Result<std::unique_ptr<Session>> open(const std::string& dbPath,
                                                     const std::string& annotator,
                                                     const std::string& scheme,
                                                     const std::string& mediaDir = "");
  ~Session() override;

  db::Database& db() { return db_; }
  const std::string& dbPath() const { return db_.path(); }
  const db::LabelScheme& scheme() const { return scheme_; }
  const std::string& annotator() const { return annotator_; }
  void setAnnotator(const std::string& name);

  const std::vector<db::Game>& games() const { return games_; }
  int gameIndex() const { return game_; }
  /// Loads game `index`'s logs, events (with their labeled state and suggestions), clocks and
  /// video; starts reading the log tracks.
  core::Status selectGame(int index);
  /// Re-reads the games (after an import) and reselects the current one (or the first).
  core::Status reload();

  const std::vector<LogEntry>& logs() const { return logs_; }
  const std::vector<EventEntry>& events() const { return events_; }
  /// Index into events() of the event with row id `eventId`, -1 if not in this game.
  int eventIndex(std::int64_t eventId) const;
  /// The media folder videos and logs are found under (`--media`, setting "media/dir"); "" =
  /// stored paths only. Setting it re-selects the current game.
  const std::string& mediaFolder() const { return mediaDir_; }
  core::Status setMediaFolder(const std::string& dir);
  /// The game's first video file on this machine, "" when it has none or it was not found.
  const std::string& videoPath() const { return video_; }
  /// Why the game's video is not there (one line: the file, its size, where it was looked
  /// for); "" when it was found or the game has none.
  const std::string& videoProblem() const { return videoProblem_; }
  /// That video's files in recording order (several when it was recorded in chapters; one clock
  /// over all of them, video/recording.h); empty when the game has no video.
  const std::vector<std::string>& videoChapters() const { return videoChapters_; }

  /// Video time (s) of an event's first / last frame.
  double eventVideoBegin(int event) const;
  double eventVideoEnd(int event) const;
  double videoTime(int log, double logMs) const { return logs_.at(log).clock.toVideo(logMs); }
  double logTime(int log, double videoS) const { return logs_.at(log).clock.toLog(videoS); }

  /// Re-reads every log's latest sync result; emits syncChanged().
  core::Status reloadSync();
  /// Re-reads one event's annotations (after a label change); emits eventLabelsChanged().
  void refreshEvent(std::int64_t eventId);
  /// Re-reads the annotations and suggestions of every event of the game (after another
  /// annotator's change, database_watch.h); emits eventLabelsChanged(i) for each event whose
  /// annotations (anyone's) or suggestions differ from what was read before and returns those
  /// indices. Only reads; a read error leaves everything as it was.
  core::Result<std::vector<int>> refreshLabels();
  /// True once the log tracks of the current game are in (tracksLoaded() was emitted).
  bool hasTracks() const { return tracksLoaded_; }

 signals:
  void gameChanged();
  void syncChanged();
  void eventLabelsChanged(int eventIndex);
  void tracksLoaded();

 private:
  Session(db::Database db, db::LabelScheme scheme, std::string annotator);
  void applyClock(LogEntry& entry, const std::optional<db::SyncResult>& sync);
  void updateLabeled(EventEntry& e);
  /// Sets e.annotations and what follows from them (labeled, annotators).
  void applyAnnotations(EventEntry& e, std::vector<db::Annotation> annotations);
  void startTrackLoading();
  void stopTrackLoading();

  db::Database db_;
  db::LabelScheme scheme_;
  std::string annotator_;
  std::vector<db::Game> games_;
  int game_ = -1;
  std::vector<LogEntry> logs_;
  std::vector<EventEntry> events_;
  std::string mediaDir_;
  std::string video_, videoProblem_;
  std::vector<std::string> videoChapters_;
  QThread* trackThread_ = nullptr;
  std::uint64_t generation_ = 0;
  bool tracksLoaded_ = false;
};

}  // namespace kicklab::app
