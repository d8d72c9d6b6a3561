#include "kicklab/experiments/experiment.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "kicklab/config/presets.h"
#include "kicklab/experiments/field.h"
#include "kicklab/experiments/samples.h"
#include "kicklab/experiments/strategies.h"

namespace kicklab::experiments {
namespace fs = std::filesystem;

class Experiment : public ::testing::Test {
 protected:
  core::FieldGeometry field;
  core::StrategicPotential potential{field};
  core::DecisionParams params = *config::loadPreset("thesis");

  static SamplesConfig quickSamples() {
    SamplesConfig c;
    c.step = 1.0;
    c.rotationStepDeg = 45.0;
    c.repetitions = 20;
    return c;
  }
};

TEST_F(Experiment, SamplesInstabilityFallsAsSamplesGrow) {
  const SamplesResult r = runSamplesExperiment(quickSamples(), field, params, potential, 1, 2);
  EXPECT_EQ(r.states, 10 * 7 * 8);
  ASSERT_EQ(r.unstable.size(), 8u);
  // N = 1 is far less stable than N = 30, which is less stable than N = 200.
  EXPECT_GT(r.unstable.front(), 2 * r.unstable[4]) << r.unstable.front() << " vs " << r.unstable[4];
  EXPECT_GE(r.unstable[4], r.unstable.back());
  EXPECT_LT(r.meanTopShare.front(), r.meanTopShare.back());
  EXPECT_GT(r.unstable.front(), 0);
}

TEST_F(Experiment, SamplesIdenticalForOneAndTwoThreads) {
  SamplesConfig c = quickSamples();
  c.sampleCounts = {1, 10};
  c.repetitions = 10;
  const SamplesResult a = runSamplesExperiment(c, field, params, potential, 5, 1);
  const SamplesResult b = runSamplesExperiment(c, field, params, potential, 5, 2);
  EXPECT_EQ(a.unstable, b.unstable);
  EXPECT_EQ(a.topShare, b.topShare);
  const SamplesResult other = runSamplesExperiment(c, field, params, potential, 6, 2);
  EXPECT_NE(a.topShare, other.topShare);  // the seed matters
}

TEST_F(Experiment, StrategiesIdenticalForOneAndTwoThreads) {
  StrategiesConfig c;
  c.step = 3.0;
  c.repetitions = 2;
  c.rotationsDeg = {0.0, 180.0};
  core::DecisionParams turn = params;
  turn.algorithm = core::Algorithm::TurnStrategy;
  turn.turn.particles = 10;
  const StrategiesResult a = runStrategiesExperiment(c, field, params, turn, potential, 3, 1);
  const StrategiesResult b = runStrategiesExperiment(c, field, params, turn, potential, 3, 2);
  ASSERT_EQ(a.cells.size(), b.cells.size());
  ASSERT_FALSE(a.cells.empty());
  for (size_t i = 0; i < a.cells.size(); ++i) {
    EXPECT_EQ(a.cells[i].meanTimeNormal, b.cells[i].meanTimeNormal);
    EXPECT_EQ(a.cells[i].meanTimeTurn, b.cells[i].meanTimeTurn);
    EXPECT_EQ(a.cells[i].meanKicksTurn, b.cells[i].meanKicksTurn);
  }
}

TEST_F(Experiment, GroundedFieldIsAntisymmetricAndFavoursTheOpponentHalf) {
  GroundedFieldConfig c;
  c.step = 1.5;
  c.rotations = 4;
  const GroundedField g = computeGroundedField(c, field, params, potential, 2, 2);
  ASSERT_EQ(g.potential.nx, 7);
  ASSERT_EQ(g.potential.ny, 5);
  const auto at = [&](int ix, int iy) { return g.potential.values[size_t(iy) * 7 + ix]; };
  for (int iy = 0; iy < 5; ++iy)
    for (int ix = 0; ix < 7; ++ix) EXPECT_DOUBLE_EQ(at(ix, iy), -at(6 - ix, iy));
  EXPECT_LT(at(5, 2), 0.0);  // x = 3 m: quicker to score than from x = -3 m
  EXPECT_LT(at(5, 2), at(4, 2));
}

TEST_F(Experiment, QuickRunsWriteDataFiguresAndSummary) {
  const fs::path out = fs::path(KICKLAB_BINARY_DIR) / "experiment_test_out";
  fs::remove_all(out);
  ExperimentOptions o;
  o.quick = true;
  o.outDir = out;
  o.threads = 2;
  const auto r = runExperiment("field", o);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_NE(r->summary.find("correlation"), std::string::npos);
  for (const char* f :
       {"grounded_field.json", "grounded_field.csv", "fig_3_6_grounded_field.png",
        "fig_3_5_strategic_field.png", "fig_3_7_region_of_influence.png", "summary-field.txt"})
    EXPECT_GT(fs::file_size(out / f), 100u) << f;
  // The saved field loads back as a potential.
  const auto loaded = config::loadGridPotential(out / "grounded_field.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  fs::remove_all(out);
}

TEST_F(Experiment, BadNamesAndPresetsAreErrors) {
  ExperimentOptions o;
  o.outDir = fs::path(KICKLAB_BINARY_DIR) / "experiment_test_bad";
  const auto unknown = runExperiment("nonsense", o);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().find("nonsense"), std::string::npos);
  o.preset = "no_such_preset";
  const auto badPreset = runExperiment("samples", o);
  ASSERT_FALSE(badPreset.ok());
  EXPECT_NE(badPreset.error().find("no_such_preset"), std::string::npos);
  o.preset = "legacy";
  EXPECT_FALSE(runExperiment("samples", o).ok());
}

}  // namespace kicklab::experiments
