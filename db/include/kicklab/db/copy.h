#pragma once
// Whole-database copy between backends (`replay db copy`) and a canonical dump of every row
// (`replay db dump`), by which two databases are compared byte for byte.

#include <functional>
#include <ostream>
#include <string>

#include "kicklab/db/database.h"

namespace kicklab::db {

/// Rows copied per table, for the summary line.
struct CopySummary {
  std::int64_t rows = 0;
  std::int64_t tables = 0;
};

/// Copies every row of every table of `source` (opened read-only) into `destination`, which
/// must be new (OpenMode::kNew), in one transaction: ids, times, annotations, suggestions and
/// the audit trail exactly as stored (the destination writes no audit rows of its own). Either
/// backend on either side. On an error nothing of the copy is committed. A file destination is
/// written as <destination>.partial-<pid> and renamed into place when complete (never over a
/// file that appeared meanwhile), so a killed copy leaves no destination file.
Result<CopySummary> copyDatabase(const std::string& source, const std::string& destination);

/// Writes every row of every table, one JSON object per line ({"table": ..., "row": {...}}),
/// tables parents first, rows by primary key, numbers as stored (integers, shortest round-trip
/// reals). Equal databases give equal bytes, whatever the backend.
Status dumpDatabase(Database& db, std::ostream& out);

}  // namespace kicklab::db
