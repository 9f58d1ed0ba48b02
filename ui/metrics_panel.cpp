#include "ui/metrics_panel.h"

#include <algorithm>
#include <array>

#include <QEvent>
#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/channels.h"
#include "core/plant_kinds.h"
#include "ui/figures.h"
#include "ui/run_text.h"

namespace fpi::ui {

namespace {

QString unitOf(Channel c, int kind) { return QString::fromStdString(channelUnit(info(c).unit, kind)); }

struct Row {
  QString name;
  QString unit;
  QString toolTip;
  QString shortName;  // the head of a narrow table (three or more variants): "rms e" over its unit
};

std::vector<Row> rows(int kind = 0) {
  const QString m = unitOf(Channel::q, kind), n = unitOf(Channel::u, kind), s = unitOf(Channel::t, kind);
  return {
      {MetricsPanel::tr("status"), {}, MetricsPanel::tr("running, ok, stopped, or diverged at t (docs/method.md §5)"),
       MetricsPanel::tr("status")},
      {MetricsPanel::tr("cycles"), {}, MetricsPanel::tr("control cycles computed"), MetricsPanel::tr("cycles")},
      {MetricsPanel::tr("rms error"), m, MetricsPanel::tr("root mean square of e = qᴺ − q (exact q)"),
       MetricsPanel::tr("rms e", "short head of the rms error")},
      {MetricsPanel::tr("max |e|"), m, MetricsPanel::tr("largest tracking error"), MetricsPanel::tr("max |e|")},
      {MetricsPanel::tr("IAE"), m + QStringLiteral("·") + s, MetricsPanel::tr("integrated absolute error Σ|e|·δt"),
       MetricsPanel::tr("IAE")},
      {MetricsPanel::tr("ISE"), m + QStringLiteral("²·") + s, MetricsPanel::tr("integrated squared error Σe²·δt"),
       MetricsPanel::tr("ISE")},
      {MetricsPanel::tr("rms u"), n, MetricsPanel::tr("root mean square of the control force"), MetricsPanel::tr("rms u")},
      {MetricsPanel::tr("max |u|"), n, MetricsPanel::tr("largest control force"), MetricsPanel::tr("max |u|")},
      {MetricsPanel::tr("control effort"), n + QStringLiteral("²·") + s, MetricsPanel::tr("Σu²·δt"),
       MetricsPanel::tr("Σu²δt", "short head of the control effort")},
      {MetricsPanel::tr("diverged at"), s, MetricsPanel::tr("t of the cycle that broke a rule of docs/method.md §5"),
       MetricsPanel::tr("t div.", "short head of 'diverged at'")},
  };
}

// Per row of rows(): the number a ratio column divides (none for status, cycles, diverged at).
constexpr std::size_t kRatioRows = 10;
std::array<std::optional<double>, kRatioRows> ratioOperands(const Metrics& m) {
  return {std::nullopt, std::nullopt, m.rmsError, m.maxAbsError, m.iae, m.ise, m.rmsU, m.maxAbsU, m.controlEffort,
          std::nullopt};
}

// Whether row `row` of rows() has a ratio (the metrics; not status, cycles, diverged at).
bool hasRatio(int row) {
  Metrics all;
  all.rmsError = all.maxAbsError = all.iae = all.ise = all.rmsU = all.maxAbsU = all.controlEffort = 1.0;
  return row >= 0 && row < static_cast<int>(kRatioRows) && ratioOperands(all)[static_cast<std::size_t>(row)].has_value();
}

// "1.45e5" for "1.45e+05", "3.2e-6" for "3.2e-06": two characters fewer, which a narrow
// column of three controllers needs (there "×1.45e+05" was elided to "×1.45e…").
QString shortExponent(QString text) {
  const qsizetype e = text.indexOf(QLatin1Char('e'));
  if (e < 0 || e + 2 >= text.size()) return text;
  const QChar sign = text[e + 1];
  qsizetype digits = e + 2;
  while (digits + 1 < text.size() && text[digits] == QLatin1Char('0')) ++digits;
  return text.left(e + 1) + (sign == QLatin1Char('-') ? QStringLiteral("-") : QString()) + text.mid(digits);
}

// `v` with `digits` significant digits in the shorter of the two forms, the exponent
// written short: "0.0579", but "2.31e-4" rather than "0.000231" (seen elided to "×0.0002…"
// in a narrow column: the ISE ratio of a 1000 s run of beyond-kick).
QString shortest(double v, int digits) {
  const QString plain = shortExponent(QString::number(v, 'g', digits));
  const QString scientific = shortExponent(QString::number(v, 'e', digits - 1));
  return scientific.size() < plain.size() ? scientific : plain;
}

// A value with four significant digits, or in a narrow table (three or more columns) three,
// in its shorter form.
QString value(const std::optional<double>& v, bool narrow) {
  if (!v) return QStringLiteral("—");
  return narrow ? shortest(*v, 3) : QString::number(*v, 'g', 4);
}
// A ratio under its value: "×0.123" (three digits say enough of a ratio).
QString ratioLine(const std::optional<double>& r) {
  return r ? QStringLiteral("×") + shortest(*r, 3) : QStringLiteral("×—");
}

// `text` broken at spaces, and after the hyphen of a compound ("non-" over "adaptive"),
// into lines no wider than `width` where it is wider (a word longer than the width keeps
// its line: the column widens for it).
QString wrapped(const QString& text, const QFontMetrics& fm, int width) {
  if (fm.horizontalAdvance(text) <= width) return text;
  struct Piece {
    QString text;
    bool spaceBefore;
  };
  std::vector<Piece> pieces;
  for (const QString& word : text.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
    bool first = true;
    for (QString rest = word; !rest.isEmpty(); first = false) {
      const qsizetype hyphen = rest.indexOf(QLatin1Char('-'), 1);
      const qsizetype end = hyphen < 0 || hyphen + 1 >= rest.size() ? rest.size() : hyphen + 1;
      pieces.push_back({rest.left(end), first});
      rest = rest.mid(end);
    }
  }
  QStringList lines;
  for (const Piece& p : pieces) {
    const QString joined = lines.isEmpty() ? QString() : lines.last() + (p.spaceBefore ? QStringLiteral(" ") : QString()) + p.text;
    if (!lines.isEmpty() && fm.horizontalAdvance(joined) <= width)
      lines.last() = joined;
    else
      lines << p.text;
  }
  return lines.join(QLatin1Char('\n'));
}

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
  table_->setToolTip(tr("Metrics of docs/method.md §7 over the computed cycles with t ≥ \"Metrics from\"; they grow "
                        "while the run streams in."));
  table_->setRowCount(static_cast<int>(rows().size()));
  setPlantKind(0);
  table_->setColumnCount(1);
  table_->setHorizontalHeaderItem(0, new QTableWidgetItem(tr("run")));
  layout->addWidget(table_);
  setSides({tr("run")});
}

void MetricsPanel::setPlantKind(int kind) {
  kind_ = kind;
  updateRowHeads();
  fitToFont();  // the kind's units lengthen or shorten the heads
}

void MetricsPanel::updateRowHeads() {
  const auto list = rows(kind_);
  for (int r = 0; r < static_cast<int>(list.size()); ++r) {
    const Row& row = list[static_cast<std::size_t>(r)];
    const QString full = row.unit.isEmpty() ? row.name : QStringLiteral("%1 (%2)").arg(row.name, row.unit);
    // Narrow (three columns or more): the short head over its unit, the full name in the tooltip.
    const QString head = !compact_ ? full
                         : row.unit.isEmpty() ? row.shortName
                                              : QStringLiteral("%1\n%2").arg(row.shortName, row.unit);
    auto* item = new QTableWidgetItem(head);
    item->setToolTip(compact_ ? QStringLiteral("%1: %2").arg(full, row.toolTip) : row.toolTip);
    table_->setVerticalHeaderItem(r, item);
  }
}

void MetricsPanel::setSides(const std::vector<QString>& labels, int baseline) {
  sides_ = static_cast<int>(labels.size());
  baseline_ = baseline >= 0 && baseline < sides_ && sides_ > 1 ? baseline : -1;
  shown_.assign(labels.size(), Metrics{});
  labels_ = labels;
  ratioOf_.clear();
  if (baseline_ >= 0)
    for (int v = 0; v < sides_; ++v)
      if (v != baseline_) ratioOf_.push_back(v);
  // Two or more ratios would need two more columns than a side dock has room for: each
  // then stands under its value, in its variant's column ("×0.12").
  ratiosUnder_ = ratioOf_.size() > 1;
  table_->setColumnCount(sides_ + (ratiosUnder_ ? 0 : static_cast<int>(ratioOf_.size())));
  // Three columns or more (twins and their ratio, three controllers) fit a side dock only
  // with short row heads over their units and three digits.
  compact_ = table_->columnCount() >= 3;
  updateRowHeads();
  for (int c = 0; c < table_->columnCount(); ++c) {
    QTableWidgetItem* header = nullptr;
    if (c < sides_) {
      const QString& name = labels[static_cast<std::size_t>(c)];
      header = new QTableWidgetItem(name);
      header->setForeground(runColor(c));
      if (ratiosUnder_ && c != baseline_)
        header->setToolTip(tr("%1; under each value its ratio %1 ÷ %2 (below 1 where the %1 run has the smaller value)")
                               .arg(name, labels[static_cast<std::size_t>(baseline_)]));
      else
        header->setToolTip(name);
    } else {
      const int v = ratioOf_[static_cast<std::size_t>(c - sides_)];
      const QString& a = labels[static_cast<std::size_t>(v)];
      const QString& b = labels[static_cast<std::size_t>(baseline_)];
      // Several ratio columns: headed by the last word of their variant ("rotation ÷").
      const QString shortName = a.section(QLatin1Char(' '), -1);
      header = new QTableWidgetItem(ratioOf_.size() == 1 ? tr("ratio") : tr("%1 ÷").arg(shortName));
      header->setForeground(runColor(v));
      header->setToolTip(tr("%1 ÷ %2: below 1 where the %1 run has the smaller value").arg(a, b));
    }
    table_->setHorizontalHeaderItem(c, header);
    for (int r = 0; r < table_->rowCount(); ++r) {
      auto* item = new QTableWidgetItem(QStringLiteral("—"));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  }
  updateRatios();
  fitToFont();
}

void MetricsPanel::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::FontChange && table_) fitToFont();
}

void MetricsPanel::fitToFont() {
  table_->ensurePolished();
  const QFontMetrics fm = table_->fontMetrics();
  const int line = fm.height() + 4;
  table_->verticalHeader()->setDefaultSectionSize(line);
  // A row with ratios under its values, or with its unit under its head, is two lines tall.
  const auto list = rows(kind_);
  for (int r = 0; r < table_->rowCount(); ++r) {
    const bool twoLines = (ratiosUnder_ && hasRatio(r)) || (compact_ && !list[static_cast<std::size_t>(r)].unit.isEmpty());
    table_->verticalHeader()->resizeSection(r, twoLines ? 2 * fm.height() + 6 : line);
  }
  // A column is as wide as the longest number ("9.999e+99"); a head wider than that is
  // broken at its spaces and hyphens ("abstract" over "rotation"), never cut: the columns stretch to
  // the dock's width, and with three of them a narrow dock would elide a long name.
  // (metrics are never negative; a narrow table shows three digits)
  const int number = fm.horizontalAdvance(compact_ ? QStringLiteral("9.99e+99") : QStringLiteral("9.999e+99"));
  const int pad = compact_ ? 8 : 14;
  const QFontMetrics headFm(table_->horizontalHeader()->font());
  int width = table_->verticalHeader()->sizeHint().width() + 2 * table_->frameWidth() + (compact_ ? 0 : 4);
  for (int c = 0; c < table_->columnCount(); ++c) {
    QTableWidgetItem* head = table_->horizontalHeaderItem(c);
    const QString full = c < sides_ ? labels_[static_cast<std::size_t>(c)] : head->text().replace(QLatin1Char('\n'), QLatin1Char(' '));
    const QString text = wrapped(full, headFm, number);
    head->setText(text);
    int widest = number;
    for (const QString& l : text.split(QLatin1Char('\n'))) widest = std::max(widest, headFm.horizontalAdvance(l));
    width += widest + pad;
  }
  table_->setMinimumWidth(width);
  emit widthChanged();
  table_->horizontalHeader()->setMinimumHeight(0);
  const int height = table_->horizontalHeader()->sizeHint().height() + table_->verticalHeader()->length() +
                     2 * table_->frameWidth() + 2;
  table_->setFixedHeight(height);
}


void MetricsPanel::setMetrics(int side, const Metrics& m, bool running, bool stopped) {
  if (side < 0 || side >= sides_) return;
  shown_[static_cast<std::size_t>(side)] = m;
  QString status;
  switch (m.outcome.status) {
    case RunStatus::Running: status = stopped ? tr("stopped") : running ? tr("running") : tr("—"); break;
    case RunStatus::Ok: status = tr("ok"); break;
    case RunStatus::Diverged: status = tr("diverged"); break;
  }
  const bool narrow = compact_;
  const QString values[] = {status,
                            QString::number(m.outcome.steps),
                            value(m.rmsError, narrow),
                            value(m.maxAbsError, narrow),
                            value(m.iae, narrow),
                            value(m.ise, narrow),
                            value(m.rmsU, narrow),
                            value(m.maxAbsU, narrow),
                            value(m.controlEffort, narrow),
                            value(m.outcome.divergedAt_s, narrow)};
  for (int r = 0; r < table_->rowCount() && r < static_cast<int>(std::size(values)); ++r) {
    QTableWidgetItem* item = table_->item(r, side);
    item->setText(values[r]);
    if (r == 0) item->setForeground(m.outcome.status == RunStatus::Diverged ? QColor(0xB0, 0x00, 0x20) : palette().text().color());
    if (r == 0)
      item->setToolTip(m.outcome.status == RunStatus::Diverged
                           ? tr("diverged at t = %1 s: %2")
                                 .arg(QString::number(m.outcome.divergedAt_s.value_or(0.0), 'g', 6),
                                      reasonText(m.outcome))
                           : QString());
  }
  updateRatios();
}

void MetricsPanel::updateRatios() {
  for (std::size_t k = 0; k < ratioOf_.size(); ++k) {
    const int v = ratioOf_[k];
    for (int r = 0; r < table_->rowCount(); ++r) {
      if (!ratiosUnder_) {
        table_->item(r, sides_ + static_cast<int>(k))->setText(value(ratio(r, v), compact_));
      } else if (hasRatio(r)) {
        const std::optional<double> own = ratioOperands(shown_[static_cast<std::size_t>(v)])[static_cast<std::size_t>(r)];
        table_->item(r, v)->setText(value(own, true) + QLatin1Char('\n') + ratioLine(ratio(r, v)));  // (ratiosUnder_: compact)
      }
    }
  }
}

int MetricsPanel::ratioColumnOf(int variant) const {
  if (ratiosUnder_) return -1;  // under the values, in no column of their own
  for (std::size_t k = 0; k < ratioOf_.size(); ++k)
    if (ratioOf_[k] == variant) return sides_ + static_cast<int>(k);
  return -1;
}

std::optional<double> MetricsPanel::ratio(int row, int variant) const {
  if (ratioOf_.empty() || row < 0 || row >= static_cast<int>(kRatioRows)) return std::nullopt;
  if (variant < 0) variant = ratioOf_.front();
  if (variant == baseline_ || variant >= sides_) return std::nullopt;
  const auto a = ratioOperands(shown_[static_cast<std::size_t>(variant)]),
             b = ratioOperands(shown_[static_cast<std::size_t>(baseline_)]);
  const auto& x = a[static_cast<std::size_t>(row)];
  const auto& y = b[static_cast<std::size_t>(row)];
  if (!x || !y || *y == 0.0) return std::nullopt;
  return *x / *y;
}

QString MetricsPanel::text(int row, int side) const {
  const QTableWidgetItem* item = table_->item(row, side);
  return item ? item->text().section(QLatin1Char('\n'), 0, 0) : QString();
}

}  // namespace fpi::ui
