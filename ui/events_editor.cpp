#include "ui/events_editor.h"

#include <QComboBox>
#include <QDialog>
#include <QPointer>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "core/keys.h"
#include "core/rules.h"
#include "ui/icons.h"
#include "ui/language.h"
#include "ui/run_text.h"

namespace fpi::ui {

namespace {

QString utf8(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

QString EventsEditor::describe(const Event& e) {
  QStringList parts;
  for (const Assignment& a : e.set) parts << QStringLiteral("%1 = %2").arg(utf8(a.key), utf8(fpi::describe(a.value, false)));
  return parts.join(QStringLiteral(", "));
}

EventsEditor::EventsEditor(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  table_ = new QTableWidget(0, 2, this);
  table_->setObjectName(QStringLiteral("eventsTable"));
  table_->setHorizontalHeaderLabels({tr("t [s]"), tr("sets")});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setMinimumHeight(table_->horizontalHeader()->sizeHint().height() + 3 * (table_->fontMetrics().height() + 8));
  table_->setMaximumHeight(table_->horizontalHeader()->sizeHint().height() + 6 * (table_->fontMetrics().height() + 8));
  table_->setToolTip(tr("Changes of parameters during the run: each takes effect at the start of the first cycle with "
                        "t ≥ its time. Changes made while a paced run is in progress are added here."));
  layout->addWidget(table_);
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row) {
    Event e = events_[static_cast<std::size_t>(row)];
    if (editInDialog(e)) {
      events_[static_cast<std::size_t>(row)] = e;
      refresh();
      emit edited();
    }
  });

  // Icons with their words in tooltips: three push buttons with Hungarian texts would be
  // wider than a narrow dock.
  auto* buttons = new QHBoxLayout;
  buttons->setSpacing(4);
  const auto button = [this](const char* icon, const QString& text, const char* name) {
    auto* b = new QToolButton(this);
    b->setIcon(programIcon(icon));
    b->setText(text);
    b->setToolTip(text);
    b->setAccessibleName(text);
    b->setObjectName(QLatin1String(name));
    b->setToolButtonStyle(Qt::ToolButtonIconOnly);
    return b;
  };
  auto* add = button("add", tr("Add…"), "addEvent");
  edit_ = button("edit", tr("Edit…"), "editEvent");
  remove_ = button("remove", tr("Remove"), "removeEvent");
  buttons->addWidget(add);
  buttons->addWidget(edit_);
  buttons->addWidget(remove_);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  connect(add, &QToolButton::clicked, this, [this] {
    Event e;
    e.t_s = 1.0;
    if (editInDialog(e)) addEvent(e);
  });
  connect(edit_, &QToolButton::clicked, this, [this] {
    if (table_->currentRow() >= 0) emit table_->cellDoubleClicked(table_->currentRow(), 0);
  });
  connect(remove_, &QToolButton::clicked, this, [this] {
    if (table_->currentRow() >= 0) removeEvent(table_->currentRow());
  });
  refresh();
}

void EventsEditor::setScenario(const Scenario& s) {
  scenario_ = s;
  events_ = s.events;
  refresh();
}

void EventsEditor::addEvent(const Event& e) {
  events_.push_back(e);
  refresh();
  emit edited();
}

void EventsEditor::removeEvent(int index) {
  if (index < 0 || index >= static_cast<int>(events_.size())) return;
  events_.erase(events_.begin() + index);
  refresh();
  emit edited();
}

void EventsEditor::refresh() {
  table_->setRowCount(static_cast<int>(events_.size()));
  for (int r = 0; r < static_cast<int>(events_.size()); ++r) {
    const Event& e = events_[static_cast<std::size_t>(r)];
    auto* t = new QTableWidgetItem(utf8(formatNumber(e.t_s)));
    t->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table_->setItem(r, 0, t);
    table_->setItem(r, 1, new QTableWidgetItem(describe(e)));
  }
  edit_->setEnabled(!events_.empty());
  remove_->setEnabled(!events_.empty());
}

bool EventsEditor::editInDialog(Event& e) {
  // On the heap, a child of the editor: the dialog's event loop may delete the editor (a
  // panel rebuilt meanwhile goes with deleteLater), and the editor then deletes the dialog;
  // a dialog on the stack would be deleted twice (found by the monkey test, seed 51).
  QPointer<EventsEditor> self(this);
  auto* owned = new QDialog(this);
  QDialog& dialog = *owned;
  dialog.setWindowTitle(tr("Event"));
  auto* form = new QFormLayout(&dialog);
  auto* time = new QLineEdit(utf8(formatNumber(e.t_s)), &dialog);
  time->setObjectName(QStringLiteral("eventTime"));
  form->addRow(tr("Time t [s]"), time);
  auto* rows = new QTableWidget(0, 2, &dialog);
  rows->setObjectName(QStringLiteral("eventAssignments"));
  rows->setHorizontalHeaderLabels({tr("key"), tr("value")});
  rows->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  rows->verticalHeader()->setVisible(false);
  std::vector<const KeyRow*> keys;
  for (const KeyRow* r : keysOf(scenario_))
    if (r->eventable) keys.push_back(r);
  auto addRow = [&](const std::string& key, const QString& value) {
    const int row = rows->rowCount();
    rows->insertRow(row);
    auto* combo = new QComboBox(rows);
    for (const KeyRow* k : keys) {
      combo->addItem(utf8(k->key), utf8(k->key));
      combo->setItemData(combo->count() - 1,
                         coreText(k->label) + (k->unit.empty() ? QString() : " [" + coreText(k->unit) + "]"),
                         Qt::ToolTipRole);
    }
    combo->setCurrentIndex(std::max(0, combo->findData(utf8(key))));
    rows->setCellWidget(row, 0, combo);
    rows->setItem(row, 1, new QTableWidgetItem(value));
  };
  for (const Assignment& a : e.set) addRow(a.key, utf8(fpi::describe(a.value, false)));
  if (e.set.empty() && !keys.empty()) {
    const KeyRow* first = keys.front();
    addRow(first->key, utf8(fpi::describe(first->get(scenario_), false)));
  }
  form->addRow(rows);
  auto* rowButtons = new QHBoxLayout;
  auto* addKey = new QPushButton(tr("Add key"), &dialog);
  auto* removeKey = new QPushButton(tr("Remove key"), &dialog);
  rowButtons->addWidget(addKey);
  rowButtons->addWidget(removeKey);
  rowButtons->addStretch(1);
  form->addRow(rowButtons);
  connect(addKey, &QPushButton::clicked, &dialog, [&] {
    if (!keys.empty()) addRow(keys.front()->key, utf8(fpi::describe(keys.front()->get(scenario_), false)));
  });
  connect(removeKey, &QPushButton::clicked, &dialog, [&] {
    if (rows->rowCount() > 0) rows->removeRow(rows->currentRow() >= 0 ? rows->currentRow() : rows->rowCount() - 1);
  });
  auto* error = new QLabel(&dialog);
  error->setObjectName(QStringLiteral("eventError"));
  error->setStyleSheet(QStringLiteral("color: #8b0000;"));
  error->setWordWrap(true);
  error->hide();
  form->addRow(error);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  Event result;
  connect(buttons, &QDialogButtonBox::accepted, &dialog, [&] {
    try {
      bool ok = false;
      const double t = time->text().trimmed().toDouble(&ok);
      if (!ok || !satisfies(t, Rule::NonNegative))
        throw ScenarioError("t_s", ruleText(Rule::NonNegative), "'" + time->text().toStdString() + "'");
      Event candidate{t, {}};
      for (int r = 0; r < rows->rowCount(); ++r) {
        const std::string key = static_cast<QComboBox*>(rows->cellWidget(r, 0))->currentData().toString().toStdString();
        const KeyRow* row = findKey(key, scenario_);
        const QString text = rows->item(r, 1) ? rows->item(r, 1)->text().trimmed() : QString();
        candidate.set.push_back(Assignment{key, parseValue(*row, text.toStdString())});
      }
      if (candidate.set.empty()) throw ScenarioError("set", "one or more KEY = VALUE", "none");
      result = candidate;
      dialog.accept();
    } catch (const ScenarioError& ex) {
      error->setText(withShortWords(QString::fromUtf8(ex.what())));
      error->show();
    }
  });
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  const int answer = dialog.exec();
  if (!self) return false;  // the editor went while the dialog was open, and the dialog with it
  delete owned;
  if (answer != QDialog::Accepted) return false;
  e = result;
  return true;
}

}  // namespace fpi::ui
