#pragma once
// Charts of the label report, painted with Qt into PNG bytes for embedding in HTML. Plain data
// in, PNG out: the report decides what is shown and in which colour, this draws it. Call from
// the main thread; the first call makes an offscreen QGuiApplication when the process has none.

#include <optional>
#include <string>
#include <vector>

#include "kicklab/render/charts.h"

namespace kicklab::render {

/// One bar: a share in percent with its interval (percent).
struct ShareBar {
  double percent = 0.0, low = 0.0, high = 0.0;
};

/// One category on the x axis: its caption and one bar per series (in series order).
struct ShareCategory {
  std::string caption;
  std::vector<ShareBar> bars;
};

/// Grouped bars on a 0..100 % axis with whiskers, a legend of the series and a note on the
/// whiskers.
struct ShareBarChart {
  std::vector<std::string> series;
  std::vector<ShareCategory> categories;
  std::string whiskerNote;
};

/// Dots on the SPL field (opponent goal on the right) with a caption and a legend below.
struct FieldDots {
  std::string caption;
  std::vector<Patch> dots;
  std::vector<LegendEntry> legend;
  std::string note;
};

/// PNG file bytes of the chart; nullopt when Qt cannot encode it.
std::optional<std::string> shareBarChartPng(const ShareBarChart& chart);
std::optional<std::string> fieldDotsPng(const FieldDots& map);

}  // namespace kicklab::render
