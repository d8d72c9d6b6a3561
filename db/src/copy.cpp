// Whole-database copy and canonical dump, table by table in tablesInOrder().

#include "kicklab/db/copy.h"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "database_impl.h"
#include "schema.h"

namespace kicklab::db {

namespace {

using detail::Query;

// The primary key a table's rows are ordered by.
std::string orderOf(std::string_view table) {
  if (table == "video_chapters") return "video_id, chapter";
  if (table == "annotation_labels") return "annotation_id, label_id";
  if (table == "suggestions") return "event_id, label_key";
  return "id";
}

bool hasIdColumn(std::string_view table) {
  return orderOf(table) == "id";
}

Result<std::vector<std::string>> columnsOf(Database::Impl& impl, std::string_view table) {
  // Column names come from the backends' catalogs, which list them in creation order.
  const std::string sql =
      impl.dialect() == detail::Dialect::kSqlite
          ? "SELECT name FROM pragma_table_info(?1) ORDER BY cid"
          : "SELECT column_name FROM information_schema.columns WHERE table_schema = "
            "current_schema() AND table_name = ?1 ORDER BY ordinal_position";
  auto c = impl.prepare(sql, "read columns of " + std::string(table));
  if (!c) return Error{c.error()};
  Query q(*c);
  q.bind(1, std::string(table));
  std::vector<std::string> out;
  int rc = detail::kRow;
  while ((rc = q.step()) == detail::kRow) out.push_back(q.text(0));
  if (rc != detail::kDone) return impl.error("read columns of " + std::string(table));
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

namespace {

Result<CopySummary> copyRows(const std::string& source, const std::string& destination);

}  // namespace

Result<CopySummary> copyDatabase(const std::string& source, const std::string& destination) {
  if (isServerUri(destination) || destination == ":memory:") return copyRows(source, destination);
  // A file is written beside the destination and renamed into place once complete, so a copy
  // killed half way leaves no destination (a schema-only file read as an empty game list).
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::symlink_status(destination, ec)))
    return Error{"db: " + destination +
                 ": already exists; give a new file to copy into; left unchanged"};
  const std::string partial = destination + ".partial-" + std::to_string(::getpid());
  const auto removePartial = [&] {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"})
      std::filesystem::remove(partial + suffix, ec);
  };
  removePartial();
  auto summary = copyRows(source, partial);  // closes the partial file before it returns
  if (!summary) {
    removePartial();
    std::string error = summary.error();
    for (std::size_t at; (at = error.find(partial)) != std::string::npos;)
      error.replace(at, partial.size(), destination);
    return Error{error};
  }
  // Never over a file that appeared meanwhile; where the file system has no RENAME_NOREPLACE,
  // a hard link does the same (it fails when the name exists).
  bool placed =
      ::renameat2(AT_FDCWD, partial.c_str(), AT_FDCWD, destination.c_str(), RENAME_NOREPLACE) == 0;
  if (!placed && (errno == EINVAL || errno == ENOSYS) &&
      ::link(partial.c_str(), destination.c_str()) == 0) {
    ::unlink(partial.c_str());
    placed = true;
  }
  if (!placed) {
    const std::string why = std::strerror(errno);
    removePartial();
    return Error{"db: " + destination + ": cannot put the copy in place: " + why};
  }
  return summary;
}

namespace {

Result<CopySummary> copyRows(const std::string& source, const std::string& destination) {
  OpenOptions srcOptions;
  srcOptions.mode = OpenMode::kReadOnly;
  auto src = Database::open(source, srcOptions);
  if (!src) return Error{src.error()};
  OpenOptions dstOptions;
  dstOptions.mode = OpenMode::kNew;
  dstOptions.recordMigrations = false;
  auto dst = Database::open(destination, dstOptions);
  if (!dst) return Error{dst.error()};
  Database::Impl& in = src->impl();
  Database::Impl& out = dst->impl();

  CopySummary summary;
  auto tx = dst->begin();
  if (!tx) return Error{tx.error()};
  for (std::string_view table : detail::tablesInOrder()) {
    auto columns = columnsOf(in, table);
    if (!columns) return Error{columns.error()};
    const std::string list = joined(*columns);
    std::string params;
    for (std::size_t i = 1; i <= columns->size(); ++i)
      params += (i == 1 ? "?" : ", ?") + std::to_string(i);
    auto read =
        in.prepare("SELECT " + list + " FROM " + std::string(table) + " ORDER BY " + orderOf(table),
                   "read " + std::string(table));
    if (!read) return Error{read.error()};
    auto write =
        out.prepare("INSERT INTO " + std::string(table) + "(" + list + ") VALUES(" + params + ")",
                    "copy " + std::string(table));
    if (!write) return Error{write.error()};
    Query r(*read);
    int rc = detail::kRow;
    while ((rc = r.step()) == detail::kRow) {
      Query w(*write);
      for (int c = 0; c < static_cast<int>(columns->size()); ++c) {
        if (r.isNull(c)) {
          w.bindNull(c + 1);
        } else if (r.isInteger(c)) {
          w.bind(c + 1, r.i64(c));
        } else if (r.isReal(c)) {
          w.bind(c + 1, r.f64(c));
        } else {
          w.bind(c + 1, r.text(c));
        }
      }
      if (w.step() != detail::kDone) return out.error("copy a row of " + std::string(table));
      ++summary.rows;
    }
    if (rc != detail::kDone) return in.error("read " + std::string(table));
    ++summary.tables;
    // Identity columns continue after the copied ids.
    if (out.dialect() == detail::Dialect::kPostgres && hasIdColumn(table)) {
      const std::string t(table);
      if (auto s = out.run("SELECT setval(pg_get_serial_sequence('" + t +
                               "', 'id'), max(id)) "
                               "FROM " +
                               t,
                           "continue the ids of " + t);
          !s) {
        return Error{s.error()};
      }
    }
  }
  if (auto c = tx->commit(); !c) return Error{c.error()};
  return summary;
}

}  // namespace

Status dumpDatabase(Database& db, std::ostream& out) {
  Database::Impl& impl = db.impl();
  for (std::string_view table : detail::tablesInOrder()) {
    auto columns = columnsOf(impl, table);
    if (!columns) return Error{columns.error()};
    auto read = impl.prepare("SELECT " + joined(*columns) + " FROM " + std::string(table) +
                                 " ORDER BY " + orderOf(table),
                             "read " + std::string(table));
    if (!read) return Error{read.error()};
    Query r(*read);
    int rc = detail::kRow;
    while ((rc = r.step()) == detail::kRow) {
      nlohmann::ordered_json row = nlohmann::ordered_json::object();
      for (int c = 0; c < static_cast<int>(columns->size()); ++c) {
        const std::string& name = (*columns)[static_cast<std::size_t>(c)];
        if (r.isNull(c)) {
          row[name] = nullptr;
        } else if (r.isInteger(c)) {
          row[name] = r.i64(c);
        } else if (r.isReal(c)) {
          row[name] = r.f64(c);
        } else {
          row[name] = r.text(c);
        }
      }
      nlohmann::ordered_json line = {{"table", std::string(table)}, {"row", std::move(row)}};
      out << line.dump() << "\n";
    }
    if (rc != detail::kDone) return impl.error("read " + std::string(table));
  }
  if (!out) return Error{"db: " + db.path() + ": dump: cannot write the output"};
  return Ok{};
}

}  // namespace kicklab::db
