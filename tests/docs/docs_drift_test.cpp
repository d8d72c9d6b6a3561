// Documentation that stays true (issue 15): what the docs say about the schema, the CLI and
// their own links is compared with the code and with the real `replay` binary.
//
// How the docs are read (keep the docs in this shape):
// - docs/formats.md has one heading "Schema (vN)"; the Markdown table after it lists one table
//   per row, its first cell the table name(s) in backticks or plain, several separated by
//   commas, each optionally followed by a note such as " (v4)".
// - docs/cli.md has one section per subcommand, starting with a line "## `replay SUB`" (SUB may
//   be two words, "labels import") and running to the next line starting with "## " outside a
//   ``` code block (example output may hold Markdown headings). Every
//   option of the subcommand appears in its section as `--name`; every `--name` written in a
//   section must be an option of that subcommand. `--help` is left out on both sides.
// - `replay --help` (and `replay SUB --help` of a command with subcommands) lists subcommands
//   after a line "Subcommands:", one per line, indented; option names are the `--name` words
//   after the line "Options:".

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "kicklab/db/database.h"
#include "run_replay.h"

namespace fs = std::filesystem;
using kicklab::cli_test::replay;
using kicklab::cli_test::slurp;

namespace {

const fs::path kSource = KICKLAB_SOURCE_DIR;

fs::path scratchDir(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("kicklab_docs_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t`");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t`");
  return s.substr(b, e - b + 1);
}

/// Every long option `--name` in `text` (not `--help`).
std::set<std::string> longOptions(const std::string& text) {
  static const std::regex option(R"((^|[^A-Za-z0-9_-])(--[a-z][a-z0-9-]*))");
  std::set<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), option);
       it != std::sregex_iterator(); ++it) {
    if ((*it)[2] != "--help") out.insert((*it)[2]);
  }
  return out;
}

/// The block of `help` after the line `heading` up to the next unindented line.
std::vector<std::string> helpBlock(const std::string& help, const std::string& heading) {
  std::vector<std::string> out;
  bool in = false;
  for (const auto& line : lines(help)) {
    if (line == heading) {
      in = true;
    } else if (in) {
      if (!line.empty() && line[0] != ' ') break;
      if (!line.empty()) out.push_back(line);
    }
  }
  return out;
}

std::vector<std::string> subcommandsOf(const std::string& help) {
  std::vector<std::string> out;
  for (const auto& line : helpBlock(help, "Subcommands:")) {
    std::istringstream words(line);
    std::string name;
    words >> name;
    out.push_back(name);
  }
  return out;
}

/// Every leaf subcommand of the binary ("decide", "labels import", ...) with its option names.
std::map<std::string, std::set<std::string>> helpOptions() {
  const auto scratch = scratchDir("help");
  std::map<std::string, std::set<std::string>> out;
  std::vector<std::string> todo;
  const auto top = replay("--help", scratch);
  EXPECT_EQ(top.exitCode, 0) << top.err;
  todo = subcommandsOf(top.out);
  EXPECT_FALSE(todo.empty()) << "replay --help lists no subcommands:\n" << top.out;
  while (!todo.empty()) {
    const auto sub = todo.back();
    todo.pop_back();
    const auto help = replay(sub + " --help", scratch);
    EXPECT_EQ(help.exitCode, 0) << sub << ": " << help.err;
    const auto nested = subcommandsOf(help.out);
    if (!nested.empty()) {
      for (const auto& n : nested) todo.push_back(sub + " " + n);
      continue;
    }
    std::string options;
    for (const auto& line : helpBlock(help.out, "Options:")) options += line + "\n";
    out[sub] = longOptions(options);
  }
  fs::remove_all(scratch);
  return out;
}

/// docs/cli.md's sections "## `replay SUB`" with the options written in each.
std::map<std::string, std::set<std::string>> documentedOptions(const std::string& cliMd) {
  static const std::regex heading(R"(^## `replay ([a-z]+( [a-z]+)?)`\s*$)");
  std::map<std::string, std::set<std::string>> out;
  std::string current, body;
  auto flush = [&] {
    if (!current.empty()) out[current] = longOptions(body);
    current.clear();
    body.clear();
  };
  bool inFence = false;
  for (const auto& line : lines(cliMd)) {
    std::smatch m;
    if (line.rfind("```", 0) == 0) inFence = !inFence;
    if (!inFence && line.rfind("## ", 0) == 0) {
      flush();
      if (std::regex_match(line, m, heading)) {
        EXPECT_EQ(out.count(m[1]), 0u) << "docs/cli.md: two sections for replay " << m[1];
        current = m[1];
      }
    } else if (!current.empty()) {
      body += line + "\n";
    }
  }
  flush();
  return out;
}

std::set<std::string> tablesOfFreshDatabase() {
  const auto dir = scratchDir("schema");
  const auto path = (dir / "fresh.db").string();
  std::set<std::string> tables;
  {
    auto db = kicklab::db::Database::open(path);
    if (!db.ok()) {
      ADD_FAILURE() << path << ": " << db.error();
      return tables;
    }
  }
  sqlite3* raw = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(raw,
                               "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT "
                               "LIKE 'sqlite\\_%' ESCAPE '\\'",
                               -1, &stmt, nullptr),
            SQLITE_OK);
  while (stmt != nullptr && sqlite3_step(stmt) == SQLITE_ROW) {
    tables.insert(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0)));
  }
  sqlite3_finalize(stmt);
  sqlite3_close(raw);
  fs::remove_all(dir);
  return tables;
}

std::string names(const std::set<std::string>& set) {
  std::string out;
  for (const auto& s : set) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

// The documented schema version and table list are those of the code (issue 15: README said
// "Schema (v2)" while the code was at v3).
TEST(DocsDrift, SchemaVersionAndTablesMatchTheDatabase) {
  const auto formats = lines(slurp(kSource / "docs/formats.md"));
  static const std::regex heading(R"(^#+ Schema \(v([0-9]+)\)\s*$)");
  int documentedVersion = -1;
  std::set<std::string> documentedTables;
  bool inTable = false;
  for (const auto& line : formats) {
    std::smatch m;
    if (std::regex_match(line, m, heading)) {
      EXPECT_EQ(documentedVersion, -1) << "docs/formats.md: two \"Schema (vN)\" headings";
      documentedVersion = std::stoi(m[1]);
      inTable = true;
      continue;
    }
    if (!inTable) continue;
    if (line.rfind("|", 0) != 0) {
      if (!documentedTables.empty()) inTable = false;  // the table ended
      continue;
    }
    const auto cell = trim(line.substr(1, line.find('|', 1) - 1));
    if (cell.empty() || cell == "table" || cell.find_first_not_of("-: ") == std::string::npos) {
      continue;  // header or separator row
    }
    std::istringstream parts(cell);
    for (std::string part; std::getline(parts, part, ',');) {
      auto name = trim(part);
      name = trim(name.substr(0, name.find(' ')));
      documentedTables.insert(name);
    }
  }
  EXPECT_EQ(documentedVersion, kicklab::db::kSchemaVersion)
      << "docs/formats.md documents \"Schema (v" << documentedVersion << ")\", the code writes v"
      << kicklab::db::kSchemaVersion;
  const auto actual = tablesOfFreshDatabase();
  EXPECT_EQ(documentedTables, actual)
      << "documented: " << names(documentedTables) << "\nin a fresh database: " << names(actual);
}

// Every subcommand has its section in docs/cli.md and every section is a subcommand; every
// option --help prints is documented in its section and every documented option exists.
TEST(DocsDrift, CliReferenceMatchesHelp) {
  const auto help = helpOptions();
  const auto docs = documentedOptions(slurp(kSource / "docs/cli.md"));
  ASSERT_FALSE(help.empty());
  for (const auto& [sub, options] : help) {
    const auto it = docs.find(sub);
    if (it == docs.end()) {
      ADD_FAILURE() << "docs/cli.md has no section \"## `replay " << sub << "`\"";
      continue;
    }
    for (const auto& o : options) {
      EXPECT_EQ(it->second.count(o), 1u)
          << "docs/cli.md, replay " << sub << ": option " << o << " of --help is not documented";
    }
    for (const auto& o : it->second) {
      EXPECT_EQ(options.count(o), 1u) << "docs/cli.md, replay " << sub << ": documents " << o
                                      << ", which `replay " << sub << " --help` does not list";
    }
  }
  for (const auto& [sub, options] : docs) {
    EXPECT_EQ(help.count(sub), 1u)
        << "docs/cli.md documents \"replay " << sub << "\", which `replay --help` does not list";
  }
}

// The README stays the front door, not the reference.
TEST(DocsDrift, ReadmeIsShort) {
  const auto n = lines(slurp(kSource / "README.md")).size();
  EXPECT_GT(n, 0u);
  EXPECT_LE(n, 220u) << "README.md has " << n << " lines; reference material goes to docs/";
}

// Every relative link of README.md and docs/*.md names an existing file.
TEST(DocsDrift, RelativeLinksPointToExistingFiles) {
  std::vector<fs::path> files = {kSource / "README.md"};
  for (const auto& entry : fs::directory_iterator(kSource / "docs")) {
    if (entry.path().extension() == ".md") files.push_back(entry.path());
  }
  ASSERT_GE(files.size(), 7u) << "README.md and the six docs files";
  static const std::regex link(R"(\]\(([^)\s]+)\))");
  int checked = 0;
  for (const auto& file : files) {
    const auto text = slurp(file);
    int lineNo = 0;
    for (const auto& line : lines(text)) {
      ++lineNo;
      for (auto it = std::sregex_iterator(line.begin(), line.end(), link);
           it != std::sregex_iterator(); ++it) {
        std::string target = (*it)[1];
        if (target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0 ||
            target.rfind("#", 0) == 0) {
          continue;
        }
        target = target.substr(0, target.find('#'));
        ++checked;
        EXPECT_TRUE(fs::exists(file.parent_path() / target))
            << fs::relative(file, kSource).string() << ":" << lineNo << ": link to " << target
            << " points to no file";
      }
    }
  }
  EXPECT_GT(checked, 0);
}
