#pragma once
// Schema versions and their migration steps (internal). Version N is reached from N-1 by
// kMigrations[N-1]; every step only adds (tables, columns, indexes, triggers), so data is kept.

#include <string_view>
#include <vector>

namespace kicklab::db::detail {

/// PRAGMA application_id of KickLab databases ("KLAB").
inline constexpr int kApplicationId = 0x4B4C4142;

/// The SQL statements that take the schema from version `index` to `index + 1`.
const std::vector<std::vector<std::string_view>>& migrationSteps();

}  // namespace kicklab::db::detail
