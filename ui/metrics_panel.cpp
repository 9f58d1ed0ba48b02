#include "ui/metrics_panel.h"

#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/channels.h"
#include "ui/figures.h"

namespace fpi::ui {

namespace {

QString unitOf(Channel c) { return QString::fromUtf8(info(c).unit.data(), static_cast<qsizetype>(info(c).unit.size())); }

struct Row {
  QString name;
  QString unit;
  QString toolTip;
};

std::vector<Row> rows() {
  const QString m = unitOf(Channel::q), n = unitOf(Channel::u), s = unitOf(Channel::t);
  return {
      {MetricsPanel::tr("status"), {}, MetricsPanel::tr("running, ok, stopped, or diverged at t (SPEC.md §5)")},
      {MetricsPanel::tr("cycles"), {}, MetricsPanel::tr("control cycles computed")},
      {MetricsPanel::tr("rms error"), m, MetricsPanel::tr("root mean square of e = qᴺ − q (exact q)")},
      {MetricsPanel::tr("max |e|"), m, MetricsPanel::tr("largest tracking error")},
      {MetricsPanel::tr("IAE"), m + QStringLiteral("·") + s, MetricsPanel::tr("integrated absolute error Σ|e|·δt")},
      {MetricsPanel::tr("ISE"), m + QStringLiteral("²·") + s, MetricsPanel::tr("integrated squared error Σe²·δt")},
      {MetricsPanel::tr("rms u"), n, MetricsPanel::tr("root mean square of the control force")},
      {MetricsPanel::tr("max |u|"), n, MetricsPanel::tr("largest control force")},
      {MetricsPanel::tr("control effort"), n + QStringLiteral("²·") + s, MetricsPanel::tr("Σu²·δt")},
  };
}

QString value(const std::optional<double>& v) { return v ? QString::number(*v, 'g', 4) : QStringLiteral("—"); }

}  // namespace

MetricsPanel::MetricsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  table_ = new QTableWidget(this);
  table_->setObjectName(QStringLiteral("metricsTable"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->setFocusPolicy(Qt::NoFocus);
  table_->setAlternatingRowColors(true);
  table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 4);
  table_->setToolTip(tr("Metrics of SPEC.md §7 over the computed cycles with t ≥ \"Metrics from\"; they grow "
                        "while the run streams in."));
  const auto list = rows();
  table_->setRowCount(static_cast<int>(list.size()));
  for (int r = 0; r < static_cast<int>(list.size()); ++r) {
    auto* header = new QTableWidgetItem(list[r].unit.isEmpty() ? list[r].name
                                                               : QStringLiteral("%1 (%2)").arg(list[r].name, list[r].unit));
    header->setToolTip(list[r].toolTip);
    table_->setVerticalHeaderItem(r, header);
  }
  table_->setColumnCount(1);
  table_->setHorizontalHeaderItem(0, new QTableWidgetItem(QStringLiteral("run")));
  table_->ensurePolished();
  const int height = table_->horizontalHeader()->sizeHint().height() + table_->verticalHeader()->length() +
                     2 * table_->frameWidth() + 2;
  table_->setFixedHeight(height);
  layout->addWidget(table_);
  setSides({tr("run")});
}

void MetricsPanel::setSides(const std::vector<QString>& labels) {
  table_->setColumnCount(static_cast<int>(labels.size()));
  for (int c = 0; c < static_cast<int>(labels.size()); ++c) {
    auto* header = new QTableWidgetItem(labels[static_cast<std::size_t>(c)]);
    header->setForeground(runColor(c));
    table_->setHorizontalHeaderItem(c, header);
    for (int r = 0; r < table_->rowCount(); ++r) {
      auto* item = new QTableWidgetItem(QStringLiteral("—"));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  }
}

void MetricsPanel::setMetrics(int side, const Metrics& m, bool running, bool stopped) {
  if (side < 0 || side >= table_->columnCount()) return;
  QString status;
  switch (m.outcome.status) {
    case RunStatus::Running: status = stopped ? tr("stopped") : running ? tr("running") : tr("—"); break;
    case RunStatus::Ok: status = tr("ok"); break;
    case RunStatus::Diverged: status = tr("diverged"); break;
  }
  const QString values[] = {status,        QString::number(m.outcome.steps), value(m.rmsError), value(m.maxAbsError),
                            value(m.iae),  value(m.ise),  value(m.rmsU),  value(m.maxAbsU), value(m.controlEffort)};
  for (int r = 0; r < table_->rowCount() && r < static_cast<int>(std::size(values)); ++r) {
    QTableWidgetItem* item = table_->item(r, side);
    item->setText(values[r]);
    if (r == 0) item->setForeground(m.outcome.status == RunStatus::Diverged ? QColor(0xB0, 0x00, 0x20) : palette().text().color());
    if (r == 0)
      item->setToolTip(m.outcome.status == RunStatus::Diverged
                           ? tr("diverged at t = %1 s: %2")
                                 .arg(QString::number(m.outcome.divergedAt_s.value_or(0.0), 'g', 6),
                                      QString::fromStdString(m.outcome.reason))
                           : QString());
  }
}

QString MetricsPanel::text(int row, int side) const {
  const QTableWidgetItem* item = table_->item(row, side);
  return item ? item->text() : QString();
}

}  // namespace fpi::ui
