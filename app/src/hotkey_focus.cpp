#include "hotkey_focus.h"

#include <QApplication>
#include <QKeyEvent>
#include <QTimer>
#include <QWidget>
#include <algorithm>

namespace kicklab::app {

HotkeyFocus::HotkeyFocus(QWidget& window) : QObject(&window), window_(window) {
  for (auto* w : window_.findChildren<QWidget*>()) w->setFocusPolicy(Qt::NoFocus);
  window_.setFocusPolicy(Qt::NoFocus);
  qApp->installEventFilter(this);
  connect(qApp, &QApplication::focusChanged, this, &HotkeyFocus::onFocusChanged);
}

void HotkeyFocus::allowEditor(QWidget* editor) {
  if (editor == nullptr || isEditor(editor)) return;
  editors_.emplace_back(editor);
  editor->setFocusPolicy(Qt::ClickFocus);
}

bool HotkeyFocus::inWindow(const QWidget* w) const {
  return w != nullptr && w->window() == &window_;
}

bool HotkeyFocus::isEditor(const QWidget* w) const {
  return std::any_of(editors_.begin(), editors_.end(),
                     [w](const QPointer<QWidget>& e) { return e == w; });
}

bool HotkeyFocus::eventFilter(QObject* watched, QEvent* event) {
  if (!watched->isWidgetType()) return false;
  auto* w = static_cast<QWidget*>(watched);
  switch (event->type()) {
    case QEvent::Polish:
      // Polish comes before a widget is first shown: in time for widgets made later (a dock's
      // tab bar once two docks are tabified, the views of a newly opened database).
      if (inWindow(w) && !isEditor(w)) w->setFocusPolicy(Qt::NoFocus);
      break;
    case QEvent::MouseButtonPress: {
      QWidget* focused = QApplication::focusWidget();
      if (inWindow(w) && isEditor(focused) && inWindow(focused) && w != focused &&
          !focused->isAncestorOf(w))
        focused->clearFocus();
      break;
    }
    case QEvent::KeyPress:
      if (isEditor(w) && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
        w->clearFocus();
        return true;
      }
      break;
    default:
      break;
  }
  return false;
}

void HotkeyFocus::onFocusChanged(QWidget*, QWidget* now) {
  if (!inWindow(now) || isEditor(now)) return;
  // Not from inside the focus change itself: Qt is still delivering its focus events.
  QTimer::singleShot(0, this, [now = QPointer<QWidget>(now)] {
    if (now && now->hasFocus()) now->clearFocus();
  });
}

}  // namespace kicklab::app
