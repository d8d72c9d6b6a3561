#include "kicklab/db/database.h"

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "database_impl.h"
#include "kicklab/db/transaction.h"
#include "schema.h"

namespace kicklab::db {

namespace {

std::int64_t systemNowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// What must hold of the file before SQLite sees it. A non-empty file that does not start with
// the SQLite header is refused here, so SQLite never gets a chance to write to it; only kCreate
// may make a new file or initialise a 0-byte one.
Status checkFile(const std::string& path, OpenMode mode) {
  if (path == ":memory:") return Ok{};
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    if (mode == OpenMode::kCreate) return Ok{};
    return Error{"db: " + path + ": no such database (create it with replay import)"};
  }
  if (!std::filesystem::is_regular_file(status))
    return Error{"db: " + path + ": not a regular file; left unchanged"};
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return Error{"db: " + path + ": cannot read file size: " + ec.message()};
  if (size == 0) {
    if (mode == OpenMode::kCreate) return Ok{};
    return Error{"db: " + path +
                 ": empty file (0 bytes), not a KickLab database (create one with replay "
                 "import); left unchanged"};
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
  detail::Query q(*s);
  const int rc = q.step();
  if (rc != SQLITE_ROW) return impl.error("read " + name);
  return q.i64(0);
}

}  // namespace

Result<sqlite3_stmt*> Database::Impl::prepare(const std::string& sql, const std::string& what) {
  if (auto it = cache.find(sql); it != cache.end()) return it->second.get();
  sqlite3_stmt* raw = nullptr;
  const int rc = sqlite3_prepare_v3(conn.get(), sql.c_str(), static_cast<int>(sql.size()),
                                    SQLITE_PREPARE_PERSISTENT, &raw, nullptr);
  detail::StatementHandle handle(raw);
  if (rc != SQLITE_OK || raw == nullptr) return error(what);
  auto [it, inserted] = cache.emplace(sql, std::move(handle));
  return it->second.get();
}

Error Database::Impl::error(const std::string& what) const {
  if (!conn) return error(what, "no connection");
  std::string cause = sqlite3_errmsg(conn.get());
  // An I/O error names the operating system's cause (no space left, file too large, ...).
  const int rc = sqlite3_extended_errcode(conn.get());
  if ((rc & 0xff) == SQLITE_IOERR || (rc & 0xff) == SQLITE_FULL) {
    if (const int sys = sqlite3_system_errno(conn.get()); sys != 0) {
      cause += std::string(" (") + std::strerror(sys) + ")";
    }
  }
  return error(what, cause);
}

Error Database::Impl::error(const std::string& what, const std::string& cause) const {
  return Error{"db: " + path + ": " + what + ": " + cause};
}

Status Database::Impl::run(const std::string& sql, const std::string& what) {
  // Statements run once (DDL, PRAGMA) are prepared, stepped and finalised without caching.
  sqlite3_stmt* raw = nullptr;
  const int rc =
      sqlite3_prepare_v2(conn.get(), sql.c_str(), static_cast<int>(sql.size()), &raw, nullptr);
  detail::StatementHandle handle(raw);
  if (rc != SQLITE_OK) return error(what);
  if (raw == nullptr) return Ok{};
  int step = SQLITE_ROW;
  while ((step = sqlite3_step(raw)) == SQLITE_ROW) {
  }
  if (step != SQLITE_DONE) return error(what);
  return Ok{};
}

Status Database::Impl::audit(const std::string& actor, const std::string& action,
                             const std::string& entity, std::int64_t entityId,
                             const std::string& detail) {
  auto s = prepare(
      "INSERT INTO audit(at_ms, actor, action, entity, entity_id, detail) VALUES(?,?,?,?,?,?)",
      "append audit");
  if (!s) return Error{s.error()};
  detail::Query q(*s);
  q.bind(1, nowMs())
      .bind(2, actor)
      .bind(3, action)
      .bind(4, entity)
      .bind(5, entityId)
      .bind(6, detail);
  if (q.step() != SQLITE_DONE) return error("append audit");
  return Ok{};
}

Result<Database> Database::open(const std::string& path, const OpenOptions& options) {
  if (options.schemaVersion < 1 || options.schemaVersion > kSchemaVersion) {
    return Error{"db: " + path + ": cannot create schema version " +
                 std::to_string(options.schemaVersion) + " (this build knows 1.." +
                 std::to_string(kSchemaVersion) + ")"};
  }
  if (auto file = checkFile(path, options.mode); !file) return Error{file.error()};
  const bool readOnly = options.mode == OpenMode::kReadOnly;
  if (readOnly && path == ":memory:") {
    return Error{"db: :memory: cannot be opened read-only (it would be empty)"};
  }

  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->nowMs = options.nowMs ? options.nowMs : systemNowMs;
  sqlite3* raw = nullptr;
  const int rc = readOnly ? sqlite3_open_v2(readOnlyUri(path).c_str(), &raw,
                                            SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr)
                          : sqlite3_open_v2(path.c_str(), &raw,
                                            SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  impl->conn.reset(raw);
  if (rc != SQLITE_OK) return impl->error("open");
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, options.busyTimeoutMs);
  // Only a file SQLite itself calls damaged is called corrupt: a valid file in a read-only
  // folder, or a locked one, is not.
  const auto readError = [&](const std::string& e) {
    return Error{e + (corruptOrForeign(impl->conn.get()) ? " (corrupt or foreign file; left "
                                                           "unchanged)"
                                                         : " (left unchanged)")};
  };

  // Validate before changing anything: application id, schema version, integrity.
  auto appId = pragmaInt(*impl, "application_id");
  if (!appId) return readError(appId.error());
  auto version = pragmaInt(*impl, "user_version");
  if (!version) return readError(version.error());
  auto objects = [&]() -> Result<std::int64_t> {
    auto s = impl->prepare("SELECT count(*) FROM sqlite_schema", "read schema");
    if (!s) return readError(s.error());
    detail::Query q(*s);
    if (q.step() != SQLITE_ROW) return readError(impl->error("read schema").message);
    return q.i64(0);
  }();
  if (!objects) return Error{objects.error()};
  const bool fresh = *appId == 0 && *version == 0 && *objects == 0;
  if (fresh && options.mode != OpenMode::kCreate) {
    return impl->error("open",
                       "an empty SQLite file, not a KickLab database (create one with replay "
                       "import); left unchanged");
  }
  if (!fresh && *appId != detail::kApplicationId) {
    return impl->error("open", "not a KickLab database (foreign SQLite file, application_id " +
                                   std::to_string(*appId) + "); left unchanged");
  }
  if (*version > options.schemaVersion) {
    return impl->error("open", "schema version " + std::to_string(*version) +
                                   " is newer than this build supports (" +
                                   std::to_string(options.schemaVersion) +
                                   "); upgrade KickLab; left unchanged");
  }
  if (readOnly && *version < options.schemaVersion) {
    return impl->error("open", "schema version " + std::to_string(*version) +
                                   " is older than this build's (" +
                                   std::to_string(options.schemaVersion) +
                                   "); a command that writes (e.g. replay sync) migrates it; left "
                                   "unchanged");
  }
  if (!fresh) {
    auto s = impl->prepare("PRAGMA quick_check", "check integrity");
    if (!s) return Error{s.error() + " (corrupt file; left unchanged)"};
    detail::Query q(*s);
    const int step = q.step();
    if (step != SQLITE_ROW) return impl->error("check integrity", "corrupt file; left unchanged");
    if (q.text(0) != "ok") {
      return impl->error("check integrity", q.text(0) + "; corrupt file; left unchanged");
    }
  }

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

  Database database(std::move(impl));
  Impl& im = *database.impl_;
  if (*version < options.schemaVersion) {
    auto tx = database.begin();
    if (!tx) return Error{tx.error()};
    // Another process may have migrated while we waited for the write lock.
    auto current = pragmaInt(im, "user_version");
    if (!current) return Error{current.error()};
    const auto& steps = detail::migrationSteps();
    for (int v = static_cast<int>(*current); v < options.schemaVersion; ++v) {
      for (std::string_view sql : steps[static_cast<std::size_t>(v)]) {
        if (auto s = im.run(std::string(sql), "migrate to schema " + std::to_string(v + 1)); !s) {
          return Error{s.error()};
        }
      }
      if (auto s = im.audit("kicklab", "migrate", "schema", v + 1,
                            "schema version " + std::to_string(v + 1));
          !s) {
        return Error{s.error()};
      }
    }
    if (*current < options.schemaVersion) {
      if (auto s = im.run("PRAGMA user_version=" + std::to_string(options.schemaVersion),
                          "set schema version");
          !s) {
        return Error{s.error()};
      }
      if (auto s = im.run("PRAGMA application_id=" + std::to_string(detail::kApplicationId),
                          "set application id");
          !s) {
        return Error{s.error()};
      }
    }
    if (auto s = tx->commit(); !s) return Error{s.error()};
  }
  return database;
}

Database::Database(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Database::Database(Database&&) noexcept = default;
Database& Database::operator=(Database&&) noexcept = default;
Database::~Database() {
  if (impl_) impl_->cache.clear();  // finalise statements before closing the connection
}

const std::string& Database::path() const {
  return impl_->path;
}

Result<int> Database::schemaVersion() {
  auto v = pragmaInt(*impl_, "user_version");
  if (!v) return Error{v.error()};
  return static_cast<int>(*v);
}

Status Database::integrityCheck() {
  auto s = impl_->prepare("PRAGMA integrity_check", "check integrity");
  if (!s) return Error{s.error()};
  detail::Query q(*s);
  std::string problems;
  int rc = SQLITE_ROW;
  while ((rc = q.step()) == SQLITE_ROW) {
    const std::string line = q.text(0);
    if (line == "ok") continue;
    if (!problems.empty()) problems += "; ";
    problems += line;
  }
  if (rc != SQLITE_DONE) return impl_->error("check integrity");
  if (!problems.empty()) return impl_->error("check integrity", problems);
  return Ok{};
}

Result<Transaction> Database::begin() {
  if (impl_->inTransaction()) {
    std::string name = "sp" + std::to_string(++impl_->savepointCounter);
    if (auto s = impl_->run("SAVEPOINT " + name, "begin savepoint"); !s) return Error{s.error()};
    return Transaction(this, std::move(name));
  }
  auto s = impl_->prepare("BEGIN IMMEDIATE", "begin transaction");
  if (!s) return Error{s.error()};
  detail::Query q(*s);
  if (q.step() != SQLITE_DONE) return impl_->error("begin transaction");
  return Transaction(this, {});
}

// --- Transaction ---

Transaction::Transaction(Database* db, std::string savepoint)
    : db_(db), savepoint_(std::move(savepoint)) {}

Transaction::Transaction(Transaction&& other) noexcept
    : db_(other.db_), savepoint_(std::move(other.savepoint_)), open_(other.open_) {
  other.open_ = false;
}

Transaction::~Transaction() {
  if (open_) rollback();
}

Status Transaction::commit() {
  if (!open_) return Error{"db: " + db_->path() + ": commit: transaction is not open"};
  auto& impl = *db_->impl_;
  const std::string sql = savepoint_.empty() ? "COMMIT" : "RELEASE " + savepoint_;
  auto s = impl.prepare(sql, "commit");
  if (!s) {
    rollback();
    return Error{s.error()};
  }
  int rc = SQLITE_OK;
  {
    detail::Query q(*s);
    rc = q.step();
  }
  if (rc != SQLITE_DONE) {
    Error e = impl.error("commit");
    rollback();
    return e;
  }
  open_ = false;
  return Ok{};
}

void Transaction::rollback() {
  if (!open_) return;
  open_ = false;
  auto& impl = *db_->impl_;
  if (savepoint_.empty()) {
    if (impl.inTransaction()) (void)impl.run("ROLLBACK", "rollback");
  } else {
    (void)impl.run("ROLLBACK TO " + savepoint_, "rollback savepoint");
    (void)impl.run("RELEASE " + savepoint_, "release savepoint");
  }
}

std::string toString(LabelGroup group) {
  switch (group) {
    case LabelGroup::kBasis:
      return "basis";
    case LabelGroup::kSituation:
      return "situation";
    case LabelGroup::kResult:
      return "result";
  }
  return "basis";
}

Result<LabelGroup> parseLabelGroup(const std::string& text) {
  if (text == "basis") return LabelGroup::kBasis;
  if (text == "situation") return LabelGroup::kSituation;
  if (text == "result") return LabelGroup::kResult;
  return Error{"unknown label group '" + text + "' (expected basis, situation or result)"};
}

}  // namespace kicklab::db
