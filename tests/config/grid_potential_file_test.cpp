#include "kicklab/config/grid_potential_file.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace kicklab::config {

GridData sampleGrid() {
  GridData g;
  g.x0 = -1.0;
  g.y0 = -0.5;
  g.step = 0.5;
  g.nx = 5;
  g.ny = 3;
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix) g.values.push_back(0.1 * ix - 2.0 * iy + 1.0 / 3.0);
  return g;
}

TEST(GridPotentialFile, RoundTripThroughTextKeepsEveryValue) {
  const GridData g = sampleGrid();
  const auto back = parseGrid(gridToJson(g), "mem");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->nx, g.nx);
  EXPECT_EQ(back->ny, g.ny);
  EXPECT_DOUBLE_EQ(back->x0, g.x0);
  EXPECT_DOUBLE_EQ(back->step, g.step);
  EXPECT_EQ(back->values, g.values);  // JSON doubles round-trip exactly
}

TEST(GridPotentialFile, LoadedPotentialInterpolatesTheGrid) {
  const GridData g = sampleGrid();
  const core::GridPotential p = toPotential(*parseGrid(gridToJson(g), "mem"));
  EXPECT_NEAR(p.value({-1.0, -0.5}), g.values[0], 1e-12);
  EXPECT_NEAR(p.value({0.0, 0.0}), g.values[1 * 5 + 2], 1e-12);
  EXPECT_NEAR(p.value({-0.75, -0.5}), 0.5 * (g.values[0] + g.values[1]), 1e-12);
}

TEST(GridPotentialFile, FileRoundTrip) {
  const auto path = std::filesystem::path(KICKLAB_BINARY_DIR) / "grid_potential_file_test.json";
  ASSERT_TRUE(saveGrid(sampleGrid(), path).ok());
  const auto p = loadGridPotential(path);
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_EQ(p->nx(), 5);
  std::filesystem::remove(path);
  const auto missing = loadGridPotential(path);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("cannot open"), std::string::npos);
}

TEST(GridPotentialFile, BadFilesAreOneLineErrors) {
  std::string good = gridToJson(sampleGrid());
  const auto expectError = [](const std::string& text, const std::string& mentions) {
    const auto r = parseGrid(text, "g.json");
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_EQ(r.error().find('\n'), std::string::npos) << r.error();
    EXPECT_NE(r.error().find("g.json"), std::string::npos) << r.error();
    EXPECT_NE(r.error().find(mentions), std::string::npos) << r.error();
  };
  expectError(good.substr(0, good.size() / 2), "parse error");  // cut file
  expectError("{}", "format");
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  expectError(replaced("\"nx\":5", "\"nx\":4"), "values");
  expectError(replaced("\"nx\":5", "\"nx\":1"), "nx");
  expectError(replaced("\"step\":0.5", "\"step\":0.0"), "step");
  expectError(replaced("\"version\":1", "\"version\":2"), "version");
  expectError(replaced("\"values\":[", "\"values\":[\"a\","), "values");
}

}  // namespace kicklab::config
