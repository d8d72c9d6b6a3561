// `replay db copy|dump`: a whole database between SQLite and a PostgreSQL server, and its
// canonical dump (to compare two databases byte for byte).

#include <fstream>
#include <iostream>

#include "commands.h"
#include "created_files.h"
#include "kicklab/db/copy.h"
#include "kicklab/db/database.h"

namespace kicklab::cli {

void addDbCommand(CLI::App& app, int& exitCode) {
  auto* dbCmd = app.add_subcommand(
      "db", "Copy a whole database between SQLite and PostgreSQL, or dump every row");
  dbCmd->require_subcommand(1);

  struct CopyOptions {
    std::string source, destination;
  };
  auto copy = std::make_shared<CopyOptions>();
  auto* cp = dbCmd->add_subcommand(
      "copy", "Copy every row (ids, labels, suggestions, audit) into a new database");
  cp->add_option("SRC", copy->source, "Database file or postgresql:// URI (read only)")
      ->required()
      ->check(keptDatabase());
  cp->add_option("DST", copy->destination,
                 "New database: a missing or 0-byte file, or an empty server database")
      ->required()
      ->check(keptDatabase());
  cp->callback([copy, &exitCode] {
    if (copy->source == copy->destination) {
      std::cerr << "replay db copy: SRC and DST are the same database (" << copy->source << ")\n";
      exitCode = kUsageExit;
      return;
    }
    // A failed copy into a new file removes the file; a server database that was empty gets
    // its empty schema back.
    const CreatedFiles created(copy->destination);
    auto summary = db::copyDatabase(copy->source, copy->destination);
    if (!summary) {
      created.remove();
      std::cerr << "replay db copy: " << summary.error() << "\n";
      exitCode = 1;
      return;
    }
    std::cout << "copied " << summary->rows << " rows of " << summary->tables << " tables to "
              << copy->destination << "\n";
  });

  struct DumpOptions {
    std::string db, out;
  };
  auto dump = std::make_shared<DumpOptions>();
  auto* dp = dbCmd->add_subcommand(
      "dump", "Every row of every table as JSON lines (equal databases give equal bytes)");
  dp->add_option("--db", dump->db, "Database file or postgresql:// URI (read only)")
      ->required()
      ->check(keptDatabase());
  dp->add_option("--out", dump->out, "Output file (default: stdout)");
  dp->callback([dump, &exitCode] {
    auto db = db::Database::open(dump->db, openMode(db::OpenMode::kReadOnly));
    if (!db) {
      std::cerr << "replay db dump: " << db.error() << "\n";
      exitCode = 1;
      return;
    }
    std::ofstream file;
    if (!dump->out.empty()) {
      file.open(dump->out, std::ios::binary | std::ios::trunc);
      if (!file) {
        std::cerr << "replay db dump: " << dump->out << ": cannot open for writing\n";
        exitCode = 1;
        return;
      }
    }
    std::ostream& out = dump->out.empty() ? std::cout : file;
    if (auto s = db::dumpDatabase(*db, out); !s) {
      std::cerr << "replay db dump: " << s.error() << "\n";
      exitCode = 1;
    }
  });
}

}  // namespace kicklab::cli
