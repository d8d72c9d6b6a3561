// Other writers' changes: LISTEN/NOTIFY on PostgreSQL, PRAGMA data_version on SQLite.

#include "database_impl.h"
#include "kicklab/db/database.h"
#include "pg_connection.h"

namespace kicklab::db {

namespace {

constexpr const char* kChannel = "kicklab_changes";

Result<std::int64_t> dataVersion(Database::Impl& impl) {
  auto s = impl.prepare("PRAGMA data_version", "read data version");
  if (!s) return Error{s.error()};
  detail::Query q(*s);
  if (q.step() != detail::kRow) return impl.error("read data version");
  return q.i64(0);
}

}  // namespace

Status Database::watchChanges() {
  if (impl_->pg != nullptr) {
    if (!impl_->pg->listen(kChannel)) return impl_->error("listen for changes");
    return Ok{};
  }
  auto v = dataVersion(*impl_);
  if (!v) return Error{v.error()};
  impl_->dataVersion = *v;
  return Ok{};
}

int Database::changeSocket() const {
  return impl_->pg != nullptr ? impl_->pg->socket() : -1;
}

Result<bool> Database::othersChanged() {
  if (impl_->pg != nullptr) {
    const int n = impl_->pg->takeNotifications();
    if (n < 0) return impl_->error("watch for changes");
    return n > 0;
  }
  auto v = dataVersion(*impl_);
  if (!v) return Error{v.error()};
  const bool changed = impl_->dataVersion >= 0 && *v != impl_->dataVersion;
  impl_->dataVersion = *v;
  return changed;
}

}  // namespace kicklab::db
