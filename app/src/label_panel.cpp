#include "label_panel.h"

#include <QCheckBox>
#include <QColor>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPalette>
#include <QPushButton>
#include <QTableView>
#include <QTime>
#include <QUndoStack>
#include <QVBoxLayout>
#include <set>

#include "annotation_model.h"
#include "event_list_model.h"
#include "label_commands.h"
#include "label_suggestions.h"
#include "session.h"

namespace kicklab::app {

LabelPanel::LabelPanel(Session& session, AnnotationModel& annotations, EventListModel& events,
                       QUndoStack& undo, QWidget* parent)
    : QWidget(parent),
      session_(session),
      annotations_(annotations),
      events_(events),
      undo_(undo),
      header_(new QLabel(this)),
      boxesHost_(new QWidget(this)),
      comment_(new QLineEdit(this)),
      saved_(new QLabel(this)),
      robot_(new QComboBox(this)),
      action_(new QComboBox(this)),
      labeled_(new QComboBox(this)),
      suggested_(new QComboBox(this)),
      accept_(new QPushButton(tr("Accept suggestions (Return)"), this)),
      table_(new QTableView(this)) {
  header_->setTextFormat(Qt::RichText);
  header_->setWordWrap(true);
  comment_->setPlaceholderText(tr("comment (Ctrl+Return to edit, Enter stores it)"));
  saved_->setTextFormat(Qt::PlainText);
  labeled_->addItems({tr("all"), tr("labeled"), tr("unlabeled")});
  // In EventFilter::Suggested order.
  suggested_->addItems({tr("all"), tr("uncertain"), tr("certain"), tr("none")});
  suggested_->setToolTip(
      tr("Suggestions: uncertain = some label unknown, without a suggestion or below %1 "
         "confidence")
          .arg(kCertainConfidence, 0, 'f', 2));

  auto* nav = new QHBoxLayout;
  auto* prev = new QPushButton(tr("◀ Previous"), this);
  auto* next = new QPushButton(tr("Next ▶"), this);
  auto* unl = new QPushButton(tr("Next unlabeled (U)"), this);
  accept_->setToolTip(
      tr("Make the suggested yes and no labels yours (one undo step), then go "
         "to the next event"));
  for (auto* b : {accept_, prev, next, unl}) {
    b->setFocusPolicy(Qt::NoFocus);
    nav->addWidget(b);
  }
  connect(prev, &QPushButton::clicked, &events_, &EventListModel::previous);
  connect(next, &QPushButton::clicked, &events_, &EventListModel::next);
  connect(unl, &QPushButton::clicked, &events_, &EventListModel::nextUnlabeled);
  connect(accept_, &QPushButton::clicked, this, &LabelPanel::acceptSuggestions);

  auto* filters = new QHBoxLayout;
  filters->addWidget(new QLabel(tr("Robot"), this));
  filters->addWidget(robot_);
  filters->addWidget(new QLabel(tr("Action"), this));
  filters->addWidget(action_);
  filters->addWidget(new QLabel(tr("Show"), this));
  filters->addWidget(labeled_);
  filters->addWidget(new QLabel(tr("Suggestions"), this));
  filters->addWidget(suggested_);
  for (auto* c : {robot_, action_, labeled_, suggested_}) {
    c->setFocusPolicy(Qt::NoFocus);
    connect(c, QOverload<int>::of(&QComboBox::activated), this, &LabelPanel::applyFilter);
  }

  table_->setModel(&events_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setFocusPolicy(Qt::NoFocus);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(20);
  table_->horizontalHeader()->setStretchLastSection(true);
  connect(table_, &QTableView::clicked, this,
          [this](const QModelIndex& i) { events_.setCurrent(events_.eventAt(i.row())); });

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(header_);
  layout->addWidget(boxesHost_);
  layout->addWidget(comment_);
  layout->addWidget(saved_);
  layout->addLayout(nav);
  layout->addLayout(filters);
  layout->addWidget(table_, 1);

  connect(comment_, &QLineEdit::editingFinished, this, &LabelPanel::commitComment);
  // Enter hands the keyboard back to the hotkeys.
  connect(comment_, &QLineEdit::returnPressed, comment_, [this] { comment_->clearFocus(); });
  connect(&annotations_, &AnnotationModel::changed, this, [this] {
    updateBoxes();
    updateHeader();
  });
  connect(&annotations_, &AnnotationModel::saved, this, [this](const QString& what) {
    saved_->setStyleSheet(QStringLiteral("color: #2a8a2a"));
    saved_->setText(tr("✔ saved: %1 · %2").arg(what, QTime::currentTime().toString("HH:mm:ss")));
  });
  connect(&annotations_, &AnnotationModel::failed, this, [this](const QString& message) {
    saved_->setStyleSheet(QStringLiteral("color: #c02020; font-weight: bold"));
    saved_->setText(tr("✘ NOT saved: %1").arg(message));
  });
  connect(&events_, &EventListModel::currentChanged, this, [this](int event) {
    const int row = events_.rowOf(event);
    if (row >= 0) {
      table_->selectRow(row);
      table_->scrollTo(events_.index(row, 0));
    } else {
      table_->clearSelection();
    }
    updateHeader();
  });
  connect(&session_, &Session::gameChanged, this, [this] {
    rebuildFilters();
    updateHeader();
  });
  connect(&session_, &Session::eventLabelsChanged, this, &LabelPanel::updateHeader);
  connect(&session_, &Session::syncChanged, this, &LabelPanel::updateHeader);
  connect(&events_, &QAbstractItemModel::modelReset, this, [this] {
    const int row = events_.rowOf(events_.current());
    if (row >= 0) table_->selectRow(row);
  });
  rebuildBoxes();
  rebuildFilters();
  updateHeader();
  saved_->setText(tr("every change is stored at once"));
}

QCheckBox* LabelPanel::box(const std::string& key) const {
  auto it = boxes_.find(key);
  return it == boxes_.end() ? nullptr : it->second;
}

QString LabelPanel::savedText() const {
  return saved_->text();
}

void LabelPanel::rebuildBoxes() {
  auto* layout = new QHBoxLayout(boxesHost_);
  layout->setContentsMargins(0, 0, 0, 0);
  const std::pair<db::LabelGroup, QString> groups[] = {
      {db::LabelGroup::kBasis, tr("Basis")},
      {db::LabelGroup::kSituation, tr("Situation")},
      {db::LabelGroup::kResult, tr("Result")}};
  for (const auto& [group, title] : groups) {
    auto* box = new QGroupBox(title, boxesHost_);
    auto* v = new QVBoxLayout(box);
    v->setSpacing(1);
    for (const auto& label : session_.scheme().labels) {
      if (label.group != group) continue;
      const QString hotkey = QString::fromStdString(label.hotkey).toUpper();
      auto* check =
          new QCheckBox((hotkey.isEmpty() ? QString() : QStringLiteral("[%1] ").arg(hotkey)) +
                            QString::fromStdString(label.key),
                        box);
      check->setToolTip(QString::fromStdString(label.text));
      check->setFocusPolicy(Qt::NoFocus);
      v->addWidget(check);
      boxes_[label.key] = check;
      boxText_[label.key] = check->text();
      const std::string key = label.key;
      // The box may show a suggestion: what a click toggles is the stored label, as the hotkey.
      connect(check, &QCheckBox::clicked, this, [this, key] {
        if (annotations_.eventId() != 0)
          undo_.push(new SetLabelCommand(annotations_, annotations_.eventId(), key,
                                         !annotations_.isSet(key)));
        updateBoxes();
      });
    }
    v->addStretch();
    layout->addWidget(box);
  }
}

void LabelPanel::rebuildFilters() {
  robot_->clear();
  robot_->addItem(tr("all"), 0);
  std::set<int> players;
  for (const auto& l : session_.logs()) players.insert(l.log.playerNumber);
  for (int p : players) robot_->addItem(tr("#%1").arg(p), p);
  action_->clear();
  action_->addItem(tr("all"), QString());
  std::set<std::string> actions;
  for (const auto& e : session_.events()) actions.insert(e.event.action);
  for (const auto& a : actions)
    action_->addItem(QString::fromStdString(a), QString::fromStdString(a));
}

void LabelPanel::applyFilter() {
  EventFilter f;
  f.player = robot_->currentData().toInt();
  f.action = action_->currentData().toString().toStdString();
  f.labeled = static_cast<EventFilter::Labeled>(labeled_->currentIndex());
  f.suggested = static_cast<EventFilter::Suggested>(suggested_->currentIndex());
  events_.setFilter(f);
}

void LabelPanel::updateHeader() {
  const int i = events_.current();
  if (i < 0 || i >= static_cast<int>(session_.events().size())) {
    header_->setText(tr("<b>No event</b> — %1 events in this game").arg(session_.events().size()));
    return;
  }
  const auto& e = session_.events()[i];
  const auto& log = session_.logs()[e.log].log;
  QStringList who;
  for (const auto& a : e.annotators) who << QString::fromStdString(a);
  QString suggested = tr("no suggestions");
  if (e.suggestionState == SuggestionState::kCertain)
    suggested = tr("<span style='color:#2060c0'>suggestions certain</span> — Return accepts them");
  else if (e.suggestionState == SuggestionState::kUncertain)
    suggested = tr("<span style='color:#c07000'>suggestions: %1 of %2 labels uncertain</span> — "
                   "Return accepts the rest")
                    .arg(uncertainCount(e.suggestions, session_.scheme()))
                    .arg(session_.scheme().labels.size());
  header_->setText(
      tr("<b>Event %1/%2</b> · robot <b>#%3</b> %4 · %5 s (log %6 ms) · <b>%7</b><br>%8 · %9")
          .arg(i + 1)
          .arg(session_.events().size())
          .arg(log.playerNumber)
          .arg(QString::fromStdString(log.robotName))
          .arg(session_.eventVideoBegin(i), 0, 'f', 2)
          .arg(e.event.beginMs)
          .arg(QString::fromStdString(e.event.action))
          .arg(e.labeled
                   ? tr("<span style='color:#2a8a2a'>labeled</span> by %1").arg(who.join(", "))
               : who.isEmpty() ? tr("<span style='color:#c07000'>not labeled</span>")
                               : tr("<span style='color:#c07000'>not labeled by you</span> (by %1)")
                                     .arg(who.join(", ")))
          .arg(suggested));
}

const db::Suggestion* LabelPanel::suggestion(const std::string& key) const {
  const int event = session_.eventIndex(annotations_.eventId());
  if (annotations_.eventId() == 0 || event < 0) return nullptr;
  for (const auto& s : session_.events()[event].suggestions)
    if (s.key == key) return &s;
  return nullptr;
}

void LabelPanel::updateBoxes() {
  std::map<std::string, QString> labelText;
  for (const auto& label : session_.scheme().labels)
    labelText[label.key] = QString::fromStdString(label.text);
  for (auto& [key, check] : boxes_) {
    const db::Suggestion* s = suggestion(key);
    check->setToolTip(suggestionTooltip(labelText[key], s));
    QFont font = check->font();
    QPalette palette = check->palette();
    if (annotations_.confirmed() || s == nullptr) {
      check->setTristate(false);
      check->setChecked(annotations_.isSet(key));
      check->setText(boxText_[key]);
      check->setProperty("suggestion", QString());
      font.setItalic(false);
      palette = QPalette();
    } else {
      const bool yes = s->value == db::SuggestedValue::kYes;
      const bool no = s->value == db::SuggestedValue::kNo;
      check->setCheckState(yes ? Qt::Checked : no ? Qt::Unchecked : Qt::PartiallyChecked);
      // On a second line, shorter than the key's: the panel, and so the window, keeps its width.
      check->setText(boxText_[key] + (yes  ? tr("\nyes %1").arg(s->confidence, 0, 'f', 2)
                                      : no ? tr("\nno %1").arg(s->confidence, 0, 'f', 2)
                                           : tr("\nunknown")));
      check->setProperty("suggestion", QString::fromStdString(db::toString(s->value)));
      font.setItalic(true);
      palette.setColor(QPalette::WindowText,
                       isCertain(*s) ? QColor(0x20, 0x60, 0xc0) : QColor(0xc0, 0x70, 0x00));
    }
    check->setFont(font);
    check->setPalette(palette);
  }
  const QString stored = QString::fromStdString(annotations_.comment());
  if (!comment_->hasFocus() || comment_->text() == stored) comment_->setText(stored);
}

void LabelPanel::toggleLabel(const std::string& key) {
  const std::int64_t id = annotations_.eventId();
  if (id == 0 || box(key) == nullptr) return;
  undo_.push(new SetLabelCommand(annotations_, id, key, !annotations_.isSet(key)));
}

bool LabelPanel::acceptSuggestions() {
  const std::int64_t id = annotations_.eventId();
  const int event = session_.eventIndex(id);
  if (id == 0 || event < 0) {
    emit status(tr("no event: no suggestions to accept"), false);
    return false;
  }
  const auto& suggestions = session_.events()[event].suggestions;
  if (suggestions.empty()) {
    emit status(tr("event %1 has no suggestions (replay suggest makes them): nothing accepted")
                    .arg(event + 1),
                false);
    return false;
  }
  const std::set<std::string> before = annotations_.labels();
  const std::set<std::string> after = acceptedLabels(before, suggestions);
  int set = 0, cleared = 0, unknown = 0;
  for (const auto& k : after) set += !before.count(k);
  for (const auto& k : before) cleared += !after.count(k);
  for (const auto& g : suggestions) unknown += g.value == db::SuggestedValue::kUnknown;
  QString line;
  if (annotations_.confirmed() && after == before) {
    line = tr("event %1: your labels already agree with its suggestions").arg(event + 1);
  } else {
    undo_.push(new AcceptSuggestionsCommand(annotations_, id, before, after));
    if (annotations_.eventId() != id || !annotations_.confirmed() ||
        annotations_.labels() != after) {
      emit status(tr("event %1: suggestions NOT accepted (%2)").arg(event + 1).arg(savedText()),
                  true);
      return false;
    }
    line = tr("event %1: suggestions accepted (%2 set, %3 cleared, %4 unknown left as they were)")
               .arg(event + 1)
               .arg(set)
               .arg(cleared)
               .arg(unknown);
  }
  if (!events_.next()) line += tr(" · last event of the list");
  emit status(line, false);
  return true;
}

void LabelPanel::commitComment() {
  const std::int64_t id = annotations_.eventId();
  const std::string text = comment_->text().toStdString();
  if (id == 0 || text == annotations_.comment()) return;
  undo_.push(new SetCommentCommand(annotations_, id, annotations_.comment(), text));
}

}  // namespace kicklab::app
