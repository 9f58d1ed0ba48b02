// The tune dialog's run and its result (TuneDialog, ui/tune_dialog.h): the tune on a
// BackgroundJob, the points taken as they come, the best shown, drawn in the figure and over
// the stability map, and Apply.
#include "ui/tune_dialog.h"

#include <atomic>
#include <cmath>
#include <stop_token>

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>

#include <qcustomplot.h>

#include "core/keys.h"
#include "ui/figures.h"
#include "ui/map_view.h"
#include "ui/parameter_widgets.h"
#include "ui/run_text.h"
#include "ui/tune_figure.h"
#include "ui/tune_names.h"

namespace fpi::ui {

using namespace tune_names;

namespace {

QString utf8(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

// The figure drawn for tune.png's width, fitted to the dialog's: the title's lines wrapped at
// word boundaries, the legend wrapped into as many columns as fit (nothing cut).
void fitToWidth(QCustomPlot& plot) {
  const int width = std::max(100, plot.width() - 16);
  for (QCPLayoutElement* e : plot.plotLayout()->elements(false)) {
    auto* title = qobject_cast<QCPTextElement*>(e);
    if (!title) continue;
    QFont font = title->font();
    font.setPointSize(10);
    title->setFont(font);
    QStringList lines;
    for (const QString& line : title->text().split(QLatin1Char('\n'))) lines << wrapAtWords(line, font, width, 4);
    title->setText(lines.join(QLatin1Char('\n')));
  }
  if (plot.legend && plot.legend->itemCount() > 0) wrapLegendToWidth(*plot.legend, width);
}

}  // namespace

bool TuneDialog::run() {
  if (running_) return false;
  refreshKeys();  // the scenario may have changed its kind since the dialog was shown
  std::optional<TuneSettings> checked = checkedSettings();
  if (!checked) return false;
  settings_ = *checked;
  result_ = TuneResult{};
  const Scenario base = source_();
  {
    std::lock_guard lock(mutex_);
    fresh_.clear();
    delivered_.reset();
    failure_.clear();
  }
  running_ = true;
  runButton_->setEnabled(false);
  cancelButton_->setEnabled(true);
  applyButton_->setEnabled(false);
  progress_->setRange(0, static_cast<int>(settings_.budget));
  progress_->setValue(0);
  best_->clear();
  status_->setText(tr("Tuning: %1 runs per point…").arg(tuneVariants(base, settings_).size()));
  if (map_) map_->setOverlay(std::nullopt);
  progress_->setTextVisible(true);
  drawTune(*figure_, settings_, result_);  // "no point evaluated" until the first comes
  fitToWidth(*figure_);
  figure_->replot(QCustomPlot::rpQueuedReplot);
  drawTimer_->start();
  job_.start(
      this,
      [this, base, settings = settings_](std::stop_token stop, BackgroundJob::Progress& progress) {
        std::atomic<bool> cancel{false};  // runTune's way to be stopped
        const std::stop_callback onStop(stop, [&cancel] { cancel = true; });
        progress.total = static_cast<std::int64_t>(settings.budget);
        TuneResult r;
        std::string failure;
        try {
          r = runTune(
              base, settings,
              [this, &progress](const TuneResult& sofar) {
                progress.done = static_cast<std::int64_t>(sofar.evaluations.size());
                std::lock_guard lock(mutex_);
                fresh_.push_back(sofar.evaluations.back());
              },
              &cancel);
        } catch (const std::exception& e) {  // checked above; NLopt may still refuse
          failure = e.what();
        }
        std::lock_guard lock(mutex_);
        delivered_ = std::move(r);
        failure_ = std::move(failure);
      },
      [this] { onFinished(); });
  return true;
}

void TuneDialog::cancel() {
  if (!running_) return;
  job_.requestStop();
  status_->setText(tr("Cancelling after the point in hand…"));
}

void TuneDialog::stop() {
  if (!running_) return;
  job_.wait();   // its end, posted or not, is not delivered now
  onFinished();  // the job left its result before it ended
}

void TuneDialog::takeNewPoints() {
  std::vector<TuneEvaluation> fresh;
  {
    std::lock_guard lock(mutex_);
    fresh.swap(fresh_);
  }
  if (fresh.empty()) return;
  for (TuneEvaluation& e : fresh) {
    if (std::isfinite(e.objective) && (!result_.best || e.objective < result_.evaluations[*result_.best].objective))
      result_.best = result_.evaluations.size();  // as core's tune: a diverged point is never the best
    result_.evaluations.push_back(std::move(e));
  }
  showResult();
  emit pointsArrived();
}

void TuneDialog::onFinished() {
  if (!running_) return;
  std::optional<TuneResult> taken;
  std::string failure;
  {
    std::lock_guard lock(mutex_);
    taken.swap(delivered_);
    failure.swap(failure_);
    fresh_.clear();
  }
  if (!taken) return;  // cannot be: the job leaves its result before its end is posted
  job_.wait();         // it has left runTune; only its return remains
  running_ = false;
  drawTimer_->stop();
  result_ = std::move(*taken);
  cancelButton_->setEnabled(false);
  showResult();
  const QString reason = result_.stopReason == "budget"      ? tr("the budget is spent")
                         : result_.stopReason == "converged" ? tr("the search converged")
                                                             : tr("cancelled");
  if (!failure.empty())
    status_->setText(tr("The tune failed: %1").arg(withShortWords(utf8(failure))));
  else
    status_->setText(tr("%1 points, %2 runs: %3.").arg(result_.evaluations.size()).arg(result_.runs).arg(reason) +
                     (map_ && map_->overlayShown() ? tr(" The points are drawn over the stability map.") : QString()));
  validate();  // Run again, unless the form has become invalid meanwhile
  emit finished();
}

QString TuneDialog::stepName() const {
  if (!result_.best) return {};
  const TuneEvaluation& e = result_.evaluations[*result_.best];
  const Scenario base = source_ ? source_() : Scenario{};
  QStringList parts;
  for (std::size_t i = 0; i < settings_.axes.size() && i < e.values.size(); ++i) {
    const KeyRow* row = findKey(settings_.axes[i].key, base);
    parts << tr("%1 = %2").arg(row ? shortName(*row) : utf8(settings_.axes[i].key), number(e.values[i]));
  }
  return tr("Tune: %1").arg(parts.join(QStringLiteral(", ")));
}

void TuneDialog::showResult() {
  progress_->setValue(static_cast<int>(std::min<std::size_t>(result_.evaluations.size(), settings_.budget)));
  const QString metric = utf8(toString(settings_.objective));
  if (result_.best) {
    const TuneEvaluation& e = result_.evaluations[*result_.best];
    const QString objective = std::isinf(e.objective) ? tr("diverged") : QString::number(e.objective, 'g', 7);
    const QString where = stepName().section(QStringLiteral(": "), 1);
    best_->setText(withMathFont(tr("Best %1 so far: <b>%2</b> at %3 (point %4)")
                                    .arg(metric, objective, where.toHtmlEscaped())
                                    .arg(*result_.best + 1)));
  }
  applyButton_->setEnabled(result_.best.has_value() && !running_ && apply_);
  drawFigure();
  if (map_ && settings_.axes.size() == 2) {
    MapOverlay overlay;
    overlay.keyX = settings_.axes[0].key;
    overlay.keyY = settings_.axes[1].key;
    for (const TuneEvaluation& e : result_.evaluations) overlay.points.emplace_back(e.values[0], e.values[1]);
    overlay.best = result_.best;
    map_->setOverlay(std::move(overlay));
  }
}

void TuneDialog::drawFigure() {
  if (result_.evaluations.empty()) return;
  drawTune(*figure_, settings_, result_);
  fitToWidth(*figure_);
  figure_->replot(QCustomPlot::rpQueuedReplot);
}

bool TuneDialog::apply() {
  if (running_ || !result_.best || !apply_) return false;
  const TuneEvaluation& e = result_.evaluations[*result_.best];
  std::vector<Override> values;
  for (std::size_t i = 0; i < settings_.axes.size(); ++i)
    values.push_back({settings_.axes[i].key, formatNumber(e.values[i])});  // reads back to the same double
  apply_(values, stepName());
  return true;
}

}  // namespace fpi::ui
