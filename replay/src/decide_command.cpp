#include <iostream>

#include "commands.h"
#include "kicklab/config/defaults.h"
#include "kicklab/config/presets.h"
#include "kicklab/core/decision.h"
#include "kicklab/pipeline/decision_report.h"

namespace kicklab::cli {

void addDecideCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::vector<double> pose, ball;
    std::string preset = config::kDefaultPreset, field = config::kDefaultField;
    std::uint64_t seed = 1;
    bool json = false, samples = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("decide", "Decide one state: robot pose and ball on the field");
  cmd->add_option("--pose", opt->pose, "Robot pose X,Y,ROT (m, m, degrees)")
      ->required()
      ->delimiter(',')
      ->expected(3)
      ->check(finiteRange(-1000.0, 1000.0));
  cmd->add_option("--ball", opt->ball, "Ball position X,Y (field, m)")
      ->required()
      ->delimiter(',')
      ->expected(2)
      ->check(finiteRange(-100.0, 100.0));
  cmd->add_option("--preset", opt->preset, "Preset name or JSON file")->capture_default_str();
  cmd->add_option("--field", opt->field, "Field geometry name or JSON file")->capture_default_str();
  cmd->add_option("--seed", opt->seed, "Random seed")->capture_default_str()->check(noMinusSign());
  cmd->add_flag("--json", opt->json, "Print one JSON object");
  cmd->add_flag("--samples", opt->samples, "With --json: include every sample");
  cmd->callback([opt, &exitCode] {
    const auto params = config::loadPreset(opt->preset);
    if (!params) {
      std::cerr << "replay decide: " << params.error() << "\n";
      exitCode = 1;
      return;
    }
    const auto field = config::loadField(opt->field);
    if (!field) {
      std::cerr << "replay decide: " << field.error() << "\n";
      exitCode = 1;
      return;
    }
    core::WorldState state;
    state.robot.translation = {opt->pose[0], opt->pose[1]};
    state.robot.rotation = core::degToRad(opt->pose[2]);
    state.ball = {opt->ball[0], opt->ball[1]};
    const core::StrategicPotential potential(*field);
    core::Rng rng(opt->seed);
    const core::Decision d = core::decide(state, *field, *params, potential, rng);
    if (opt->json) {
      auto j = pipeline::decisionToJson(d, opt->samples);
      j["preset"] = params->name;
      j["seed"] = opt->seed;
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << "preset: " << params->name << ", seed " << opt->seed << "\n"
                << pipeline::formatDecision(d);
    }
  });
}

}  // namespace kicklab::cli
