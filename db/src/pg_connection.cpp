#include "pg_connection.h"

#include <libpq-fe.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <map>
#include <optional>
#include <vector>

#include "schema.h"

namespace kicklab::db::detail {

namespace {

// Type OIDs of the parameters KickLab binds (PostgreSQL's catalog, src/include/catalog/
// pg_type.dat: int8 20, float8 701, text 25); 0 lets the server infer (a NULL).
constexpr Oid kInt8 = 20, kFloat8 = 701, kText = 25;
// Result column types read as numbers: int2 21, int4 23, int8 20; float4 700, float8 701,
// numeric 1700.
bool integerType(Oid t) {
  return t == 20 || t == 21 || t == 23;
}
bool realType(Oid t) {
  return t == 700 || t == 701 || t == 1700;
}

// libpq's messages can span lines ("...failed: ...\n\tIs the server running...?\n"); KickLab
// reports errors on one line.
std::string oneLine(const char* message) {
  std::string out;
  bool space = false;
  for (const char* p = message == nullptr ? "" : message; *p != '\0'; ++p) {
    const bool ws = *p == '\n' || *p == '\t' || *p == '\r' || *p == ' ';
    if (ws) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += *p;
  }
  return out.empty() ? "unknown error" : out;
}

void ignoreNotice(void*, const char*) {}

// The password file libpq would read ($PGPASSFILE, else ~/.pgpass) when libpq would refuse it
// with a warning of its own: "<path> is not a plain file" or "<path> has group or world access
// (chmod 0600 it)"; "" when it is usable or absent.
std::string unusablePasswordFile() {
  std::string path;
  if (const char* env = std::getenv("PGPASSFILE"); env != nullptr && *env != '\0') {
    path = env;
  } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    path = std::string(home) + "/.pgpass";
  } else if (const passwd* pw = ::getpwuid(::getuid()); pw != nullptr) {
    path = std::string(pw->pw_dir) + "/.pgpass";
  } else {
    return "";
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";
  if (!S_ISREG(st.st_mode)) return path + " is not a plain file";
  if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0)
    return path + " has group or world access (chmod 0600 it)";
  return "";
}

}  // namespace

std::string toPostgresPlaceholders(const std::string& sql, int& params) {
  std::string out;
  out.reserve(sql.size() + 8);
  params = 0;
  int next = 0;
  for (std::size_t i = 0; i < sql.size(); ++i) {
    if (sql[i] != '?') {
      out += sql[i];
      continue;
    }
    std::size_t j = i + 1;
    while (j < sql.size() && sql[j] >= '0' && sql[j] <= '9') ++j;
    int n = 0;
    if (j > i + 1) {
      std::from_chars(sql.data() + i + 1, sql.data() + j, n);
      i = j - 1;
    } else {
      n = ++next;
    }
    out += '$' + std::to_string(n);
    params = std::max(params, n);
  }
  return out;
}

struct PgConnection::State {
  PGconn* conn = nullptr;
  std::string uri;
  bool readOnly = false;
  std::vector<std::string> channels;
  std::map<std::string, std::unique_ptr<Statement>, std::less<>> cache;
  int nextName = 0;
  bool reconnected = false;
};

class PgStatement final : public Statement {
 public:
  PgStatement(PgConnection* owner, const std::string& sql) : owner_(owner) {
    sql_ = toPostgresPlaceholders(sql, params_);
    values_.resize(static_cast<std::size_t>(params_));
    types_.assign(static_cast<std::size_t>(params_), 0);
  }
  ~PgStatement() override { PQclear(result_); }
  PgStatement(const PgStatement&) = delete;
  PgStatement& operator=(const PgStatement&) = delete;

  void bindInt(int i, std::int64_t v) override { set(i, std::to_string(v), kInt8); }
  void bindDouble(int i, double v) override {
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest round trip
    set(i, std::string(buf, ec == std::errc() ? end : buf), kFloat8);
  }
  void bindText(int i, const std::string& v) override { set(i, v, kText); }
  void bindNull(int i) override {
    if (i < 1 || i > params_) return;
    values_[static_cast<std::size_t>(i - 1)].reset();
    types_[static_cast<std::size_t>(i - 1)] = 0;
  }

  int step() override {
    if (result_ == nullptr) {
      if (!execute()) return kError;
      row_ = 0;
    } else {
      ++row_;
    }
    return row_ < PQntuples(result_) ? kRow : kDone;
  }
  void reset() override {
    PQclear(result_);
    result_ = nullptr;
    row_ = -1;
    for (auto& v : values_) v.reset();
    types_.assign(types_.size(), 0);
  }
  bool isNull(int col) const override { return PQgetisnull(result_, row_, col) != 0; }
  std::int64_t i64(int col) const override {
    const char* p = PQgetvalue(result_, row_, col);
    std::int64_t v = 0;
    std::from_chars(p, p + PQgetlength(result_, row_, col), v);
    return v;
  }
  double f64(int col) const override {
    const char* p = PQgetvalue(result_, row_, col);
    double v = 0;
    std::from_chars(p, p + PQgetlength(result_, row_, col), v);
    return v;
  }
  std::string text(int col) const override {
    if (PQgetisnull(result_, row_, col) != 0) return {};
    return std::string(PQgetvalue(result_, row_, col),
                       static_cast<std::size_t>(PQgetlength(result_, row_, col)));
  }
  bool isInteger(int col) const override {
    return !isNull(col) && integerType(PQftype(result_, col));
  }
  bool isReal(int col) const override { return !isNull(col) && realType(PQftype(result_, col)); }

  /// The server forgot its prepared statements (a new session).
  void forgetPrepared() { prepared_.clear(); }

 private:
  void set(int i, std::string v, Oid type) {
    if (i < 1 || i > params_) return;
    values_[static_cast<std::size_t>(i - 1)] = std::move(v);
    types_[static_cast<std::size_t>(i - 1)] = type;
  }

  // Prepares (once per parameter-type signature) and executes; retries once on a fresh
  // connection when the connection was lost outside a transaction.
  bool execute() {
    if (!owner_->ensureConnected()) return false;
    for (int attempt = 0; attempt < 2; ++attempt) {
      PGconn* conn = owner_->s_->conn;
      const bool idle = PQtransactionStatus(conn) == PQTRANS_IDLE;
      if (executeOnce(conn)) return true;
      if (attempt > 0 || !idle || PQstatus(conn) != CONNECTION_BAD) return false;
      if (!owner_->reconnect()) return false;
    }
    return false;
  }

  bool executeOnce(PGconn* conn) {
    std::string signature;
    for (Oid t : types_) signature += std::to_string(t) + ',';
    auto it = prepared_.find(signature);
    if (it == prepared_.end()) {
      const std::string name = "kl" + std::to_string(++owner_->s_->nextName);
      PGresult* r = PQprepare(conn, name.c_str(), sql_.c_str(), params_, types_.data());
      const bool ok = PQresultStatus(r) == PGRES_COMMAND_OK;
      if (!ok) owner_->fail(r);
      PQclear(r);
      if (!ok) return false;
      it = prepared_.emplace(signature, name).first;
    }
    std::vector<const char*> values(values_.size(), nullptr);
    for (std::size_t k = 0; k < values_.size(); ++k)
      if (values_[k]) values[k] = values_[k]->c_str();
    result_ = PQexecPrepared(conn, it->second.c_str(), params_, values.data(), nullptr, nullptr, 0);
    const ExecStatusType status = PQresultStatus(result_);
    if (status != PGRES_TUPLES_OK && status != PGRES_COMMAND_OK) {
      owner_->fail(result_);
      PQclear(result_);
      result_ = nullptr;
      return false;
    }
    const char* tuples = PQcmdTuples(result_);
    owner_->changes_ = std::strtoll(tuples, nullptr, 10);
    return true;
  }

  PgConnection* owner_;
  std::string sql_;
  int params_ = 0;
  std::vector<std::optional<std::string>> values_;
  std::vector<Oid> types_;
  std::map<std::string, std::string> prepared_;
  PGresult* result_ = nullptr;
  int row_ = -1;
};

namespace {

// The URI's options by keyword (only those given); `valid` false when libpq cannot parse it.
std::map<std::string, std::string> uriOptions(const std::string& uri, bool& valid) {
  std::map<std::string, std::string> out;
  PQconninfoOption* options = PQconninfoParse(uri.c_str(), nullptr);
  valid = options != nullptr;
  if (options == nullptr) return out;
  for (PQconninfoOption* o = options; o->keyword != nullptr; ++o) {
    if (o->val != nullptr && *o->val != '\0') out[o->keyword] = o->val;
  }
  PQconninfoFree(options);
  return out;
}

// `text` with every password it may hold masked, by its form alone (for a URI libpq cannot
// parse): the part after ':' in the user info of "scheme://user:password@host", and the value
// of a "password=" option (URI query or key/value form), up to '&', a space or the end.
std::string maskedCredentials(std::string text) {
  if (const auto scheme = text.find("://"); scheme != std::string::npos) {
    const auto authorityEnd = text.find_first_of("/?#", scheme + 3);
    const auto at = text.rfind('@', authorityEnd == std::string::npos ? text.size() : authorityEnd);
    if (at != std::string::npos && at > scheme + 3) {
      const auto colon = text.find(':', scheme + 3);
      if (colon != std::string::npos && colon < at) text.replace(colon + 1, at - colon - 1, "***");
    }
  }
  for (std::size_t from = 0;;) {
    // libpq's keywords are lower case; PASSWORD= in a URI it cannot parse is masked as well.
    std::size_t key = std::string::npos;
    for (std::size_t i = from; i + 9 <= text.size() && key == std::string::npos; ++i) {
      bool same = true;
      for (std::size_t k = 0; k < 9 && same; ++k)
        same = std::tolower(static_cast<unsigned char>(text[i + k])) == "password="[k];
      if (same) key = i;
    }
    if (key == std::string::npos) break;
    const std::size_t value = key + 9;
    const auto end = text.find_first_of("& \t", value);
    text.replace(value, (end == std::string::npos ? text.size() : end) - value, "***");
    from = value + 3;
  }
  return text;
}

}  // namespace

std::string displayUri(const std::string& uri) {
  bool valid = false;
  auto options = uriOptions(uri, valid);
  if (!valid) return maskedCredentials(uri);
  if (options.count("password") == 0) return maskedCredentials(uri);
  std::string shown = "postgresql://";
  if (options.count("user") > 0) shown += options["user"] + "@";
  if (options.count("host") > 0) shown += options["host"];
  if (options.count("port") > 0) shown += ":" + options["port"];
  return shown + "/" + options["dbname"] + " (password not shown)";
}

Result<std::unique_ptr<PgConnection>> PgConnection::connect(const std::string& uri, bool readOnly) {
  bool valid = false;
  const auto options = uriOptions(uri, valid);
  if (!valid) return Error{"not a valid PostgreSQL connection URI"};
  if (options.count("password") > 0) {
    return Error{
        "the connection URI carries a password, which KickLab refuses to take (it would show in "
        "shell history and process lists); put it in ~/.pgpass or PGPASSFILE, or use a service "
        "file"};
  }
  auto state = std::make_unique<State>();
  state->uri = uri;
  state->readOnly = readOnly;
  auto conn = std::unique_ptr<PgConnection>(new PgConnection(std::move(state)));
  if (!conn->open()) return Error{conn->error_};
  return conn;
}

PgConnection::PgConnection(std::unique_ptr<State> state) : s_(std::move(state)) {}

PgConnection::~PgConnection() {
  s_->cache.clear();
  PQfinish(s_->conn);
}

bool PgConnection::open() {
  // Keywords before "dbname" are defaults the URI may override (expand_dbname).
  std::vector<const char*> keys = {"connect_timeout", "fallback_application_name"};
  std::vector<const char*> values = {"10", "kicklab"};
  // libpq would print its own "WARNING: password file ..." to stderr and then ignore the
  // file; KickLab passes a file that does not exist instead (libpq skips that silently) and
  // names the unusable one when the connection fails.
  const std::string unusable = unusablePasswordFile();
  if (!unusable.empty()) {
    keys.push_back("passfile");
    values.push_back("/nonexistent/kicklab-unusable-password-file");
  }
  keys.push_back("dbname");
  values.push_back(s_->uri.c_str());
  keys.push_back(nullptr);
  values.push_back(nullptr);
  PQfinish(s_->conn);
  s_->conn = PQconnectdbParams(keys.data(), values.data(), 1);
  if (s_->conn == nullptr || PQstatus(s_->conn) != CONNECTION_OK) {
    error_ = oneLine(s_->conn == nullptr ? "out of memory" : PQerrorMessage(s_->conn));
    if (!unusable.empty()) error_ += " (" + unusable + ", so it was not used)";
    return false;
  }
  return configure();
}

bool PgConnection::configure() {
  PQsetNoticeProcessor(s_->conn, ignoreNotice, nullptr);
  // extra_float_digits 3: every float8 is sent in a form that reads back exactly (the default
  // since PostgreSQL 12, set for older servers).
  std::string settings = "SET client_encoding = 'UTF8'; SET extra_float_digits = 3";
  if (s_->readOnly) settings += "; SET default_transaction_read_only = on";
  for (const auto& c : s_->channels) settings += "; LISTEN " + c;
  PGresult* r = PQexec(s_->conn, settings.c_str());
  const bool ok = PQresultStatus(r) == PGRES_COMMAND_OK;
  if (!ok) fail(r);
  PQclear(r);
  return ok;
}

bool PgConnection::reconnect() {
  for (auto& [sql, st] : s_->cache) static_cast<PgStatement*>(st.get())->forgetPrepared();
  PQreset(s_->conn);
  if (PQstatus(s_->conn) != CONNECTION_OK) {
    error_ = "connection to the server lost and not re-established: " +
             oneLine(PQerrorMessage(s_->conn));
    return false;
  }
  s_->reconnected = true;
  return configure();
}

bool PgConnection::ensureConnected() {
  // A connection lost earlier (and not re-established then) is tried again before a statement;
  // a transaction it held is gone, so this only happens between transactions.
  if (PQstatus(s_->conn) != CONNECTION_BAD) return true;
  return reconnect();
}

void PgConnection::fail(const PGresult* result) {
  const char* m = result == nullptr ? nullptr : PQresultErrorMessage(result);
  if (m == nullptr || *m == '\0') m = PQerrorMessage(s_->conn);
  error_ = oneLine(m);
  if (PQstatus(s_->conn) == CONNECTION_BAD) error_ = "connection to the server lost: " + error_;
}

Statement* PgConnection::prepare(const std::string& sql) {
  if (auto it = s_->cache.find(sql); it != s_->cache.end()) return it->second.get();
  auto [it, inserted] = s_->cache.emplace(sql, std::make_unique<PgStatement>(this, sql));
  return it->second.get();
}

bool PgConnection::run(const std::string& sql) {
  // COMMIT of a failed transaction "succeeds" as a ROLLBACK; KickLab calls that an error.
  if (PQtransactionStatus(s_->conn) == PQTRANS_INERROR &&
      (sql.rfind("COMMIT", 0) == 0 || sql.rfind("RELEASE", 0) == 0)) {
    error_ = "the transaction failed earlier and was rolled back";
    return false;
  }
  if (!ensureConnected()) return false;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const bool idle = PQtransactionStatus(s_->conn) == PQTRANS_IDLE;
    PGresult* r = PQexec(s_->conn, sql.c_str());
    const ExecStatusType status = PQresultStatus(r);
    const bool ok = status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK;
    if (ok) changes_ = std::strtoll(PQcmdTuples(r), nullptr, 10);
    if (!ok) fail(r);
    PQclear(r);
    if (ok) return true;
    if (attempt > 0 || !idle || PQstatus(s_->conn) != CONNECTION_BAD) return false;
    if (!reconnect()) return false;
  }
  return false;
}

bool PgConnection::inTransaction() const {
  const PGTransactionStatusType t = PQtransactionStatus(s_->conn);
  return t == PQTRANS_INTRANS || t == PQTRANS_INERROR || t == PQTRANS_ACTIVE;
}

std::string PgConnection::beginSql() const {
  // One advisory lock per database serialises writers as SQLite's write lock does, so the
  // read-check-write steps of a label change see each other's commits.
  return "BEGIN; SELECT pg_advisory_xact_lock(" + std::to_string(kApplicationId) + ")";
}

bool PgConnection::listen(const std::string& channel) {
  if (!run("LISTEN " + channel)) return false;
  s_->channels.push_back(channel);
  return true;
}

int PgConnection::socket() const {
  return PQsocket(s_->conn);
}

int PgConnection::takeNotifications() {
  int count = 0;
  if (PQstatus(s_->conn) == CONNECTION_OK && PQconsumeInput(s_->conn) == 0) {
    error_ = "connection to the server lost: " + oneLine(PQerrorMessage(s_->conn));
  }
  if (PQstatus(s_->conn) != CONNECTION_OK) {
    if (!reconnect()) return -1;
  }
  if (s_->reconnected) {
    s_->reconnected = false;
    ++count;
  }
  while (PGnotify* n = PQnotifies(s_->conn)) {
    ++count;
    PQfreemem(n);
  }
  return count;
}

}  // namespace kicklab::db::detail
