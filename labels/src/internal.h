#pragma once
// Shared between the label import/export translation units (internal to kicklab_labels).

#include "kicklab/labels/io.h"

namespace kicklab::labels::labels_detail {

/// The tag of the first mapping matching "<game>-<half>" or the game name; empty if none.
std::string groupTagFor(const std::vector<GroupMapping>& groups, const std::string& name, int half);
/// Stores the mapped group tag of `game`, if a mapping matches.
core::Status applyGroup(db::Database& db, const db::Game& game,
                        const std::vector<GroupMapping>& groups);
/// Merges (or with `replace`, sets) one annotation.
core::Status writeAnnotation(db::Database& db, const db::LabelScheme& scheme, std::int64_t eventId,
                             const std::string& annotator, std::vector<std::string> labels,
                             const std::string& comment, bool replace, LabelImportSummary& summary);
core::Result<LabelImportSummary> importCsv(db::Database& db, const std::string& text,
                                           const std::filesystem::path& source,
                                           const LabelImportOptions& options);
core::Result<std::string> exportCsv(db::Database& db);

}  // namespace kicklab::labels::labels_detail
