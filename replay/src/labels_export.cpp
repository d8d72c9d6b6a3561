// Label export in the labeling tool's merged-archive JSON.

#include <map>

#include "kicklab/replay/labels_io.h"
#include "labels_internal.h"

namespace kicklab::replay {

using core::Error;

namespace {

// key → group, per scheme name, read once per export.
class SchemeGroups {
 public:
  explicit SchemeGroups(db::Database& db) : db_(db) {}
  core::Result<const std::map<std::string, db::LabelGroup>*> of(const std::string& scheme) {
    if (auto it = cache_.find(scheme); it != cache_.end()) return &it->second;
    auto s = db_.labelScheme(scheme);
    if (!s) return Error{s.error()};
    if (!s->has_value()) return Error{db_.path() + ": label scheme '" + scheme + "' missing"};
    auto& groups = cache_[scheme];
    for (const auto& l : (*s)->labels) groups.emplace(l.key, l.group);
    return &groups;
  }

 private:
  db::Database& db_;
  std::map<std::string, std::map<std::string, db::LabelGroup>> cache_;
};

}  // namespace

core::Result<std::string> exportLabels(db::Database& db, LabelExportFormat format) {
  if (format == LabelExportFormat::kCsv) return labels_detail::exportCsv(db);
  auto rows = db.eventAnnotations();
  if (!rows) return Error{rows.error()};
  SchemeGroups schemes(db);
  LabelArchive archive;
  std::map<std::int64_t, std::map<std::int64_t, std::size_t>> logIndex;  // game → log → index
  for (const db::EventAnnotation& row : *rows) {
    const std::string key = gameKey(row.game.name, row.game.half);
    auto& index = logIndex[row.game.id];
    if (index.empty()) {
      auto logs = db.robotLogs(row.game.id);
      if (!logs) return Error{logs.error()};
      for (std::size_t k = 0; k < logs->size(); ++k) index[(*logs)[k].id] = k;
      archive[key].resize(logs->size());
    }
    auto groups = schemes.of(row.annotation.scheme);
    if (!groups) return Error{groups.error()};
    LabeledInterval i;
    i.type = row.event.action;
    i.begin = row.event.beginFrame;
    i.end = row.event.endFrame;
    i.poseX = row.event.poseX * 1000.0;
    i.poseY = row.event.poseY * 1000.0;
    i.poseR = row.event.poseRot;
    i.ballX = row.event.ballX * 1000.0;
    i.ballY = row.event.ballY * 1000.0;
    for (const std::string& k : row.annotation.labels) {
      switch ((*groups)->at(k)) {
        case db::LabelGroup::kBasis:
          i.basis.push_back(k);
          break;
        case db::LabelGroup::kSituation:
          i.situation.push_back(k);
          break;
        case db::LabelGroup::kResult:
          i.result.push_back(k);
          break;
      }
    }
    i.comment = row.annotation.comment;
    archive[key][index.at(row.robotLog.id)][row.annotation.annotator].push_back(std::move(i));
  }
  return labelArchiveToJson(archive);
}

}  // namespace kicklab::replay
