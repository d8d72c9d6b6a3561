#include "window_fit.h"

#include <QDockWidget>
#include <QGuiApplication>
#include <QMainWindow>
#include <QScreen>
#include <algorithm>

namespace kicklab::app {

namespace {

QScreen* screenOf(const QWidget& window) {
  QScreen* s = window.screen();
  return s != nullptr ? s : QGuiApplication::primaryScreen();
}

// A window manager's frame around the client area; before the first show Qt does not know it,
// so a title bar and thin borders are assumed.
QSize frameExtra(const QWidget& window) {
  const QSize extra = window.frameGeometry().size() - window.geometry().size();
  return extra.isEmpty() || !window.isVisible() ? QSize(8, 32) : extra;
}

}  // namespace

void fitIntoScreen(QWidget& window) {
  const QScreen* screen = screenOf(window);
  if (screen == nullptr) return;
  const QRect avail = screen->availableGeometry();
  const QSize extra = frameExtra(window);
  const QSize most = avail.size() - extra;
  if (window.width() <= most.width() && window.height() <= most.height()) {
    QPoint at = window.pos();
    at.setX(std::clamp(at.x(), avail.left(),
                       std::max(avail.left(), avail.right() + 1 - window.width() - extra.width())));
    at.setY(
        std::clamp(at.y(), avail.top(),
                   std::max(avail.top(), avail.bottom() + 1 - window.height() - extra.height())));
    if (at != window.pos()) window.move(at);
    return;
  }
  // Larger than the screen: maximized, which a window manager fits frame and all; without one
  // the size that fits.
  window.resize(most.boundedTo(window.size()));
  window.move(avail.topLeft());
  window.setWindowState(window.windowState() | Qt::WindowMaximized);
}

QString layoutKey(const QWidget& window) {
  const QScreen* screen = screenOf(window);
  const QSize s = screen != nullptr ? screen->availableGeometry().size() : QSize();
  return QStringLiteral("window/state/%1x%2").arg(s.width()).arg(s.height());
}

void repairLayout(QMainWindow& window, const std::vector<QDockWidget*>& docks) {
  const QScreen* screen = screenOf(window);
  if (screen == nullptr) return;
  const QRect avail = screen->availableGeometry();
  for (QDockWidget* d : docks)
    if (d->isFloating() && !avail.contains(d->frameGeometry())) d->setFloating(false);
  fitIntoScreen(window);
}

}  // namespace kicklab::app
