#include "ui/tune_dialog.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include "core/keys.h"
#include "ui/language.h"
#include "ui/map_view.h"
#include "ui/parameter_panel.h"
#include "ui/figures.h"
#include "ui/parameter_widgets.h"
#include "ui/run_text.h"
#include "ui/tune_figure.h"
#include "ui/tune_names.h"

namespace fpi::ui {

using namespace tune_names;

namespace {

constexpr int kDrawMs = 100;  // new points are shown at most this often
constexpr TuneObjective kObjectives[] = {
    TuneObjective::RmsError, TuneObjective::MaxAbsError, TuneObjective::Iae,          TuneObjective::Ise,
    TuneObjective::RmsU,     TuneObjective::MaxAbsU,     TuneObjective::ControlEffort};

QString utf8(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

QString objectiveText(TuneObjective o) {
  switch (o) {
    case TuneObjective::RmsError: return TuneDialog::tr("rms tracking error (rms_error)");
    case TuneObjective::MaxAbsError: return TuneDialog::tr("largest tracking error (max_abs_error)");
    case TuneObjective::Iae: return TuneDialog::tr("integral of |error| (iae)");
    case TuneObjective::Ise: return TuneDialog::tr("integral of error² (ise)");
    case TuneObjective::RmsU: return TuneDialog::tr("rms control force (rms_u)");
    case TuneObjective::MaxAbsU: return TuneDialog::tr("largest control force (max_abs_u)");
    case TuneObjective::ControlEffort: return TuneDialog::tr("control effort (control_effort)");
  }
  return {};
}

// The keys core's tune takes in `s`: its numbers and integers other than the seed.
std::vector<const KeyRow*> tunableKeys(const Scenario& s) {
  std::vector<const KeyRow*> out;
  for (const KeyRow* row : keysOf(s))
    if ((row->type == ValueType::Number || row->type == ValueType::Integer) && row->get && row->key != "seed")
      out.push_back(row);
  return out;
}

// A box around the value `v` within the key's rule: v/2 … 2v (the other way round below 0).
std::pair<double, double> defaultBox(const KeyRow& row, double v) {
  if (row.type == ValueType::Integer) {
    const double lo0 = static_cast<double>(row.minimum);
    const double hi0 = std::min(static_cast<double>(row.maximum), static_cast<double>(INT_MAX));
    const double half = std::max(2.0, std::round(std::abs(v) / 2));
    double lo = std::max(lo0, v - half), hi = std::min(hi0, v + half);
    if (lo >= hi) hi = std::min(hi0, lo + 1);
    return {lo, hi};
  }
  double lo = v > 0 ? v / 2 : v < 0 ? 2 * v : -1.0;
  double hi = v > 0 ? 2 * v : v < 0 ? v / 2 : 1.0;
  switch (row.rule) {
    case Rule::NonNegative: lo = std::max(lo, 0.0); break;
    case Rule::UnitInterval:
      lo = std::max(lo, 0.0);
      hi = std::min(hi, 1.0);
      if (v == 0.0) hi = 0.5;
      break;
    case Rule::SignedUnitNonZero:
      lo = std::max(lo, -1.0);
      hi = std::min(hi, 1.0);
      break;
    default: break;
  }
  if (lo >= hi) lo = hi / 2;
  return {lo, hi};
}

// Whether v lies within the key's rule (an integer key: an integer within its bounds).
bool withinRule(const KeyRow& row, double v) {
  if (row.type == ValueType::Integer)
    return std::isfinite(v) && v == std::round(v) && v >= static_cast<double>(row.minimum) &&
           v <= static_cast<double>(row.maximum);
  return satisfies(v, row.rule);
}

QString ruleDescription(const KeyRow& row) {
  if (row.type == ValueType::Integer) return TuneDialog::tr("an integer >= %1").arg(row.minimum);
  return coreText(ruleText(row.rule));
}

}  // namespace

double TuneDialog::KeyEditors::loValue() const { return loInt ? loInt->value() : lo->value(); }
double TuneDialog::KeyEditors::hiValue() const { return hiInt ? hiInt->value() : hi->value(); }

TuneDialog::TuneDialog(std::function<Scenario()> source, MapView* map, ApplyHandler apply, QWidget* parent)
    : QDialog(parent), source_(std::move(source)), map_(map), apply_(std::move(apply)) {
  setObjectName(QStringLiteral("tuneDialog"));
  setWindowTitle(tr("Tune"));
  setSizeGripEnabled(true);
  auto* columns = new QHBoxLayout(this);
  auto* left = new QVBoxLayout;
  columns->addLayout(left, 0);

  auto* keysBox = new QGroupBox(tr("Parameters to tune and their boxes"), this);
  auto* keysColumn = new QVBoxLayout(keysBox);
  auto* scroll = new QScrollArea(keysBox);
  scroll->setObjectName(QStringLiteral("tune/keys"));
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  keysWidget_ = new QWidget(scroll);
  keysGrid_ = new QGridLayout(keysWidget_);
  keysGrid_->setContentsMargins(2, 2, 2, 2);
  scroll->setWidget(keysWidget_);
  scroll->setMinimumHeight(200);
  keysColumn->addWidget(scroll);
  left->addWidget(keysBox, 1);

  auto* settingsBox = new QGroupBox(tr("Objective and budget"), this);
  auto* form = new QFormLayout(settingsBox);
  objective_ = new QComboBox(settingsBox);
  objective_->setObjectName(QStringLiteral("tune/objective"));
  for (TuneObjective o : kObjectives) objective_->addItem(objectiveText(o), static_cast<int>(o));
  objective_->setToolTip(
      tr("The metric of the run (over t ≥ metrics_from_s) that the tune makes as small as it can; "
         "a diverged run counts as +∞"));
  form->addRow(tr("Minimise"), objective_);
  budget_ = new QSpinBox(settingsBox);
  budget_->setObjectName(QStringLiteral("tune/budget"));
  budget_->setRange(0, static_cast<int>(kMaxTuneBudget));
  budget_->setValue(static_cast<int>(kDefaultTuneBudget));
  budget_->setSuffix(tr(" points"));
  budget_->setToolTip(tr("At most this many distinct points are evaluated, each one run per variant"));
  form->addRow(tr("Budget"), budget_);
  left->addWidget(settingsBox);

  auto* variantsBox = new QGroupBox(tr("Variants (robust tuning)"), this);
  auto* variantsGrid = new QGridLayout(variantsBox);
  QStringList overKeys = MapView::numericKeys();
  overKeys << QStringLiteral("seed");
  for (int r = 0; r < kVariantRows; ++r) {
    VariantEditors& v = variants_[r];
    v.key = new QComboBox(variantsBox);
    v.key->setObjectName(QStringLiteral("tune/over/%1/key").arg(r));
    v.key->addItem(tr("(none)"), QString());
    for (const QString& k : overKeys) v.key->addItem(k, k);
    v.values = new QLineEdit(variantsBox);
    v.values->setObjectName(QStringLiteral("tune/over/%1/values").arg(r));
    v.values->setPlaceholderText(tr("V1,V2,… or START:STOP:STEP"));
    v.key->setToolTip(
        tr("A key whose values make the variants: every combination of the rows is one variant, "
           "and each point is run once per variant"));
    variantsGrid->addWidget(v.key, r, 0);
    variantsGrid->addWidget(v.values, r, 1);
    connect(v.key, &QComboBox::currentIndexChanged, this, &TuneDialog::validate);
    connect(v.values, &QLineEdit::textChanged, this, &TuneDialog::validate);
  }
  variantsGrid->setColumnStretch(1, 1);
  robust_ = new QComboBox(variantsBox);
  robust_->setObjectName(QStringLiteral("tune/robust"));
  robust_->addItem(tr("the worst variant's objective"), static_cast<int>(TuneRobust::Worst));
  robust_->addItem(tr("the mean of the variants' objectives"), static_cast<int>(TuneRobust::Mean));
  auto* robustRow = new QHBoxLayout;
  robustRow->addWidget(new QLabel(tr("A point counts"), variantsBox));
  robustRow->addWidget(robust_, 1);
  variantsGrid->addLayout(robustRow, kVariantRows, 0, 1, 2);
  left->addWidget(variantsBox);

  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("tune/error"));
  error_->setWordWrap(true);
  error_->setStyleSheet(QStringLiteral("QLabel { color: #b00020; }"));
  error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_->hide();
  left->addWidget(error_);

  auto* buttons = new QHBoxLayout;
  runButton_ = new QPushButton(tr("&Run"), this);
  runButton_->setObjectName(QStringLiteral("tune/run"));
  runButton_->setToolTip(tr("Search the boxes from the current scenario (off the window's thread)"));
  cancelButton_ = new QPushButton(tr("&Cancel"), this);
  cancelButton_->setObjectName(QStringLiteral("tune/cancel"));
  cancelButton_->setToolTip(tr("Stop after the point in hand; the points found so far are kept"));
  cancelButton_->setEnabled(false);
  applyButton_ = new QPushButton(tr("&Apply best"), this);
  applyButton_->setObjectName(QStringLiteral("tune/apply"));
  applyButton_->setToolTip(tr("Put the best point's values into the parameter panel (one undo step)"));
  applyButton_->setEnabled(false);
  auto* close = new QPushButton(tr("C&lose"), this);
  close->setObjectName(QStringLiteral("tune/close"));
  for (QPushButton* b : {runButton_, cancelButton_, applyButton_, close}) {
    b->setAutoDefault(false);
    buttons->addWidget(b);
  }
  buttons->addStretch(1);
  left->addLayout(buttons);
  connect(runButton_, &QPushButton::clicked, this, [this] { run(); });
  connect(cancelButton_, &QPushButton::clicked, this, &TuneDialog::cancel);
  connect(applyButton_, &QPushButton::clicked, this, [this] { this->apply(); });
  connect(close, &QPushButton::clicked, this, &QDialog::reject);

  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("tune/progress"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setFormat(tr("%v of %m points"));
  progress_->setTextVisible(false);  // until a tune runs: not "0 of 1 points"
  left->addWidget(progress_);
  best_ = new QLabel(this);
  best_->setObjectName(QStringLiteral("tune/best"));
  best_->setWordWrap(true);
  best_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  left->addWidget(best_);
  status_ = new QLabel(tr("Choose the parameters and their boxes, then run the tune."), this);
  status_->setObjectName(QStringLiteral("tune/status"));
  status_->setWordWrap(true);
  left->addWidget(status_);

  figure_ = new QCustomPlot(this);
  figure_->setObjectName(QStringLiteral("tune/figure"));
  figure_->setMinimumSize(420, 320);
  figure_->setToolTip(
      tr("The objective of every point and the best so far; for two parameters, the points over "
         "the box, coloured by their objective, the best ringed"));
  figure_->plotLayout()->clear();  // no axes before the first tune
  figure_->plotLayout()->addElement(0, 0,
                                    new QCPTextElement(figure_, tr("The points of the tune appear here as it runs."),
                                                       QFont(QStringLiteral("DejaVu Sans"), 10)));
  columns->addWidget(figure_, 1);
  figure_->installEventFilter(this);

  connect(objective_, &QComboBox::currentIndexChanged, this, &TuneDialog::validate);
  connect(robust_, &QComboBox::currentIndexChanged, this, &TuneDialog::validate);
  connect(budget_, &QSpinBox::valueChanged, this, &TuneDialog::validate);
  drawTimer_ = new QTimer(this);
  drawTimer_->setInterval(kDrawMs);
  connect(drawTimer_, &QTimer::timeout, this, &TuneDialog::takeNewPoints);
  if (parent) parent->installEventFilter(this);  // the window's close stops the tune
  resize(1120, 700);
  refreshKeys();
}

TuneDialog::~TuneDialog() {
  job_.wait();
  // ~QDialog hides the editors after this dialog's members are gone, and a spin box hidden
  // with a value typed into it reports that value: it must not reach this dialog's slots.
  disconnectDescendants(this, this);
}

void TuneDialog::buildKeys(const Scenario& s) {
  // The boxes chosen so far, for the keys that stay.
  struct Kept {
    bool use;
    double lo, hi;
  };
  std::vector<std::pair<std::string, Kept>> kept;
  for (const KeyEditors& e : keys_) kept.push_back({e.key, {e.use->isChecked(), e.loValue(), e.hiValue()}});
  while (QLayoutItem* item = keysGrid_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  keys_.clear();
  keysGrid_->addWidget(new QLabel(tr("Parameter"), keysWidget_), 0, 0, 1, 2);
  keysGrid_->addWidget(new QLabel(tr("from (LO)"), keysWidget_), 0, 2);
  keysGrid_->addWidget(new QLabel(tr("to (HI)"), keysWidget_), 0, 3);
  const std::vector<const KeyRow*> rows = tunableKeys(s);
  keys_.reserve(rows.size());
  int line = 1;
  for (const KeyRow* row : rows) {
    KeyEditors e;
    e.key = row->key;
    const QString name = utf8(row->key);
    const QString tip = ParameterPanel::toolTipOf(*row);
    e.use = new QCheckBox(keysWidget_);
    e.use->setObjectName(QStringLiteral("tune/%1/use").arg(name));
    e.use->setToolTip(tip);
    QString text = ParameterPanel::labelOf(*row).toHtmlEscaped();
    if (!row->symbol.empty() && row->label.find(row->symbol) == std::string::npos)
      text += QStringLiteral(" (%1)").arg(utf8(row->symbol).toHtmlEscaped());
    e.label = new QLabel(withMathFont(text), keysWidget_);
    e.label->setToolTip(tip);
    const double v = numberOf(row->get(s));
    const auto [lo, hi] = defaultBox(*row, v);
    if (row->type == ValueType::Integer) {
      for (QSpinBox** box : {&e.loInt, &e.hiInt}) {
        *box = new QSpinBox(keysWidget_);
        (*box)->setRange(-INT_MAX, INT_MAX);  // a value outside the key's rule is shown inline, not clamped
        (*box)->setToolTip(tip);
        (*box)->setMinimumWidth(90);
        (*box)->setAlignment(Qt::AlignRight);  // as the number boxes beside them
        connect(*box, &QSpinBox::valueChanged, this, &TuneDialog::validate);
      }
      e.loInt->setValue(static_cast<int>(lo));
      e.hiInt->setValue(static_cast<int>(hi));
    } else {
      for (QDoubleSpinBox** box : {&e.lo, &e.hi}) {
        auto* spin = new SciSpinBox(keysWidget_);
        spin->setRange(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
        spin->setSingleStep(v != 0.0 ? std::abs(v) / 10 : 0.1);
        spin->setToolTip(tip);
        spin->setMinimumWidth(90);
        *box = spin;
        connect(spin, &QDoubleSpinBox::valueChanged, this, &TuneDialog::validate);
      }
      e.lo->setValue(lo);
      e.hi->setValue(hi);
    }
    for (const auto& [key, k] : kept)
      if (key == e.key) {
        e.use->setChecked(k.use);
        if (e.loInt) {
          e.loInt->setValue(static_cast<int>(k.lo));
          e.hiInt->setValue(static_cast<int>(k.hi));
        } else {
          e.lo->setValue(k.lo);
          e.hi->setValue(k.hi);
        }
      }
    QWidget* loBox = e.loInt ? static_cast<QWidget*>(e.loInt) : e.lo;
    QWidget* hiBox = e.hiInt ? static_cast<QWidget*>(e.hiInt) : e.hi;
    loBox->setObjectName(QStringLiteral("tune/%1/lo").arg(name));
    hiBox->setObjectName(QStringLiteral("tune/%1/hi").arg(name));
    connect(e.use, &QCheckBox::toggled, this, &TuneDialog::validate);
    keysGrid_->addWidget(e.use, line, 0);
    keysGrid_->addWidget(e.label, line, 1);
    keysGrid_->addWidget(loBox, line, 2);
    keysGrid_->addWidget(hiBox, line, 3);
    keys_.push_back(e);
    ++line;
  }
  keysGrid_->setColumnStretch(1, 1);
  keysGrid_->setRowStretch(line, 1);
}

void TuneDialog::refreshKeys() {
  if (!source_ || running_) return;
  const Scenario s = source_();
  std::vector<std::string> keys;
  for (const KeyRow* row : tunableKeys(s)) keys.push_back(row->key);
  if (keys != shownKeys_) {
    validating_ = true;  // one validation once the rows are built
    buildKeys(s);
    shownKeys_ = std::move(keys);
    validating_ = false;
  }
  validate();
}

TuneDialog::KeyEditors* TuneDialog::editorsOf(const std::string& key) {
  for (KeyEditors& e : keys_)
    if (e.key == key) return &e;
  return nullptr;
}

bool TuneDialog::setRange(const std::string& key, double lo, double hi) {
  KeyEditors* e = editorsOf(key);
  if (!e) return false;
  if (e->loInt) {
    e->loInt->setValue(static_cast<int>(lo));
    e->hiInt->setValue(static_cast<int>(hi));
  } else {
    e->lo->setValue(lo);
    e->hi->setValue(hi);
  }
  e->use->setChecked(true);
  validate();
  return true;
}

bool TuneDialog::setTuned(const std::string& key, bool tuned) {
  KeyEditors* e = editorsOf(key);
  if (!e) return false;
  e->use->setChecked(tuned);
  return true;
}

void TuneDialog::setObjective(TuneObjective objective) {
  objective_->setCurrentIndex(objective_->findData(static_cast<int>(objective)));
}
void TuneDialog::setRobust(TuneRobust robust) { robust_->setCurrentIndex(robust_->findData(static_cast<int>(robust))); }
void TuneDialog::setBudget(int budget) { budget_->setValue(budget); }

bool TuneDialog::setVariant(int row, const std::string& key, const QString& values) {
  if (row < 0 || row >= kVariantRows) return false;
  const int index = variants_[row].key->findData(utf8(key));
  if (index < 0) return false;
  variants_[row].key->setCurrentIndex(index);
  variants_[row].values->setText(values);
  return true;
}

void TuneDialog::setError(const QString& message) {
  error_->setText(withShortWords(message));  // a pasted megabyte is named by its ends
  error_->setVisible(!message.isEmpty());
  runButton_->setEnabled(message.isEmpty() && !running_);
}

std::optional<TuneSettings> TuneDialog::checkedSettings() {
  TuneSettings t;
  t.objective = static_cast<TuneObjective>(objective_->currentData().toInt());
  t.robust = static_cast<TuneRobust>(robust_->currentData().toInt());
  if (!source_) {
    setError(tr("There is no scenario to tune."));
    return std::nullopt;
  }
  const Scenario base = source_();
  for (const KeyEditors& e : keys_) {
    if (!e.use->isChecked()) continue;
    const KeyRow* row = findKey(e.key, base);
    if (!row) continue;  // rows of another kind: refreshKeys rebuilds them
    const QString name = shortName(*row);
    const double lo = e.loValue(), hi = e.hiValue();
    for (double v : {lo, hi})
      if (!withinRule(*row, v)) {
        setError(tr("%1: %2 is outside its rule (%3).").arg(name, number(v), ruleDescription(*row)));
        return std::nullopt;
      }
    if (lo >= hi) {
      setError(tr("%1: LO %2 must be below HI %3.").arg(name, number(lo), number(hi)));
      return std::nullopt;
    }
    try {  // core's own parse, as --tune KEY=LO:HI
      t.axes.push_back(parseTuneAxis(e.key + "=" + formatNumber(lo) + ":" + formatNumber(hi)));
    } catch (const ScenarioError& error) {
      setError(tr("%1: %2").arg(name, utf8(error.detail())));
      return std::nullopt;
    }
  }
  if (t.axes.empty()) {
    setError(tr("Choose at least one parameter to tune."));
    return std::nullopt;
  }
  if (t.axes.size() > kMaxTuneKeys) {
    setError(tr("At most %1 parameters can be tuned at once; %2 are chosen.").arg(kMaxTuneKeys).arg(t.axes.size()));
    return std::nullopt;
  }
  if (budget_->value() < 1) {
    setError(tr("The budget must be at least 1 point, not %1.").arg(budget_->value()));
    return std::nullopt;
  }
  t.budget = static_cast<std::size_t>(budget_->value());
  for (const VariantEditors& v : variants_) {
    const QString key = v.key->currentData().toString();
    if (key.isEmpty()) continue;
    const QString values = v.values->text().trimmed();
    if (values.isEmpty()) {
      setError(tr("Variants of %1: give its values (V1,V2,… or START:STOP:STEP).").arg(key));
      return std::nullopt;
    }
    for (const SweepAxis& o : t.over)
      if (o.key == key.toStdString()) {
        setError(tr("Variants of %1 are given twice: give all its values in one row.").arg(key));
        return std::nullopt;
      }
    try {  // core's own parse, as --over KEY=…
      t.over.push_back(parseSweepAxis((key + QLatin1Char('=') + values).toStdString(), "--over"));
    } catch (const ScenarioError& error) {
      setError(tr("Variants of %1: '%2' is not a list V1,V2,… or START:STOP:STEP (%3).")
                   .arg(key, values, utf8(error.detail())));
      return std::nullopt;
    }
  }
  try {
    checkTune(base, t);
  } catch (const ScenarioError& error) {
    setError(tr("Cannot run: %1").arg(utf8(error.what())));
    return std::nullopt;
  }
  setError({});
  return t;
}

void TuneDialog::validate() {
  if (validating_) return;
  checkedSettings();
}

void TuneDialog::closeEvent(QCloseEvent* event) {
  stop();
  QDialog::closeEvent(event);
}

void TuneDialog::done(int r) {
  stop();
  QDialog::done(r);
}

bool TuneDialog::eventFilter(QObject* watched, QEvent* event) {
  if (watched == parent() && event->type() == QEvent::Close) stop();
  if (watched == figure_ && event->type() == QEvent::Resize) drawFigure();  // refitted to its new width
  return QDialog::eventFilter(watched, event);
}

TuneDialog* showTuneDialog(QWidget* window, std::function<Scenario()> source, MapView* map,
                           TuneDialog::ApplyHandler apply) {
  auto* dialog = window->findChild<TuneDialog*>(QString(), Qt::FindDirectChildrenOnly);
  if (!dialog) dialog = new TuneDialog(std::move(source), map, std::move(apply), window);
  dialog->refreshKeys();
  dialog->show();
  dialog->raise();
  dialog->activateWindow();
  return dialog;
}

}  // namespace fpi::ui
