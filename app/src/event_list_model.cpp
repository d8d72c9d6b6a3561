#include "event_list_model.h"

#include <QColor>
#include <QFont>
#include <algorithm>

#include "session.h"

namespace kicklab::app {

QString formatVideoTime(double s) {
  const int total = static_cast<int>(s * 10.0 + 0.5);
  return QStringLiteral("%1:%2.%3")
      .arg(total / 600)
      .arg((total / 10) % 60, 2, 10, QLatin1Char('0'))
      .arg(total % 10);
}

EventListModel::EventListModel(Session& session, QObject* parent)
    : QAbstractTableModel(parent), session_(session) {
  connect(&session_, &Session::gameChanged, this, [this] {
    current_ = -1;
    rebuild();
    emit currentChanged(-1);
  });
  connect(&session_, &Session::syncChanged, this, [this] {
    if (!rows_.empty()) emit dataChanged(index(0, kTime), index(rowCount() - 1, kTime));
  });
  connect(&session_, &Session::eventLabelsChanged, this, [this](int event) {
    const int row = rowOf(event);
    if (row >= 0) emit dataChanged(index(row, 0), index(row, kColumnCount - 1));
  });
  rebuild();
}

int EventListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int EventListModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant EventListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const int event = rows_[index.row()];
  const auto& e = session_.events()[event];
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case kRobot:
        return session_.logs()[e.log].log.playerNumber;
      case kTime:
        return formatVideoTime(session_.eventVideoBegin(event));
      case kAction:
        return QString::fromStdString(e.event.action);
      case kSuggestions:
        switch (e.suggestionState) {
          case SuggestionState::kNone:
            return QString();
          case SuggestionState::kCertain:
            return tr("certain");
          case SuggestionState::kUncertain:
            return tr("%1 uncertain").arg(uncertainCount(e.suggestions, session_.scheme()));
        }
        return {};
      case kLabeled: {
        QStringList who;
        for (const auto& a : e.annotators) who << QString::fromStdString(a);
        return who.join(QStringLiteral(", "));
      }
      default:
        return {};
    }
  }
  if (role == Qt::FontRole && event == current_) {
    QFont f;
    f.setBold(true);
    return f;
  }
  if (role == Qt::ForegroundRole && index.column() == kLabeled && !e.labeled)
    return QColor(Qt::darkGray);
  if (role == Qt::ForegroundRole && index.column() == kSuggestions)
    return e.suggestionState == SuggestionState::kUncertain ? QColor(0xc0, 0x70, 0x00)
                                                            : QColor(0x20, 0x60, 0xc0);
  return {};
}

QVariant EventListModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kRobot:
      return tr("Robot");
    case kTime:
      return tr("Video time");
    case kAction:
      return tr("Action");
    case kSuggestions:
      return tr("Suggestions");
    case kLabeled:
      return tr("Labeled by");
    default:
      return {};
  }
}

void EventListModel::setFilter(const EventFilter& filter) {
  filter_ = filter;
  rebuild();
}

bool EventListModel::passes(int event) const {
  const auto& e = session_.events()[event];
  if (filter_.player != 0 && session_.logs()[e.log].log.playerNumber != filter_.player)
    return false;
  if (!filter_.action.empty() && e.event.action != filter_.action) return false;
  if (!filter_.turns && filter_.action != "turn" && e.event.action == "turn") return false;
  if (filter_.labeled == EventFilter::Labeled::kLabeled && !e.labeled) return false;
  if (filter_.labeled == EventFilter::Labeled::kUnlabeled && e.labeled) return false;
  switch (filter_.suggested) {
    case EventFilter::Suggested::kAll:
      return true;
    case EventFilter::Suggested::kUncertain:
      return e.suggestionState == SuggestionState::kUncertain;
    case EventFilter::Suggested::kCertain:
      return e.suggestionState == SuggestionState::kCertain;
    case EventFilter::Suggested::kNone:
      return e.suggestionState == SuggestionState::kNone;
  }
  return true;
}

void EventListModel::rebuild() {
  beginResetModel();
  rows_.clear();
  for (int i = 0; i < static_cast<int>(session_.events().size()); ++i)
    if (passes(i)) rows_.push_back(i);
  endResetModel();
}

int EventListModel::eventAt(int row) const {
  return row >= 0 && row < rowCount() ? rows_[row] : -1;
}

int EventListModel::rowOf(int event) const {
  auto it = std::find(rows_.begin(), rows_.end(), event);
  return it == rows_.end() ? -1 : static_cast<int>(it - rows_.begin());
}

void EventListModel::setCurrent(int event) {
  if (event < -1 || event >= static_cast<int>(session_.events().size())) return;
  const int old = rowOf(current_);
  current_ = event;
  if (old >= 0) emit dataChanged(index(old, 0), index(old, kColumnCount - 1));
  const int row = rowOf(current_);
  if (row >= 0) emit dataChanged(index(row, 0), index(row, kColumnCount - 1));
  emit currentChanged(current_);
}

bool EventListModel::next() {
  if (rows_.empty()) return false;
  const int row = rowOf(current_);
  if (current_ < 0 || row < 0) {
    // The current event is filtered out: continue from the first row after it in time.
    for (int r = 0; r < rowCount(); ++r)
      if (current_ < 0 || rows_[r] > current_) {
        setCurrent(rows_[r]);
        return true;
      }
    return false;
  }
  if (row + 1 >= rowCount()) return false;
  setCurrent(rows_[row + 1]);
  return true;
}

bool EventListModel::previous() {
  if (rows_.empty()) return false;
  const int row = rowOf(current_);
  if (row < 0) {
    for (int r = rowCount() - 1; r >= 0; --r)
      if (current_ < 0 || rows_[r] < current_) {
        setCurrent(rows_[r]);
        return true;
      }
    return false;
  }
  if (row == 0) return false;
  setCurrent(rows_[row - 1]);
  return true;
}

bool EventListModel::nextUnlabeled() {
  return moveUnlabeled(1);
}

bool EventListModel::previousUnlabeled() {
  return moveUnlabeled(-1);
}

bool EventListModel::moveUnlabeled(int step) {
  const int n = rowCount();
  if (n == 0) return false;
  int start = rowOf(current_);
  if (start < 0) {
    // Filtered out (or none): from where the current event would be in time.
    start = step > 0 ? -1 : n;
    for (int r = 0; current_ >= 0 && r < n; ++r)
      if (rows_[r] > current_) {
        start = step > 0 ? r - 1 : r;
        break;
      }
  }
  for (int k = 1; k <= n; ++k) {
    const int r = ((start + step * k) % n + n) % n;
    if (!session_.events()[rows_[r]].labeled && rows_[r] != current_) {
      setCurrent(rows_[r]);
      return true;
    }
  }
  return false;
}

}  // namespace kicklab::app
