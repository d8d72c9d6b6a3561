#include <iostream>

#include "commands.h"
#include "kicklab/experiments/experiment.h"

namespace kicklab::cli {

void addExperimentCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::string name;
    experiments::ExperimentOptions run;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "experiment", "Reproduce a thesis chapter-4 experiment: samples, strategies or field");
  cmd->add_option("name", opt->name, "samples | strategies | field")
      ->required()
      ->check(CLI::IsMember(experiments::experimentNames()));
  cmd->add_flag("--quick", opt->run.quick, "Reduced run (coarse grid, few repetitions)");
  cmd->add_option("--out", opt->run.outDir, "Output folder (CSV, JSON, PNG, summary)")
      ->capture_default_str();
  cmd->add_option("--threads", opt->run.threads, "Worker threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  cmd->add_option("--seed", opt->run.seed, "Random seed")
      ->capture_default_str()
      ->check(noMinusSign());
  cmd->add_option("--preset", opt->run.preset, "Preset name or JSON file (default: thesis)");
  cmd->add_option("--field", opt->run.field, "Field geometry name or JSON file")
      ->capture_default_str();
  cmd->callback([opt, &exitCode] {
    opt->run.progress = [](const std::string& line) { std::cerr << line << "\n"; };
    const auto report = experiments::runExperiment(opt->name, opt->run);
    if (!report) {
      std::cerr << "replay experiment: " << report.error() << "\n";
      exitCode = 1;
      return;
    }
    std::cout << report->summary << "files:\n";
    for (const auto& f : report->files) std::cout << "  " << f.string() << "\n";
  });
}

}  // namespace kicklab::cli
