#pragma once
// The charts' colours as Qt draws them.

#include <QColor>

#include "kicklab/render/charts.h"

namespace kicklab::render {

inline QColor toQColor(const Rgb& c) {
  return QColor(c.r, c.g, c.b);
}

}  // namespace kicklab::render
