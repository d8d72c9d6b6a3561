// libFuzzer target: any bytes as a field geometry (data/fields/*.json, `--field`) or a gridded
// potential file (`experiment` output, loadGridPotential) must parse to checked values or one
// error, without a crash, leak or UB (issue 14); an accepted grid is evaluated as decide()
// does.
// Seeds: tests/fuzz-seeds/kicklab_field_files_fuzz. (The kick-rule table has its own target in
// tests/logparsing.)

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "kicklab/config/grid_potential_file.h"
#include "kicklab/config/presets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kicklab;
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (const auto f = config::parseField(text, "fuzz_field.json")) {
    if (!(f->xOpponentGoal > 0) || !(f->goalHalfWidth < f->ySideline)) std::abort();
  }
  if (const auto g = config::parseGrid(text, "fuzz_grid.json")) {
    const core::GridPotential potential = config::toPotential(*g);
    for (const double x : {-5.0, 0.0, 0.3, 4.5, 1e6})
      for (const double y : {-3.0, 0.0, 2.9}) (void)potential.value(core::Vec2(x, y));
  }
  return 0;
}
