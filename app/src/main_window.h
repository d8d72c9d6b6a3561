#pragma once
// The main window: menus (File: open a file, open a server database by its PostgreSQL URI, recent,
// import a game folder, quit; Edit: undo/redo; Game: which game of the database; Replay: run a
// preset, automatic sync, export the report; View: the docks, other robots' beliefs; Settings:
// annotator), the window-wide hotkeys, and the docks holding the Workspace's views. Remembers the
// window layout, recent databases and the annotator name in QSettings. The keyboard belongs to the
// hotkeys: no widget but the comment field, while the user edits it, takes the focus (HotkeyFocus).
// The title shows where the user is (DB: the file's name, or "NAME on HOST" for a server):
// "KickLab — DB — GAME — event 3/11 · frame 412 · paused · 1× · loop on". GUI thread only.

#include <QMainWindow>
#include <QString>
#include <memory>
#include <vector>

#include "kicklab/config/defaults.h"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;

namespace kicklab::app {

class HotkeyFocus;
class Workspace;

struct WindowOptions {
  QString annotator;  ///< empty: from QSettings, else the user name
  QString scheme = QString::fromLatin1(config::kDefaultLabelScheme);
  QString preset = QString::fromLatin1(config::kDefaultPreset);
  /// One line on stderr for every refresh that brought in another session's changes ("kicklab:
  /// refreshed event 3/11 (id 17): alice [badView]; bob []"), every lost connection and every
  /// reconnect (`kicklab --verbose`).
  bool verbose = false;
  /// Where this machine keeps its copy of the game folders (videos and logs not at their
  /// stored paths are found below it, pipeline/media.h); empty: from QSettings "media/dir".
  QString mediaDir;
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(WindowOptions options, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Opens a database file or a `postgresql://` URI (closing the current one); false with a message
  /// box-free status line on failure (the message is returned through lastError()).
  bool openDatabase(const QString& path);
  /// Help ▸ Keys (F1): every shortcut of the window, with the mouse's, as a table.
  void showKeys();
  QString keysText() const;
  Workspace* workspace() const { return workspace_.get(); }
  /// The newest problem shown in the status line (a failed open, import, replay, sync or
  /// export), "" before the first.
  const QString& lastError() const { return lastError_; }
  /// Shows a problem in the status bar (red) and keeps it as lastError().
  void reportProblem(const QString& message) { showProblem(message); }
  /// The status line as shown (the outcome of the last menu action, or the last problem).
  QString statusText() const;
  /// The window's action bound to `key` (e.g. "Q", "Space", "Ctrl+Z"), or null.
  QAction* actionFor(const QKeySequence& key) const;
  QString annotator() const { return options_.annotator; }
  /// The media folder in use ("" = stored paths only).
  QString mediaFolder() const { return options_.mediaDir; }
  /// Uses `dir` as the media folder from now on (stored in QSettings "media/dir") and re-opens
  /// the current game's video and logs through it. False (status line) when `dir` is not a
  /// folder; nothing changes then.
  bool setMediaFolder(const QString& dir);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();

  void installShortcuts();
  void placeViews();
  void rememberRecent(const QString& path);
  void openServerDatabase();
  /// --verbose: the events a refresh brought in, as the session now holds them.
  void reportRefresh(const QList<int>& events) const;
  void rebuildRecentMenu();
  void rebuildGameMenu();
  void chooseAnnotator();
  void chooseMediaFolder();
  void importFolder();
  void runReplay();
  void runAutoSync();
  void exportReport();
  void showProblem(const QString& message);
  void showStatus(const QString& text);
  /// A message about the event shown now (an undo, Return's result): cleared once another
  /// event is shown, so that it never stands next to the wrong event (issue 24).
  void showEventStatus(const QString& text, bool problem);
  void updateTitle();
  QAction* addKey(const QString& text, const QList<QKeySequence>& keys, std::function<void()> slot);

  WindowOptions options_;
  std::unique_ptr<Workspace> workspace_;
  std::vector<QDockWidget*> docks_;
  std::vector<QAction*> keyActions_;
  QMenu* recentMenu_ = nullptr;
  QMenu* editMenu_ = nullptr;
  QMenu* gameMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QLabel* status_ = nullptr;
  std::int64_t statusEvent_ = 0;  ///< the event the status message is about; 0: none
  HotkeyFocus* hotkeyFocus_ = nullptr;
  QString dbName_;
  QString lastError_;
  /// Why the annotator name is a default (empty when it was given or chosen).
  QString annotatorWarning_;
};

}  // namespace kicklab::app
