// Opening a SQLite file: what must hold before SQLite sees it, read-only opens without -wal,
// and the checks of application id, schema version and integrity before anything is written.

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "database_impl.h"
#include "schema.h"
#include "sqlite_connection.h"

namespace kicklab::db::detail {

namespace {

// What must hold of the file before SQLite sees it. A non-empty file that does not start with
// the SQLite header is refused here, so SQLite never gets a chance to write to it; only kCreate
// may make a new file or initialise a 0-byte one.
Status checkFile(const std::string& path, OpenMode mode) {
  if (path == ":memory:") return Ok{};
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  const bool creates = mode == OpenMode::kCreate || mode == OpenMode::kNew;
  // A path that cannot be looked at (a folder on the way without search permission) is not
  // "no such database": say why.
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    return Error{"db: " + path + ": cannot reach the file: " + ec.message()};
  if (!std::filesystem::exists(status)) {
    if (creates) return Ok{};
    return Error{"db: " + path + ": no such database (create it with replay import)"};
  }
  if (!std::filesystem::is_regular_file(status))
    return Error{"db: " + path + ": not a regular file; left unchanged"};
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return Error{"db: " + path + ": cannot read file size: " + ec.message()};
  if (size == 0) {
    if (creates) return Ok{};
    return Error{"db: " + path +
                 ": empty file (0 bytes), not a KickLab database (create one with replay "
                 "import); left unchanged"};
  }
  if (mode == OpenMode::kNew) {
    return Error{"db: " + path + ": already exists; give a new file to copy into; left unchanged"};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"db: " + path + ": cannot open for reading: " + std::strerror(errno)};
  char header[16] = {};
  in.read(header, sizeof header);
  if (!in || std::memcmp(header, "SQLite format 3", 16) != 0) {
    return Error{"db: " + path +
                 ": not a SQLite database (corrupt or foreign file); left unchanged"};
  }
  return Ok{};
}

// A URI for sqlite3_open_v2 naming `path` exactly: every byte other than letters and digits is
// percent-encoded, so '?', '#' and '%' in a file name stay part of it.
std::string fileUri(const std::string& path, const std::string& query) {
  static const char* const kHex = "0123456789ABCDEF";
  std::string uri = "file:";
  for (unsigned char c : path) {
    if (std::isalnum(c)) {
      uri += static_cast<char>(c);
    } else {
      uri += '%';
      uri += kHex[c >> 4];
      uri += kHex[c & 15];
    }
  }
  return uri + "?" + query;
}

// SQLite's rules for a WAL database opened read-only (https://sqlite.org/wal.html, "Read-Only
// Databases"): it can be read if the -shm and -wal files exist, or can be created, or the file
// is opened immutable. A plain read-only open creates -wal and -shm when they are missing (and
// leaves them), and fails in a read-only folder. So:
// - a -wal file exists: another connection is open, or a crash left committed pages in it; both
//   must be seen, so the file is opened read-only the ordinary way (with locks).
// - no -wal file: no connection is open and every committed page is in the main file, which is
//   then opened immutable (no locks, no -wal/-shm). A writer that opens the file while we read
//   writes its pages to its own new -wal; only a checkpoint of >1000 pages during our short read
//   could be seen half done, and then the read reports a problem instead of wrong numbers
//   (quick_check below) -- accepted for a command that only reads.
std::string readOnlyUri(const std::string& path) {
  std::error_code ec;
  const bool wal = std::filesystem::exists(path + "-wal", ec);
  return fileUri(path, wal ? "mode=ro" : "mode=ro&immutable=1");
}

// SQLite says a file is damaged or not a database (as opposed to: locked, read-only, missing).
bool corruptOrForeign(sqlite3* conn) {
  const int code = sqlite3_errcode(conn) & 0xff;
  return code == SQLITE_CORRUPT || code == SQLITE_NOTADB;
}

Result<std::int64_t> pragmaInt(Database::Impl& impl, const std::string& name) {
  auto s = impl.prepare("PRAGMA " + name, "read " + name);
  if (!s) return Error{s.error()};
  Query q(*s);
  if (q.step() != kRow) return impl.error("read " + name);
  return q.i64(0);
}

sqlite3* rawOf(const Database::Impl& impl) {
  return static_cast<const SqliteConnection&>(*impl.conn).raw();
}

}  // namespace

Result<int> storedVersion(Database::Impl& impl) {
  if (impl.dialect() == Dialect::kSqlite) {
    auto v = pragmaInt(impl, "user_version");
    if (!v) return Error{v.error()};
    return static_cast<int>(*v);
  }
  auto s = impl.prepare("SELECT max(version) FROM kicklab_schema", "read schema version");
  if (!s) return Error{s.error()};
  Query q(*s);
  if (q.step() != kRow) return impl.error("read schema version");
  return q.isNull(0) ? 0 : q.i32(0);
}

Status storeVersion(Database::Impl& impl, int version) {
  if (impl.dialect() == Dialect::kPostgres) {
    if (auto s = impl.run("DELETE FROM kicklab_schema", "set schema version"); !s) return s;
    return impl.run("INSERT INTO kicklab_schema(version) VALUES(" + std::to_string(version) + ")",
                    "set schema version");
  }
  if (auto s = impl.run("PRAGMA user_version=" + std::to_string(version), "set schema version"); !s)
    return s;
  return impl.run("PRAGMA application_id=" + std::to_string(kApplicationId), "set application id");
}

Result<std::unique_ptr<Database::Impl>> openSqlite(const std::string& path,
                                                   const OpenOptions& options, int& version,
                                                   bool& fresh) {
  if (auto file = checkFile(path, options.mode); !file) return Error{file.error()};
  const bool readOnly = options.mode == OpenMode::kReadOnly;
  if (readOnly && path == ":memory:") {
    return Error{"db: :memory: cannot be opened read-only (it would be empty)"};
  }
  auto impl = std::make_unique<Database::Impl>();
  impl->path = path;
  impl->readOnly = readOnly;
  sqlite3* raw = nullptr;
  const int rc = readOnly ? sqlite3_open_v2(readOnlyUri(path).c_str(), &raw,
                                            SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr)
                          : sqlite3_open_v2(path.c_str(), &raw,
                                            SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  impl->conn = std::make_unique<SqliteConnection>(raw);
  if (rc != SQLITE_OK) return impl->error("open");
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, options.busyTimeoutMs);
  // Only a file SQLite itself calls damaged is called corrupt: a valid file in a read-only
  // folder, or a locked one, is not.
  const auto readError = [&](const std::string& e) {
    return Error{e + (corruptOrForeign(rawOf(*impl)) ? " (corrupt or foreign file; left "
                                                       "unchanged)"
                                                     : " (left unchanged)")};
  };

  // Validate before changing anything: application id, schema version, integrity.
  auto appId = pragmaInt(*impl, "application_id");
  if (!appId) return readError(appId.error());
  auto stored = pragmaInt(*impl, "user_version");
  if (!stored) return readError(stored.error());
  auto objects = [&]() -> Result<std::int64_t> {
    auto s = impl->prepare("SELECT count(*) FROM sqlite_schema", "read schema");
    if (!s) return readError(s.error());
    Query q(*s);
    if (q.step() != kRow) return readError(impl->error("read schema").message);
    return q.i64(0);
  }();
  if (!objects) return Error{objects.error()};
  fresh = *appId == 0 && *stored == 0 && *objects == 0;
  version = static_cast<int>(*stored);
  if (fresh && options.mode != OpenMode::kCreate && options.mode != OpenMode::kNew) {
    return impl->error("open",
                       "an empty SQLite file, not a KickLab database (create one with replay "
                       "import); left unchanged");
  }
  if (!fresh && *appId != kApplicationId) {
    return impl->error("open", "not a KickLab database (foreign SQLite file, application_id " +
                                   std::to_string(*appId) + "); left unchanged");
  }
  if (!fresh && version <= options.schemaVersion) {
    auto s = impl->prepare("PRAGMA quick_check", "check integrity");
    if (!s) return Error{s.error() + " (corrupt file; left unchanged)"};
    Query q(*s);
    if (q.step() != kRow) return impl->error("check integrity", "corrupt file; left unchanged");
    if (q.text(0) != "ok") {
      return impl->error("check integrity", q.text(0) + "; corrupt file; left unchanged");
    }
  }
  if (version > options.schemaVersion) return impl;  // refused by the caller, unchanged

  if (path != ":memory:" && !readOnly) {
    if (auto s = impl->run("PRAGMA journal_mode=WAL", "enable WAL"); !s) return Error{s.error()};
  }
  if (auto s = impl->run("PRAGMA foreign_keys=ON", "enable foreign keys"); !s) {
    return Error{s.error()};
  }
  if (!readOnly) {
    if (auto s = impl->run(
            options.syncEveryCommit ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL",
            "set synchronous");
        !s) {
      return Error{s.error()};
    }
  }
  return impl;
}

}  // namespace kicklab::db::detail
