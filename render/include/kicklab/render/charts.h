#pragma once
// Figures of the chapter-4 experiments, painted with Qt (QImage + QPainter) into PNG files.
// Call from one thread only (the thread that runs the experiment's reporting step); the first
// call creates an offscreen QGuiApplication when the process has none.

#include <filesystem>
#include <string>
#include <vector>

#include "kicklab/core/field.h"
#include "kicklab/core/result.h"

namespace kicklab::render {

/// A regular grid over the field: value[iy * nx + ix] at (x0 + ix*step, y0 + iy*step) (m).
struct FieldGrid {
  double x0 = 0.0, y0 = 0.0, step = 0.1;
  int nx = 0, ny = 0;
  std::vector<double> values;
};

/// An RGB colour, 0..255.
struct Rgb {
  int r = 0, g = 0, b = 0;
};

/// One coloured square patch centred at (x, y) (field, m).
struct Patch {
  double x = 0.0, y = 0.0;
  Rgb colour;
};

/// One panel of a patch map: its caption, patches, and an optional heading arrow (deg) per panel.
struct PatchPanel {
  std::string caption;
  std::vector<Patch> patches;
  double headingDeg = 0.0;
};

struct LegendEntry {
  Rgb colour;
  std::string text;
};

/// The grid as a colour map over the field lines, with a colour bar from `lo` to `hi` (blue =
/// low = good); non-finite cells stay white.
core::Status saveFieldHeatmap(const std::filesystem::path& png, const std::string& title,
                              const core::FieldGeometry& field, const FieldGrid& grid, double lo,
                              double hi);

/// Side-by-side field panels with coloured square patches of side `patchSize` (m) and a legend.
core::Status savePatchMaps(const std::filesystem::path& png, const std::string& title,
                           const core::FieldGeometry& field, const std::vector<PatchPanel>& panels,
                           double patchSize, const std::vector<LegendEntry>& legend);

/// A line chart with markers; x on a log scale when `logX` (all x > 0).
core::Status saveLineChart(const std::filesystem::path& png, const std::string& title,
                           const std::string& xLabel, const std::string& yLabel,
                           const std::vector<double>& xs, const std::vector<double>& ys, bool logX);

}  // namespace kicklab::render
