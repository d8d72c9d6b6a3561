#include "kicklab/db/database.h"

#include <algorithm>
#include <cctype>
#include <chrono>

#include "database_impl.h"
#include "kicklab/db/transaction.h"
#include "pg_connection.h"
#include "schema.h"

namespace kicklab::db {

namespace {

std::int64_t systemNowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

Result<detail::Statement*> Database::Impl::prepare(const std::string& sql,
                                                   const std::string& what) {
  detail::Statement* s = conn->prepare(sql);
  if (s == nullptr) return error(what);
  return s;
}

Error Database::Impl::error(const std::string& what) const {
  if (!conn) return error(what, "no connection");
  return error(what, conn->errorMessage());
}

Error Database::Impl::error(const std::string& what, const std::string& cause) const {
  return Error{"db: " + path + ": " + what + ": " + cause};
}

Status Database::Impl::run(const std::string& sql, const std::string& what) {
  if (!conn->run(sql)) return error(what);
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
  if (q.step() != detail::kDone) return error("append audit");
  return Ok{};
}

bool isServerUri(const std::string& spec) {
  return spec.rfind("postgresql://", 0) == 0 || spec.rfind("postgres://", 0) == 0;
}

namespace {

// "POSTGRESQL://", "Postgres://": meant as a server, but libpq reads the scheme in lower case only.
bool serverUriInOtherCase(const std::string& spec) {
  std::string head = spec.substr(0, 13);  // "postgresql://" is the longer scheme
  for (char& c : head) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return !isServerUri(spec) && isServerUri(head);
}

}  // namespace

Result<Database> Database::open(const std::string& path, const OpenOptions& options) {
  // A URI never shows with its password, whatever its form (it is not taken as a file name).
  if (serverUriInOtherCase(path))
    return Error{"db: " + detail::displayUri(path) +
                 ": write the scheme in lower case (postgresql://); libpq reads no other"};
  if (options.schemaVersion < 1 || options.schemaVersion > kSchemaVersion) {
    return Error{"db: " + (isServerUri(path) ? detail::displayUri(path) : path) +
                 ": cannot create schema version " + std::to_string(options.schemaVersion) +
                 " (this build knows 1.." + std::to_string(kSchemaVersion) + ")"};
  }
  int version = 0;
  bool fresh = false;
  auto opened = isServerUri(path) ? detail::openPostgres(path, options, version, fresh)
                                  : detail::openSqlite(path, options, version, fresh);
  if (!opened) return Error{opened.error()};
  std::unique_ptr<Impl> impl = std::move(*opened);
  impl->nowMs = options.nowMs ? options.nowMs : systemNowMs;
  if (version > options.schemaVersion) {
    return impl->error("open", "schema version " + std::to_string(version) +
                                   " is newer than this build supports (" +
                                   std::to_string(options.schemaVersion) +
                                   "); upgrade KickLab; left unchanged");
  }
  if (impl->readOnly && version < options.schemaVersion) {
    return impl->error("open", "schema version " + std::to_string(version) +
                                   " is older than this build's (" +
                                   std::to_string(options.schemaVersion) +
                                   "); a command that writes (e.g. replay sync) migrates it; left "
                                   "unchanged");
  }

  Database database(std::move(impl));
  if (version < options.schemaVersion) {
    if (auto s = database.migrate(options.schemaVersion, options.recordMigrations); !s)
      return Error{s.error()};
  }
  return database;
}

Status Database::migrate(int target, bool record) {
  Impl& im = *impl_;
  auto tx = begin();
  if (!tx) return Error{tx.error()};
  if (im.dialect() == detail::Dialect::kPostgres) {
    if (auto s = im.run("CREATE TABLE IF NOT EXISTS kicklab_schema(version BIGINT NOT NULL)",
                        "create schema version table");
        !s)
      return s;
  }
  // Another process may have migrated while we waited for the write lock.
  auto current = detail::storedVersion(im);
  if (!current) return Error{current.error()};
  if (*current > target) {
    return im.error("open", "schema version " + std::to_string(*current) +
                                " is newer than this build supports; left unchanged");
  }
  for (int v = *current; v < target; ++v) {
    for (const std::string& sql : detail::migrationSql(v, im.dialect())) {
      if (auto s = im.run(sql, "migrate to schema " + std::to_string(v + 1)); !s) return s;
    }
    if (!record) continue;
    if (auto s = im.audit("kicklab", "migrate", "schema", v + 1,
                          "schema version " + std::to_string(v + 1));
        !s) {
      return s;
    }
  }
  if (*current < target) {
    if (auto s = detail::storeVersion(im, target); !s) return s;
  }
  return tx->commit();
}

Database::Database(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Database::Database(Database&&) noexcept = default;
Database& Database::operator=(Database&&) noexcept = default;
Database::~Database() = default;

const std::string& Database::path() const {
  return impl_->path;
}

Result<int> Database::schemaVersion() {
  return detail::storedVersion(*impl_);
}

bool Database::isServer() const {
  return impl_->dialect() == detail::Dialect::kPostgres;
}

Status Database::integrityCheck() {
  // A PostgreSQL server keeps its own pages consistent; SQLite's file is checked here.
  if (isServer()) return Ok{};
  auto s = impl_->prepare("PRAGMA integrity_check", "check integrity");
  if (!s) return Error{s.error()};
  detail::Query q(*s);
  std::string problems;
  int rc = detail::kRow;
  while ((rc = q.step()) == detail::kRow) {
    const std::string line = q.text(0);
    if (line == "ok") continue;
    if (!problems.empty()) problems += "; ";
    problems += line;
  }
  if (rc != detail::kDone) return impl_->error("check integrity");
  if (!problems.empty()) return impl_->error("check integrity", problems);
  return Ok{};
}

Result<Transaction> Database::begin() {
  if (impl_->inTransaction()) {
    std::string name = "sp" + std::to_string(++impl_->savepointCounter);
    if (auto s = impl_->run("SAVEPOINT " + name, "begin savepoint"); !s) return Error{s.error()};
    return Transaction(this, std::move(name));
  }
  if (auto s = impl_->run(impl_->conn->beginSql(), "begin transaction"); !s) {
    return Error{s.error()};
  }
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
  if (auto s = impl.run(sql, "commit"); !s) {
    rollback();
    return s;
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
