#include "ui/field_table.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QMenu>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "core/rules.h"
#include "ui/language.h"

namespace fpi::ui {

namespace {

QString utf8(const std::string& s) { return QString::fromStdString(s); }
QString kindName(DisturbanceKind k) { return coreText(toString(k)); }
QString number(double v) { return QString::fromStdString(formatNumber(v)); }

}  // namespace

FieldTable::FieldTable(const std::vector<FieldRow>& fields, std::vector<DisturbanceKind> kinds, int maxRows,
                       QWidget* parent)
    : QWidget(parent), fields_(fields), kinds_(std::move(kinds)), maxRows_(maxRows) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  table_ = new QTableWidget(this);
  const int offset = kinds_.empty() ? 0 : 1;
  table_->setColumnCount(static_cast<int>(fields_.size()) + offset);
  if (offset) {
    auto* h = new QTableWidgetItem(tr("Kind"));
    table_->setHorizontalHeaderItem(0, h);
  }
  for (std::size_t f = 0; f < fields_.size(); ++f) {
    const FieldRow& row = fields_[f];
    auto* h =
        new QTableWidgetItem(row.unit.empty() ? coreText(row.label)
                                              : QStringLiteral("%1 [%2]").arg(coreText(row.label), coreText(row.unit)));
    h->setToolTip(QStringLiteral("<b>%1</b> (%2)<br>%3").arg(coreText(row.label), utf8(row.name), coreText(row.help)));
    table_->setHorizontalHeaderItem(static_cast<int>(f) + offset, h);
  }
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setMinimumHeight(table_->horizontalHeader()->sizeHint().height() + 3 * (table_->fontMetrics().height() + 8));
  table_->setMaximumHeight(table_->horizontalHeader()->sizeHint().height() + 6 * (table_->fontMetrics().height() + 8));
  layout->addWidget(table_);
  connect(table_, &QTableWidget::itemChanged, this, [this] {
    if (!filling_) emit edited();
  });

  auto* buttons = new QHBoxLayout;
  add_ = new QToolButton(this);
  add_->setText(tr("Add"));
  add_->setObjectName(QStringLiteral("add"));
  if (!kinds_.empty()) {
    auto* menu = new QMenu(add_);
    for (DisturbanceKind k : kinds_) menu->addAction(kindName(k), this, [this, k] { addEntry(k); });
    add_->setMenu(menu);
    add_->setPopupMode(QToolButton::InstantPopup);
  } else {
    connect(add_, &QToolButton::clicked, this, [this] { addEntry(); });
  }
  remove_ = new QPushButton(tr("Remove"), this);
  remove_->setObjectName(QStringLiteral("remove"));
  connect(remove_, &QPushButton::clicked, this, [this] {
    const int row = table_->currentRow() >= 0 ? table_->currentRow() : table_->rowCount() - 1;
    if (row < 0) return;
    table_->removeRow(row);
    add_->setEnabled(table_->rowCount() < maxRows_);
    emit edited();
  });
  buttons->addWidget(add_);
  buttons->addWidget(remove_);
  buttons->addStretch(1);
  layout->addLayout(buttons);
}

int FieldTable::rowCount() const { return table_->rowCount(); }

void FieldTable::appendRow(const Entry& e) {
  const int row = table_->rowCount();
  table_->insertRow(row);
  const int offset = kinds_.empty() ? 0 : 1;
  for (std::size_t f = 0; f < fields_.size(); ++f) {
    auto* item = new QTableWidgetItem(f < e.values.size() ? number(e.values[f]) : number(fields_[f].defaultValue));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table_->setItem(row, static_cast<int>(f) + offset, item);
  }
  if (offset) {
    auto* combo = new QComboBox(table_);
    for (DisturbanceKind k : kinds_) combo->addItem(kindName(k), static_cast<int>(k));
    const DisturbanceKind kind = e.kind.value_or(kinds_.front());
    combo->setCurrentIndex(combo->findData(static_cast<int>(kind)));
    connect(combo, &QComboBox::activated, this, [this, combo] {
      for (int r = 0; r < table_->rowCount(); ++r)
        if (table_->cellWidget(r, 0) == combo) showKind(r, static_cast<DisturbanceKind>(combo->currentData().toInt()));
      emit edited();
    });
    table_->setCellWidget(row, 0, combo);
    showKind(row, kind);
  }
  add_->setEnabled(table_->rowCount() < maxRows_);
}

// Fields the kind does not have are greyed out and not editable.
void FieldTable::showKind(int row, DisturbanceKind kind) {
  const QSignalBlocker block(table_);
  for (std::size_t f = 0; f < fields_.size(); ++f) {
    QTableWidgetItem* item = table_->item(row, static_cast<int>(f) + 1);
    if (!item) continue;
    const bool has = hasField(kind, fields_[f]);
    item->setFlags(has ? (Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable) : Qt::ItemIsSelectable);
    if (!has) item->setText(QStringLiteral("—"));
    else if (item->text() == QStringLiteral("—")) item->setText(number(fields_[f].defaultValue));
  }
}

void FieldTable::setEntries(const std::vector<Entry>& entries) {
  filling_ = true;
  {
    const QSignalBlocker block(table_);
    table_->setRowCount(0);
    for (const Entry& e : entries) appendRow(e);
  }
  filling_ = false;
  add_->setEnabled(table_->rowCount() < maxRows_);
}

void FieldTable::addEntry(std::optional<DisturbanceKind> kind) {
  if (table_->rowCount() >= maxRows_) return;
  Entry e;
  e.kind = kinds_.empty() ? std::nullopt : std::optional(kind.value_or(kinds_.front()));
  for (const FieldRow& f : fields_) e.values.push_back(f.defaultValue);
  filling_ = true;
  {
    const QSignalBlocker block(table_);
    appendRow(e);
  }
  filling_ = false;
  table_->setCurrentCell(table_->rowCount() - 1, kinds_.empty() ? 0 : 1);
  emit edited();
}

std::vector<FieldTable::Entry> FieldTable::entries(const std::string& listKey) const {
  std::vector<Entry> out;
  const int offset = kinds_.empty() ? 0 : 1;
  for (int r = 0; r < table_->rowCount(); ++r) {
    Entry e;
    if (offset) e.kind = static_cast<DisturbanceKind>(static_cast<QComboBox*>(table_->cellWidget(r, 0))->currentData().toInt());
    for (std::size_t f = 0; f < fields_.size(); ++f) {
      const QTableWidgetItem* item = table_->item(r, static_cast<int>(f) + offset);
      if (e.kind && !hasField(*e.kind, fields_[f])) {
        e.values.push_back(0.0);
        continue;
      }
      bool ok = false;
      const double v = item ? item->text().trimmed().toDouble(&ok) : 0.0;
      if (!ok)
        throw ScenarioError(listKey + "[" + std::to_string(r) + "]." + fields_[f].name, ruleText(fields_[f].rule),
                            "'" + (item ? item->text().toStdString() : std::string()) + "'");
      e.values.push_back(v);
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<FieldTable::Entry> entriesOf(const std::vector<Disturbance>& terms) {
  std::vector<FieldTable::Entry> out;
  for (const Disturbance& d : terms) {
    FieldTable::Entry e{d.kind, {}};
    for (const FieldRow& f : disturbanceFields()) e.values.push_back(disturbanceField(d, f.name));
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<Disturbance> disturbanceOf(const std::vector<FieldTable::Entry>& entries) {
  std::vector<Disturbance> out;
  for (const FieldTable::Entry& e : entries) {
    Disturbance d;
    d.kind = e.kind.value_or(DisturbanceKind::Step);
    for (std::size_t f = 0; f < disturbanceFields().size() && f < e.values.size(); ++f)
      if (hasField(d.kind, disturbanceFields()[f])) disturbanceField(d, disturbanceFields()[f].name) = e.values[f];
    out.push_back(d);
  }
  return out;
}

std::vector<FieldTable::Entry> entriesOf(const std::vector<MultisineTerm>& terms) {
  std::vector<FieldTable::Entry> out;
  for (const MultisineTerm& t : terms) out.push_back({std::nullopt, {t.amplitude, t.omega_rad_per_s, t.phase_rad}});
  return out;
}

std::vector<MultisineTerm> termsOf(const std::vector<FieldTable::Entry>& entries) {
  std::vector<MultisineTerm> out;
  for (const FieldTable::Entry& e : entries) out.push_back({e.values.at(0), e.values.at(1), e.values.at(2)});
  return out;
}

}  // namespace fpi::ui
