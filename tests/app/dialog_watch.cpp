#include "dialog_watch.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDialog>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QPointer>
#include <QProgressDialog>
#include <QTimer>
#include <cstdlib>

#include "watchdog.h"

namespace kicklab::app::test {

namespace {

QString describe(const QWidget& w) {
  QString text = QString::fromLatin1(w.metaObject()->className()) + " '" + w.windowTitle() + "'";
  if (const auto* box = qobject_cast<const QMessageBox*>(&w)) text += ": " + box->text();
  return text;
}

}  // namespace

void watchDialogs(std::chrono::seconds defaultBound) {
  std::chrono::seconds bound = defaultBound;
  if (const char* s = std::getenv("KICKLAB_TEST_DIALOG_BOUND_S")) {
    char* end = nullptr;
    const long v = std::strtol(s, &end, 10);
    if (end != s && *end == '\0' && v > 0) bound = std::chrono::seconds(v);
  }
  struct Seen {
    QPointer<QWidget> widget;
    QElapsedTimer open;
  };
  auto* timer = new QTimer(qApp);
  auto seen = std::make_shared<Seen>();
  timer->setInterval(100);
  QObject::connect(timer, &QTimer::timeout, [seen, bound] {
    QWidget* modal = QApplication::activeModalWidget();
    if (modal == nullptr) {
      if (seen->widget != nullptr || seen->open.isValid()) kicklab::test::setWaitingOn({});
      seen->widget = nullptr;
      seen->open.invalidate();
      return;
    }
    if (seen->widget != modal) {
      seen->widget = modal;
      seen->open.start();
    }
    const qint64 seconds = seen->open.elapsed() / 1000;
    const QString what = describe(*modal);
    kicklab::test::setWaitingOn("open dialog: " + what.toStdString() + " for " +
                                std::to_string(seconds) + " s");
    if (qobject_cast<QProgressDialog*>(modal) != nullptr) return;
    if (seen->open.elapsed() <= std::chrono::milliseconds(bound).count()) return;
    ADD_FAILURE() << "dialog watch: " << what.toStdString() << " open for " << seconds
                  << " s with no answer; rejected";
    seen->open.start();
    if (auto* dialog = qobject_cast<QDialog*>(modal))
      dialog->reject();
    else
      modal->close();
  });
  timer->start();
}

}  // namespace kicklab::app::test
