// The window's run toolbar (MainWindow, ui/main_window.h): run, pause, stop and reset, the
// speed, the controllers and the kick.
#include "ui/main_window.h"

#include <QComboBox>
#include <QEvent>
#include <QLabel>
#include <QStatusBar>
#include <QToolBar>

#include "ui/kick_control.h"
#include "ui/parameter_widgets.h"

namespace fpi::ui {

namespace {

QString utf8(const std::string& s) { return QString::fromStdString(s); }

struct SpeedChoice {
  const char* text;
  double speed;
};
constexpr SpeedChoice kSpeeds[] = {
    {QT_TRANSLATE_NOOP("fpi::ui::MainWindow", "0.1× real time"), 0.1},
    {QT_TRANSLATE_NOOP("fpi::ui::MainWindow", "0.2× real time"), 0.2},
    {QT_TRANSLATE_NOOP("fpi::ui::MainWindow", "0.5× real time"), 0.5},
    {QT_TRANSLATE_NOOP("fpi::ui::MainWindow", "1× real time"), 1.0},
    {QT_TRANSLATE_NOOP("fpi::ui::MainWindow", "2× real time"), 2.0},
    {QT_TRANSLATE_NOOP("fpi::ui::MainWindow", "5× real time"), 5.0},
    {QT_TRANSLATE_NOOP("fpi::ui::MainWindow", "10× real time"), 10.0},
    {QT_TRANSLATE_NOOP("fpi::ui::MainWindow", "As fast as possible"), 0.0},
};

// The run toolbar's buttons drop their text where the bar does not fit the window with it
// (presentation mode's fonts; Hungarian's longer words at 1280 px), so that the kick and Help
// stay in sight rather than behind the bar's » menu. Their icons and tooltips still name
// them. The width the bar needs with its text is measured again when a font, the language,
// the style or the icons' size change; a resize only compares.
class ToolBarFit final : public QObject {
 public:
  ToolBarFit(QMainWindow* window, QToolBar* bar) : QObject(bar), window_(window), bar_(bar) {
    window->installEventFilter(this);
    connect(bar, &QToolBar::iconSizeChanged, this, [this] { measureLater(); });
    measureLater();
  }

  bool eventFilter(QObject*, QEvent* event) override {
    switch (event->type()) {
      case QEvent::FontChange:
      case QEvent::LanguageChange:
      case QEvent::StyleChange: measureLater(); break;
      case QEvent::Resize:
      case QEvent::Show: apply(); break;
      default: break;
    }
    return false;
  }

 private:
  // After the window's own handling (its texts are translated in its changeEvent).
  void measureLater() {
    if (pending_) return;
    pending_ = true;
    QMetaObject::invokeMethod(this, [this] {
      pending_ = false;
      const Qt::ToolButtonStyle style = bar_->toolButtonStyle();
      bar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
      withText_ = bar_->sizeHint().width();
      bar_->setToolButtonStyle(style);
      apply();
    }, Qt::QueuedConnection);
  }
  void apply() {
    if (withText_ <= 0) return;
    const Qt::ToolButtonStyle style = withText_ > window_->width() ? Qt::ToolButtonIconOnly : Qt::ToolButtonTextBesideIcon;
    if (bar_->toolButtonStyle() != style) bar_->setToolButtonStyle(style);
  }

  QMainWindow* window_;
  QToolBar* bar_;
  int withText_ = 0;
  bool pending_ = false;
};

}  // namespace

void MainWindow::buildToolBar() {
  QToolBar* bar = addToolBar(tr("Run"));
  bar->setObjectName(QStringLiteral("runToolBar"));
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addAction(actRun_);
  bar->addAction(actPause_);
  bar->addAction(actStop_);
  bar->addAction(actReset_);
  bar->addSeparator();

  auto* speedLabel = new QLabel(tr(" Speed "), bar);
  bar->addWidget(speedLabel);
  speedCombo_ = new QComboBox(bar);
  speedCombo_->setObjectName(QStringLiteral("speedCombo"));
  for (const SpeedChoice& s : kSpeeds) speedCombo_->addItem(tr(s.text), s.speed);
  speedCombo_->setCurrentIndex(speedCombo_->count() - 1);
  const QString speedTip =
      tr("<b>Speed</b><br>Simulated time per wall-clock time. \"As fast as possible\" computes a whole run at once "
         "(a default run of 10 000 cycles takes milliseconds), so a parameter change shows its effect immediately; "
         "the real-time speeds let you watch a run unfold. Changing the speed does not restart the run.");
  speedCombo_->setToolTip(speedTip);
  speedLabel->setToolTip(speedTip);
  connect(speedCombo_, &QComboBox::activated, this,
          [this](int index) { setSpeed(speedCombo_->itemData(index).toDouble()); });
  bar->addWidget(speedCombo_);

  auto* modeLabel = new QLabel(tr("  Controller "), bar);
  bar->addWidget(modeLabel);
  modeCombo_ = new QComboBox(bar);
  modeCombo_->setObjectName(QStringLiteral("modeCombo"));
  using CC = ControllerChoice;
  modeCombo_->addItem(tr("Adaptive"), utf8(choiceNames({CC::Adaptive})));
  modeCombo_->addItem(tr("Non-adaptive"), utf8(choiceNames({CC::NonAdaptive})));
  modeCombo_->addItem(tr("Both (twins, same noise)"), utf8(choiceNames({CC::Adaptive, CC::NonAdaptive})));
  // The last entry: the non-adaptive controller and every deformation of core's list, by
  // their number (the strip above the plots names them, and so does the tooltip: a list of
  // names made the box, as wide as its longest entry, push the kick out of the bar).
  const std::vector<ControllerChoice> all = everyDeformation();
  const QString every = controllersName(all);
  //: the controller menu's entry that runs the non-adaptive controller and every deformation; %1 is how many
  modeCombo_->addItem(tr("All %1 controllers").arg(all.size()), utf8(choiceNames(all)));
  const QString modeTip =
      tr("<b>Controller</b> (controller.adaptive, controller.deformation)<br>Adaptive: the chosen deformation "
         "(controller.deformation) adapts the desired acceleration. Non-adaptive: the approximate model gets q̈ᴰᵉˢ "
         "unchanged. Both: the two run side by side with the same measurement noise and are overlaid in every plot. "
         "All controllers: %1 on the same noise and events, with their metrics divided by the non-adaptive ones.")
          .arg(every);
  modeCombo_->setToolTip(withMathFont(modeTip));
  modeLabel->setToolTip(withMathFont(modeTip));
  connect(modeCombo_, &QComboBox::activated, this,
          [this](int index) {
            setControllers(parseControllerList(modeCombo_->itemData(index).toString().toStdString()));
          });
  bar->addWidget(modeCombo_);

  bar->addSeparator();
  kick_ = new KickControl(bar);
  connect(kick_, &KickControl::kick, this, [this](double amplitude, double width) {
    if (!kick(amplitude, width)) statusBar()->showMessage(tr("A kick needs a run in progress (Run at a real-time speed)"), 5000);
  });
  bar->addWidget(kick_);
  new ToolBarFit(this, bar);
}

}  // namespace fpi::ui
