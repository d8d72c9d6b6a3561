// Opening a PostgreSQL database: connect through libpq, then check what the database holds
// (a KickLab schema, nothing, or another application's tables) before anything is written.

#include "database_impl.h"
#include "pg_connection.h"
#include "schema.h"

namespace kicklab::db::detail {

namespace {

Result<std::int64_t> count(Database::Impl& impl, const std::string& sql, const std::string& what) {
  auto s = impl.prepare(sql, what);
  if (!s) return Error{s.error()};
  Query q(*s);
  if (q.step() != kRow) return impl.error(what);
  return q.i64(0);
}

}  // namespace

Result<std::unique_ptr<Database::Impl>> openPostgres(const std::string& uri,
                                                     const OpenOptions& options, int& version,
                                                     bool& fresh) {
  auto impl = std::make_unique<Database::Impl>();
  impl->path = displayUri(uri);
  impl->readOnly = options.mode == OpenMode::kReadOnly;
  auto conn = PgConnection::connect(uri, impl->readOnly);
  if (!conn) return impl->error("connect", conn.error());
  impl->pg = conn->get();
  impl->conn = std::move(*conn);

  const std::string inSchema =
      "SELECT count(*) FROM pg_catalog.pg_tables WHERE schemaname = current_schema()";
  auto kicklab = count(*impl, inSchema + " AND tablename = 'kicklab_schema'", "read schema");
  if (!kicklab) return Error{kicklab.error()};
  auto tables = count(*impl, inSchema, "read schema");
  if (!tables) return Error{tables.error()};
  if (*kicklab == 0) {
    if (*tables > 0) {
      return impl->error("open", "not a KickLab database (" + std::to_string(*tables) +
                                     " tables of another application and no kicklab_schema); "
                                     "left unchanged");
    }
    if (options.mode != OpenMode::kCreate && options.mode != OpenMode::kNew) {
      return impl->error("open",
                         "an empty database, not a KickLab database (create one with replay "
                         "import); left unchanged");
    }
    fresh = true;
    version = 0;
    return impl;
  }
  fresh = false;
  if (options.mode == OpenMode::kNew) {
    auto rows = count(*impl,
                      "SELECT (SELECT count(*) FROM games) + (SELECT count(*) FROM label_schemes) "
                      "+ (SELECT count(*) FROM audit)",
                      "read schema");
    if (!rows) return Error{rows.error()};
    if (*rows > 0) {
      return impl->error("open",
                         "already holds a KickLab database; give a new, empty database to copy "
                         "into; left unchanged");
    }
  }
  auto stored = storedVersion(*impl);
  if (!stored) return Error{stored.error()};
  version = *stored;
  return impl;
}

}  // namespace kicklab::db::detail

namespace kicklab::db {

namespace {

// A connection to `uri` wrapped for detail::count and Impl::run, outside any Database.
Result<std::unique_ptr<Database::Impl>> connectTo(const std::string& uri, bool readOnly) {
  auto conn = detail::PgConnection::connect(uri, readOnly);
  if (!conn) return Error{detail::displayUri(uri) + ": connect: " + conn.error()};
  auto impl = std::make_unique<Database::Impl>();
  impl->path = detail::displayUri(uri);
  impl->pg = conn->get();
  impl->conn = std::move(*conn);
  return impl;
}

}  // namespace

Result<bool> serverDatabaseIsEmpty(const std::string& uri) {
  auto connected = connectTo(uri, true);
  if (!connected) return Error{connected.error()};
  Database::Impl& impl = **connected;
  auto tables = detail::count(impl,
                              "SELECT count(*) FROM pg_catalog.pg_tables WHERE schemaname = "
                              "current_schema()",
                              "read schema");
  if (!tables) return Error{tables.error()};
  return *tables == 0;
}

Status uninitialiseServer(const std::string& uri) {
  auto connected = connectTo(uri, false);
  if (!connected) return Error{connected.error()};
  Database::Impl& impl = **connected;
  if (auto s = impl.run("BEGIN", "uninitialise"); !s) return s;
  // Locks the tables first, so that no other client writes between the check and the drop.
  if (auto s = impl.run("LOCK TABLE games, label_schemes, audit IN ACCESS EXCLUSIVE MODE",
                        "uninitialise");
      !s)
    return s;
  auto rows =
      detail::count(impl,
                    "SELECT (SELECT count(*) FROM games) + (SELECT count(*) FROM label_schemes) + "
                    "(SELECT count(*) FROM audit WHERE action <> 'migrate')",
                    "uninitialise");
  if (!rows) return Error{rows.error()};
  if (*rows > 0) {
    (void)impl.run("ROLLBACK", "uninitialise");
    return impl.error("uninitialise", "it holds data now; left initialised");
  }
  std::string tables = "kicklab_schema";
  for (std::string_view t : detail::tablesInOrder()) tables += ", " + std::string(t);
  for (const std::string& sql :
       {"DROP TABLE " + tables + " CASCADE",
        std::string("DROP FUNCTION IF EXISTS kicklab_audit_append_only() CASCADE"),
        std::string("DROP FUNCTION IF EXISTS kicklab_notify_change() CASCADE"),
        std::string("COMMIT")}) {
    if (auto s = impl.run(sql, "uninitialise"); !s) {
      (void)impl.run("ROLLBACK", "uninitialise");
      return s;
    }
  }
  return Ok{};
}

}  // namespace kicklab::db
