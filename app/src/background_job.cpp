#include "background_job.h"

#include <QPointer>
#include <QProgressDialog>
#include <QThread>
#include <exception>

namespace kicklab::app {

void runInBackground(QWidget* parent, const QString& title, JobWork work,
                     std::function<void(bool ok, const QString& text)> done) {
  auto* dialog = new QProgressDialog(title, QString(), 0, 0, parent);
  dialog->setWindowTitle(title);
  dialog->setMinimumDuration(0);
  dialog->setWindowModality(Qt::WindowModal);
  dialog->show();
  QPointer<QProgressDialog> guard(dialog);
  QThread* thread = QThread::create([guard, work = std::move(work), done = std::move(done)] {
    const JobProgress progress = [guard](int n, int total, const std::string& line) {
      QMetaObject::invokeMethod(
          guard.data(),
          [guard, n, total, text = QString::fromStdString(line)] {
            if (!guard) return;
            guard->setMaximum(total);
            guard->setValue(n);
            if (!text.isEmpty()) guard->setLabelText(text);
          },
          Qt::QueuedConnection);
    };
    bool ok = false;
    QString text;
    try {
      auto r = work(progress);
      ok = r.ok();
      text = QString::fromStdString(ok ? r.value() : r.error());
    } catch (const std::exception& e) {
      text = QStringLiteral("unexpected error: %1").arg(e.what());
    }
    QMetaObject::invokeMethod(
        guard.data(),
        [guard, done, ok, text] {
          done(ok, text);
          if (guard) guard->deleteLater();
        },
        Qt::QueuedConnection);
  });
  QObject::connect(thread, &QThread::finished, thread, &QObject::deleteLater);
  thread->start();
}

}  // namespace kicklab::app
