// The tune figure (ui/tune_figure.h) drawn offscreen from made-up evaluations: the best so
// far never rises and ends at the best point, the points over the box for two keys with
// the best one marked and diverged ones crossed, and labels that tell the colours apart.

#include <cmath>
#include <limits>
#include <set>

#include <gtest/gtest.h>

#include <QImage>
#include <QTemporaryDir>

#include <qcustomplot.h>

#include "core/tune.h"
#include "ui/tune_figure.h"

namespace fpi::ui {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TuneSettings settingsOf(const std::vector<std::string>& specs) {
  TuneSettings t;
  for (const auto& s : specs) t.axes.push_back(parseTuneAxis(s));
  return t;
}

// Evaluations with the given values and objectives; the best is the first least one.
TuneResult made(const std::vector<std::vector<double>>& values, const std::vector<double>& objectives) {
  TuneResult r;
  for (std::size_t i = 0; i < values.size(); ++i) {
    TuneEvaluation e;
    e.phase = i == 0 ? TunePhase::Start : i < values.size() / 2 ? TunePhase::Global : TunePhase::Local;
    e.values = values[i];
    e.objective = objectives[i];
    if (!r.best || e.objective < r.evaluations[*r.best].objective) r.best = i;
    r.evaluations.push_back(e);
  }
  return r;
}

QCPGraph* graphNamed(QCustomPlot& plot, const QString& name) {
  for (int i = 0; i < plot.graphCount(); ++i)
    if (plot.graph(i)->name() == name) return plot.graph(i);
  return nullptr;
}

QCPColorScale* colourScaleOf(QCustomPlot& plot) {
  for (auto* element : plot.plotLayout()->elements(true))
    if (auto* scale = qobject_cast<QCPColorScale*>(element)) return scale;
  return nullptr;
}

std::vector<std::pair<double, double>> pointsOf(const QCPGraph* g) {
  std::vector<std::pair<double, double>> out;
  for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) out.emplace_back(it->key, it->value);
  return out;
}

}  // namespace

TEST(TuneFigure, TwoKeysShowTheHistoryAndThePointsOverTheBox) {
  const TuneSettings t = settingsOf({"controller.lambda_a=0.1:1", "controller.Lambda_per_s=0.5:20"});
  const TuneResult r =
      made({{0.9, 2}, {0.5, 10}, {0.2, 18}, {0.7, 5}, {0.25, 19}, {0.3, 15}}, {0.05, 0.01, 0.006, kInf, 0.0058, 0.007});
  QCustomPlot plot;
  plot.resize(1200, 800);
  drawTune(plot, t, r);
  plot.replot();
  EXPECT_EQ(plot.axisRects().size(), 2);
  ASSERT_NE(colourScaleOf(plot), nullptr);

  // The best so far: one step per finite evaluation, never rising, ending at the best.
  const QCPGraph* best = graphNamed(plot, "best so far");
  ASSERT_NE(best, nullptr);
  const auto steps = pointsOf(best);
  ASSERT_EQ(steps.size(), 6u);
  for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_LE(steps[i].second, steps[i - 1].second);
  EXPECT_EQ(steps.back().second, 0.0058);

  // The best point ringed where its values are; the diverged one crossed and counted.
  const QCPGraph* ring = graphNamed(plot, "best point");
  ASSERT_NE(ring, nullptr);
  EXPECT_EQ(pointsOf(ring), (std::vector<std::pair<double, double>>{{0.25, 19}}));
  const QCPGraph* diverged = graphNamed(plot, "diverged (1)");
  ASSERT_NE(diverged, nullptr);
  const auto crossed = pointsOf(diverged);
  ASSERT_EQ(crossed.size(), 1u);
  EXPECT_EQ(crossed[0].first, 4) << "the fourth evaluation";
  EXPECT_GT(crossed[0].second, 0.05) << "drawn above the finite objectives";
  // Every finite point is drawn over the box once, coloured by its objective.
  std::size_t overTheBox = 0;
  for (int i = 0; i < plot.graphCount(); ++i)
    if (plot.graph(i)->keyAxis()->axisRect() == plot.axisRects()[1] && plot.graph(i)->name().isEmpty() &&
        plot.graph(i)->scatterStyle().shape() == QCPScatterStyle::ssDisc)
      overTheBox += static_cast<std::size_t>(plot.graph(i)->dataCount());
  EXPECT_EQ(overTheBox, 5u);
}

TEST(TuneFigure, OneKeyShowsTheHistoryAlone) {
  const TuneSettings t = settingsOf({"buffer_length=3:9"});
  const TuneResult r = made({{5}, {6}, {4}, {3}}, {0.1, 0.08, 0.2, 0.3});
  QCustomPlot plot;
  plot.resize(900, 600);
  drawTune(plot, t, r);
  plot.replot();
  EXPECT_EQ(plot.axisRects().size(), 1);
  EXPECT_EQ(colourScaleOf(plot), nullptr);
  EXPECT_EQ(graphNamed(plot, "best point"), nullptr);
  ASSERT_NE(graphNamed(plot, "best so far"), nullptr);
}

// Objectives within 2 % of each other: no 1, 2 or 5 of a decade among them, so the colour
// bar and the objective axis take linear steps, labelled so that no two read the same.
TEST(TuneFigure, LabelsOfANarrowRangeDiffer) {
  const TuneSettings t = settingsOf({"controller.lambda_a=0.1:1", "controller.Lambda_per_s=0.5:20"});
  const TuneResult r = made({{0.9, 2}, {0.5, 10}, {0.2, 18}, {0.7, 5}}, {0.1228, 0.1224, 0.1219, 0.1215});
  QCustomPlot plot;
  plot.resize(1200, 800);
  drawTune(plot, t, r);
  plot.replot();
  QCPColorScale* scale = colourScaleOf(plot);
  ASSERT_NE(scale, nullptr);
  for (QCPAxis* axis : {scale->axis(), plot.axisRects()[0]->axis(QCPAxis::atLeft)}) {
    const QVector<QString> labels = axis->tickVectorLabels();
    ASSERT_GE(labels.size(), 3) << labels.join(" | ").toStdString();
    EXPECT_EQ(std::set<QString>(labels.begin(), labels.end()).size(), static_cast<std::size_t>(labels.size()))
        << labels.join(" | ").toStdString();
  }
}

TEST(TuneFigure, IsSavedAtTheSizeAsked) {
  QTemporaryDir tmp;
  const TuneSettings t = settingsOf({"controller.lambda_a=0.1:1", "controller.Lambda_per_s=0.5:20"});
  const TuneResult r = made({{0.9, 2}, {0.5, 10}}, {0.05, 0.01});
  QString error;
  ASSERT_TRUE(saveTuneFigure(t, r, ImageFormat::Png, tmp.filePath("tune.png"), 1000, 620, &error))
      << error.toStdString();
  EXPECT_EQ(QImage(tmp.filePath("tune.png")).size(), QSize(1000, 620));
}

}  // namespace fpi::ui
