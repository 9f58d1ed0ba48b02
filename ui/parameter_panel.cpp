#include "ui/parameter_panel.h"

#include <charconv>
#include <limits>

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpressionValidator>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "core/presets.h"
#include "ui/parameter_widgets.h"

namespace fpi::ui {

namespace {

constexpr double kHuge = 1e12;  // spin box limit for keys that only need to be finite

QString tip(const QString& title, const QString& unit, const QString& body) {
  QString t = QStringLiteral("<b>%1</b>").arg(title);
  if (!unit.isEmpty()) t += QStringLiteral(" &nbsp;[%1]").arg(unit);
  return withMathFont(t + QStringLiteral("<br>") + body);
}

QString formatSeed(std::uint64_t seed) { return QString::number(static_cast<qulonglong>(seed)); }

}  // namespace

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->setSpacing(4);

  // Preset selector (SPEC.md §8).
  auto* presetRow = new QFormLayout;
  presetRow->setContentsMargins(6, 6, 6, 0);
  presetCombo_ = new QComboBox(this);
  presetCombo_->setObjectName(QStringLiteral("presetCombo"));
  presetCombo_->addItem(tr("Custom"), QString());
  for (const Preset& p : presets()) {
    presetCombo_->addItem(QString::fromStdString(p.name), QString::fromStdString(p.name));
    presetCombo_->setItemData(presetCombo_->count() - 1,
                              withMathFont(tr("Seed paper figures %1: %2")
                                               .arg(QString::fromStdString(p.figures),
                                                    QString::fromStdString(p.description).toHtmlEscaped())),
                              Qt::ToolTipRole);
  }
  presetCombo_->setToolTip(tip(tr("Preset"), {},
                               tr("The simulations of the seed paper (SPEC.md §8). Choosing one replaces every "
                                  "parameter and restarts the run; editing any parameter afterwards shows "
                                  "\"Custom\".")));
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

  auto* scroll = new QScrollArea(this);
  scroll->setObjectName(QStringLiteral("parameterScroll"));
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* content = new QWidget(scroll);
  auto* groups = new QVBoxLayout(content);
  groups->setContentsMargins(4, 0, 4, 4);
  scroll->setWidget(content);
  outer->addWidget(scroll, 1);

  QFormLayout* form = nullptr;
  auto group = [&](const QString& title, const QString& toolTip) {
    auto* box = new QGroupBox(title, content);
    box->setToolTip(toolTip);
    form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    form->setContentsMargins(6, 4, 6, 4);
    form->setVerticalSpacing(3);
    groups->addWidget(box);
  };
  std::vector<QLabel*> labels;
  auto addLabel = [&](const QString& text, QWidget* field, const QString& toolTip) {
    auto* label = new QLabel(text, content);
    labels.push_back(label);
    label->setToolTip(toolTip);
    label->setBuddy(field);
    form->addRow(label, field);
  };

  // A slider with its spin box.
  auto linked = [&](const QString& key, const QString& label, const QString& toolTip, LinkedSlider::Scale scale,
                    double sliderMin, double sliderMax, double spinMin, double spinMax,
                    std::function<double(const Scenario&)> get, std::function<void(Scenario&, double)> set) {
    auto* editor = new LinkedSlider(scale, sliderMin, sliderMax, spinMin, spinMax, content);
    editor->setObjectNames(key);
    editor->setToolTips(toolTip);
    connect(editor, &LinkedSlider::valueChanged, this, &ParameterPanel::edited);
    addLabel(label, editor, toolTip);
    numbers_.push_back({std::move(get), std::move(set), editor, nullptr});
  };
  // A spin box alone.
  auto spin = [&](const QString& key, const QString& label, const QString& toolTip, double min, double max,
                  double step, std::function<double(const Scenario&)> get,
                  std::function<void(Scenario&, double)> set, bool integer = false) {
    auto* box = new SciSpinBox(content);
    box->setObjectName(key);
    box->setRange(min, max);
    box->setSingleStep(step);
    box->setIntegerOnly(integer);
    box->setToolTip(toolTip);
    connect(box, &QDoubleSpinBox::valueChanged, this, &ParameterPanel::edited);
    addLabel(label, box, toolTip);
    numbers_.push_back({std::move(get), std::move(set), nullptr, box});
  };
  auto choice = [&](const QString& key, const QString& label, const QString& toolTip,
                    const std::vector<std::pair<QString, QString>>& items,
                    std::function<QString(const Scenario&)> get, std::function<void(Scenario&, const QString&)> set) {
    auto* combo = new QComboBox(content);
    combo->setObjectName(key);
    for (const auto& [text, data] : items) combo->addItem(text, data);
    combo->setToolTip(toolTip);
    connect(combo, &QComboBox::activated, this, &ParameterPanel::edited);
    addLabel(label, combo, toolTip);
    choices_.push_back({std::move(get), std::move(set), combo});
  };

  using Scale = LinkedSlider::Scale;

  // ---- Controller --------------------------------------------------------------------
  group(tr("Controller"), tr("The fixed point iteration-based adaptive controller (SPEC.md §2, §3)"));
  linked("buffer_length", tr("Buffer length L"),
         tip(tr("L — buffer length"), tr("samples, integer ≥ 3"),
             tr("How many of the latest measured positions the quadratic least-squares filter fits and the "
                "abstract rotation works on. A longer buffer smooths noise better but lags behind the motion: "
                "the paper finds L = 5 good and L = 25 too long. L = 3 means no smoothing.")),
         Scale::Integer, 3, 50, 3, kMaxBufferLength,
         [](const Scenario& s) { return double(s.bufferLength); },
         [](Scenario& s, double v) { s.bufferLength = static_cast<int>(v); });
  spin("controller.Lambda_per_s", tr("Λ"),
       tip(tr("Λ — kinematic feedback gain"), tr("1/s, > 0"),
           tr("Pole of the kinematic block: the tracking error is prescribed to decay like (d/dt + Λ)³∫e = 0 "
              "(PID) or (d/dt + Λ)²e = 0 (PD). Larger Λ corrects errors faster but asks for larger "
              "accelerations and forces.")),
       1e-6, 1e6, 0.5, [](const Scenario& s) { return s.controller.Lambda_per_s; },
       [](Scenario& s, double v) { s.controller.Lambda_per_s = v; });
  linked("controller.R", tr("R"),
         tip(tr("R — radius of the buffer dimension"), tr("same unit as q, > 0"),
             tr("The buffers are lifted onto a sphere of radius R in one more dimension, where the abstract "
                "rotation works. Larger R makes each rotation smaller and the adaptation gentler; R must exceed "
                "the norm of every buffer, or the run stops with \"buffer norm ≥ R\".")),
         Scale::Logarithmic, 1, 1e6, 1e-6, 1e15, [](const Scenario& s) { return s.controller.R; },
         [](Scenario& s, double v) { s.controller.R = v; });
  linked("controller.lambda_a", tr("λₐ"),
         tip(tr("λₐ — rotation fraction"), tr("dimensionless, 0 … 1"),
             tr("Fraction of the angle between the observed and the desired buffer that each cycle's rotation "
                "applies. 0 switches the adaptation off; 1 rotates fully. Smaller values converge more slowly "
                "but more calmly; the paper uses 0.9.")),
         Scale::Linear, 0, 1, 0, 1, [](const Scenario& s) { return s.controller.lambda_a; },
         [](Scenario& s, double v) { s.controller.lambda_a = v; });
  choice("controller.kinematic", tr("Kinematic block"),
         tip(tr("Kinematic block"), {},
             tr("PID: q̈ᴰᵉˢ = q̈ᴺ + 3Λė + 3Λ²e + Λ³∫e (with the error integral, removes steady errors). "
                "PD: q̈ᴰᵉˢ = q̈ᴺ + 2Λė + Λ²e.")),
         {{tr("PID"), QStringLiteral("PID")}, {tr("PD"), QStringLiteral("PD")}},
         [](const Scenario& s) { return QString::fromUtf8(toString(s.controller.kinematic)); },
         [](Scenario& s, const QString& v) { s.controller.kinematic = v == QLatin1String("PD") ? Kinematic::PD : Kinematic::PID; });

  // ---- Timing & noise ----------------------------------------------------------------
  group(tr("Timing && noise"), tr("Control cycle, run length and measurement noise (SPEC.md §2, §4)"));
  linked("cycle_time_s", tr("Cycle time δt"),
         tip(tr("δt — control cycle time"), tr("s, > 0 and ≤ T"),
             tr("The controller measures and sets u once per cycle. The accelerations are estimated by "
                "dividing by δt², so a finer δt amplifies measurement noise into the control force; the paper "
                "finds δt = 10 ms far calmer than 1 ms with noise.")),
         Scale::Logarithmic, 1e-4, 1e-1, 1e-9, 1e6, [](const Scenario& s) { return s.cycleTime_s; },
         [](Scenario& s, double v) { s.cycleTime_s = v; });
  spin("duration_s", tr("Duration T"),
       tip(tr("T — duration of the run"), tr("s, > 0"),
           tr("Simulated time; the run has N = round(T/δt) control cycles and the time axes span it.")),
       1e-6, 1e9, 1, [](const Scenario& s) { return s.duration_s; }, [](Scenario& s, double v) { s.duration_s = v; });
  linked("noise_amplitude", tr("Noise amplitude"),
         tip(tr("A_noise — measurement noise amplitude"), tr("same unit as q, ≥ 0"),
             tr("The controller sees q̃ = q + A_noise·2(0.5 − r), r uniform in [0, 1): uniform noise in "
                "±A_noise. The paper uses 0.02. More noise makes the estimated accelerations and the control "
                "force fluctuate.")),
         Scale::Linear, 0, 0.1, 0, 1e6, [](const Scenario& s) { return s.noiseAmplitude; },
         [](Scenario& s, double v) { s.noiseAmplitude = v; });
  {
    seedEdit_ = new QLineEdit(content);
    seedEdit_->setObjectName(QStringLiteral("seed"));
    seedEdit_->setValidator(new QRegularExpressionValidator(QRegularExpression(QStringLiteral("\\d{0,20}")), seedEdit_));
    seedEdit_->setAlignment(Qt::AlignRight);
    const QString t = tip(tr("Seed of the noise generator"), tr("integer ≥ 0"),
                          tr("SplitMix64 seed (SPEC.md §4): the same seed gives the same noise on every machine, and "
                             "both twins of a comparison get the same sequence. Change it to see another noise "
                             "realisation."));
    seedEdit_->setToolTip(t);
    connect(seedEdit_, &QLineEdit::editingFinished, this, [this] {
      if (seedEdit_->isModified()) {
        seedEdit_->setModified(false);
        emit edited();
      }
    });
    addLabel(tr("Seed"), seedEdit_, t);
  }
  spin("metrics_from_s", tr("Metrics from"),
       tip(tr("Start of the metrics window"), tr("s, ≥ 0"),
           tr("The metrics (rms error, IAE, control effort, …) count only the cycles with t ≥ this time, "
              "e.g. to leave out the initial transient.")),
       0, 1e9, 0.5, [](const Scenario& s) { return s.metricsFrom_s; }, [](Scenario& s, double v) { s.metricsFrom_s = v; });

  // ---- Plant and model (seed Table 1) ------------------------------------------------
  struct Physical {
    const char* name;
    QString label, modelLabel, title, unit, body;
    double min, max, step;
    double PlantParams::*plant;
    double ModelParams::*model;
  };
  const std::vector<Physical> physical = {
      {"k", tr("Stiffness k"), tr("Stiffness k"), tr("k — \"spring stiffness\""), tr("N/m"),
       tr("Restoring force −k·q(t−τ). Larger k makes the free oscillation faster."), -kHuge, kHuge, 10,
       &PlantParams::k, &ModelParams::k},
      {"m", tr("Inertia m"), tr("Inertia m"), tr("m — \"inertia\""), tr("kg, > 0"),
       tr("Divides the sum of the forces: q̈ = (…)/m. A larger m responds more slowly to u."), 0, kHuge, 0.1,
       &PlantParams::m, &ModelParams::m},
      {"tau_s", tr("Delay τ"), tr("Delay τ"), tr("τ — time delay"), tr("s, ≥ 0"),
       tr("The forces act on the state of τ seconds ago. A longer delay makes the system harder to control."), 0,
       1e6, 1e-3, &PlantParams::tau_s, &ModelParams::tau_s},
      {"a", tr("Separator a"), tr("Separator a"), tr("a — separator"), tr("m"),
       tr("Where the van der Pol term changes sign: it pumps energy in for |q| < a and damps for |q| > a."),
       -kHuge, kHuge, 0.1, &PlantParams::a, &ModelParams::a},
      {"b1", tr("Excitation b₁"), tr("Excitation b₁"), tr("b₁ — excitation / damping strength"), tr("N·s/m"),
       tr("Strength of the van der Pol term b₁(a² − q²)q̇; larger b₁ means a stronger self-excited oscillation."),
       -kHuge, kHuge, 0.1, &PlantParams::b1, &ModelParams::b1},
      {"b2", tr("Damping b₂"), tr("Damping b₂"), tr("b₂ — viscous damping"), tr("N·s/m"),
       tr("Ordinary viscous damping −b₂·q̇."), -kHuge, kHuge, 0.1, &PlantParams::b2, &ModelParams::b2},
  };

  group(tr("Plant (exact)"), tr("The van der Pol oscillator with delay that is really controlled (SPEC.md §1)"));
  for (const Physical& p : physical) {
    const auto member = p.plant;
    spin(QStringLiteral("plant.") + QLatin1String(p.name), p.label,
         tip(p.title + tr(" of the exact plant"), p.unit,
             p.body + tr(" The controller does not know this value; it uses the model's.")),
         p.min, p.max, p.step, [member](const Scenario& s) { return s.plant.*member; },
         [member](Scenario& s, double v) { s.plant.*member = v; });
  }
  spin("plant.q0", tr("Initial position"),
       tip(tr("q(0) — initial position"), tr("m"), tr("The plant's position at t = 0 (and its history before).")),
       -kHuge, kHuge, 0.1, [](const Scenario& s) { return s.plant.q0; }, [](Scenario& s, double v) { s.plant.q0 = v; });
  spin("plant.qdot0", tr("Initial velocity"),
       tip(tr("q̇(0) — initial velocity"), tr("m/s"), tr("The plant's velocity at t = 0 (and its history before).")),
       -kHuge, kHuge, 0.1, [](const Scenario& s) { return s.plant.qdot0; },
       [](Scenario& s, double v) { s.plant.qdot0 = v; });
  choice("plant.integrator", tr("Integrator"),
         tip(tr("Integration of the plant"), {},
             tr("Semi-implicit Euler (default) updates q̇ first and q with the new q̇; explicit Euler uses the old "
                "q̇. Both hold u constant over a cycle.")),
         {{tr("semi-implicit Euler"), QStringLiteral("semi-implicit-euler")},
          {tr("explicit Euler"), QStringLiteral("explicit-euler")}},
         [](const Scenario& s) { return QString::fromUtf8(toString(s.plant.integrator)); },
         [](Scenario& s, const QString& v) {
           s.plant.integrator = v == QLatin1String("explicit-euler") ? Integrator::ExplicitEuler : Integrator::SemiImplicitEuler;
         });
  spin("plant.substeps", tr("Substeps"),
       tip(tr("Integration substeps per cycle"), tr("integer ≥ 1"),
           tr("The plant is integrated with steps h = δt/substeps; more substeps integrate the plant more "
              "accurately (and resolve its delay on a finer grid) at a higher cost.")),
       1, kMaxSubsteps, 1, [](const Scenario& s) { return double(s.plant.substeps); },
       [](Scenario& s, double v) { s.plant.substeps = static_cast<int>(v); }, true);

  group(tr("Model (approximate)"),
        tr("The imprecise model the controller computes its force from (hatted symbols, seed Table 1)"));
  for (const Physical& p : physical) {
    const auto member = p.model;
    spin(QStringLiteral("model.") + QLatin1String(p.name), p.modelLabel,
         tip(p.title + tr(" of the approximate model (hatted)"), p.unit,
             tr("The value the controller believes in: u = m̂·q̈ᴰᵉᶠ + k̂·q̄ − b̂₁(â² − q̄²)q̄̇ + b̂₂·q̄̇ with the "
                "filtered state delayed by τ̂. The further it is from the plant's, the more the adaptive "
                "deformation has to do.")),
         p.min, p.max, p.step, [member](const Scenario& s) { return s.model.*member; },
         [member](Scenario& s, double v) { s.model.*member = v; });
  }

  group(tr("Nominal trajectory"), tr("The motion to track: qᴺ(t) = c + A·sin(ωt)"));
  {
    auto* kind = new QLabel(tr("sine: qᴺ(t) = c + A·sin(ωt)"), content);
    kind->setObjectName(QStringLiteral("nominal.kind"));
    addLabel(tr("Kind"), kind, tr("The nominal trajectory is a sine (the only kind of SPEC.md §2)."));
  }
  spin("nominal.amplitude", tr("Amplitude A"),
       tip(tr("A — amplitude of the nominal sine"), tr("m"), tr("Larger amplitudes ask for larger accelerations.")),
       -kHuge, kHuge, 0.1, [](const Scenario& s) { return s.nominal.amplitude; },
       [](Scenario& s, double v) { s.nominal.amplitude = v; });
  spin("nominal.omega_rad_per_s", tr("Frequency ω"),
       tip(tr("ω — angular frequency of the nominal sine"), tr("rad/s"),
           tr("Faster motions ask for accelerations growing like ω² and make the buffer's lag more visible.")),
       -kHuge, kHuge, 0.5, [](const Scenario& s) { return s.nominal.omega_rad_per_s; },
       [](Scenario& s, double v) { s.nominal.omega_rad_per_s = v; });
  spin("nominal.offset", tr("Offset c"),
       tip(tr("c — offset of the nominal sine"), tr("m"), tr("Shifts the whole nominal trajectory.")), -kHuge, kHuge,
       0.1, [](const Scenario& s) { return s.nominal.offset; }, [](Scenario& s, double v) { s.nominal.offset = v; });

  groups->addStretch(1);
  // One label column width in every group, so the editors line up.
  int labelWidth = 0;
  for (QLabel* l : labels) labelWidth = std::max(labelWidth, l->sizeHint().width());
  for (QLabel* l : labels) l->setMinimumWidth(labelWidth);

  connect(presetCombo_, &QComboBox::activated, this, [this](int index) {
    showPresetDescription();
    const QString name = presetCombo_->itemData(index).toString();
    if (!name.isEmpty()) emit presetChosen(name);
  });
  setScenario(Scenario{});
}

void ParameterPanel::setScenario(const Scenario& s) {
  base_ = s;
  for (NumberEditor& e : numbers_) {
    const double v = e.get(s);
    if (e.linked) e.linked->setValue(v);
    else {
      const QSignalBlocker block(e.spin);
      e.spin->setValue(v);
    }
  }
  for (ChoiceEditor& c : choices_) {
    const QSignalBlocker block(c.combo);
    c.combo->setCurrentIndex(std::max(0, c.combo->findData(c.get(s))));
  }
  const QSignalBlocker block(seedEdit_);
  seedEdit_->setText(formatSeed(s.seed));
  seedEdit_->setModified(false);
}

Scenario ParameterPanel::scenario() const {
  Scenario s = base_;
  for (const NumberEditor& e : numbers_) e.set(s, e.linked ? e.linked->value() : e.spin->value());
  for (const ChoiceEditor& c : choices_) c.set(s, c.combo->currentData().toString());
  const QByteArray seedText = seedEdit_->text().trimmed().toLatin1();
  std::uint64_t seed = 0;
  const auto [ptr, ec] = std::from_chars(seedText.constData(), seedText.constData() + seedText.size(), seed);
  if (seedText.isEmpty() || ec != std::errc{} || ptr != seedText.constData() + seedText.size())
    throw ScenarioError("seed must be an integer from 0 to " + std::to_string(std::numeric_limits<std::uint64_t>::max()) +
                        ", got '" + seedText.toStdString() + "'");
  s.seed = seed;
  return s;
}

void ParameterPanel::setError(const QString& message) {
  errorLabel_->setText(message);
  errorLabel_->setVisible(!message.isEmpty());
}

QString ParameterPanel::error() const { return errorLabel_->isVisible() ? errorLabel_->text() : QString(); }

void ParameterPanel::setPresetName(const QString& name) {
  const QSignalBlocker block(presetCombo_);
  presetCombo_->setCurrentIndex(std::max(0, presetCombo_->findData(name)));
  showPresetDescription();
}

QString ParameterPanel::presetName() const { return presetCombo_->currentData().toString(); }

void ParameterPanel::showPresetDescription() {
  const QString name = presetCombo_->currentData().toString();
  if (const Preset* p = name.isEmpty() ? nullptr : findPreset(name.toStdString()))
    presetDescription_->setText(withMathFont(tr("Seed figures %1 — %2")
                                                 .arg(QString::fromStdString(p->figures),
                                                      QString::fromStdString(p->description).toHtmlEscaped())));
  else
    presetDescription_->setText(tr("Parameters edited by hand or loaded from a file."));
}

}  // namespace fpi::ui
