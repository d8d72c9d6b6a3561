#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QSettings>
#include <QStatusBar>
#include <algorithm>
#include <cstdio>
#include <set>

#include "annotation_model.h"
#include "background_job.h"
#include "field_view.h"
#include "hotkey_focus.h"
#include "kicklab/config/defaults.h"
#include "kicklab/config/presets.h"
#include "kicklab/db/database.h"
#include "kicklab/media/in_process.h"
#include "kicklab/pipeline/import.h"
#include "kicklab/pipeline/media.h"
#include "kicklab/pipeline/replay_run.h"
#include "kicklab/pipeline/sync.h"
#include "kicklab/report/report.h"
#include "label_panel.h"
#include "sync_panel.h"
#include "timeline_view.h"
#include "video_view.h"
#include "window_fit.h"
#include "workspace.h"

namespace kicklab::app {

namespace {
constexpr int kMaxRecent = 8;

// What the title calls a database: a file's name, or "NAME on HOST" for a server URI
// (postgresql://[user@]host[:port]/NAME?host=... — libpq's URI form; no password, Database::open
// refuses one).
QString databaseName(const QString& spec) {
  if (!db::isServerUri(spec.toStdString())) return QFileInfo(spec).fileName();
  const int scheme = spec.indexOf(QStringLiteral("://")) + 3;
  const int query = spec.indexOf(QLatin1Char('?'), scheme);
  const QString base = spec.mid(scheme, query < 0 ? -1 : query - scheme);
  const int slash = base.indexOf(QLatin1Char('/'));
  QString host = slash < 0 ? base : base.left(slash);
  host = host.section(QLatin1Char('@'), -1);
  const QString name = slash < 0 ? QString() : base.mid(slash + 1);
  for (const QString& p : spec.mid(query < 0 ? spec.size() : query + 1).split(QLatin1Char('&')))
    if (p.startsWith(QStringLiteral("host="))) host = p.mid(5);
  return (name.isEmpty() ? QStringLiteral("?") : name) + QStringLiteral(" on ") +
         (host.isEmpty() ? QStringLiteral("localhost") : host);
}

}  // namespace

MainWindow::MainWindow(WindowOptions options, QWidget* parent)
    : QMainWindow(parent), options_(std::move(options)) {
  // The app links FFmpeg and Qt itself: import and sync use them in this process (one copy of the
  // video library and of libav's log state), not through the media module.
  media::provide(media::inProcessMedia());
  QSettings settings;
  if (options_.annotator.isEmpty() && settings.contains("annotator")) {
    options_.annotator = settings.value("annotator").toString();
  } else if (options_.annotator.isEmpty()) {
    // No name given or chosen: the login name, said on screen as a default (issue 24).
    const QString user = qEnvironmentVariable("USER");
    options_.annotator = user.isEmpty() ? QStringLiteral("annotator") : user;
    annotatorWarning_ = user.isEmpty()
                            ? tr("a default name: $USER is not set (Settings ▸ Annotator name)")
                            : tr("the login name (Settings ▸ Annotator name)");
  }
  if (options_.mediaDir.isEmpty()) options_.mediaDir = settings.value("media/dir").toString();
  setWindowTitle(tr("KickLab"));
  hotkeyFocus_ = new HotkeyFocus(*this);
  status_ = new QLabel(this);
  // A long message is cut, never widens the window, and a new one relays out nothing else.
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  status_->setMinimumWidth(1);
  statusBar()->addWidget(status_, 1);
  auto* placeholder = new QLabel(tr("Open a KickLab database (File ▸ Open, Ctrl+O)"), this);
  placeholder->setAlignment(Qt::AlignCenter);
  setCentralWidget(placeholder);
  buildMenus();
  restoreGeometry(settings.value("window/geometry").toByteArray());
  if (!settings.contains("window/geometry")) resize(1500, 940);
  fitIntoScreen(*this);
}

MainWindow::~MainWindow() {
  // Docks and central widget hold the workspace's views; the workspace deletes those first.
  workspace_.reset();
}

void MainWindow::buildMenus() {
  auto* file = menuBar()->addMenu(tr("&File"));
  file->addAction(
      tr("&Open database…"), this,
      [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open KickLab database"), {},
                                         tr("KickLab databases (*.db *.sqlite);;All files (*)"));
        if (!path.isEmpty()) openDatabase(path);
      },
      QKeySequence::Open);
  file->addAction(tr("Open &server database…"), this, &MainWindow::openServerDatabase);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  file->addAction(tr("&Import game folder…"), this, &MainWindow::importFolder);
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);
  editMenu_ = menuBar()->addMenu(tr("&Edit"));
  gameMenu_ = menuBar()->addMenu(tr("&Game"));
  auto* replay = menuBar()->addMenu(tr("&Replay"));
  replay->addAction(tr("&Run a preset on all kick events…"), this, &MainWindow::runReplay);
  replay->addAction(tr("Run automatic &sync"), this, &MainWindow::runAutoSync);
  replay->addAction(tr("&Export report…"), this, &MainWindow::exportReport);
  viewMenu_ = menuBar()->addMenu(tr("&View"));
  auto* settingsMenu = menuBar()->addMenu(tr("&Settings"));
  settingsMenu->addAction(tr("&Annotator name…"), this, &MainWindow::chooseAnnotator);
  settingsMenu->addAction(tr("&Media folder…"), this, &MainWindow::chooseMediaFolder);
  auto* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Keys…"), this, &MainWindow::showKeys, QKeySequence(Qt::Key_F1));
}

QString MainWindow::keysText() const {
  QStringList rows;
  const auto row = [&rows](const QString& keys, const QString& what) {
    rows << QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                .arg(keys.toHtmlEscaped(), what.toHtmlEscaped());
  };
  for (QAction* a : keyActions_) {
    QStringList keys;
    for (const auto& k : a->shortcuts()) keys << k.toString(QKeySequence::NativeText);
    if (!keys.isEmpty()) row(keys.join(QStringLiteral(", ")), a->text().remove(QLatin1Char('&')));
  }
  for (auto* menu : menuBar()->findChildren<QMenu*>())
    for (QAction* a : menu->actions())
      if (!a->shortcuts().isEmpty() &&
          std::find(keyActions_.begin(), keyActions_.end(), a) == keyActions_.end())
        row(a->shortcut().toString(QKeySequence::NativeText),
            menu->title().remove(QLatin1Char('&')) + QStringLiteral(" ▸ ") +
                a->text().remove(QLatin1Char('&')));
  row(tr("Mouse wheel on the video / field"),
      tr("zoom around the pointer (0 or double click: fit)"));
  row(tr("Mouse wheel on the timeline"), tr("zoom; Shift+wheel or right drag scrolls"));
  return QStringLiteral("<table cellspacing=4>") + rows.join(QString()) +
         QStringLiteral("</table>");
}

void MainWindow::showKeys() {
  auto* box =
      new QMessageBox(QMessageBox::NoIcon, tr("Keys"), keysText(), QMessageBox::Close, this);
  box->setTextFormat(Qt::RichText);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

QAction* MainWindow::addKey(const QString& text, const QList<QKeySequence>& keys,
                            std::function<void()> slot) {
  auto* a = new QAction(text, this);
  a->setShortcuts(keys);
  a->setShortcutContext(Qt::WindowShortcut);
  connect(a, &QAction::triggered, this, std::move(slot));
  addAction(a);
  keyActions_.push_back(a);
  return a;
}

QAction* MainWindow::actionFor(const QKeySequence& key) const {
  for (auto* a : actions())
    for (const auto& k : a->shortcuts())
      if (k == key) return a;
  for (auto* menu : menuBar()->findChildren<QMenu*>())
    for (auto* a : menu->actions())
      for (const auto& k : a->shortcuts())
        if (k == key) return a;
  return nullptr;
}

void MainWindow::installShortcuts() {
  for (auto* a : keyActions_) delete a;
  keyActions_.clear();
  editMenu_->clear();
  if (!workspace_) return;
  Workspace* w = workspace_.get();
  auto* undo = w->undoStack().createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence(QStringLiteral("Ctrl+Z")));
  auto* redo = w->undoStack().createRedoAction(this, tr("&Redo"));
  redo->setShortcuts(
      {QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y"))});
  editMenu_->addAction(undo);
  editMenu_->addAction(redo);
  keyActions_.push_back(undo);
  keyActions_.push_back(redo);

  std::set<QString> labelKeys;
  for (const auto& label : w->session().scheme().labels) {
    if (label.hotkey.empty()) continue;
    const QString key = QString::fromStdString(label.hotkey).toUpper();
    labelKeys.insert(key);
    const std::string k = label.key;
    addKey(tr("Toggle %1").arg(QString::fromStdString(label.key)), {QKeySequence(key)},
           [w, k] { w->labelPanel()->toggleLabel(k); });
  }
  // Navigation letters yield to a scheme's label hotkeys; the arrows always work.
  const auto keys = [&labelKeys](QList<QKeySequence> list, const QString& letter) {
    if (!labelKeys.count(letter)) list << QKeySequence(letter);
    return list;
  };
  VideoController* video = &w->video();
  EventListModel* events = &w->events();
  addKey(tr("Play/pause"), {QKeySequence(Qt::Key_Space)}, [video] { video->togglePlay(); });
  addKey(tr("Previous frame"), {QKeySequence(Qt::Key_Left)}, [video] { video->stepFrames(-1); });
  addKey(tr("Next frame"), {QKeySequence(Qt::Key_Right)}, [video] { video->stepFrames(1); });
  addKey(tr("Back 1 s"), {QKeySequence(QStringLiteral("Shift+Left"))},
         [video] { video->stepSeconds(-1.0); });
  addKey(tr("Forward 1 s"), {QKeySequence(QStringLiteral("Shift+Right"))},
         [video] { video->stepSeconds(1.0); });
  addKey(tr("Next event"), keys({QKeySequence(Qt::Key_Down)}, "N"), [events] { events->next(); });
  addKey(tr("Previous event"), keys({QKeySequence(Qt::Key_Up)}, "P"),
         [events] { events->previous(); });
  addKey(tr("Next unlabeled event"), keys({QKeySequence(Qt::Key_PageDown)}, "U"),
         [events] { events->nextUnlabeled(); });
  addKey(tr("Previous unlabeled event"),
         {QKeySequence(Qt::Key_PageUp), QKeySequence(QStringLiteral("Shift+U"))},
         [events] { events->previousUnlabeled(); });
  addKey(tr("Zoom in (video)"), {QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal)},
         [w] { w->videoView()->zoomBy(1.25); });
  addKey(tr("Zoom out (video)"), {QKeySequence(Qt::Key_Minus)},
         [w] { w->videoView()->zoomBy(0.8); });
  addKey(tr("Fit the video"), {QKeySequence(Qt::Key_0)}, [w] { w->videoView()->zoomFit(); });
  addKey(tr("Event start"), {QKeySequence(Qt::Key_Home)}, [w] { w->seekToCurrentEvent(); });
  addKey(tr("Loop event on/off"), keys({}, "L"), [video] { video->setLooping(!video->looping()); });
  addKey(tr("Slower"), {QKeySequence(Qt::Key_BracketLeft)},
         [video] { video->setSpeed(slowerSpeed(video->speed())); });
  addKey(tr("Faster"), {QKeySequence(Qt::Key_BracketRight)},
         [video] { video->setSpeed(fasterSpeed(video->speed())); });
  // Not plain Return: the comment field needs Return to store itself.
  addKey(tr("Comment"), {QKeySequence(QStringLiteral("Ctrl+Return"))},
         [w] { w->labelPanel()->commentEdit()->setFocus(); });
  // Return (and the keypad's Enter) stores what is shown, except while the comment is being
  // edited: a window shortcut would take Return from the comment field (QLineEdit does not claim
  // it in its ShortcutOverride), so the action is off while the field has the focus.
  QAction* accept = addKey(tr("Store what is shown and go on"),
                           {QKeySequence(Qt::Key_Return), QKeySequence(Qt::Key_Enter)},
                           [w] { w->labelPanel()->confirmShown(); });
  QPointer<QLineEdit> comment = w->labelPanel()->commentEdit();
  connect(qApp, &QApplication::focusChanged, accept,
          [accept, comment](QWidget*, QWidget* now) { accept->setEnabled(now != comment); });
}

void MainWindow::placeViews() {
  for (auto* d : docks_) d->deleteLater();
  docks_.clear();
  viewMenu_->clear();
  if (!workspace_) return;
  Workspace* w = workspace_.get();
  setCentralWidget(w->videoView());
  const auto dock = [this](QWidget* view, const QString& title, const QString& name,
                           Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(view);
    addDockWidget(area, d);
    viewMenu_->addAction(d->toggleViewAction());
    docks_.push_back(d);
    return d;
  };
  // The label dock runs the window's full height; the timeline spans the field and the video.
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
  dock(w->labelPanel(), tr("Labels"), "labels", Qt::RightDockWidgetArea);
  w->labelPanel()->setAnnotatorNote(options_.annotator, annotatorWarning_);
  connect(w->labelPanel(), &LabelPanel::status, this, &MainWindow::showEventStatus);
  hotkeyFocus_->allowEditor(w->labelPanel()->commentEdit());
  auto* field = dock(w->fieldView(), tr("Field"), "field", Qt::LeftDockWidgetArea);
  auto* sync = dock(w->syncPanel(), tr("Sync"), "sync", Qt::LeftDockWidgetArea);
  auto* list = dock(w->labelPanel()->eventList(), tr("Events"), "events", Qt::LeftDockWidgetArea);
  tabifyDockWidget(field, sync);
  tabifyDockWidget(sync, list);
  field->raise();
  dock(w->timelineArea(), tr("Timeline"), "timeline", Qt::BottomDockWidgetArea);
  viewMenu_->addSeparator();
  auto* others = viewMenu_->addAction(tr("Other robots' beliefs"));
  others->setCheckable(true);
  others->setChecked(QSettings().value("view/otherRobots", false).toBool());
  w->setShowOtherRobots(others->isChecked());
  connect(others, &QAction::toggled, this, [w](bool on) {
    QSettings().setValue("view/otherRobots", on);
    w->setShowOtherRobots(on);
  });
  resizeDocks({docks_[1]}, {420}, Qt::Horizontal);
  resizeDocks({docks_[0]}, {w->labelPanel()->minimumSizeHint().width()}, Qt::Horizontal);
  // A layout saved on this screen size only (a squeezed one from a small screen does not come
  // back on a large one), and repaired when it does not fit (window_fit.h).
  QSettings settings;
  restoreState(settings.value(layoutKey(*this)).toByteArray());
  repairLayout(*this, docks_);
}

bool MainWindow::openDatabase(const QString& path) {
  auto session = Session::open(path.toStdString(), options_.annotator.toStdString(),
                               options_.scheme.toStdString(), options_.mediaDir.toStdString());
  if (!session) {
    showProblem(QString::fromStdString(session.error()));
    return false;
  }
  workspace_.reset();
  auto* placeholder = new QLabel(this);
  setCentralWidget(placeholder);
  workspace_ = std::make_unique<Workspace>(std::move(*session), options_.preset.toStdString());
  connect(workspace_.get(), &Workspace::problem, this, [this](const QString& message) {
    showProblem(message);
    if (options_.verbose) std::fprintf(stderr, "kicklab: %s\n", message.toUtf8().constData());
  });
  connect(workspace_.get(), &Workspace::reconnected, this, [this](const QString& message) {
    showStatus(message);
    if (options_.verbose) std::fprintf(stderr, "kicklab: %s\n", message.toUtf8().constData());
  });
  connect(workspace_.get(), &Workspace::labelsRefreshed, this, &MainWindow::reportRefresh);
  connect(&workspace_->annotations(), &AnnotationModel::announced, this,
          [this](const QString& text) { showEventStatus(text, false); });
  connect(&workspace_->events(), &EventListModel::currentChanged, this, [this](int event) {
    const auto& events = workspace_->session().events();
    const std::int64_t shown =
        event >= 0 && event < static_cast<int>(events.size()) ? events[event].event.id : 0;
    if (statusEvent_ != 0 && shown != statusEvent_) {
      status_->clear();
      statusEvent_ = 0;
    }
  });
  placeViews();
  installShortcuts();
  rebuildGameMenu();
  connect(&workspace_->session(), &Session::gameChanged, this, &MainWindow::rebuildGameMenu);
  rememberRecent(path);
  dbName_ = databaseName(path);
  VideoController* video = &workspace_->video();
  connect(&workspace_->events(), &EventListModel::currentChanged, this, &MainWindow::updateTitle);
  connect(&workspace_->session(), &Session::gameChanged, this, &MainWindow::updateTitle);
  connect(video, &VideoController::frameShown, this, &MainWindow::updateTitle);
  connect(video, &VideoController::playingChanged, this, &MainWindow::updateTitle);
  connect(video, &VideoController::speedChanged, this, &MainWindow::updateTitle);
  connect(video, &VideoController::loopingChanged, this, &MainWindow::updateTitle);
  updateTitle();
  const auto& s = workspace_->session();
  const QString game =
      s.gameIndex() >= 0 ? QString::fromStdString(s.games()[s.gameIndex()].name) : tr("no game");
  showStatus(tr("%1: %2 events of %3 robot logs · annotator %4 · scheme %5")
                 .arg(game)
                 .arg(s.events().size())
                 .arg(s.logs().size())
                 .arg(options_.annotator, QString::fromStdString(s.scheme().name)) +
             (workspace_->problems().isEmpty()
                  ? QString()
                  : QStringLiteral(" · ") + workspace_->problems().join(QStringLiteral("; "))));
  return true;
}

void MainWindow::rebuildGameMenu() {
  gameMenu_->clear();
  if (!workspace_) return;
  Session& s = workspace_->session();
  auto* group = new QActionGroup(gameMenu_);
  for (int i = 0; i < static_cast<int>(s.games().size()); ++i) {
    const auto& g = s.games()[i];
    auto* a = gameMenu_->addAction(tr("%1 (half %2, %3)")
                                       .arg(QString::fromStdString(g.name))
                                       .arg(g.half)
                                       .arg(QString::fromStdString(g.groupTag)));
    a->setCheckable(true);
    a->setChecked(i == s.gameIndex());
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, i] {
      if (!workspace_ || workspace_->session().gameIndex() == i) return;
      if (auto st = workspace_->session().selectGame(i); !st)
        showProblem(QString::fromStdString(st.error()));
      const auto& ss = workspace_->session();
      if (ss.gameIndex() >= 0)
        showStatus(tr("%1: %2 events of %3 robot logs")
                       .arg(QString::fromStdString(ss.games()[ss.gameIndex()].name))
                       .arg(ss.events().size())
                       .arg(ss.logs().size()));
    });
  }
  gameMenu_->setEnabled(!gameMenu_->isEmpty());
}

void MainWindow::updateTitle() {
  if (!workspace_) return setWindowTitle(tr("KickLab"));
  const Session& s = workspace_->session();
  const VideoController& v = workspace_->video();
  const QString game =
      s.gameIndex() >= 0 ? QString::fromStdString(s.games()[s.gameIndex()].name) : tr("no game");
  const int event = workspace_->events().current();
  QString where = event >= 0 ? tr("event %1/%2").arg(event + 1).arg(s.events().size())
                             : tr("no event (%1)").arg(s.events().size());
  if (v.isOpen() && v.current().number >= 0) where += tr(" · frame %1").arg(v.current().number);
  setWindowTitle(tr("KickLab — %1 — %2 — %3 · %4 · %5× · loop %6")
                     .arg(dbName_, game, where, v.playing() ? tr("playing") : tr("paused"))
                     .arg(v.speed())
                     .arg(v.looping() ? tr("on") : tr("off")));
}

QString MainWindow::statusText() const {
  return status_->text();
}

void MainWindow::showProblem(const QString& message) {
  lastError_ = message;
  status_->setText(message);
  status_->setStyleSheet(QStringLiteral("color: #c02020"));
  statusEvent_ = 0;
}

void MainWindow::showStatus(const QString& text) {
  status_->setText(text);
  status_->setStyleSheet(QString());
  statusEvent_ = 0;
}

void MainWindow::showEventStatus(const QString& text, bool problem) {
  problem ? showProblem(text) : showStatus(text);
  if (!workspace_) return;
  const int event = workspace_->events().current();
  const auto& events = workspace_->session().events();
  statusEvent_ = event >= 0 && event < static_cast<int>(events.size()) ? events[event].event.id : 0;
}

void MainWindow::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recent").toStringList();
  // A server URI as given (it carries no password: Database::open refuses one).
  const QString full =
      db::isServerUri(path.toStdString()) ? path : QFileInfo(path).absoluteFilePath();
  recent.removeAll(full);
  recent.prepend(full);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue("recent", recent);
  rebuildRecentMenu();
}

void MainWindow::openServerDatabase() {
  bool ok = false;
  const QString uri = QInputDialog::getText(
                          this, tr("Open server database"),
                          tr("PostgreSQL connection URI, e.g. postgresql://host/kicklab?user=NAME\n"
                             "(no password here: libpq takes it from ~/.pgpass or PGPASSFILE)"),
                          QLineEdit::Normal, QStringLiteral("postgresql://"), &ok)
                          .trimmed();
  if (!ok || uri.isEmpty()) return;
  if (!db::isServerUri(uri.toStdString()))
    return showProblem(
        tr("%1: not a PostgreSQL URI (postgresql://…); open a file with File ▸ Open").arg(uri));
  openDatabase(uri);
}

void MainWindow::reportRefresh(const QList<int>& events) const {
  if (!options_.verbose || !workspace_) return;
  const Session& s = workspace_->session();
  for (int i : events) {
    const EventEntry& e = s.events()[static_cast<std::size_t>(i)];
    QStringList who;
    for (const auto& a : e.annotations) {
      QStringList labels;
      for (const auto& l : a.labels) labels << QString::fromStdString(l);
      who << QStringLiteral("%1 [%2]").arg(QString::fromStdString(a.annotator), labels.join(' '));
    }
    std::fprintf(stderr, "kicklab: refreshed event %d/%zu (id %lld): %s\n", i + 1,
                 s.events().size(), static_cast<long long>(e.event.id),
                 who.join(QStringLiteral("; ")).toUtf8().constData());
  }
  std::fflush(stderr);
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  QSettings settings;
  for (const QString& path : settings.value("recent").toStringList())
    recentMenu_->addAction(path, this, [this, path] { openDatabase(path); });
  recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

void MainWindow::chooseMediaFolder() {
  const QString dir = QFileDialog::getExistingDirectory(
      this, tr("Media folder: this machine's copy of the game folders"), options_.mediaDir);
  if (!dir.isEmpty()) setMediaFolder(dir);
}

bool MainWindow::setMediaFolder(const QString& dir) {
  if (auto folder = pipeline::MediaLocator::open(dir.toStdString()); !folder) {
    showProblem(QString::fromStdString(folder.error()));
    return false;
  }
  options_.mediaDir = dir;
  QSettings().setValue("media/dir", dir);
  if (workspace_) {
    if (auto s = workspace_->session().setMediaFolder(dir.toStdString()); !s) {
      showProblem(QString::fromStdString(s.error()));
      return false;
    }
  }
  showStatus(tr("media folder: %1").arg(dir));
  return true;
}

void MainWindow::chooseAnnotator() {
  bool ok = false;
  const QString name = QInputDialog::getText(this, tr("Annotator"), tr("Your name:"),
                                             QLineEdit::Normal, options_.annotator, &ok)
                           .trimmed();
  if (!ok || name.isEmpty()) return;
  options_.annotator = name;
  annotatorWarning_.clear();
  QSettings().setValue("annotator", name);
  if (workspace_) workspace_->labelPanel()->setAnnotatorNote(name, {});
  showStatus(tr("annotator: %1").arg(name));
  if (workspace_) {
    workspace_->session().setAnnotator(name.toStdString());
    workspace_->undoStack().clear();
    workspace_->annotations().clearDrafts();
    workspace_->annotations().showEvent(workspace_->annotations().eventId());
  }
}

void MainWindow::importFolder() {
  if (!workspace_) {
    showProblem(tr("open or create a database first (File ▸ Open)"));
    return;
  }
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Import game folder"));
  if (dir.isEmpty()) return;
  const std::string dbPath = workspace_->session().dbPath();
  runInBackground(
      this, tr("Importing %1").arg(dir),
      [dbPath, dir = dir.toStdString()](const JobProgress& progress) -> core::Result<std::string> {
        auto db = db::Database::open(dbPath);
        if (!db) return core::Error{db.error()};
        pipeline::ImportOptions options;
        int lines = 0;
        options.report = [&](const std::string& line) { progress(++lines, 0, line); };
        auto summary = pipeline::importGames(dir, *db, options);
        if (!summary) return core::Error{summary.error()};
        return "imported " + std::to_string(summary->games) + " games, " +
               std::to_string(summary->events) + " events, " +
               std::to_string(summary->problems.size()) + " problems";
      },
      [this](bool ok, const QString& text) {
        if (!ok) return showProblem(text);
        showStatus(text);
        if (workspace_) {
          if (auto s = workspace_->session().reload(); !s)
            showProblem(QString::fromStdString(s.error()));
        }
      });
}

void MainWindow::runReplay() {
  if (!workspace_) return;
  QStringList presets;
  for (const auto& p : config::presetNames()) presets << QString::fromStdString(p);
  bool chosen = false;
  const QString preset = QInputDialog::getItem(this, tr("Replay"), tr("Preset:"), presets,
                                               presets.indexOf(options_.preset), false, &chosen);
  if (!chosen) return;
  const std::string dbPath = workspace_->session().dbPath();
  runInBackground(
      this, tr("Replaying %1").arg(preset),
      [dbPath,
       preset = preset.toStdString()](const JobProgress& progress) -> core::Result<std::string> {
        auto db = db::Database::open(dbPath);
        if (!db) return core::Error{db.error()};
        auto params = config::loadPreset(preset);
        if (!params) return core::Error{params.error()};
        auto field = config::loadField(config::kDefaultField);
        if (!field) return core::Error{field.error()};
        pipeline::RunOptions options;
        options.params = std::move(*params);
        options.field = std::move(*field);
        options.threads = 2;
        options.progress = [&](std::size_t done, std::size_t total) {
          progress(static_cast<int>(done), static_cast<int>(total), {});
        };
        pipeline::RunSummary summary;
        auto run = pipeline::replayRun(*db, options, summary);
        if (!run) return core::Error{run.error()};
        return pipeline::formatRunSummary(summary);
      },
      [this](bool ok, const QString& text) {
        if (!ok) return showProblem(text);
        showStatus(text.section('\n', 0, 0));
        if (workspace_) workspace_->events().setCurrent(workspace_->events().current());
      });
}

void MainWindow::runAutoSync() {
  if (!workspace_) return;
  const std::string dbPath = workspace_->session().dbPath();
  runInBackground(
      this, tr("Synchronising every robot log"),
      [dbPath, mediaDir = options_.mediaDir.toStdString()](
          const JobProgress& progress) -> core::Result<std::string> {
        auto db = db::Database::open(dbPath);
        if (!db) return core::Error{db.error()};
        // The job's own locator (not thread-safe, so not shared with the GUI's session).
        auto media = mediaDir.empty()
                         ? core::Result<pipeline::MediaLocator>(pipeline::MediaLocator{})
                         : pipeline::MediaLocator::open(mediaDir);
        if (!media) return core::Error{media.error()};
        pipeline::SyncOptions options;
        options.media = &*media;
        int lines = 0;
        options.report = [&](const std::string& line) { progress(++lines, 0, line); };
        auto synced = pipeline::syncGames(*db, options);
        if (!synced) return core::Error{synced.error()};
        int failed = 0;
        for (const auto& r : *synced) failed += !r.result;
        return "synchronised " + std::to_string(synced->size() - failed) + " robot logs" +
               (failed > 0 ? ", " + std::to_string(failed) + " failed" : std::string());
      },
      [this](bool ok, const QString& text) {
        if (!ok) return showProblem(text);
        showStatus(text);
        if (workspace_) {
          if (auto s = workspace_->session().reload(); !s)
            showProblem(QString::fromStdString(s.error()));
        }
      });
}

void MainWindow::exportReport() {
  if (!workspace_) return;
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export report"), QString(),
      tr("HTML report (*.html);;Markdown (*.md);;CSV (*.csv);;JSON (*.json)"));
  if (path.isEmpty()) return;
  const QString suffix = QFileInfo(path).suffix().toLower();
  auto format = report::parseReportFormat(suffix == "markdown" ? "md" : suffix.toStdString());
  if (!format) return showProblem(QString::fromStdString(format.error()));
  // The report is quick (tens of ms) and paints charts: it runs here, on the GUI thread.
  auto db = db::Database::open(workspace_->session().dbPath());
  if (!db) return showProblem(QString::fromStdString(db.error()));
  auto report = report::buildReport(*db, {});
  if (!report) return showProblem(QString::fromStdString(report.error()));
  auto text = report::formatReport(*report, *format);
  if (!text) return showProblem(QString::fromStdString(text.error()));
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(text->data(), static_cast<qint64>(text->size())) !=
          static_cast<qint64>(text->size()))
    return showProblem(tr("%1: cannot write the report: %2").arg(path, file.errorString()));
  showStatus(tr("report written to %1").arg(path));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (workspace_) workspace_->labelPanel()->commitComment();
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue(layoutKey(*this), saveState());
  QMainWindow::closeEvent(event);
}

}  // namespace kicklab::app
