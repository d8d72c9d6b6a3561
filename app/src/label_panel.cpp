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
#include <QStyle>
#include <QTableView>
#include <QTime>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <set>

#include "annotation_model.h"
#include "event_list_model.h"
#include "label_commands.h"
#include "label_sheet.h"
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
      progress_(new QLabel(this)),
      next_(new QLabel(this)),
      boxesHost_(new QWidget(this)),
      comment_(new QLineEdit(this)),
      saved_(new QLabel(this)),
      confirm_(new QPushButton(tr("Store as shown (Return)"), this)),
      eventList_(new QWidget) {
  // Text never widens the panel (and so the window): long lines wrap or are cut, the heights
  // are fixed (issue 24).
  for (QLabel* l : {header_, progress_, next_, saved_}) {
    l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    l->setMinimumWidth(1);
  }
  header_->setTextFormat(Qt::RichText);
  header_->setWordWrap(true);
  header_->setFixedHeight(2 * fontMetrics().lineSpacing() + 4);
  progress_->setTextFormat(Qt::RichText);
  progress_->setWordWrap(true);
  progress_->setFixedHeight(2 * fontMetrics().lineSpacing() + 4);
  next_->setTextFormat(Qt::PlainText);
  next_->setWordWrap(true);
  next_->setFixedHeight(2 * fontMetrics().lineSpacing() + 4);
  comment_->setPlaceholderText(tr("comment (Ctrl+Return to edit, Enter stores it)"));
  saved_->setTextFormat(Qt::PlainText);
  saved_->setFixedHeight(fontMetrics().lineSpacing() + 2);

  auto* nav = new QGridLayout;
  nav->setSpacing(2);
  auto* prev = new QPushButton(tr("◀ Previous (↑)"), this);
  auto* next = new QPushButton(tr("Next (↓) ▶"), this);
  auto* prevUnl = new QPushButton(tr("◀ Unlabeled (Shift+U)"), this);
  auto* unl = new QPushButton(tr("Unlabeled (U) ▶"), this);
  confirm_->setToolTip(
      tr("Store exactly what the boxes show as your labels (one undo step) and go to the next "
         "event; on an event you confirmed already: only go to the next event"));
  for (auto* b : {confirm_, prev, next, prevUnl, unl}) {
    b->setFocusPolicy(Qt::NoFocus);
    b->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  }
  nav->addWidget(confirm_, 0, 0, 1, 2);
  nav->addWidget(prev, 1, 0);
  nav->addWidget(next, 1, 1);
  nav->addWidget(prevUnl, 2, 0);
  nav->addWidget(unl, 2, 1);
  connect(prev, &QPushButton::clicked, &events_, &EventListModel::previous);
  connect(next, &QPushButton::clicked, &events_, &EventListModel::next);
  connect(prevUnl, &QPushButton::clicked, &events_, &EventListModel::previousUnlabeled);
  connect(unl, &QPushButton::clicked, &events_, &EventListModel::nextUnlabeled);
  connect(confirm_, &QPushButton::clicked, this, &LabelPanel::confirmShown);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(3);
  layout->addWidget(header_);
  layout->addWidget(progress_);
  layout->addWidget(boxesHost_);
  layout->addWidget(next_);
  layout->addWidget(comment_);
  layout->addWidget(saved_);
  layout->addLayout(nav);
  layout->addStretch(1);

  // The event list: filters, table.
  robot_ = new QComboBox(eventList_);
  action_ = new QComboBox(eventList_);
  labeled_ = new QComboBox(eventList_);
  suggested_ = new QComboBox(eventList_);
  table_ = new QTableView(eventList_);
  labeled_->addItems({tr("all"), tr("labeled"), tr("unlabeled")});
  // In EventFilter::Suggested order.
  suggested_->addItems({tr("all"), tr("uncertain"), tr("certain"), tr("none")});
  suggested_->setToolTip(
      tr("Suggestions: uncertain = some label unknown, without a suggestion or below %1 "
         "confidence")
          .arg(kCertainConfidence, 0, 'f', 2));
  action_->setToolTip(tr("kicks: every action but turns (the default work list)"));
  auto* filters = new QGridLayout;
  filters->addWidget(new QLabel(tr("Robot"), eventList_), 0, 0);
  filters->addWidget(robot_, 0, 1);
  filters->addWidget(new QLabel(tr("Action"), eventList_), 0, 2);
  filters->addWidget(action_, 0, 3);
  filters->addWidget(new QLabel(tr("Show"), eventList_), 1, 0);
  filters->addWidget(labeled_, 1, 1);
  filters->addWidget(new QLabel(tr("Suggestions"), eventList_), 1, 2);
  filters->addWidget(suggested_, 1, 3);
  for (auto* c : {robot_, action_, labeled_, suggested_}) {
    c->setFocusPolicy(Qt::NoFocus);
    c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    c->setMinimumContentsLength(6);
    connect(c, QOverload<int>::of(&QComboBox::activated), this, &LabelPanel::applyFilter);
  }
  table_->setModel(&events_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setFocusPolicy(Qt::NoFocus);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(20);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  connect(table_, &QTableView::clicked, this,
          [this](const QModelIndex& i) { events_.setCurrent(events_.eventAt(i.row())); });
  auto* listLayout = new QVBoxLayout(eventList_);
  listLayout->setContentsMargins(4, 4, 4, 4);
  listLayout->addLayout(filters);
  listLayout->addWidget(table_, 1);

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
    // A message about the event left behind does not stay on the next one.
    saved_->setStyleSheet(QString());
    saved_->setText(tr("every change is stored at once"));
    updateHeader();
  });
  connect(&session_, &Session::gameChanged, this, [this] {
    rebuildFilters();
    applyFilter();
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
  applyFilter();
  updateHeader();
  saved_->setText(tr("every change is stored at once"));
}

LabelPanel::~LabelPanel() {
  delete eventList_.data();
}

void LabelPanel::setAnnotatorNote(const QString& name, const QString& warning) {
  annotatorName_ = name;
  annotatorWarning_ = warning;
  updateHeader();
}

QString LabelPanel::progressText() const {
  return progress_->text();
}

QString LabelPanel::returnText() const {
  return next_->text();
}

QCheckBox* LabelPanel::box(const std::string& key) const {
  auto it = boxes_.find(key);
  return it == boxes_.end() ? nullptr : it->second;
}

QString LabelPanel::savedText() const {
  return saved_->text();
}

void LabelPanel::rebuildBoxes() {
  auto* layout = new QVBoxLayout(boxesHost_);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  const std::pair<db::LabelGroup, QString> groups[] = {
      {db::LabelGroup::kBasis, tr("Basis")},
      {db::LabelGroup::kSituation, tr("Situation")},
      {db::LabelGroup::kResult, tr("Result")}};
  // Every box as wide as the widest text any box can show (italic, "unknown" or a confidence
  // below; a touched label is underlined, which takes no width): the panel's size does not
  // follow the event.
  QFont wide = font();
  wide.setItalic(true);
  const QFontMetrics fm(wide);
  int width = fm.horizontalAdvance(tr("unknown 0.00"));
  for (const auto& label : session_.scheme().labels)
    width = std::max(
        width, fm.horizontalAdvance(QStringLiteral("[W] ") + QString::fromStdString(label.key)));
  width += style()->pixelMetric(QStyle::PM_IndicatorWidth) +
           style()->pixelMetric(QStyle::PM_CheckBoxLabelSpacing) + 4;
  constexpr int kColumns = 3;
  for (const auto& [group, title] : groups) {
    auto* box = new QGroupBox(title, boxesHost_);
    auto* grid = new QGridLayout(box);
    grid->setContentsMargins(4, 2, 4, 2);
    grid->setHorizontalSpacing(4);
    grid->setVerticalSpacing(0);
    int n = 0;
    for (const auto& label : session_.scheme().labels) {
      if (label.group != group) continue;
      const QString hotkey = QString::fromStdString(label.hotkey).toUpper();
      auto* check = new QCheckBox(box);
      check->setFocusPolicy(Qt::NoFocus);
      check->setFixedWidth(width);
      grid->addWidget(check, n / kColumns, n % kColumns);
      ++n;
      boxes_[label.key] = check;
      boxText_[label.key] = (hotkey.isEmpty() ? QString() : QStringLiteral("[%1] ").arg(hotkey)) +
                            QString::fromStdString(label.key);
      check->setText(boxText_[label.key] + QStringLiteral("\n "));
      const std::string key = label.key;
      // What a click toggles is what the box shows, as the hotkey (LabelSheet::afterToggle).
      connect(check, &QCheckBox::clicked, this, [this, key] {
        toggleLabel(key);
        updateBoxes();
      });
    }
    if (n == 0) {
      delete box;
      continue;
    }
    layout->addWidget(box);
  }
  boxesHost_->setFixedHeight(boxesHost_->sizeHint().height());
}

void LabelPanel::rebuildFilters() {
  robot_->clear();
  robot_->addItem(tr("all"), 0);
  std::set<int> players;
  for (const auto& l : session_.logs()) players.insert(l.log.playerNumber);
  for (int p : players) robot_->addItem(tr("#%1").arg(p), p);
  action_->clear();
  action_->addItem(tr("kicks"), QString());
  action_->addItem(tr("kicks and turns"), QStringLiteral("*"));
  std::set<std::string> actions;
  for (const auto& e : session_.events()) actions.insert(e.event.action);
  for (const auto& a : actions)
    action_->addItem(QString::fromStdString(a), QString::fromStdString(a));
}

void LabelPanel::applyFilter() {
  EventFilter f;
  f.player = robot_->currentData().toInt();
  const QString action = action_->currentData().toString();
  f.turns = action == QLatin1String("*");
  f.action = f.turns ? std::string() : action.toStdString();
  f.labeled = static_cast<EventFilter::Labeled>(labeled_->currentIndex());
  f.suggested = static_cast<EventFilter::Suggested>(suggested_->currentIndex());
  events_.setFilter(f);
}

void LabelPanel::updateHeader() {
  // The annotator's progress over the game's kicks (turns are not kicks, issue 24).
  int kicks = 0, labeled = 0, uncertain = 0;
  for (const auto& e : session_.events()) {
    if (e.event.action == "turn") continue;
    ++kicks;
    labeled += e.labeled;
    uncertain += !e.labeled && e.suggestionState == SuggestionState::kUncertain;
  }
  QString who = tr("annotator <b>%1</b>").arg(annotatorName_.toHtmlEscaped());
  if (!annotatorWarning_.isEmpty())
    who += QStringLiteral(" <span style='color:#c07000'>⚠ %1</span>")
               .arg(annotatorWarning_.toHtmlEscaped());
  progress_->setText(tr("%1<br>%2 of %3 kicks labeled by you · %4 uncertain suggestions left")
                         .arg(who)
                         .arg(labeled)
                         .arg(kicks)
                         .arg(uncertain));

  const int i = events_.current();
  if (i < 0 || i >= static_cast<int>(session_.events().size())) {
    header_->setText(tr("<b>No event</b> — %1 events in this game").arg(session_.events().size()));
    next_->setText(QString());
    return;
  }
  const auto& e = session_.events()[i];
  const auto& log = session_.logs()[e.log].log;
  QStringList others;
  for (const auto& a : e.annotators)
    if (a != session_.annotator()) others << QString::fromStdString(a).toHtmlEscaped();
  const LabelSheet sheet = annotations_.sheet();
  QString state;
  switch (sheet.state()) {
    case SheetState::kOpen:
      state = tr("<span style='color:#c07000'>not labeled</span>, no suggestions");
      break;
    case SheetState::kSuggested:
      state = e.suggestionState == SuggestionState::kCertain
                  ? tr("<span style='color:#c07000'>not labeled</span> · "
                       "<span style='color:#2060c0'>suggestions certain</span>")
                  : tr("<span style='color:#c07000'>not labeled</span> · "
                       "<span style='color:#c07000'>%1 of %2 labels uncertain</span>")
                        .arg(uncertainCount(e.suggestions, session_.scheme()))
                        .arg(session_.scheme().labels.size());
      break;
    case SheetState::kDraft:
      state = tr("<span style='color:#c07000'>draft</span>: %1 changed by you, not confirmed")
                  .arg(sheet.touchedCount());
      break;
    case SheetState::kConfirmed:
      state = tr("<span style='color:#2a8a2a'>confirmed</span> by you");
      break;
  }
  if (!others.isEmpty()) state += tr(" · also by %1").arg(others.join(", "));
  header_->setText(tr("<b>Event %1/%2</b> · <b>#%3</b> %4 · %5 (log %6 ms) · <b>%7</b><br>%8")
                       .arg(i + 1)
                       .arg(session_.events().size())
                       .arg(log.playerNumber)
                       .arg(QString::fromStdString(log.robotName).toHtmlEscaped())
                       .arg(formatVideoTime(session_.eventVideoBegin(i)))
                       .arg(e.event.beginMs)
                       .arg(QString::fromStdString(e.event.action).toHtmlEscaped())
                       .arg(state));
  next_->setText(QString::fromStdString(sheet.returnText()));
  next_->setStyleSheet(sheet.state() == SheetState::kConfirmed
                           ? QStringLiteral("color: #2a8a2a")
                           : QStringLiteral("color: #2060c0; font-weight: bold"));
}

void LabelPanel::updateBoxes() {
  std::map<std::string, QString> labelText;
  for (const auto& label : session_.scheme().labels)
    labelText[label.key] = QString::fromStdString(label.text);
  const LabelSheet sheet = annotations_.sheet();
  for (auto& [key, check] : boxes_) {
    const ShownLabel* shown = sheet.label(key);
    if (shown == nullptr) continue;
    const db::Suggestion* s = shown->suggestion ? &*shown->suggestion : nullptr;
    check->setToolTip(suggestionTooltip(labelText[key], s));
    QFont font = this->font();
    QPalette palette;
    QString second = QStringLiteral(" ");
    QString source;
    check->setTristate(shown->unknown);
    check->setCheckState(shown->unknown ? Qt::PartiallyChecked
                         : shown->on    ? Qt::Checked
                                        : Qt::Unchecked);
    switch (shown->source) {
      case LabelSource::kSuggested: {
        const bool yes = s->value == db::SuggestedValue::kYes;
        const bool no = s->value == db::SuggestedValue::kNo;
        second = yes  ? tr("yes %1").arg(s->confidence, 0, 'f', 2)
                 : no ? tr("no %1").arg(s->confidence, 0, 'f', 2)
                      : tr("unknown");
        font.setItalic(true);
        palette.setColor(QPalette::WindowText,
                         isCertain(*s) ? QColor(0x20, 0x60, 0xc0) : QColor(0xc0, 0x70, 0x00));
        source = QStringLiteral("suggested");
        break;
      }
      case LabelSource::kTouched:
        second = tr("yours");
        font.setUnderline(true);
        source = QStringLiteral("touched");
        break;
      case LabelSource::kStored:
        source = QStringLiteral("stored");
        break;
      case LabelSource::kNone:
        source = QStringLiteral("none");
        break;
    }
    if (const QString text = boxText_[key] + QLatin1Char('\n') + second; check->text() != text)
      check->setText(text);
    check->setProperty("suggestion", shown->source == LabelSource::kSuggested
                                         ? QString::fromStdString(db::toString(s->value))
                                         : QString());
    check->setProperty("source", source);
    // Only what changed: every set font or palette relays the box out again.
    if (check->font() != font) check->setFont(font);
    if (check->palette() != palette) check->setPalette(palette);
  }
  const QString stored = QString::fromStdString(annotations_.comment());
  if (!comment_->hasFocus() || comment_->text() == stored) comment_->setText(stored);
}

void LabelPanel::toggleLabel(const std::string& key) {
  const std::int64_t id = annotations_.eventId();
  if (id == 0 || box(key) == nullptr) return;
  const LabelSheet sheet = annotations_.sheet();
  const auto after = sheet.afterToggle(key);
  if (!after) return;
  if (sheet.state() == SheetState::kConfirmed) {
    undo_.push(new SetLabelCommand(annotations_, id, key, after->labels->count(key) != 0));
    return;
  }
  const bool on = after->draft->at(key);
  undo_.push(new StoreSheetCommand(annotations_, id, annotations_.snapshot(), *after,
                                   tr("%1 %2").arg(QString::fromStdString(key), on ? "on" : "off"),
                                   key));
}

bool LabelPanel::confirmShown() {
  const std::int64_t id = annotations_.eventId();
  const int event = session_.eventIndex(id);
  if (id == 0 || event < 0) {
    emit status(tr("no event: nothing to store"), false);
    return false;
  }
  const LabelSheet sheet = annotations_.sheet();
  const auto after = sheet.afterReturn();
  QString line;
  if (!after) {
    line = tr("%1: confirmed already, nothing changed").arg(annotations_.eventName(id));
  } else {
    const std::set<std::string> on = *after->labels;
    undo_.push(new StoreSheetCommand(annotations_, id, annotations_.snapshot(), *after,
                                     tr("stored as shown")));
    if (annotations_.eventId() != id || annotations_.sheet().state() != SheetState::kConfirmed ||
        annotations_.labels() != on) {
      emit status(tr("%1: NOT stored (%2)").arg(annotations_.eventName(id), savedText()), true);
      return false;
    }
    QStringList keys;
    for (const auto& k : on) keys << QString::fromStdString(k);
    line = tr("%1: stored as shown (%2 on: %3)")
               .arg(annotations_.eventName(id))
               .arg(on.size())
               .arg(keys.isEmpty() ? tr("none") : keys.join(QStringLiteral(", ")));
  }
  if (!events_.next()) line += tr(" · last event of the list");
  emit status(line, false);
  return true;
}

void LabelPanel::commitComment() {
  const std::int64_t id = annotations_.eventId();
  const std::string text = comment_->text().toStdString();
  if (id == 0 || text == annotations_.comment()) return;
  const LabelSheet sheet = annotations_.sheet();
  if (sheet.state() == SheetState::kOpen || sheet.state() == SheetState::kSuggested) {
    // A comment makes an annotation: what the boxes show is stored with it, as a draft, so the
    // suggestions stay on screen and what is stored is what is shown.
    undo_.push(new SetCommentCommand(
        annotations_, id, annotations_.comment(), text,
        std::make_pair(annotations_.snapshot(), LabelSnapshot{sheet.shownSet(), LabelDraft{}})));
    return;
  }
  undo_.push(new SetCommentCommand(annotations_, id, annotations_.comment(), text));
}

}  // namespace kicklab::app
