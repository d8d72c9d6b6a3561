#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "kicklab/base/parallel_for.h"
#include "kicklab/config/presets.h"
#include "kicklab/experiments/experiment.h"
#include "kicklab/experiments/field.h"
#include "kicklab/experiments/samples.h"
#include "kicklab/experiments/strategies.h"
#include "kicklab/media/media.h"
#include "kicklab/render/charts.h"

namespace kicklab::experiments {
namespace fs = std::filesystem;
using core::Error;

namespace {

// The figures of render/charts.h, drawn in the video and chart module (media.h), which is loaded
// for the first figure.
namespace charts {

core::Status saveFieldHeatmap(const fs::path& png, const std::string& title,
                              const core::FieldGeometry& field, const render::FieldGrid& grid,
                              double lo, double hi) {
  auto loaded = media::load();
  if (!loaded) return Error{"cannot draw " + png.string() + ": " + loaded.error()};
  return (*loaded)->saveFieldHeatmap(png.string(), title, field, grid, lo, hi);
}

core::Status savePatchMaps(const fs::path& png, const std::string& title,
                           const core::FieldGeometry& field,
                           const std::vector<render::PatchPanel>& panels, double patchSize,
                           const std::vector<render::LegendEntry>& legend) {
  auto loaded = media::load();
  if (!loaded) return Error{"cannot draw " + png.string() + ": " + loaded.error()};
  return (*loaded)->savePatchMaps(png.string(), title, field, panels, patchSize, legend);
}

core::Status saveLineChart(const fs::path& png, const std::string& title, const std::string& xLabel,
                           const std::string& yLabel, const std::vector<double>& xs,
                           const std::vector<double>& ys, bool logX) {
  auto loaded = media::load();
  if (!loaded) return Error{"cannot draw " + png.string() + ": " + loaded.error()};
  return (*loaded)->saveLineChart(png.string(), title, xLabel, yLabel, xs, ys, logX);
}

}  // namespace charts

constexpr int kThesisStates = 22032;  // thesis section 4.1

std::string format(const char* fmt, double a) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

// Collects the outputs of one run; the first write error sticks and is reported.
struct Writer {
  fs::path dir;
  ExperimentReport report;
  std::string error;

  void text(const std::string& name, const std::string& content) {
    if (!error.empty()) return;
    const fs::path path = dir / name;
    std::ofstream out(path, std::ios::binary);
    out << content;
    if (!out) {
      error = path.string() + ": cannot write file";
      return;
    }
    report.files.push_back(path);
  }
  void status(const core::Status& s, const std::string& name) {
    if (!error.empty()) return;
    if (!s)
      error = s.error();
    else
      report.files.push_back(dir / name);
  }
};

void say(const ExperimentOptions& o, const std::string& line) {
  if (o.progress) o.progress(line);
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// ---- samples (Figure 4.2) ----
void samples(const ExperimentOptions& o, const core::FieldGeometry& field,
             const core::DecisionParams& params, Writer& w) {
  SamplesConfig cfg;
  if (o.quick) {
    cfg.step = 1.0;
    cfg.rotationStepDeg = 45.0;
    cfg.repetitions = 20;
  }
  const core::StrategicPotential potential(field);
  say(o, "samples: deciding every grid state " + std::to_string(cfg.repetitions) +
             " times per sample count ...");
  const auto t0 = std::chrono::steady_clock::now();
  const SamplesResult r = runSamplesExperiment(cfg, field, params, potential, o.seed, o.threads);
  const double wall = seconds(t0);

  std::ostringstream csv;
  csv << "samples,unstable_states,unstable_share,mean_top_share,states,repetitions\n";
  nlohmann::json j;
  j["experiment"] = "samples";
  j["preset"] = params.name;
  j["states"] = r.states;
  j["thesis_states"] = kThesisStates;
  j["grid"] = {{"nx", r.nx},
               {"ny", r.ny},
               {"rotations", r.rotations},
               {"step_m", cfg.step},
               {"rotation_step_deg", cfg.rotationStepDeg}};
  j["repetitions"] = cfg.repetitions;
  j["seed"] = o.seed;
  j["wall_seconds"] = wall;
  std::vector<double> xs, ys;
  for (size_t k = 0; k < r.sampleCounts.size(); ++k) {
    csv << r.sampleCounts[k] << "," << r.unstable[k] << "," << double(r.unstable[k]) / r.states
        << "," << r.meanTopShare[k] << "," << r.states << "," << cfg.repetitions << "\n";
    j["results"].push_back({{"samples", r.sampleCounts[k]},
                            {"unstable_states", r.unstable[k]},
                            {"mean_top_share", r.meanTopShare[k]}});
    xs.push_back(r.sampleCounts[k]);
    ys.push_back(r.unstable[k]);
  }
  w.text("samples.csv", csv.str());
  w.text("samples.json", j.dump(2) + "\n");
  w.status(
      charts::saveLineChart(w.dir / "fig_4_2_samples.png",
                            "Unstable states (top decision < 50 % of " +
                                std::to_string(cfg.repetitions) + " votes), preset " + params.name,
                            "samples per action (log scale)", "unstable states", xs, ys, true),
      "fig_4_2_samples.png");

  std::ostringstream s;
  s << "experiment samples (thesis 4.1, Figure 4.2), preset " << params.name << ", seed " << o.seed
    << (o.quick ? ", QUICK run" : "") << "\n";
  s << "grid: " << r.nx << " x " << r.ny << " positions (" << cfg.step << " m) x " << r.rotations
    << " rotations (" << cfg.rotationStepDeg << " deg) = " << r.states
    << " states (thesis: " << kThesisStates << "), " << cfg.repetitions << " decisions each\n";
  s << "  N    unstable  share    mean top share\n";
  for (size_t k = 0; k < r.sampleCounts.size(); ++k) {
    char line[128];
    std::snprintf(line, sizeof line, "  %-4d %8d  %5.1f %%  %.3f\n", r.sampleCounts[k],
                  r.unstable[k], 100.0 * r.unstable[k] / r.states, r.meanTopShare[k]);
    s << line;
  }
  const auto at = [&](int n) {
    for (size_t k = 0; k < r.sampleCounts.size(); ++k)
      if (r.sampleCounts[k] == n) return r.unstable[k];
    return -1;
  };
  if (at(1) >= 0 && at(30) >= 0 && at(100) >= 0 && at(200) >= 0) {
    s << "thesis: \"using 30 samples ... is appropriate as increasing the number of samples has "
         "only a small effect\"; here N=1 -> "
      << at(1) << ", N=30 -> " << at(30) << ", N=100 -> " << at(100) << ", N=200 -> " << at(200)
      << " unstable states: "
      << (at(30) <= at(1) / 2 ? "most of the gain is reached by N=30"
                              : "N=30 is still far from the plateau")
      << "; "
      << (at(200) > 0 ? "some states stay unstable even at N=200, as the thesis notes"
                      : "no state is unstable at N=200")
      << ".\n";
  }
  s << "wall time " << format("%.1f", wall) << " s on " << base::resolveThreads(o.threads)
    << " threads\n";
  w.report.summary = s.str();
}

// ---- strategies (Figures 4.3, 4.4) ----
render::Rgb classColour(double normalMinusTurn, double threshold) {
  if (normalMinusTurn >= threshold) return {46, 160, 67};   // turn strategy faster: green
  if (normalMinusTurn <= -threshold) return {200, 40, 40};  // normal faster: red
  return {60, 110, 200};                                    // blue: no significant difference
}

void strategies(const ExperimentOptions& o, const core::FieldGeometry& field,
                const core::DecisionParams& params, Writer& w) {
  StrategiesConfig cfg;
  if (o.quick) {
    cfg.step = 2.0;
    cfg.repetitions = 2;
  }
  core::DecisionParams normal = params, turn = params;
  normal.algorithm = core::Algorithm::Simulation;
  turn.algorithm = core::Algorithm::TurnStrategy;
  if (o.quick) turn.turn.particles = 20;
  const core::StrategicPotential potential(field);
  say(o, "strategies: time to score from every start, " + std::to_string(cfg.repetitions) +
             " runs per strategy ...");
  const auto t0 = std::chrono::steady_clock::now();
  const StrategiesResult r =
      runStrategiesExperiment(cfg, field, normal, turn, potential, o.seed, o.threads);
  const double wall = seconds(t0);

  std::ostringstream csv;
  csv << "x,y,rotation_deg,time_normal_s,time_turn_s,kicks_normal,kicks_turn,scored_normal,"
         "scored_turn\n";
  std::vector<render::PatchPanel> timePanels, kickPanels;
  std::ostringstream s;
  s << "experiment strategies (thesis 4.2, Figures 4.3/4.4), preset " << params.name
    << " (simulation vs turn strategy), seed " << o.seed << (o.quick ? ", QUICK run" : "") << "\n";
  s << "start positions every " << cfg.step << " m, " << r.repetitions
    << " runs each; future ball = mean of the chosen kick; walk " << cfg.sim.walkSpeed
    << " m/s, turn 60 deg/s; a run without a goal counts " << cfg.sim.maxTime << " s\n";
  double allNormal = 0, allTurn = 0;
  int allCells = 0;
  std::vector<double> turnFasterShare, normalFasterShare;  // per rotation
  for (double rot : cfg.rotationsDeg) {
    render::PatchPanel tp, kp;
    tp.caption = kp.caption = "start rotation " + format("%.0f", rot) + " deg";
    tp.headingDeg = kp.headingDeg = rot;
    int green = 0, red = 0, blue = 0, fewer = 0, more = 0, same = 0, n = 0;
    double tn = 0, tt = 0, kn = 0, kt = 0;
    for (const StrategyCell& c : r.cells) {
      if (c.rotationDeg != rot) continue;
      csv << c.x << "," << c.y << "," << c.rotationDeg << "," << c.meanTimeNormal << ","
          << c.meanTimeTurn << "," << c.meanKicksNormal << "," << c.meanKicksTurn << ","
          << c.scoredNormal << "," << c.scoredTurn << "\n";
      const double dt = c.meanTimeNormal - c.meanTimeTurn;
      const render::Rgb colour = classColour(dt, cfg.significantSeconds);
      (dt >= cfg.significantSeconds ? green : dt <= -cfg.significantSeconds ? red : blue)++;
      tp.patches.push_back({c.x, c.y, colour});
      const double dk = c.meanKicksNormal - c.meanKicksTurn;
      const render::Rgb kc = dk >= 0.5    ? render::Rgb{46, 160, 67}
                             : dk <= -0.5 ? render::Rgb{200, 40, 40}
                                          : render::Rgb{60, 110, 200};
      (dk >= 0.5 ? fewer : dk <= -0.5 ? more : same)++;
      kp.patches.push_back({c.x, c.y, kc});
      tn += c.meanTimeNormal;
      tt += c.meanTimeTurn;
      kn += c.meanKicksNormal;
      kt += c.meanKicksTurn;
      ++n;
    }
    turnFasterShare.push_back(double(green) / std::max(n, 1));
    normalFasterShare.push_back(double(red) / std::max(n, 1));
    timePanels.push_back(tp);
    kickPanels.push_back(kp);
    allNormal += tn;
    allTurn += tt;
    allCells += n;
    char line[400];
    std::snprintf(line, sizeof line,
                  "rotation %3.0f deg: mean time normal %.1f s, turn %.1f s; turn faster by >= "
                  "5 s at %d, normal faster at %d, no difference at %d of %d starts; kicks "
                  "normal %.2f, turn %.2f (turn fewer at %d, more at %d, same at %d)\n",
                  rot, tn / std::max(n, 1), tt / std::max(n, 1), green, red, blue, n,
                  kn / std::max(n, 1), kt / std::max(n, 1), fewer, more, same);
    s << line;
  }
  s << "overall mean time: normal " << format("%.1f", allNormal / std::max(allCells, 1))
    << " s, turn strategy " << format("%.1f", allTurn / std::max(allCells, 1)) << " s\n";
  s << "thesis: \"overall the turn strategy seems to be an improvement\" -> here "
    << (allTurn < allNormal ? "reproduced" : "NOT reproduced") << " (mean time "
    << format("%.1f", allTurn / std::max(allCells, 1)) << " s vs "
    << format("%.1f", allNormal / std::max(allCells, 1)) << " s)\n";
  if (!cfg.rotationsDeg.empty() && cfg.rotationsDeg.front() == 0.0 && turnFasterShare.size() > 1) {
    double others = 0;
    for (size_t k = 1; k < turnFasterShare.size(); ++k) others += turnFasterShare[k];
    others /= double(turnFasterShare.size() - 1);
    s << "thesis: the turn strategy loses time when the robot already faces the goal (0 deg) -> "
         "here the simulation is >= 5 s faster at "
      << format("%.0f", 100 * normalFasterShare[0]) << " % of the 0 deg starts and the turn "
      << "strategy faster at " << format("%.0f", 100 * turnFasterShare[0])
      << " % (other rotations: " << format("%.0f", 100 * others) << " %): "
      << (turnFasterShare[0] < others ? "the turn strategy's advantage is smallest at 0 deg"
                                      : "not reproduced, its advantage is as large at 0 deg")
      << "\n";
  }
  s << "wall time " << format("%.1f", wall) << " s on " << base::resolveThreads(o.threads)
    << " threads\n";
  w.text("strategies.csv", csv.str());
  const std::vector<render::LegendEntry> timeLegend{{{46, 160, 67}, "turn strategy >= 5 s faster"},
                                                    {{200, 40, 40}, "simulation >= 5 s faster"},
                                                    {{60, 110, 200}, "difference < 5 s"}};
  const std::vector<render::LegendEntry> kickLegend{{{46, 160, 67}, "turn strategy fewer kicks"},
                                                    {{200, 40, 40}, "simulation fewer kicks"},
                                                    {{60, 110, 200}, "same (< 0.5 kicks)"}};
  w.status(charts::savePatchMaps(w.dir / "fig_4_3_time.png",
                                 "Time to score: turn strategy vs simulation (" + params.name + ")",
                                 field, timePanels, cfg.step, timeLegend),
           "fig_4_3_time.png");
  w.status(
      charts::savePatchMaps(w.dir / "fig_4_4_kicks.png",
                            "Kicks to score: turn strategy vs simulation (" + params.name + ")",
                            field, kickPanels, cfg.step, kickLegend),
      "fig_4_4_kicks.png");
  w.report.summary = s.str();
}

// ---- field (eq. 3.20, 3.25, 3.26-3.27) ----
render::FieldGrid sampleField(const core::PotentialField& f, const core::FieldGeometry& field,
                              double step) {
  render::FieldGrid g;
  g.step = step;
  g.x0 = -field.xOpponentGoal - 0.5;
  g.y0 = -field.ySideline - 0.5;
  g.nx = int(std::lround((2 * field.xOpponentGoal + 1.0) / step)) + 1;
  g.ny = int(std::lround((2 * field.ySideline + 1.0) / step)) + 1;
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix)
      g.values.push_back(f.value({g.x0 + ix * step, g.y0 + iy * step}));
  return g;
}

std::pair<double, double> range(const std::vector<double>& v) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v)
    if (std::isfinite(x)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  return {lo, hi};
}

void fieldExperiment(const ExperimentOptions& o, const core::FieldGeometry& field,
                     const core::DecisionParams& params, Writer& w) {
  GroundedFieldConfig cfg;
  if (o.quick) {
    cfg.step = 0.5;
    cfg.rotations = 8;
  }
  auto strategic = std::make_shared<core::StrategicPotential>(field);
  say(o, "field: time to score from every grid cell over " + std::to_string(cfg.rotations) +
             " rotations ...");
  const auto t0 = std::chrono::steady_clock::now();
  const GroundedField g = computeGroundedField(cfg, field, params, *strategic, o.seed, o.threads);
  const double wall = seconds(t0);
  w.status(config::saveGrid(g.potential, w.dir / "grounded_field.json"), "grounded_field.json");
  w.status(config::saveGrid(g.timeToGoal, w.dir / "time_to_goal.json"), "time_to_goal.json");
  std::ostringstream csv;
  csv << "x,y,time_to_goal_s,grounded_potential_s,strategic_potential\n";
  double sxy = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
  const size_t n = g.potential.values.size();
  for (int iy = 0; iy < g.potential.ny; ++iy)
    for (int ix = 0; ix < g.potential.nx; ++ix) {
      const size_t i = size_t(iy) * g.potential.nx + ix;
      const double x = g.potential.x0 + ix * g.potential.step,
                   y = g.potential.y0 + iy * g.potential.step;
      const double a = g.potential.values[i], b = strategic->value({x, y});
      csv << x << "," << y << "," << g.timeToGoal.values[i] << "," << a << "," << b << "\n";
      sx += a;
      sy += b;
      sxy += a * b;
      sxx += a * a;
      syy += b * b;
    }
  const double cov = sxy / n - sx / n * sy / n;
  const double corr = cov / std::sqrt((sxx / n - sx / n * sx / n) * (syy / n - sy / n * sy / n));
  w.text("grounded_field.csv", csv.str());

  render::FieldGrid grounded{g.potential.x0, g.potential.y0, g.potential.step,
                             g.potential.nx, g.potential.ny, g.potential.values};
  auto [glo, ghi] = range(grounded.values);
  const double gabs = std::max(std::abs(glo), std::abs(ghi));
  w.status(charts::saveFieldHeatmap(w.dir / "fig_3_6_grounded_field.png",
                                    "Grounded potential field, eq. 3.25 (s), preset " + params.name,
                                    field, grounded, -gabs, gabs),
           "fig_3_6_grounded_field.png");
  const render::FieldGrid eq320 = sampleField(*strategic, field, 0.05);
  auto [slo, shi] = range(eq320.values);
  w.status(charts::saveFieldHeatmap(w.dir / "fig_3_5_strategic_field.png",
                                    "Strategic potential field, eq. 3.20", field, eq320, slo, shi),
           "fig_3_5_strategic_field.png");
  core::Pose2D mate;
  mate.translation = {1.5, 1.0};
  mate.rotation = core::degToRad(180.0);
  const core::InfluencedPotential influenced(strategic, {mate}, core::InfluenceParams{});
  const render::FieldGrid roi = sampleField(influenced, field, 0.05);
  auto [rlo, rhi] = range(roi.values);
  w.status(charts::saveFieldHeatmap(w.dir / "fig_3_7_region_of_influence.png",
                                    "Eq. 3.20 + region of influence (eq. 3.27) of a teammate at "
                                    "(1.5, 1.0) facing 180 deg",
                                    field, roi, rlo, rhi),
           "fig_3_7_region_of_influence.png");

  std::ostringstream s;
  auto [tlo, thi] = range(g.timeToGoal.values);
  s << "experiment field (thesis 3.2.2, eq. 3.25 and Figure 3.6), preset " << params.name
    << ", seed " << o.seed << (o.quick ? ", QUICK run" : "") << "\n";
  s << "grid " << g.potential.nx << " x " << g.potential.ny << " (" << cfg.step << " m), "
    << cfg.rotations << " rotations per cell; T_goal from " << format("%.1f", tlo) << " s to "
    << format("%.1f", thi) << " s; P = T(x,y) - T(-x,y) from " << format("%.1f", glo) << " to "
    << format("%.1f", ghi) << " s\n";
  s << "correlation with the strategic field of eq. 3.20 over the grid: " << format("%.3f", corr)
    << " (thesis: evaluating positions by the time to score \"results in a similar potential "
       "field\")\n";
  s << "load grounded_field.json with config::loadGridPotential() as a core::GridPotential\n";
  s << "wall time " << format("%.1f", wall) << " s on " << base::resolveThreads(o.threads)
    << " threads\n";
  w.report.summary = s.str();
}

}  // namespace

std::vector<std::string> experimentNames() {
  return {"samples", "strategies", "field"};
}

core::Result<ExperimentReport> runExperiment(const std::string& name,
                                             const ExperimentOptions& options) {
  const auto names = experimentNames();
  if (std::find(names.begin(), names.end(), name) == names.end())
    return Error{"experiment '" + name + "': unknown (samples, strategies, field)"};
  const auto params = config::loadPreset(options.preset.empty() ? "thesis" : options.preset);
  if (!params) return Error{params.error()};
  if (params->algorithm == core::Algorithm::Legacy)
    return Error{"experiment " + name + ": preset " + params->name +
                 " uses the legacy algorithm; the experiments need simulated kicks"};
  const auto field = config::loadField(options.field);
  if (!field) return Error{field.error()};
  // The figures are drawn by the media module: without it nothing is computed or written.
  if (auto loaded = media::load(); !loaded)
    return Error{"experiment " + name + ": " + loaded.error()};
  std::error_code ec;
  fs::create_directories(options.outDir, ec);
  if (ec) return Error{options.outDir.string() + ": cannot create folder: " + ec.message()};

  Writer w{options.outDir, {}, {}};
  if (name == "samples")
    samples(options, *field, *params, w);
  else if (name == "strategies")
    strategies(options, *field, *params, w);
  else
    fieldExperiment(options, *field, *params, w);
  w.text("summary-" + name + ".txt", w.report.summary);
  if (!w.error.empty()) return Error{w.error};
  return w.report;
}

}  // namespace kicklab::experiments
