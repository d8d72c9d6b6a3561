#pragma once
// Schema versions and their migration steps (internal). Version N is reached from N-1 by
// kMigrations[N-1]; every step only adds (tables, columns, indexes, triggers), so data is kept.

#include <string>
#include <string_view>
#include <vector>

#include "connection.h"

namespace kicklab::db::detail {

/// PRAGMA application_id of KickLab databases ("KLAB").
inline constexpr int kApplicationId = 0x4B4C4142;

/// The SQL statements that take the schema from version `index` to `index + 1`, as SQLite
/// writes them.
const std::vector<std::vector<std::string_view>>& migrationSteps();

/// The statements of step `index` in `dialect`: on PostgreSQL, column types become BIGINT,
/// DOUBLE PRECISION and TEXT COLLATE "C" (bytewise order, as SQLite's BINARY), integer primary
/// keys identity columns, and SQLite's triggers PL/pgSQL ones (plus the change notification).
std::vector<std::string> migrationSql(int index, Dialect dialect);

/// The tables of the schema, parents before children (the order a copy fills them in).
const std::vector<std::string_view>& tablesInOrder();

}  // namespace kicklab::db::detail
