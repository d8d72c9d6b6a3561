#pragma once
// The keyboard belongs to a window's hotkeys (issue 13). A focused widget that takes text (a line
// edit, a spin box's field, an editable combo box) gets letters, Space, brackets and Ctrl+Z before
// the window's shortcuts do, so no widget of the guarded window holds the focus, whether Qt gives
// it on activation (the first focusable widget), on a click or on Tab, except the text editors
// allowed here while the user edits in them. An edit starts when the user clicks into the editor
// or the window's action focuses it (Ctrl+Return for the comment) and ends, giving the keys back,
// on Escape or a click anywhere else in the window (the editor's own Return handling aside); the
// editor sees the usual focus-out then (a QLineEdit emits editingFinished).
// GUI thread only; the window and the editors must outlive the guard (it is their child).

#include <QObject>
#include <QPointer>
#include <vector>

class QWidget;

namespace kicklab::app {

class HotkeyFocus : public QObject {
  Q_OBJECT

 public:
  /// Guards `window` (a top-level widget) from now on: its widgets, present and future, are
  /// made Qt::NoFocus when they are polished, and any of them that still gets the focus loses it.
  explicit HotkeyFocus(QWidget& window);

  /// Lets `editor` (a widget of the window) take the focus by a click (Qt::ClickFocus, never by
  /// Tab or activation) and by setFocus(), until the edit ends.
  void allowEditor(QWidget* editor);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool inWindow(const QWidget* w) const;
  bool isEditor(const QWidget* w) const;
  void onFocusChanged(QWidget* old, QWidget* now);

  QWidget& window_;
  std::vector<QPointer<QWidget>> editors_;
};

}  // namespace kicklab::app
