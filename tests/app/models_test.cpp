// Models and parsers without the window: bad input is refused with one line, never a crash.
#include <gtest/gtest.h>

#include <unistd.h>
#include <QUndoStack>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "annotation_model.h"
#include "demo_fixture.h"
#include "kicklab/config/presets.h"
#include "kicklab/core/potential.h"
#include "kicklab/core/rng.h"
#include "kicklab/db/database.h"
#include "kicklab/pipeline/decision_report.h"
#include "label_commands.h"
#include "main_window.h"
#include "sample_decision.h"
#include "session.h"

namespace kicklab::app::test {
namespace {

TEST(DecisionJson, RoundTripsDecisionToJsonWithSamples) {
  auto params = config::loadPreset("rc15");
  auto field = config::loadField("spl2015");
  ASSERT_TRUE(params.ok() && field.ok());
  db::KickEvent e;
  e.id = 42;
  e.poseX = 1.0;
  e.ballX = 1.2;
  const EventDecision live = simulateEvent(e, *params, *field);
  std::size_t expected = 0;
  for (const auto& a : live.actions) expected += a.samples.size();
  EXPECT_EQ(live.sampleCount(), expected);
  // Same state and seed rule as replay run: the JSON replay run stores parses to the same.
  core::WorldState state;
  state.robot = {{1.0, 0.0}, 0.0};
  state.ball = {1.2, 0.0};
  core::Rng rng(core::Rng::deriveSeed(1, 42));
  const core::StrategicPotential potential(*field);
  const auto d = core::decide(state, *field, *params, potential, rng);
  auto parsed = parseDecisionJson(pipeline::decisionToJson(d, true).dump(), "stored rc15");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  EXPECT_EQ(parsed->sampleCount(), live.sampleCount());
  EXPECT_EQ(parsed->chosen, live.chosen);
  ASSERT_EQ(parsed->actions.size(), live.actions.size());
  EXPECT_DOUBLE_EQ(parsed->actions.back().samples.front().x, live.actions.back().samples.front().x);
}

TEST(DecisionJson, RefusesBadJson) {
  EXPECT_FALSE(parseDecisionJson("{", "d").ok());
  EXPECT_FALSE(parseDecisionJson(R"({"best_action": "turn"})", "d").ok());
  EXPECT_FALSE(parseDecisionJson(R"({"actions": [{"action": "kick_short"}]})", "d").ok());
  auto bad =
      parseDecisionJson(R"({"actions": [{"action": "x", "samples": [[1, "y", "INFIELD"]]}]})", "d");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("d: actions[0]"), std::string::npos) << bad.error();
}

TEST(Session, RefusesWhatIsNotADatabaseAndUnknownSchemes) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("kicklab-app-bad-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto junk = dir / "junk.db";
  std::ofstream(junk) << "this is not an SQLite file, just some text that is long enough";
  auto s = Session::open(junk.string(), "t", "default15");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("junk.db"), std::string::npos) << s.error();
  auto unknown = Session::open((dir / "empty.db").string(), "t", "no-such-scheme");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().find("no-such-scheme"), std::string::npos) << unknown.error();
  // An empty database opens with no game and no events.
  auto empty = Session::open((dir / "empty2.db").string(), "t", "default15");
  ASSERT_TRUE(empty.ok()) << empty.error();
  EXPECT_EQ((*empty)->gameIndex(), -1);
  EXPECT_TRUE((*empty)->events().empty());
  // The window reports the error instead of crashing.
  MainWindow window({});
  EXPECT_FALSE(window.openDatabase(QString::fromStdString(junk.string())));
  EXPECT_FALSE(window.lastError().isEmpty());
  EXPECT_EQ(window.workspace(), nullptr);
  std::filesystem::remove_all(dir);
}

TEST(AnnotationModel, AFailedWriteLeavesNoCommandAndSaysWhy) {
  auto session = Session::open(freshDemoCopy("annotation_model"), "tester", "default15");
  ASSERT_TRUE(session.ok()) << session.error();
  ASSERT_FALSE((*session)->events().empty());
  AnnotationModel model(**session);
  const std::int64_t id = (*session)->events().front().event.id;
  model.showEvent(id);
  QString failure;
  QObject::connect(&model, &AnnotationModel::failed, [&](const QString& m) { failure = m; });
  QUndoStack stack;
  stack.push(new SetLabelCommand(model, id, "no_such_label", true));
  EXPECT_FALSE(failure.isEmpty());
  EXPECT_EQ(stack.count(), 0);  // obsolete: nothing to undo that was never stored
  stack.push(new SetLabelCommand(model, id, "fall", true));
  EXPECT_TRUE(model.isSet("fall"));
  EXPECT_EQ(stack.count(), 1);
  stack.undo();
  EXPECT_FALSE(model.isSet("fall"));
  // Labeling an event that does not exist fails too.
  failure.clear();
  EXPECT_FALSE(model.writeLabel(987654321, "fall", true));
  EXPECT_FALSE(failure.isEmpty());
}

}  // namespace
}  // namespace kicklab::app::test
