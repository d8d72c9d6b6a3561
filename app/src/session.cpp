#include "session.h"

#include <algorithm>
#include <map>

#include "kicklab/labels/scheme.h"
#include "kicklab/pipeline/media.h"
#include "kicklab/pipeline/sync.h"

namespace kicklab::app {

namespace {

// The video times of a stored sync result's whistle anchors.
std::vector<double> whistleAnchors(const std::string& anchorsJson) {
  std::vector<double> out;
  for (const auto& a : pipeline::anchorsFromJson(anchorsJson))
    if (a.kind == "whistle") out.push_back(a.videoTime);
  return out;
}

// The same annotations, as far as a view shows them (the row id and clock aside).
bool sameAnnotations(const std::vector<db::Annotation>& a, const std::vector<db::Annotation>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.annotator == y.annotator && x.scheme == y.scheme && x.labels == y.labels &&
           x.comment == y.comment && x.updatedMs == y.updatedMs;
  });
}

bool sameSuggestions(const std::vector<db::Suggestion>& a, const std::vector<db::Suggestion>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.key == y.key && x.value == y.value && x.confidence == y.confidence &&
           x.evidence == y.evidence && x.rules == y.rules;
  });
}

// A fresh locator (each lists its folder once: one per game selection sees new copies). A
// media folder that is gone since it was chosen: stored paths only, and the problem said.
pipeline::MediaLocator locatorFor(const std::string& dir, std::string& problem) {
  if (dir.empty()) return {};
  auto locator = pipeline::MediaLocator::open(dir);
  if (locator) return std::move(*locator);
  problem = locator.error();
  return {};
}

}  // namespace

core::Result<std::unique_ptr<Session>> Session::open(const std::string& dbPath,
                                                     const std::string& annotator,
                                                     const std::string& scheme,
                                                     const std::string& mediaDir) {
  auto db = db::Database::open(dbPath);
  if (!db) return core::Error{db.error()};
  auto labels = labels::ensureLabelScheme(*db, scheme);
  if (!labels) return core::Error{labels.error()};
  std::unique_ptr<Session> session(new Session(std::move(*db), std::move(*labels), annotator));
  session->mediaDir_ = mediaDir;
  if (auto s = session->reload(); !s) return core::Error{s.error()};
  return session;
}

Session::Session(db::Database db, db::LabelScheme scheme, std::string annotator)
    : db_(std::move(db)), scheme_(std::move(scheme)), annotator_(std::move(annotator)) {}

Session::~Session() {
  stopTrackLoading();
}

void Session::setAnnotator(const std::string& name) {
  annotator_ = name;
  for (int i = 0; i < static_cast<int>(events_.size()); ++i) {
    updateLabeled(events_[i]);
    emit eventLabelsChanged(i);
  }
}

core::Status Session::setMediaFolder(const std::string& dir) {
  mediaDir_ = dir;
  return selectGame(game_);
}

core::Status Session::reload() {
  auto games = db_.games();
  if (!games) return core::Error{games.error()};
  std::int64_t current =
      game_ >= 0 && game_ < static_cast<int>(games_.size()) ? games_[game_].id : 0;
  games_ = std::move(*games);
  int index = games_.empty() ? -1 : 0;
  for (int i = 0; i < static_cast<int>(games_.size()); ++i)
    if (games_[i].id == current) index = i;
  return selectGame(index);
}

core::Status Session::selectGame(int index) {
  stopTrackLoading();
  logs_.clear();
  events_.clear();
  video_.clear();
  videoProblem_.clear();
  videoChapters_.clear();
  game_ = -1;
  tracksLoaded_ = false;
  if (index < 0 || index >= static_cast<int>(games_.size())) {
    emit gameChanged();
    return core::Ok{};
  }
  game_ = index;
  const auto& game = games_[index];
  auto videos = db_.videos(game.id);
  if (!videos) return core::Error{videos.error()};
  if (!videos->empty()) {
    auto media = locatorFor(mediaDir_, videoProblem_);
    for (const auto& c : videos->front().chapters) {
      auto local = media.locate(pipeline::mediaRef(c));
      if (!local) {
        videoProblem_ = local.error();
        videoChapters_.clear();
        break;
      }
      videoChapters_.push_back(*local);
    }
    if (!videoChapters_.empty()) video_ = videoChapters_.front();
  }
  auto logs = db_.robotLogs(game.id);
  if (!logs) return core::Error{logs.error()};
  std::sort(logs->begin(), logs->end(), [](const db::RobotLog& a, const db::RobotLog& b) {
    return a.playerNumber != b.playerNumber ? a.playerNumber < b.playerNumber : a.path < b.path;
  });
  for (auto& l : *logs) {
    LogEntry entry;
    entry.log = std::move(l);
    auto sync = db_.latestSync(entry.log.id);
    if (!sync) return core::Error{sync.error()};
    applyClock(entry, *sync);
    logs_.push_back(std::move(entry));
  }
  auto suggestions = db_.allSuggestions();
  if (!suggestions) return core::Error{suggestions.error()};
  std::map<std::int64_t, std::vector<db::Suggestion>> suggestionsByEvent;
  for (auto& g : *suggestions) suggestionsByEvent[g.eventId].push_back(std::move(g));
  for (int li = 0; li < static_cast<int>(logs_.size()); ++li) {
    auto events = db_.kickEvents(logs_[li].log.id);
    if (!events) return core::Error{events.error()};
    for (auto& ev : *events) {
      EventEntry e;
      e.event = std::move(ev);
      e.log = li;
      updateLabeled(e);
      if (auto it = suggestionsByEvent.find(e.event.id); it != suggestionsByEvent.end()) {
        e.suggestions = suggestionsOfScheme(std::move(it->second), scheme_);
        e.suggestionState = app::suggestionState(e.suggestions, scheme_);
      }
      events_.push_back(std::move(e));
    }
  }
  std::stable_sort(events_.begin(), events_.end(),
                   [this](const EventEntry& a, const EventEntry& b) {
                     return logs_[a.log].clock.toVideo(static_cast<double>(a.event.beginMs)) <
                            logs_[b.log].clock.toVideo(static_cast<double>(b.event.beginMs));
                   });
  emit gameChanged();
  startTrackLoading();
  return core::Ok{};
}

void Session::applyClock(LogEntry& entry, const std::optional<db::SyncResult>& sync) {
  LogClock c;
  entry.syncWhistlesS = sync ? whistleAnchors(sync->anchorsJson) : std::vector<double>{};
  if (sync) {
    c.offsetMs = sync->offsetMs;
    c.drift = sync->drift;
    c.residualMs = sync->residualMs;
    c.synced = true;
    c.method = sync->method;
  } else if (entry.track && entry.track->firstReadyMs) {
    c.offsetMs = -static_cast<double>(*entry.track->firstReadyMs);
    c.method = "unsynced: video starts at READY";
  } else {
    c.offsetMs = -static_cast<double>(entry.log.beginMs);
    c.method = "unsynced: video starts at the log's first frame";
  }
  entry.clock = c;
}

void Session::updateLabeled(EventEntry& e) {
  auto annotations = db_.annotations(e.event.id);
  applyAnnotations(e, annotations ? std::move(*annotations) : std::vector<db::Annotation>{});
}

void Session::applyAnnotations(EventEntry& e, std::vector<db::Annotation> annotations) {
  e.annotations = std::move(annotations);
  e.labeled = false;
  e.annotators.clear();
  for (const auto& a : e.annotations) {
    e.annotators.push_back(a.annotator);
    if (a.annotator == annotator_) e.labeled = true;
  }
}

core::Result<std::vector<int>> Session::refreshLabels() {
  std::map<std::int64_t, int> byId;
  for (int i = 0; i < static_cast<int>(events_.size()); ++i) byId[events_[i].event.id] = i;
  auto all = db_.eventAnnotations();
  if (!all) return core::Error{all.error()};
  auto suggestions = db_.allSuggestions();
  if (!suggestions) return core::Error{suggestions.error()};
  std::vector<std::vector<db::Annotation>> annotations(events_.size());
  for (auto& a : *all)
    if (auto it = byId.find(a.event.id); it != byId.end())
      annotations[it->second].push_back(std::move(a.annotation));
  std::vector<std::vector<db::Suggestion>> suggested(events_.size());
  for (auto& s : *suggestions)
    if (auto it = byId.find(s.eventId); it != byId.end())
      suggested[it->second].push_back(std::move(s));
  std::vector<int> changed;
  for (int i = 0; i < static_cast<int>(events_.size()); ++i) {
    EventEntry& e = events_[i];
    // eventAnnotations() orders by annotator, as annotations(eventId) does.
    const bool annotationsDiffer = !sameAnnotations(e.annotations, annotations[i]);
    auto ofScheme = suggestionsOfScheme(std::move(suggested[i]), scheme_);
    const bool suggestionsDiffer = !sameSuggestions(e.suggestions, ofScheme);
    if (!annotationsDiffer && !suggestionsDiffer) continue;
    if (annotationsDiffer) applyAnnotations(e, std::move(annotations[i]));
    if (suggestionsDiffer) {
      e.suggestions = std::move(ofScheme);
      e.suggestionState = app::suggestionState(e.suggestions, scheme_);
    }
    changed.push_back(i);
  }
  for (int i : changed) emit eventLabelsChanged(i);
  return changed;
}

int Session::eventIndex(std::int64_t eventId) const {
  for (int i = 0; i < static_cast<int>(events_.size()); ++i)
    if (events_[i].event.id == eventId) return i;
  return -1;
}

double Session::eventVideoBegin(int event) const {
  const auto& e = events_.at(event);
  return videoTime(e.log, static_cast<double>(e.event.beginMs));
}

double Session::eventVideoEnd(int event) const {
  const auto& e = events_.at(event);
  return videoTime(e.log, static_cast<double>(e.event.endMs));
}

core::Status Session::reloadSync() {
  for (auto& l : logs_) {
    auto sync = db_.latestSync(l.log.id);
    if (!sync) return core::Error{sync.error()};
    applyClock(l, *sync);
  }
  emit syncChanged();
  return core::Ok{};
}

void Session::refreshEvent(std::int64_t eventId) {
  const int i = eventIndex(eventId);
  if (i < 0) return;
  updateLabeled(events_[i]);
  emit eventLabelsChanged(i);
}

void Session::startTrackLoading() {
  std::vector<pipeline::MediaRef> refs;
  for (const auto& l : logs_) refs.push_back(pipeline::mediaRef(l.log));
  const std::uint64_t generation = ++generation_;
  trackThread_ = QThread::create([this, refs, dir = mediaDir_, generation] {
    std::vector<std::shared_ptr<const LogTrack>> tracks;
    std::vector<std::string> errors;
    std::string folderProblem;
    auto media = locatorFor(dir, folderProblem);  // this thread's own: locators are not shared
    for (const auto& ref : refs) {
      auto local = media.locate(ref);
      auto t = local ? loadLogTrack(*local) : core::Result<LogTrack>(core::Error{local.error()});
      tracks.push_back(t ? std::make_shared<const LogTrack>(std::move(*t)) : nullptr);
      errors.push_back(t ? std::string() : t.error());
    }
    QMetaObject::invokeMethod(
        this,
        [this, tracks, errors, generation] {
          if (generation != generation_ || tracks.size() != logs_.size()) return;
          for (std::size_t i = 0; i < logs_.size(); ++i) {
            logs_[i].track = tracks[i];
            logs_[i].trackError = errors[i];
            if (!logs_[i].clock.synced) {
              auto sync = db_.latestSync(logs_[i].log.id);
              applyClock(logs_[i], sync ? *sync : std::nullopt);
            }
          }
          tracksLoaded_ = true;
          emit syncChanged();
          emit tracksLoaded();
        },
        Qt::QueuedConnection);
  });
  trackThread_->start();
}

void Session::stopTrackLoading() {
  ++generation_;
  if (trackThread_ != nullptr) {
    trackThread_->wait();
    delete trackThread_;
    trackThread_ = nullptr;
  }
}

}  // namespace kicklab::app
