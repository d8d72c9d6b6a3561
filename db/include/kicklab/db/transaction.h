#pragma once
// Transaction guard: BEGIN IMMEDIATE on construction (a SAVEPOINT when a transaction is already
// open), ROLLBACK in the destructor unless commit() succeeded. Move-only; the Database must
// outlive the guard. Obtain one with Database::begin().

#include <string>

#include "kicklab/db/result.h"

namespace kicklab::db {

class Database;

class Transaction {
 public:
  Transaction(Transaction&& other) noexcept;
  Transaction& operator=(Transaction&&) = delete;
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();

  /// Commits (or releases the savepoint). After an error the transaction is rolled back.
  Status commit();
  /// Rolls back now; the destructor then does nothing.
  void rollback();

 private:
  friend class Database;
  Transaction(Database* db, std::string savepoint);
  Database* db_;
  std::string savepoint_;  ///< empty for a top-level transaction
  bool open_ = true;
};

}  // namespace kicklab::db
