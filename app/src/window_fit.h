#pragma once
// The window on the annotator's screen (issue 24): never larger than the screen's available
// area, a dock layout saved per screen size (one squeezed on a laptop does not come back on a
// large screen, and the other way round), and a restored layout whose floating docks lie off the
// screen put back into the window. GUI thread only.

#include <QString>
#include <vector>

class QDockWidget;
class QMainWindow;
class QWidget;

namespace kicklab::app {

/// Moves `window` (a top-level widget) into its screen's available geometry, leaving room for a
/// window manager's frame; one larger than that is maximized (a window manager then fits it,
/// frame and all). No change when it fits.
void fitIntoScreen(QWidget& window);

/// The QSettings key of the dock layout for `window`'s screen size: "window/state/1366x768".
QString layoutKey(const QWidget& window);

/// After restoreState: every floating dock of `docks` that is not inside the screen's available
/// geometry is docked again; the window fitted into the screen.
void repairLayout(QMainWindow& window, const std::vector<QDockWidget*>& docks);

}  // namespace kicklab::app
