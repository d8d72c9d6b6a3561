#pragma once
// The simulation-based kick decision (thesis section 3.3, eq. 3.28–3.32), the turn strategy
// (section 3.3.1) and the older gradient-following method ("legacy").

#include <array>
#include <string>
#include <vector>

#include "kicklab/core/action.h"
#include "kicklab/core/classify.h"
#include "kicklab/core/potential.h"
#include "kicklab/core/rng.h"

namespace kicklab::core {

enum class Algorithm {
  Simulation,    ///< eq. 3.28–3.32
  TurnStrategy,  ///< section 3.3.1: particle filter over rotations, then the least-turn kick
  Legacy,        ///< potential-field gradient plus rules near the opponent goal; no uncertainty
};

/// How value(a) of eq. 3.32 averages the samples' potentials.
enum class Averaging {
  InPlay,  ///< over INFIELD/GOALOPP/COLLISION samples only (2016 on)
  All,     ///< over all samples (2015)
};

/// Turn strategy settings (section 3.3.1).
struct TurnParams {
  int particles = 60;
  int iterations = 10;
  double jitter = 0.0872664626;            ///< rad (±5°), uniform
  double executeThreshold = 0.0872664626;  ///< rad (5°): below it the kick is executed
};

/// A decision parameter set: the kick presets of DESIGN.md §5 are values of this.
struct DecisionParams {
  std::string name = "custom";
  Algorithm algorithm = Algorithm::Simulation;
  std::vector<KickAction> kicks;  ///< kicks to evaluate (`none` is added implicitly)
  double rollingResistance = 0.0275;
  int samples = 30;                ///< samples per kick
  double t0 = 0.85;                ///< min p(INFIELD ∪ GOALOPP)
  double t1 = 0.0;                 ///< max p(GOALOWN)
  int minGoalSamples = 1;          ///< goal preference: at least this many GOALOPP samples ...
  double minGoalLikelihood = 0.0;  ///< ... and at least this share (0 disables the share test)
  Averaging averaging = Averaging::InPlay;
  TurnParams turn;
};

/// What the robot believes when it decides (field coordinates, m, rad).
struct WorldState {
  Pose2D robot;                   ///< robot pose on the field
  Vec2 ball = Vec2::Zero();       ///< ball position on the field
  std::vector<Circle> obstacles;  ///< robots that stop the ball
};

/// The simulated outcome of one action.
struct ActionEvaluation {
  ActionType type = ActionType::None;
  std::vector<Vec2> ends;                       ///< final ball positions (field, m), one per sample
  std::vector<SampleLabel> labels;              ///< label per sample
  std::array<int, kSampleLabelCount> counts{};  ///< samples per label
  double meanPotential = 0.0;  ///< value(a) of eq. 3.32 (+inf when no sample counts)
  bool acceptable = false;     ///< passes eq. 3.29
  double rotation = 0.0;       ///< turn strategy only: rotation to apply first (rad)

  /// Samples drawn (the sum of `counts`: still known after dropSamples()).
  int sampleCount() const;
  /// Frees `ends` and `labels` (the per-sample data), keeping counts and figures: for
  /// decisions only counted or summarised (replay run over every logged state).
  void dropSamples();
  double share(SampleLabel l) const;
  double inPlayShare() const;
};

/// The decision: the chosen action (Turn when nothing acceptable or `none` wins) and, for the
/// field view and reports, every action's samples and figures.
struct Decision {
  ActionType action = ActionType::Turn;
  double turnAngle = 0.0;  ///< when action == Turn: by how much to turn around the ball (rad)
  std::vector<ActionEvaluation> evaluations;  ///< `none` first, then the kicks in params order
};

/// Simulates `a` from `state` with `samples` draws (samples == 0 for `none` gives one sample).
ActionEvaluation simulateAction(const WorldState& state, const KickAction& a, int samples,
                                const FieldGeometry& field, const PotentialField& potential,
                                const DecisionParams& params, Rng& rng);

/// Decides what to do in `state`. Deterministic for a given `rng` state.
Decision decide(const WorldState& state, const FieldGeometry& field, const DecisionParams& params,
                const PotentialField& potential, Rng& rng);

}  // namespace kicklab::core
