#pragma once
// A gridded potential as a JSON file that core::GridPotential loads:
// {"format": "kicklab-grid-potential", "version": 1, "x0": m, "y0": m, "step": m, "nx": int,
//  "ny": int, "values": [nx*ny numbers, row-major, rows along y]} (field coordinates).

#include <filesystem>
#include <string>
#include <vector>

#include "kicklab/core/potential.h"
#include "kicklab/core/result.h"

namespace kicklab::config {

/// The grid as plain data: values[iy * nx + ix] at (x0 + ix*step, y0 + iy*step).
struct GridData {
  double x0 = 0.0, y0 = 0.0, step = 0.0;
  int nx = 0, ny = 0;
  std::vector<double> values;
};

std::string gridToJson(const GridData& grid);
/// Parses and validates (nx, ny >= 2, step > 0, nx*ny finite values); `source` names the text
/// in errors.
core::Result<GridData> parseGrid(const std::string& json, const std::string& source);
core::Status saveGrid(const GridData& grid, const std::filesystem::path& path);
core::Result<GridData> loadGrid(const std::filesystem::path& path);
/// Loads a file as a potential for decide().
core::Result<core::GridPotential> loadGridPotential(const std::filesystem::path& path);
core::GridPotential toPotential(const GridData& grid);

}  // namespace kicklab::config
