#include "demo_fixture.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <fstream>

#include "kicklab/config/presets.h"
#include "kicklab/db/database.h"
#include "kicklab/demo/demo_game.h"
#include "kicklab/pipeline/import.h"
#include "kicklab/pipeline/replay_run.h"

namespace fs = std::filesystem;

// Test binaries that ctest may run at the same time each make their own copy of the demo game.
#ifndef KICKLAB_DEMO_FOLDER
#define KICKLAB_DEMO_FOLDER "demo-s7-0.5min-2019-v4"
#endif
// Its length: half a minute unless a binary needs more (the laptop tests want turns).
#ifndef KICKLAB_DEMO_MINUTES
#define KICKLAB_DEMO_MINUTES 0.5
#endif

namespace kicklab::app::test {

fs::path demoGameFolder() {
  const fs::path dir = fs::path(KICKLAB_BINARY_DIR) / "tests" / "app" / KICKLAB_DEMO_FOLDER;
  const fs::path done = dir / "complete";
  if (fs::exists(done)) return dir;
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto home = config::loadPreset("rc15");
  auto away = config::loadPreset("legacy");
  if (!home || !away) {
    ADD_FAILURE() << "presets: " << (home ? away.error() : home.error());
    return {};
  }
  demo::DemoGameSpec spec;
  spec.name = "RC15-demo-half1";
  spec.group = "new";
  spec.home = *home;
  spec.away = *away;
  spec.seed = 7;
  spec.minutes = KICKLAB_DEMO_MINUTES;
  spec.logStyle = "2019";  // robots log whistles: the timeline tests count their ticks
  demo::DemoVideoSettings video;
  video.width = 640;
  video.height = 360;
  if (auto s = demo::generateDemoGame(spec, video, dir, {}); !s) {
    ADD_FAILURE() << "demo: " << s.error();
    return {};
  }
  std::ofstream(done) << "ok\n";
  return dir;
}

namespace {

DemoDatabase build() {
  DemoDatabase d;
  const fs::path demo = demoGameFolder();
  // A new folder of its own (mkdtemp): a name made of the process id is not unique across the
  // PID namespaces of sessions sharing /tmp, and a second test binary removed the first's files.
  std::string dir = (fs::temp_directory_path() / "kicklab-app-test-XXXXXX").string();
  if (::mkdtemp(dir.data()) == nullptr) {
    ADD_FAILURE() << "cannot make a folder like " << dir;
    return d;
  }
  d.dir = dir;
  d.db = (d.dir / "demo.db").string();
  if (demo.empty()) return d;
  auto db = db::Database::open(d.db);
  if (!db) {
    ADD_FAILURE() << db.error();
    return d;
  }
  pipeline::ImportOptions io;
  io.group = "new";
  auto imported = pipeline::importGames(demo, *db, io);
  if (!imported) {
    ADD_FAILURE() << "import: " << imported.error();
    return d;
  }
  pipeline::RunOptions ro;
  ro.params = *config::loadPreset("rc15");
  ro.field = *config::loadField("spl2015");
  pipeline::RunSummary summary;
  if (auto run = pipeline::replayRun(*db, ro, summary); !run)
    ADD_FAILURE() << "run: " << run.error();
  return d;
}

}  // namespace

const DemoDatabase& demoDatabase() {
  static const DemoDatabase d = build();
  return d;
}

std::string freshDemoCopy(const std::string& name) {
  const auto& d = demoDatabase();
  const fs::path copy = d.dir / (name + ".db");
  fs::remove(copy);
  // The demo database is closed (WAL checkpointed) between uses, so the main file is complete.
  fs::copy_file(d.db, copy);
  return copy.string();
}

}  // namespace kicklab::app::test
