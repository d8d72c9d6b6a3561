// `replay report`: Table 4.1 statistics from the label database.

#include <fstream>
#include <iostream>

#include "commands.h"
#include "kicklab/base/output_file.h"
#include "kicklab/db/database.h"
#include "kicklab/report/report.h"

namespace kicklab::cli {

void addReportCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::string db, groupBy = "tag", format = "md", out, annotator;
    std::vector<std::string> compare;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("report", "Table 4.1 statistics per group from the labels");
  cmd->add_option("--db", opt->db, "Database file or postgresql:// URI")
      ->required()
      ->check(keptDatabase());
  cmd->add_option("--group-by", opt->groupBy, "tag, event, robot or annotator")
      ->capture_default_str();
  cmd->add_option("--format", opt->format, "md, csv, json or html")->capture_default_str();
  cmd->add_option("--out", opt->out, "Output file (default: stdout)");
  cmd->add_option("--annotator", opt->annotator, "Count only this annotator's labels");
  cmd->add_option("--compare", opt->compare,
                  "A,B: the two groups the Fisher test compares; auto,ANNOTATOR: the label "
                  "suggestions (replay suggest) against ANNOTATOR's labels")
      ->delimiter(',')
      ->expected(2);
  cmd->callback([opt, &exitCode] {
    report::ReportOptions options;
    auto groupBy = report::parseGroupBy(opt->groupBy);
    auto format = report::parseReportFormat(opt->format);
    if (!groupBy || !format) {
      std::cerr << "replay report: " << (!groupBy ? groupBy.error() : format.error()) << "\n";
      exitCode = 2;
      return;
    }
    options.groupBy = *groupBy;
    options.primaryAnnotator = opt->annotator;
    if (opt->compare.size() == 2) {
      const std::string suggestions = db::kSuggestionAnnotator;
      const auto& [a, b] = std::pair(opt->compare[0], opt->compare[1]);
      if (a == suggestions && b == suggestions) {
        std::cerr << "replay report: --compare auto,auto: compare the suggestions with a person "
                     "(--compare auto,ANNOTATOR)\n";
        exitCode = 2;
        return;
      }
      if (a == b) {
        std::cerr << "replay report: --compare " << a << "," << b
                  << ": compare two different groups (or auto,ANNOTATOR)\n";
        exitCode = 2;
        return;
      }
      if (a == suggestions || b == suggestions) {
        options.suggestionsVersus = a == suggestions ? b : a;
      } else {
        options.compareA = a;
        options.compareB = b;
      }
    }
    auto db = db::Database::open(opt->db, openMode(db::OpenMode::kReadOnly));
    if (!db) {
      std::cerr << "replay report: " << db.error() << "\n";
      exitCode = 1;
      return;
    }
    auto report = report::buildReport(*db, options);
    if (!report) {
      std::cerr << "replay report: " << report.error() << "\n";
      exitCode = 1;
      return;
    }
    auto text = report::formatReport(*report, *format);
    if (!text) {
      std::cerr << "replay report: " << text.error() << "\n";
      exitCode = 1;
      return;
    }
    if (opt->out.empty()) {
      std::cout << *text;
      return;
    }
    if (auto s = base::writeOutputFile(opt->out, *text); !s) {
      std::cerr << "replay report: " << s.error() << "\n";
      exitCode = 1;
    }
  });
}

}  // namespace kicklab::cli
