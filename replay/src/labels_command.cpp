// `replay labels import|export`: the label archive and CSV in and out of the database.

#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.h"
#include "created_files.h"
#include "kicklab/base/output_file.h"
#include "kicklab/config/defaults.h"
#include "kicklab/db/database.h"
#include "kicklab/labels/io.h"

namespace kicklab::cli {

void addLabelsCommand(CLI::App& app, int& exitCode) {
  auto* labels = app.add_subcommand("labels", "Import and export labels (labeling-tool JSON, CSV)");
  labels->require_subcommand(1);

  struct ImportOptions {
    std::string file, db, annotator, scheme = config::kDefaultLabelScheme;
    std::vector<std::string> groups;
    bool replace = false;
  };
  auto in = std::make_shared<ImportOptions>();
  auto* imp = labels->add_subcommand(
      "import", "Import labels-<annotator>.json, the merged label archive, or CSV");
  imp->add_option("FILE", in->file, "Label file")->required();
  imp->add_option("--db", in->db, "Database file (created when missing) or postgresql:// URI")
      ->required()
      ->check(keptDatabase());
  imp->add_option("--group", in->groups, "GAME_PATTERN=TAG (glob on <game>-<half>), repeatable");
  imp->add_option("--annotator", in->annotator, "Annotator name (overrides the file's)");
  imp->add_option("--scheme", in->scheme, "Label scheme of JSON imports")->capture_default_str();
  imp->add_flag("--replace", in->replace, "The file replaces the annotations it names");
  imp->callback([in, &exitCode] {
    labels::LabelImportOptions options;
    options.annotator = in->annotator;
    options.scheme = in->scheme;
    options.replace = in->replace;
    for (const auto& g : in->groups) {
      auto m = labels::parseGroupMapping(g);
      if (!m) {
        std::cerr << "replay labels import: " << m.error() << "\n";
        exitCode = 2;
        return;
      }
      options.groups.push_back(*m);
    }
    // It fills a database (games, logs and events named in the file are created), so it may
    // create one; a failed import removes the database it created.
    const CreatedFiles created(in->db);
    auto summary = [&]() -> core::Result<labels::LabelImportSummary> {
      auto db = db::Database::open(in->db, openMode(db::OpenMode::kCreate));
      if (!db) return core::Error{db.error()};
      auto imported = importLabels(*db, in->file, options);
      if (!imported) return core::Error{imported.error() + " (nothing imported)"};
      return imported;
    }();  // the database is closed here, before a failed run removes what it created
    if (!summary) {
      created.remove();
      std::cerr << "replay labels import: " << summary.error() << "\n";
      exitCode = 1;
      return;
    }
    std::cerr << "replay labels import: " << in->file << ": " << summary->annotations
              << " annotations (" << summary->annotationsChanged << " changed); created "
              << summary->gamesCreated << " games, " << summary->robotLogsCreated << " robot logs, "
              << summary->eventsCreated << " events\n";
  });

  struct ExportOptions {
    std::string db, format = "videologlabeling", out, outDir, media;
  };
  auto ex = std::make_shared<ExportOptions>();
  auto* exp = labels->add_subcommand("export", "Export every annotation");
  exp->add_option("--db", ex->db, "Database file or postgresql:// URI")
      ->required()
      ->check(keptDatabase());
  exp->add_option("--format", ex->format, "videologlabeling or csv")->capture_default_str();
  auto* outOpt = exp->add_option("--out", ex->out, "Output file (default: stdout)");
  exp->add_option("--out-dir", ex->outDir,
                  "videologlabeling: write the tool's per-log files "
                  "DIR/<game>/half<N>/<robot>/labels-<annotator>.json (and labels.json) instead")
      ->excludes(outOpt);
  addMediaOption(exp, ex->media);
  exp->callback([ex, &exitCode] {
    auto format = labels::parseLabelExportFormat(ex->format);
    if (!format) {
      std::cerr << "replay labels export: " << format.error() << "\n";
      exitCode = 2;
      return;
    }
    auto media = mediaLocator(ex->media);
    if (!media) {
      std::cerr << "replay labels export: " << media.error() << "\n";
      exitCode = kUsageExit;
      return;
    }
    auto db = db::Database::open(ex->db, openMode(db::OpenMode::kReadOnly));
    if (!db) {
      std::cerr << "replay labels export: " << db.error() << "\n";
      exitCode = 1;
      return;
    }
    if (!ex->outDir.empty()) {
      if (*format != labels::LabelExportFormat::kVideoLogLabeling) {
        std::cerr << "replay labels export: --out-dir writes the videologlabeling format only\n";
        exitCode = 2;
        return;
      }
      auto files = labels::exportLabelFiles(*db, &*media);
      if (!files) {
        std::cerr << "replay labels export: " << files.error() << "\n";
        exitCode = 1;
        return;
      }
      for (const auto& [relative, text] : *files) {
        const std::filesystem::path path = std::filesystem::path(ex->outDir) / relative;
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec) {
          std::cerr << "replay labels export: " << path.parent_path().string()
                    << ": cannot create the folder (" << ec.message() << ")\n";
          exitCode = 1;
          return;
        }
        if (auto s = base::writeOutputFile(path, text); !s) {
          std::cerr << "replay labels export: " << s.error() << "\n";
          exitCode = 1;
          return;
        }
      }
      std::cerr << "replay labels export: " << files->size() << " files below " << ex->outDir
                << "\n";
      return;
    }
    auto text = labels::exportLabels(*db, *format, &*media);
    if (!text) {
      std::cerr << "replay labels export: " << text.error() << "\n";
      exitCode = 1;
      return;
    }
    if (ex->out.empty()) {
      std::cout << *text;
      return;
    }
    if (auto s = base::writeOutputFile(ex->out, *text); !s) {
      std::cerr << "replay labels export: " << s.error() << "\n";
      exitCode = 1;
    }
  });
}

}  // namespace kicklab::cli
