#include "sync_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "kicklab/pipeline/sync.h"
#include "session.h"
#include "time_cursor.h"

namespace kicklab::app {

SyncPanel::SyncPanel(Session& session, TimeCursor& cursor, QWidget* parent)
    : QWidget(parent),
      session_(session),
      cursor_(cursor),
      table_(new QTableWidget(this)),
      moment_(new QComboBox(this)),
      status_(new QLabel(this)) {
  table_->setColumnCount(5);
  table_->setHorizontalHeaderLabels(
      {tr("Robot"), tr("Method"), tr("Offset ms"), tr("Drift ppm"), tr("Residual ms")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setFocusPolicy(Qt::NoFocus);
  moment_->setFocusPolicy(Qt::NoFocus);
  auto* mark = new QPushButton(tr("Mark this frame"), this);
  auto* store = new QPushButton(tr("Store manual sync"), this);
  auto* clear = new QPushButton(tr("Clear points"), this);
  for (auto* b : {mark, store, clear}) b->setFocusPolicy(Qt::NoFocus);
  // Narrow enough for a laptop's side dock (issue 24): the moment on a row of its own, the
  // buttons below it, the status line cut rather than widening the dock.
  moment_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  moment_->setMinimumContentsLength(12);
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  status_->setMinimumWidth(1);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Log moment"), this));
  row->addWidget(moment_, 1);
  auto* row2 = new QHBoxLayout;
  row2->addWidget(mark);
  row2->addWidget(store);
  auto* row3 = new QHBoxLayout;
  row3->addWidget(status_, 1);
  row3->addWidget(clear);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(table_, 1);
  layout->addLayout(row);
  layout->addLayout(row2);
  layout->addLayout(row3);

  connect(mark, &QPushButton::clicked, this, qOverload<>(&SyncPanel::markPoint));
  connect(store, &QPushButton::clicked, this, &SyncPanel::storeManualSync);
  connect(clear, &QPushButton::clicked, this, [this] {
    points_.clear();
    status_->setText(tr("no manual points"));
  });
  connect(table_, &QTableWidget::itemSelectionChanged, this, &SyncPanel::refreshMoments);
  connect(&session_, &Session::gameChanged, this, [this] {
    points_.clear();
    refresh();
  });
  connect(&session_, &Session::syncChanged, this, &SyncPanel::refresh);
  refresh();
  status_->setText(tr("no manual points"));
}

void SyncPanel::refresh() {
  const auto& logs = session_.logs();
  const int selected = selectedLog();
  table_->setRowCount(static_cast<int>(logs.size()));
  for (int i = 0; i < static_cast<int>(logs.size()); ++i) {
    const auto& c = logs[i].clock;
    const QStringList cells{
        tr("#%1 %2")
            .arg(logs[i].log.playerNumber)
            .arg(QString::fromStdString(logs[i].log.robotName)),
        c.synced ? QString::fromStdString(c.method)
                 : tr("unsynced (%1)")
                       .arg(QString::fromStdString(c.method.substr(c.method.find(':') + 1))),
        QString::number(c.offsetMs, 'f', 1), QString::number(c.drift * 1e6, 'f', 1),
        c.synced ? QString::number(c.residualMs, 'f', 1) : tr("—")};
    for (int col = 0; col < cells.size(); ++col) {
      auto* item = new QTableWidgetItem(cells[col]);
      if (!c.synced) item->setForeground(QColor(200, 110, 0));
      table_->setItem(i, col, item);
    }
  }
  table_->resizeColumnsToContents();
  if (selected >= 0 && selected < table_->rowCount())
    table_->selectRow(selected);
  else if (table_->rowCount() > 0)
    table_->selectRow(0);
  refreshMoments();
}

int SyncPanel::selectedLog() const {
  const auto rows =
      table_->selectionModel() ? table_->selectionModel()->selectedRows() : QModelIndexList{};
  return rows.isEmpty() ? -1 : rows.front().row();
}

void SyncPanel::selectLog(int log) {
  table_->selectRow(log);
}

void SyncPanel::refreshMoments() {
  moment_->clear();
  const int log = selectedLog();
  moment_->addItem(tr("log time at the cursor"), -1.0);
  if (log < 0) return;
  const auto& track = session_.logs()[log].track;
  if (!track) return;
  for (const auto& band : track->bands)
    moment_->addItem(tr("→ %1 at log %2 s")
                         .arg(QString::fromStdString(band.state))
                         .arg(band.beginMs / 1000.0, 0, 'f', 3),
                     band.beginMs / 1000.0);
}

void SyncPanel::markPoint() {
  const int log = selectedLog();
  double logS = moment_->currentData().toDouble();
  if (log >= 0 && logS < 0) logS = session_.logTime(log, cursor_.time()) / 1000.0;
  markPoint(logS);
}

void SyncPanel::markPoint(double logS) {
  const int log = selectedLog();
  if (log < 0) {
    status_->setText(tr("select a robot log first"));
    return;
  }
  if (log != pointsLog_) points_.clear();
  pointsLog_ = log;
  points_.emplace_back(logS, cursor_.time());
  status_->setText(tr("%1 point(s) for #%2; last: log %3 s = video %4 s")
                       .arg(points_.size())
                       .arg(session_.logs()[log].log.playerNumber)
                       .arg(logS, 0, 'f', 3)
                       .arg(cursor_.time(), 0, 'f', 3));
}

bool SyncPanel::storeManualSync() {
  if (points_.empty() || pointsLog_ < 0 || pointsLog_ >= static_cast<int>(session_.logs().size())) {
    status_->setText(tr("mark at least one point first"));
    return false;
  }
  // The same library call as `replay sync --log ID --point L=V`.
  auto fit = pipeline::syncManually(session_.db(), session_.logs()[pointsLog_].log.id, points_);
  if (!fit) {
    status_->setText(QString::fromStdString(fit.error()));
    return false;
  }
  status_->setText(tr("stored manual sync for #%1: offset %2 ms, drift %3 ppm")
                       .arg(session_.logs()[pointsLog_].log.playerNumber)
                       .arg(fit->offset * 1000.0, 0, 'f', 1)
                       .arg(fit->drift * 1e6, 0, 'f', 1));
  points_.clear();
  if (auto s = session_.reloadSync(); !s) status_->setText(QString::fromStdString(s.error()));
  return true;
}

}  // namespace kicklab::app
