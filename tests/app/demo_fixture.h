#pragma once
// The demo game the app tests run on: generated once per build tree (deterministic: seed 7,
// 0.5 min, 640x360) by demo/'s generateDemoGame, then imported into a fresh database and
// replayed with rc15 for every test run. Needs the QApplication of test_main.cpp.

#include <filesystem>
#include <string>

namespace kicklab::app::test {

struct DemoDatabase {
  std::filesystem::path dir;  ///< fresh temporary folder of this run
  std::string db;             ///< the database file in it
};

/// The generated demo game folder (what File ▸ Import takes); empty after a gtest failure.
std::filesystem::path demoGameFolder();
/// The demo database of this run; the first call builds it (gtest failure when it cannot).
const DemoDatabase& demoDatabase();
/// A fresh copy of the demo database (its own file) for tests that must not see others' labels.
std::string freshDemoCopy(const std::string& name);

}  // namespace kicklab::app::test
