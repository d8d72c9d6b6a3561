#pragma once
// Draws simulated game cycles as the match video's frames: carpet, lines, goals, robots in team
// colours with their numbers, and the ball. Needs a QGuiApplication (offscreen is fine) for fonts.

#include <QImage>

#include "field_camera.h"
#include "kicklab/core/sim/game.h"

namespace kicklab::replay::demo {

class FieldRenderer {
 public:
  FieldRenderer(const core::FieldGeometry& field, int width, int height);
  /// Renders one cycle into an RGB888 image of the renderer's size (reused between calls).
  const QImage& render(const core::sim::CycleSnapshot& cycle);

 private:
  void drawBackground();
  core::FieldGeometry field_;
  FieldCamera camera_;
  QImage background_;
  QImage frame_;
};

}  // namespace kicklab::replay::demo
