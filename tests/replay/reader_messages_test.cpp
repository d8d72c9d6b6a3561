// Issue 14: the data-file readers through the real `replay` binary. A UTF-8 byte order mark (as
// editors on Windows write it) is accepted silently in label JSON/CSV, presets, fields, kick rules
// and GameController logs; a type error, a number too large for a double and a YAML syntax error
// each give ONE line naming the file, the place (key path, or line and column) and the cause.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "naoth_fixtures.h"
#include "run_replay.h"

namespace kicklab {
namespace {
namespace fs = std::filesystem;

const std::string kBom = "\xEF\xBB\xBF";
const fs::path kData = KICKLAB_DATA_DIR;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / "reader-messages" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

using cli_test::q;

// Exit code `exitCode`, exactly one line on stderr, holding every one of `parts`, no crash.
void expectOneLine(const cli_test::Run& r, int exitCode, std::initializer_list<std::string> parts) {
  EXPECT_EQ(r.exitCode, exitCode) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const std::string& p : parts)
    EXPECT_NE(r.err.find(p), std::string::npos) << p << "\n" << r.err;
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("json.exception.type_error"), std::string::npos) << r.err;
}

// A CSV as `labels export --format csv` writes it: one labeled kick of a game not yet stored.
std::string labelCsv() {
  const auto scheme =
      nlohmann::json::parse(cli_test::slurp(kData / "label_schemes" / "default15.json"));
  std::string header =
      "game,half,event,date,team_a,team_b,group,robot_log,player,robot,begin_frame,end_frame,"
      "begin_ms,end_ms,action,logged_best_action,pose_x,pose_y,pose_rot,ball_x,ball_y,annotator,"
      "scheme";
  std::string row =
      "RC15-bom,1,RC15,2015-07-22,A,B,new,g/game_logs/r3/game.log,3,nao3,120,150,4000,5000,"
      "kick_long,,1.5,-0.25,0.1,2,0,anna,default15";
  for (std::size_t k = 0; k < scheme.at("labels").size(); ++k) {
    header += "," + scheme.at("labels")[k].at("key").get<std::string>();
    row += k == 0 ? ",1" : ",0";
  }
  return header + ",comment\n" + row + ",from a Windows editor\n";
}

// KickLab's older frame-number archive: creates its game, robot log and event.
const std::string kArchive = R"({"RC15-archive-half1": [{"anna": {"intervals": [
  {"type": "kick_long", "begin": 120, "end": 150, "labels": {"comment": "ok"}}]}}]})";

std::string gcYaml() {
  return "- timestamp:\n    secs: 2\n    nanos: 0\n  entry: !gameState\n    state: ready\n"
         "- timestamp:\n    secs: 40\n    nanos: 0\n  entry: !gameState\n    state: set\n"
         "- timestamp:\n    secs: 45\n    nanos: 0\n  entry: !gameState\n    state: playing\n";
}

// A game folder (one NaoTH robot log, `gc` as its GameController log) imported into `db`; the
// stderr of `replay sync` on it.
cli_test::Run syncWithGcLog(const fs::path& dir, const std::string& gcName, const std::string& gc) {
  const fs::path game = dir / "RC15-gc-half1";
  write(game / "game_logs" / "r3" / "game.log",
        log::naothfixture::naothGameLog(log::naothfixture::Naoth2015{}));
  write(game / "gc_logs" / gcName, gc);
  const fs::path db = dir / "k.db";
  const auto imported = cli_test::replay("import " + q(game) + " --db " + q(db) + " -q", dir);
  EXPECT_EQ(imported.exitCode, 0) << imported.err;
  return cli_test::replay("sync --db " + q(db), dir);
}

TEST(ReaderMessages, ByteOrderMarkIsAcceptedInPresetFieldAndRules) {
  const fs::path dir = scratch("bom-data");
  const fs::path preset = dir / "rc15-bom.json", field = dir / "field-bom.json",
                 rules = dir / "rules-bom.json", gameLog = dir / "game.log";
  write(preset, kBom + cli_test::slurp(kData / "presets" / "rc15.json"));
  write(field, kBom + cli_test::slurp(kData / "fields" / "spl2015.json"));
  write(rules, kBom + cli_test::slurp(kData / "kick_rules.json"));
  write(gameLog, log::naothfixture::naothGameLog(log::naothfixture::Naoth2015{}));
  const auto decided = cli_test::replay(
      "decide --pose 0,0,0 --ball 1,0 --preset " + q(preset) + " --field " + q(field), dir);
  EXPECT_EQ(decided.exitCode, 0) << decided.err;
  EXPECT_FALSE(decided.out.empty());
  const auto inspected = cli_test::replay("inspect " + q(gameLog) + " --rules " + q(rules), dir);
  EXPECT_EQ(inspected.exitCode, 0) << inspected.err;
  EXPECT_EQ(inspected.err, "");
}

TEST(ReaderMessages, ByteOrderMarkIsAcceptedInLabelCsvAndJson) {
  const fs::path dir = scratch("bom-labels");
  const fs::path csv = dir / "labels.csv", archive = dir / "archive.json", db = dir / "k.db";
  write(csv, kBom + labelCsv());
  write(archive, kBom + kArchive);
  const auto fromCsv = cli_test::replay("labels import " + q(csv) + " --db " + q(db), dir);
  EXPECT_EQ(fromCsv.exitCode, 0) << fromCsv.err;
  const auto fromJson = cli_test::replay("labels import " + q(archive) + " --db " + q(db), dir);
  EXPECT_EQ(fromJson.exitCode, 0) << fromJson.err;
  const auto exported = cli_test::replay("labels export --format csv --db " + q(db), dir);
  ASSERT_EQ(exported.exitCode, 0) << exported.err;
  EXPECT_NE(exported.out.find("RC15-bom,1,"), std::string::npos) << exported.out;
  EXPECT_NE(exported.out.find("from a Windows editor"), std::string::npos) << exported.out;
  EXPECT_NE(exported.out.find("RC15-archive,1,"), std::string::npos) << exported.out;
}

// Issue 26: a CSV comment in another encoding (Latin-1 "é") is refused with the file and line,
// nothing is stored, and the database stays exportable.
TEST(ReaderMessages, LabelCsvThatIsNotUtf8IsRefusedWithItsLine) {
  const fs::path dir = scratch("latin1-labels");
  const fs::path csv = dir / "labels.csv", archive = dir / "archive.json", db = dir / "k.db";
  write(archive, kArchive);
  ASSERT_EQ(cli_test::replay("labels import " + q(archive) + " --db " + q(db), dir).exitCode, 0);
  std::string text = labelCsv();
  text.replace(text.find("from a Windows editor"), 4, "caf\xE9");
  write(csv, text);
  const auto r = cli_test::replay("labels import " + q(csv) + " --db " + q(db), dir);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("labels.csv:2: not valid UTF-8"), std::string::npos) << r.err;
  const auto exported = cli_test::replay("labels export --format csv --db " + q(db), dir);
  ASSERT_EQ(exported.exitCode, 0) << exported.err;
  EXPECT_EQ(exported.out.find("RC15-bom"), std::string::npos) << exported.out;
}

TEST(ReaderMessages, ByteOrderMarkIsAcceptedInAGameControllerLog) {
  const auto r = syncWithGcLog(scratch("bom-gc"), "gc.yaml", kBom + gcYaml());
  EXPECT_NE(r.err.find("3 GameController events on the video clock"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("gc.yaml: line"), std::string::npos) << r.err;
}

// Issue 26: a GameController log sync cannot use is an input problem (exit 3, named), not a
// silent fallback that exits 0.
TEST(ReaderMessages, AnUnusableGameControllerLogIsAnInputProblemOfSync) {
  const auto r = syncWithGcLog(scratch("gc-unusable"), "gc.yaml", "just: [garbage\n");
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_NE(r.err.find("gc.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(no GameController anchors)"), std::string::npos) << r.err;
}

TEST(ReaderMessages, YamlSyntaxErrorNamesLineAndColumn) {
  // The second entry's state opens a flow sequence that never closes (line 10).
  std::string gc = gcYaml();
  gc.replace(gc.find("state: set"), 10, "state: [set");
  gc.replace(gc.find("state: ready"), 12, "state: {ready");
  const auto r = syncWithGcLog(scratch("yaml-syntax"), "gc.yaml", gc);
  EXPECT_NE(r.err.find("gc.yaml: line "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(", column "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("YAML syntax error"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("no GameController 3 entry found"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;

  // One broken entry among good ones: skipped, and said so in one line with its place.
  std::string one = gcYaml();
  one.replace(one.find("state: set"), 10, "state: [set");
  const auto s = syncWithGcLog(scratch("yaml-one-bad"), "gc.yaml", one);
  // yaml-cpp finds the unclosed "[" where the entry's text ends: line 11, column 1.
  EXPECT_NE(s.err.find("gc.yaml: line 11, column 1: cannot parse entry (YAML syntax error)"),
            std::string::npos)
      << s.err;
  EXPECT_NE(s.err.find("(skipped)"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("2 GameController events on the video clock"), std::string::npos) << s.err;
}

TEST(ReaderMessages, PresetTypeErrorsNameTheKeyPath) {
  const fs::path dir = scratch("preset-types");
  const std::string kick = R"({"type": "kick_short", "speed": 0.78})";
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {R"({"samples": "abc", "kicks": [)" + kick + "]}", {"samples: not a number (\"abc\")"}},
      {R"({"turn": {"particles": 1e10}, "kicks": [)" + kick + "]}",
       {"turn.particles: not an integer in"}},
      {R"({"samples": 2.5, "kicks": [)" + kick + "]}", {"samples: not an integer in"}},
      {R"({"kicks": [{"type": 5, "speed": 1}]})", {"kicks[0].type: not a string (5)"}},
      {R"({"kicks": [)" + kick + R"(, {"type": "kick_long"}]})", {"kicks[1].speed: missing"}},
      {R"({"kicks": [{"type": "kick_long", "speed": {"x": 1}}]})",
       {"kicks[0].speed: not a number ({\"x\":1})"}},
      {R"({"t0": 1e999, "kicks": [)" + kick + "]}", {"number overflow"}},
      {R"({"name": "x", "kicks": [)" + kick + "]", {"parse error at line 1, column"}},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path preset = dir / ("p" + std::to_string(i) + ".json");
    write(preset, cases[i].first);
    const auto r = cli_test::replay("decide --pose 0,0,0 --ball 1,0 --preset " + q(preset), dir);
    SCOPED_TRACE(cases[i].first);
    expectOneLine(r, 1, {preset.string() + ": "});
    for (const auto& p : cases[i].second) EXPECT_NE(r.err.find(p), std::string::npos) << r.err;
  }
}

TEST(ReaderMessages, FieldAndRulesErrorsNameTheKeyPath) {
  const fs::path dir = scratch("field-rules");
  const fs::path field = dir / "field.json";
  write(field, R"({"x_opponent_goal": "far", "y_sideline": 3, "goal_half_width": 0.75,
                   "goal_depth": 0.5})");
  expectOneLine(cli_test::replay("decide --pose 0,0,0 --ball 1,0 --field " + q(field), dir), 1,
                {field.string() + ": x_opponent_goal: not a number (\"far\")"});
  write(field, R"({"y_sideline": 3, "goal_half_width": 0.75, "goal_depth": 0.5})");
  expectOneLine(cli_test::replay("decide --pose 0,0,0 --ball 1,0 --field " + q(field), dir), 1,
                {field.string() + ": x_opponent_goal: missing"});
  write(field, R"({"x_opponent_goal": 4.5, "y_sideline": 3, "goal_half_width": 0.75,
                   "goal_depth": 0.5, "goal_widht": 1})");
  expectOneLine(cli_test::replay("decide --pose 0,0,0 --ball 1,0 --field " + q(field), dir), 1,
                {field.string() + ": unknown key 'goal_widht'"});

  // Found by kicklab_kick_rules_fuzz: a number literal too large for a double was an uncaught
  // nlohmann out_of_range (abort) instead of a parse error.
  const fs::path rules = dir / "rules.json", gameLog = dir / "game.log";
  write(gameLog, log::naothfixture::naothGameLog(log::naothfixture::Naoth2015{}));
  write(rules, "555e51116");
  expectOneLine(cli_test::replay("inspect " + q(gameLog) + " --rules " + q(rules), dir), 1,
                {rules.string() + ": ", "number overflow"});
  write(rules,
        R"({"rules": [{"option": "a", "action": "turn"}, {"option": 7, "action": "turn"}]})");
  expectOneLine(cli_test::replay("inspect " + q(gameLog) + " --rules " + q(rules), dir), 1,
                {rules.string() + ": rules[1]: \"option\" must be a non-empty string"});
}

TEST(ReaderMessages, LabelJsonTypeErrorsNameTheIntervalAndKey) {
  const fs::path dir = scratch("label-types");
  const fs::path db = dir / "k.db";
  struct Case {
    std::string json, expected;
  };
  const std::vector<Case> cases = {
      {R"({"G-1": [{"anna": {"intervals": [{"type": "turn", "begin": 1}, {"type": "turn", "begin": "abc"}]}}]})",
       "archive.json: G-1[0].anna.intervals[1].begin: not a number (\"abc\")"},
      {R"({"G-1": [{"anna": {"intervals": [{"type": "turn", "begin": 1, "pose": 5}]}}]})",
       "archive.json: G-1[0].anna.intervals[0].pose: 5 is not an object {x, y, r}"},
      {R"({"G-1": [{"anna": {"intervals": [{"type": "turn", "begin": 1, "labels": {"basisLabels": "moved"}}]}}]})",
       "archive.json: G-1[0].anna.intervals[0].labels.basisLabels: not an array of label keys"},
      {R"({"G-1": [{"anna": {"intervals": [7]}}]})",
       "archive.json: G-1[0].anna.intervals[0]: 7 is not an object"},
      {R"({"G-1": [{"anna": {"intervals": [{"type": "turn", "begin": 1e999}]}}]})",
       "archive.json: [json.exception.out_of_range.406] number overflow"},
      {"{\"G-1\": [\n  {\"anna\": }]}",
       "archive.json: [json.exception.parse_error.101] parse error at line 2, column"},
  };
  for (const Case& c : cases) {
    const fs::path file = dir / "archive.json";
    write(file, c.json);
    const auto r = cli_test::replay("labels import " + q(file) + " --db " + q(db), dir);
    SCOPED_TRACE(c.json);
    expectOneLine(r, 1, {file.parent_path().string() + "/" + c.expected});
  }
}

}  // namespace
}  // namespace kicklab
