#pragma once
// Draws simulated game cycles as the match video's frames: carpet, lines, goals, robots in team
// colours with their numbers, and the ball, seen by a fixed camera on the stands. Needs a
// QGuiApplication (ensureOffscreenGui() is enough) for fonts; Qt stays out of this header.

#include <cstdint>
#include <memory>

#include "kicklab/core/sim/game.h"

namespace kicklab::render {

/// One rendered frame: RGB888 rows of `bytesPerLine` bytes, valid until the next render().
struct RgbFrame {
  const std::uint8_t* pixels = nullptr;
  int width = 0, height = 0, bytesPerLine = 0;
};

class FieldRenderer {
 public:
  FieldRenderer(const core::FieldGeometry& field, int width, int height);
  ~FieldRenderer();
  FieldRenderer(const FieldRenderer&) = delete;
  FieldRenderer& operator=(const FieldRenderer&) = delete;

  /// Renders one cycle into the renderer's frame (reused between calls).
  RgbFrame render(const core::sim::CycleSnapshot& cycle);

 private:
  struct State;
  void drawBackground();
  std::unique_ptr<State> state_;
};

}  // namespace kicklab::render
