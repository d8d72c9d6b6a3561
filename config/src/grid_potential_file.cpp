#include "kicklab/config/grid_potential_file.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "json_fields.h"
#include "kicklab/base/input_file.h"

namespace kicklab::config {
using core::Error;
using nlohmann::json;

namespace {
constexpr const char* kFormat = "kicklab-grid-potential";
}  // namespace

std::string gridToJson(const GridData& grid) {
  json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["x0"] = grid.x0;
  j["y0"] = grid.y0;
  j["step"] = grid.step;
  j["nx"] = grid.nx;
  j["ny"] = grid.ny;
  j["values"] = grid.values;
  return j.dump();
}

core::Result<GridData> parseGrid(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    if (!j.is_object()) return Error{source + ": a grid potential must be a JSON object"};
    namespace jf = json_fields;
    if (jf::optional(j, "format", "", std::string(), jf::string) != kFormat)
      return Error{source + ": format: expected \"" + kFormat + "\""};
    if (jf::optional(j, "version", "", 0, jf::integer) != 1)
      return Error{source + ": version: only version 1 is known"};
    GridData g;
    g.x0 = jf::required(j, "x0", "", jf::number);
    g.y0 = jf::required(j, "y0", "", jf::number);
    g.step = jf::required(j, "step", "", jf::number);
    g.nx = jf::required(j, "nx", "", jf::integer);
    g.ny = jf::required(j, "ny", "", jf::integer);
    if (g.nx < 2 || g.ny < 2) return Error{source + ": nx and ny must be >= 2"};
    if (!(g.step > 0.0) || !std::isfinite(g.step)) return Error{source + ": step must be > 0"};
    const auto valuesIt = j.find("values");
    if (valuesIt == j.end()) return Error{source + ": values: missing"};
    const json& values = *valuesIt;
    if (!values.is_array() || values.size() != size_t(g.nx) * size_t(g.ny))
      return Error{source + ": values: need nx*ny = " + std::to_string(size_t(g.nx) * g.ny) +
                   " numbers"};
    g.values.reserve(values.size());
    for (size_t i = 0; i < values.size(); ++i) {
      if (!values[i].is_number())
        return Error{source + ": values[" + std::to_string(i) + "]: not a number"};
      g.values.push_back(values[i].get<double>());
      if (!std::isfinite(g.values.back()))
        return Error{source + ": values[" + std::to_string(i) + "]: not finite"};
    }
    return g;
  } catch (const json_fields::JsonFieldError& e) {
    return Error{source + ": " + e.what()};
  } catch (const json::exception& e) {
    return Error{source + ": " + e.what()};
  }
}

core::Status saveGrid(const GridData& grid, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{path.string() + ": cannot write file"};
  out << gridToJson(grid) << "\n";
  if (!out) return Error{path.string() + ": write failed"};
  return core::Ok{};
}

core::Result<GridData> loadGrid(const std::filesystem::path& path) {
  auto text = base::readInputFile(path, base::kConfigFileLimit, "grid file");
  if (!text) return Error{text.error()};
  return parseGrid(*text, path.string());
}

core::GridPotential toPotential(const GridData& grid) {
  return core::GridPotential(grid.x0, grid.y0, grid.step, grid.nx, grid.ny, grid.values);
}

core::Result<core::GridPotential> loadGridPotential(const std::filesystem::path& path) {
  auto grid = loadGrid(path);
  if (!grid) return Error{grid.error()};
  return toPotential(*grid);  // parseGrid checked every precondition of the constructor
}

}  // namespace kicklab::config
