#include "ui/parameter_panel.h"

#include <charconv>
#include <cmath>
#include <limits>

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpressionValidator>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSlider>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include "core/deformation_kinds.h"
#include "core/list_keys.h"
#include "core/nominal_kinds.h"
#include "core/presets.h"
#include "ui/events_editor.h"
#include "ui/field_table.h"
#include "ui/language.h"
#include "ui/parameter_widgets.h"
#include "ui/run_text.h"

namespace fpi::ui {

namespace {

QString utf8(const std::string& s) { return QString::fromStdString(s); }

// The spin box takes every value the key's rule allows (no clamping of a loaded value).
std::pair<double, double> rangeOf(const KeyRow& row) {
  constexpr double kMax = std::numeric_limits<double>::max();
  if (row.type == ValueType::Integer) return {static_cast<double>(row.minimum), static_cast<double>(row.maximum)};
  switch (row.rule) {
    case Rule::Finite:
    case Rule::NonZero: return {-kMax, kMax};
    case Rule::Positive: return {std::numeric_limits<double>::min(), kMax};
    case Rule::NonNegative: return {0.0, kMax};
    case Rule::UnitInterval: return {0.0, 1.0};
    case Rule::SignedUnitNonZero: return {-1.0, 1.0};
  }
  return {-kMax, kMax};
}

// A spin box step of about a tenth of the default's size (1 for integers).
double stepOf(const KeyRow& row, const Scenario& s) {
  if (row.type == ValueType::Integer) return 1.0;
  const double v = row.defaultValue ? std::abs(numberOf(row.defaultValue(s))) : 1.0;
  if (!(v > 0.0) || !std::isfinite(v)) return 0.1;
  return std::pow(10.0, std::floor(std::log10(v)) - 1.0) * (v < 10 ? 1.0 : 10.0);
}

// A choice box that asks for its longest choice whole, at every font size: where the panel
// is too narrow for it beside its label (presentation mode), the row puts the label above
// it. QComboBox forgets its size hint when its font changes but keeps its minimum one, so a
// box made before presentation mode scaled the fonts was squeezed to its small-font width
// and cut its choice ("abstract-rotati", 202 px of text in 168).
class ChoiceBox : public QComboBox {
 public:
  explicit ChoiceBox(QWidget* parent) : QComboBox(parent) { setSizeAdjustPolicy(QComboBox::AdjustToContents); }
  QSize minimumSizeHint() const override { return sizeHint(); }
};

QString groupTitle(KeyGroup g) {
  switch (g) {
    case KeyGroup::Controller: return ParameterPanel::tr("Controller");
    case KeyGroup::Deformation: return {};  // a box per deformation, titled by it
    case KeyGroup::Timing: return ParameterPanel::tr("Timing && noise");
    case KeyGroup::Plant: return ParameterPanel::tr("Plant (exact)");
    case KeyGroup::Model: return ParameterPanel::tr("Model (approximate)");
    case KeyGroup::Nominal: return ParameterPanel::tr("Nominal trajectory");
    case KeyGroup::Disturbance: return ParameterPanel::tr("Disturbance forces");
    case KeyGroup::Events: return ParameterPanel::tr("Events");
  }
  return {};
}

QString groupToolTip(KeyGroup g) {
  switch (g) {
    case KeyGroup::Controller: return ParameterPanel::tr("The fixed point iteration-based adaptive controller (docs/method.md §2, §3, §9.2)");
    case KeyGroup::Deformation: return {};
    case KeyGroup::Timing: return ParameterPanel::tr("Control cycle, run length and measurement noise (docs/method.md §2, §4)");
    case KeyGroup::Plant: return ParameterPanel::tr("The system that is really controlled (docs/method.md §1, §9.1)");
    case KeyGroup::Model: return ParameterPanel::tr("The imprecise model the controller computes its force from (hatted symbols)");
    case KeyGroup::Nominal: return ParameterPanel::tr("The motion to track (docs/method.md §2, §9.4)");
    case KeyGroup::Disturbance: return ParameterPanel::tr("Forces on the plant that the model does not know (docs/method.md §9.3)");
    case KeyGroup::Events: return ParameterPanel::tr("Changes of parameters during the run (docs/method.md §9.3)");
  }
  return {};
}

constexpr KeyGroup kGroups[] = {KeyGroup::Controller, KeyGroup::Deformation, KeyGroup::Timing,      KeyGroup::Plant,
                                KeyGroup::Model,      KeyGroup::Nominal,     KeyGroup::Disturbance, KeyGroup::Events};

// The panel's boxes: one per group, and one per deformation that has parameters (its rows
// are shown while it is chosen, or while the window compares every deformation).
struct Box {
  QString title, toolTip;
  std::vector<const KeyRow*> rows;
};

std::vector<Box> boxesOf(const std::vector<const KeyRow*>& shown) {
  std::vector<Box> boxes;
  for (KeyGroup g : kGroups) {
    if (g == KeyGroup::Deformation) {
      for (int k = 0; k < deformationCount(); ++k) {
        const DeformationInfo& d = deformationInfo(static_cast<DeformationKind>(k));
        Box box{d.groupTitle ? coreText(d.groupTitle) : coreText(d.label),
                d.groupHelp ? coreText(d.groupHelp) : QString(), {}};
        for (const KeyRow* row : shown)
          if (row->group == g && row->deformationKind == d.name) box.rows.push_back(row);
        if (!box.rows.empty()) boxes.push_back(std::move(box));
      }
      continue;
    }
    Box box{groupTitle(g), groupToolTip(g), {}};
    for (const KeyRow* row : shown)
      if (row->group == g) box.rows.push_back(row);
    if (!box.rows.empty()) boxes.push_back(std::move(box));
  }
  return boxes;
}

}  // namespace

QString ParameterPanel::labelOf(const KeyRow& row) {
  QString label = coreText(row.label);
  if (!row.unit.empty()) label += QStringLiteral(" [%1]").arg(coreText(row.unit));
  return label;
}

QString ParameterPanel::toolTipOf(const KeyRow& row) {
  QString what;
  switch (row.type) {
    case ValueType::Number: what = coreText(ruleText(row.rule)); break;
    case ValueType::Integer: what = tr("an integer >= %1").arg(row.minimum); break;
    default: break;
  }
  QString head = QStringLiteral("<b>%1</b>").arg(coreText(row.label).toHtmlEscaped());
  if (!row.symbol.empty() && row.label.find(row.symbol) == std::string::npos)
    head += QStringLiteral(" (%1)").arg(utf8(row.symbol).toHtmlEscaped());
  QStringList facts;
  if (!row.unit.empty()) facts << coreText(row.unit).toHtmlEscaped();
  if (!what.isEmpty()) facts << what.toHtmlEscaped();
  if (!facts.isEmpty()) head += QStringLiteral(" &nbsp;[%1]").arg(facts.join(QStringLiteral(", ")));
  QString body = coreText(row.help).toHtmlEscaped();
  if (row.eventable) body += tr(" An event may change it during a run.");
  return withMathFont(QStringLiteral("%1<br>%2<br><span style=\"color:gray\">%3</span>")
                          .arg(head, body, utf8(row.key).toHtmlEscaped()));
}

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->setSpacing(4);

  // Preset selector: the seed paper's simulations (docs/method.md §8), then those beyond it (§9.5).
  // Its box asks for its longest name whole, and where the panel is too narrow for it beside
  // its label (presentation mode) the label goes above it.
  auto* presetRow = new QFormLayout;
  presetRow->setContentsMargins(6, 6, 6, 0);
  presetRow->setRowWrapPolicy(QFormLayout::WrapLongRows);
  presetCombo_ = new ChoiceBox(this);
  presetCombo_->setObjectName(QStringLiteral("presetCombo"));
  presetCombo_->addItem(tr("Custom"), QString());
  bool beyondHeader = false;
  auto addHeader = [this](const QString& text) {
    presetCombo_->addItem(text, QString());
    auto* model = qobject_cast<QStandardItemModel*>(presetCombo_->model());
    if (model) model->item(presetCombo_->count() - 1)->setEnabled(false);
  };
  addHeader(tr("— the seed paper —"));
  for (const Preset& p : presets()) {
    const bool paper = !p.figures.empty();
    if (!paper && !beyondHeader) {
      addHeader(tr("— beyond the paper —"));
      beyondHeader = true;
    }
    presetCombo_->addItem(QString::fromStdString(p.name), QString::fromStdString(p.name));
    const QString description = coreText(p.description).toHtmlEscaped();
    presetCombo_->setItemData(presetCombo_->count() - 1,
                              withMathFont(paper ? tr("Seed paper figures %1: %2").arg(QString::fromStdString(p.figures), description)
                                                 : description),
                              Qt::ToolTipRole);
  }
  presetCombo_->setToolTip(withMathFont(tr("<b>Preset</b><br>The simulations of the seed paper (docs/method.md §8) and twelve "
                                           "beyond it (§9.5). Choosing one replaces every parameter and restarts the "
                                           "run; editing any parameter afterwards shows \"Custom\".")));
  presetRow->addRow(tr("Preset"), presetCombo_);
  outer->addLayout(presetRow);
  presetDescription_ = new QLabel(this);
  presetDescription_->setObjectName(QStringLiteral("presetDescription"));
  presetDescription_->setWordWrap(true);
  presetDescription_->setTextFormat(Qt::RichText);
  presetDescription_->setContentsMargins(8, 0, 6, 0);
  presetDescription_->setStyleSheet(QStringLiteral("color: palette(mid);"));
  outer->addWidget(presetDescription_);

  errorLabel_ = new QLabel(this);
  errorLabel_->setObjectName(QStringLiteral("validationError"));
  errorLabel_->setWordWrap(true);
  errorLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  errorLabel_->setStyleSheet(QStringLiteral(
      "QLabel { color: #8b0000; background: #fde8e8; border: 1px solid #d9534f; border-radius: 3px; padding: 4px; }"));
  errorLabel_->setVisible(false);
  outer->addWidget(errorLabel_);

  scroll_ = new QScrollArea(this);
  scroll_->setObjectName(QStringLiteral("parameterScroll"));
  scroll_->setWidgetResizable(true);
  scroll_->setFrameShape(QFrame::NoFrame);
  // A panel narrowed below its editors' width scrolls sideways rather than cutting them.
  scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  outer->addWidget(scroll_, 1);

  connect(presetCombo_, &QComboBox::activated, this, [this](int index) {
    showPresetDescription();
    const QString name = presetCombo_->itemData(index).toString();
    if (!name.isEmpty()) emit presetChosen(name);
  });
  setScenario(Scenario{});
}

std::vector<const KeyRow*> ParameterPanel::shownRows(const Scenario& s) const {
  std::vector<const KeyRow*> rows;
  const std::string_view chosen = deformationInfo(s.controller.deformation).name;
  for (const KeyRow* row : keysOf(s)) {
    if (row->group == KeyGroup::Deformation && !showAllControllers_ && row->deformationKind != chosen) continue;
    rows.push_back(row);
  }
  return rows;
}

QLabel* ParameterPanel::addEditor(const KeyRow& row, QWidget* parent, QFormLayout* form) {
  KeyEditor e;
  e.row = &row;
  const QString key = utf8(row.key);
  const QString tip = toolTipOf(row);
  QWidget* field = nullptr;
  if (row.type == ValueType::Choice) {
    e.combo = new ChoiceBox(parent);
    e.combo->setObjectName(key);
    for (const auto& c : row.choices) e.combo->addItem(coreText(c), utf8(c));
    e.combo->setToolTip(tip);
    const KeyRow* r = &row;
    connect(e.combo, &QComboBox::activated, this, [this, r, combo = e.combo] {
      if (r->isKind) onKindChosen(*r, combo->currentData().toString());
      else emit edited();
    });
    field = e.combo;
  } else if (row.type == ValueType::Integer && row.maximum > (std::uint64_t{1} << 53)) {
    e.line = new QLineEdit(parent);
    e.line->setObjectName(key);
    e.line->setValidator(new QRegularExpressionValidator(QRegularExpression(QStringLiteral("\\d{0,20}")), e.line));
    e.line->setAlignment(Qt::AlignRight);
    e.line->setToolTip(tip);
    connect(e.line, &QLineEdit::editingFinished, this, [this, line = e.line] {
      if (line->isModified()) {
        line->setModified(false);
        emit edited();
      }
    });
    field = e.line;
  } else {
    const auto [lo, hi] = rangeOf(row);
    if (row.editor == Editor::Spin || row.editor == Editor::Hidden) {
      e.spin = new SciSpinBox(parent);
      e.spin->setObjectName(key);
      e.spin->setRange(lo, hi);
      e.spin->setSingleStep(stepOf(row, base_));
      e.spin->setIntegerOnly(row.type == ValueType::Integer);
      e.spin->setToolTip(tip);
      connect(e.spin, &QDoubleSpinBox::valueChanged, this, &ParameterPanel::edited);
      field = e.spin;
    } else {
      const auto scale = row.editor == Editor::LogSlider    ? LinkedSlider::Scale::Logarithmic
                         : row.editor == Editor::IntegerSlider ? LinkedSlider::Scale::Integer
                                                               : LinkedSlider::Scale::Linear;
      e.linked = new LinkedSlider(scale, row.sliderMin, row.sliderMax, lo, hi, parent);
      e.linked->setObjectNames(key);
      e.linked->setToolTips(tip);
      connect(e.linked, &LinkedSlider::valueChanged, this, &ParameterPanel::edited);
      connect(e.linked->slider(), &QSlider::sliderPressed, this, &ParameterPanel::dragStarted);
      field = e.linked;
    }
  }
  auto* label = new QLabel(withMathFont(labelOf(row).toHtmlEscaped()), parent);
  label->setToolTip(tip);
  label->setBuddy(field);
  form->addRow(label, field);
  editors_.push_back(e);
  return label;
}

void ParameterPanel::rebuild() {
  const int scrolled = scroll_->verticalScrollBar()->value();
  editors_.clear();
  disturbance_ = terms_ = nullptr;
  events_ = nullptr;
  auto* content = new QWidget;
  auto* groups = new QVBoxLayout(content);
  groups->setContentsMargins(4, 0, 4, 4);
  std::vector<QLabel*> labels;
  for (const Box& b : boxesOf(shown_)) {
    const std::vector<const KeyRow*>& rows = b.rows;
    auto* box = new QGroupBox(b.title, content);
    box->setObjectName(QStringLiteral("group/") + QString(b.title).remove(QLatin1Char('&')));
    box->setToolTip(b.toolTip);
    auto* form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);  // a narrowed panel puts labels above their editors
    form->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    form->setContentsMargins(6, 4, 6, 4);
    form->setVerticalSpacing(3);
    for (const KeyRow* row : rows) {
      if (row->type == ValueType::List) {
        if (row->list == &kDisturbanceList) {
          disturbance_ = new FieldTable(disturbanceFields(),
                                        {DisturbanceKind::Step, DisturbanceKind::Pulse, DisturbanceKind::Sine},
                                        static_cast<int>(kMaxListEntries), box);
          disturbance_->setObjectName(QStringLiteral("disturbance"));
          disturbance_->setToolTip(toolTipOf(*row));
          connect(disturbance_, &FieldTable::edited, this, &ParameterPanel::edited);
          form->addRow(disturbance_);
        } else if (row->list == &kEventsList) {
          events_ = new EventsEditor(box);
          events_->setObjectName(QStringLiteral("events"));
          connect(events_, &EventsEditor::edited, this, &ParameterPanel::edited);
          form->addRow(events_);
        } else if (row->list == &kNominalTermsList) {
          terms_ = new FieldTable(multisineFields(), {}, static_cast<int>(kMaxMultisineTerms), box);
          terms_->setObjectName(QStringLiteral("nominal.terms"));
          terms_->setToolTip(toolTipOf(*row));
          connect(terms_, &FieldTable::edited, this, &ParameterPanel::edited);
          form->addRow(new QLabel(withMathFont(labelOf(*row)), box));
          form->addRow(terms_);
        }
        continue;
      }
      if (row->editor == Editor::Hidden) continue;
      labels.push_back(addEditor(*row, box, form));
    }
    groups->addWidget(box);
  }
  groups->addStretch(1);
  // One label column width in every group, so the editors line up.
  int labelWidth = 0;
  for (QLabel* l : labels) labelWidth = std::max(labelWidth, l->sizeHint().width());
  for (QLabel* l : labels) l->setMinimumWidth(labelWidth);
  // The previous content goes once control is back in the event loop, not here: a rebuild
  // may come from inside a signal of one of its editors (a kind chosen in its combo box
  // with the keyboard), which goes on using the editor after its slots return.
  // Its editors are cut off from the panel first: hidden, a spin box with a value typed into
  // it would report that value as an edit of the new editors.
  if (QWidget* previous = scroll_->widget()) {
    disconnectDescendants(previous, this);
    scroll_->takeWidget();
    previous->hide();
    previous->deleteLater();
  }
  scroll_->setWidget(content);
  scroll_->verticalScrollBar()->setValue(scrolled);
}

void ParameterPanel::setValues(const Scenario& s) {
  for (KeyEditor& e : editors_) {
    if (!e.row->get) continue;
    const KeyValue v = e.row->get(s);
    if (e.combo) {
      const QSignalBlocker block(e.combo);
      e.combo->setCurrentIndex(std::max(0, e.combo->findData(utf8(describe(v, false)))));
    } else if (e.line) {
      const QSignalBlocker block(e.line);
      e.line->setText(utf8(describe(v, false)));
      e.line->setModified(false);
    } else if (e.linked) {
      e.linked->setValue(numberOf(v));
    } else if (e.spin) {
      const QSignalBlocker block(e.spin);
      e.spin->setValue(numberOf(v));
    }
  }
  if (disturbance_) disturbance_->setEntries(entriesOf(s.disturbance));
  if (terms_) terms_->setEntries(entriesOf(s.nominal.terms));
  if (events_) events_->setScenario(s);
}

void ParameterPanel::setScenario(const Scenario& s) {
  base_ = s;
  const auto rows = shownRows(s);
  if (rows != shown_ || editors_.empty()) {
    shown_ = rows;
    rebuild();
  }
  setValues(s);
}

void ParameterPanel::setShowAllControllers(bool on) {
  if (on == showAllControllers_) return;
  Scenario s = base_;
  try {
    s = scenario();
  } catch (const ScenarioError&) {
  }
  showAllControllers_ = on;
  setScenario(s);
}

Scenario ParameterPanel::scenario() const {
  Scenario s = base_;
  for (const KeyEditor& e : editors_) {
    if (e.row->isKind) continue;  // in base_ already: applied when chosen (a kind resets its keys)
    if (e.combo) e.row->assign(s, e.combo->currentData().toString().toStdString());
    else if (e.line) {
      const QByteArray text = e.line->text().trimmed().toLatin1();
      std::uint64_t v = 0;
      const auto [ptr, ec] = std::from_chars(text.constData(), text.constData() + text.size(), v);
      if (text.isEmpty() || ec != std::errc{} || ptr != text.constData() + text.size())
        throw ScenarioError(e.row->key, ruleOf(*e.row), "'" + text.toStdString() + "'");
      e.row->assign(s, v);
    } else {
      const double v = e.linked ? e.linked->value() : e.spin->value();
      if (e.row->type == ValueType::Integer) e.row->assign(s, static_cast<std::uint64_t>(std::llround(v)));
      else e.row->assign(s, v);
    }
  }
  if (disturbance_) s.disturbance = disturbanceOf(disturbance_->entries("disturbance"));
  if (terms_) s.nominal.terms = termsOf(terms_->entries("nominal.terms"));
  if (events_) s.events = events_->events();
  return s;
}

// A kind gives its keys their defaults (core/keys.h): the panel is rebuilt with them.
void ParameterPanel::onKindChosen(const KeyRow& row, const QString& value) {
  Scenario s = base_;
  try {
    s = scenario();
  } catch (const ScenarioError&) {
  }
  row.assign(s, value.toStdString());
  if (row.key == "nominal.kind" && nominalKind(s.nominal.kind).termsHelp && s.nominal.terms.empty())
    s.nominal.terms = {MultisineTerm{1.0, 2.0, 0.0}};
  setScenario(s);
  emit edited();
}

void ParameterPanel::setError(const QString& message) {
  errorLabel_->setText(withShortWords(message));
  errorLabel_->setVisible(!message.isEmpty());
}

QString ParameterPanel::error() const { return errorLabel_->isVisible() ? errorLabel_->text() : QString(); }

void ParameterPanel::setPresetName(const QString& name) {
  const QSignalBlocker block(presetCombo_);
  presetCombo_->setCurrentIndex(name.isEmpty() ? 0 : std::max(0, presetCombo_->findData(name)));
  showPresetDescription();
}

QString ParameterPanel::presetName() const { return presetCombo_->currentData().toString(); }

void ParameterPanel::showPresetDescription() {
  const QString name = presetCombo_->currentData().toString();
  if (const Preset* p = name.isEmpty() ? nullptr : findPreset(name.toStdString())) {
    const QString description = coreText(p->description).toHtmlEscaped();
    presetDescription_->setText(withMathFont(p->figures.empty() ? tr("Beyond the paper — %1").arg(description)
                                                                : tr("Seed figures %1 — %2")
                                                                      .arg(QString::fromStdString(p->figures), description)));
  } else {
    presetDescription_->setText(tr("Parameters edited by hand or loaded from a file."));
  }
}

}  // namespace fpi::ui
