// The sweep figure (ui/sweep_figure.h) drawn offscreen: what a reader of sweep.png sees —
// colour-bar labels that tell the colours apart, and one heat map per value of a third key.

#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QTemporaryDir>

#include <qcustomplot.h>

#include "core/sweep.h"
#include "ui/sweep_figure.h"

namespace fpi::ui {
namespace {

// A plan with made-up results: rmsError(c) for every combination, no run computed.
struct Made {
  SweepPlan plan;
  SweepResult result;
};

template <typename Rms>
Made made(const std::vector<std::string>& specs, Rms rms) {
  Made m;
  std::vector<SweepAxis> axes;
  for (const auto& s : specs) axes.push_back(parseSweepAxis(s));
  m.plan = planSweep(Scenario{}, axes);
  const std::size_t n = m.plan.size();
  m.result.metrics.resize(n);
  m.result.done.assign(n, true);
  m.result.completed = n;
  for (std::size_t c = 0; c < n; ++c) {
    m.result.metrics[c].outcome.status = RunStatus::Ok;
    m.result.metrics[c].rmsError = rms(c);
  }
  return m;
}

QCPColorScale* colourScaleOf(QCustomPlot& plot) {
  for (auto* element : plot.plotLayout()->elements(true))
    if (auto* scale = qobject_cast<QCPColorScale*>(element)) return scale;
  return nullptr;
}

std::vector<QCPColorMap*> colourMapsOf(QCustomPlot& plot) {
  std::vector<QCPColorMap*> maps;
  for (int i = 0; i < plot.plottableCount(); ++i)
    if (auto* map = qobject_cast<QCPColorMap*>(plot.plottable(i))) maps.push_back(map);
  return maps;
}

// rms errors from 0.12150 to 0.12279, as λa = 0.5…0.9 over 2 s gives them: less than a
// decade, where log ticks fall back to linear steps 0.0002 apart.
TEST(SweepFigure, ColourBarLabelsOfANarrowRangeDiffer) {
  Made m = made({"controller.lambda_a=0.5:0.9:0.1", "controller.R=10000:12000:1000"},
                [](std::size_t c) { return 0.12279 - 0.00032 * static_cast<double>(c / 3); });
  QCustomPlot plot;
  plot.resize(1200, 800);
  drawSweep(plot, m.plan, m.result);
  plot.replot();
  QCPColorScale* scale = colourScaleOf(plot);
  ASSERT_NE(scale, nullptr);
  const QVector<QString> labels = scale->axis()->tickVectorLabels();
  const QVector<double> ticks = scale->axis()->tickVector();
  ASSERT_GE(labels.size(), 3);
  EXPECT_EQ(std::set<QString>(labels.begin(), labels.end()).size(), static_cast<std::size_t>(labels.size()))
      << labels.join(" | ").toStdString();
  // Each label reads back as its tick, to the tick spacing.
  const double spacing = ticks[1] - ticks[0];
  for (int i = 0; i < labels.size(); ++i)
    EXPECT_NEAR(QString(labels[i]).replace(QChar(0x2212), '-').toDouble(), ticks[i], 0.5 * spacing)
        << labels[i].toStdString();
}

// Three keys: one heat map over the first two per value of the third, each holding the
// results of its own combinations, all on one colour scale.
TEST(SweepFigure, ThreeKeysDrawOneHeatMapPerValueOfTheThird) {
  // rms error 0.01·(1 + i + 10·j + 100·k): every cell tells which combination it shows.
  Made m = made({"buffer_length=3:6:1", "controller.lambda_a=0.5,0.7", "noise_amplitude=0,0.01,0.02"},
                [](std::size_t) { return 0.0; });
  for (std::size_t c = 0; c < m.plan.size(); ++c) {
    const auto idx = m.plan.indexOf(c);
    m.result.metrics[c].rmsError = 0.01 * static_cast<double>(1 + idx[0] + 10 * idx[1] + 100 * idx[2]);
  }
  m.result.metrics[5].outcome.status = RunStatus::Diverged;  // L = 3, λa = 0.7, noise 0.02
  ASSERT_FALSE(sweepFigureUnavailable(m.plan).has_value());
  QCustomPlot plot;
  plot.resize(1200, 800);
  drawSweep(plot, m.plan, m.result);
  plot.replot();
  EXPECT_EQ(plot.axisRectCount(), 3);
  auto maps = colourMapsOf(plot);
  ASSERT_EQ(maps.size(), 3u);
  // Panels left to right (one row of three).
  std::sort(maps.begin(), maps.end(),
            [](QCPColorMap* a, QCPColorMap* b) { return a->keyAxis()->axisRect()->left() < b->keyAxis()->axisRect()->left(); });
  QCPColorScale* scale = colourScaleOf(plot);
  ASSERT_NE(scale, nullptr);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(maps[k]->colorScale(), scale) << k;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 2; ++j) {
        const std::size_t c = (static_cast<std::size_t>(i) * 2 + j) * 3 + k;  // the last key varies fastest
        const double cell = maps[k]->data()->cell(i, j);
        if (c == 5) EXPECT_TRUE(std::isnan(cell)) << "the diverged cell has no colour";
        else EXPECT_DOUBLE_EQ(cell, 0.01 * (1 + i + 10 * j + 100 * static_cast<double>(k))) << i << "," << j << "," << k;
      }
  }
  // Each panel is captioned with its value of the third key.
  QStringList captions;
  for (auto* element : plot.plotLayout()->elements(true))
    if (auto* text = qobject_cast<QCPTextElement*>(element)) captions << text->text();
  for (const char* caption : {"noise_amplitude = 0", "noise_amplitude = 0.01", "noise_amplitude = 0.02"})
    EXPECT_TRUE(captions.contains(caption)) << caption << " in " << captions.join(" | ").toStdString();
  // The diverged combination is crossed in its own panel, at its cell (i = 0, j = 1).
  int crossed = 0;
  for (int g = 0; g < plot.graphCount(); ++g) {
    QCPGraph* graph = plot.graph(g);
    if (graph->dataCount() == 0) continue;
    EXPECT_EQ(graph->keyAxis()->axisRect(), maps[2]->keyAxis()->axisRect());
    EXPECT_EQ(graph->data()->begin()->key, 0.0);
    EXPECT_EQ(graph->data()->begin()->value, 1.0);
    crossed += graph->dataCount();
  }
  EXPECT_EQ(crossed, 1);

  // The image shows the three maps: three separate runs of colour across its middle row.
  QTemporaryDir tmp;
  const QString path = tmp.filePath("sweep.png");
  QString error;
  ASSERT_TRUE(saveSweepFigure(m.plan, m.result, ImageFormat::Png, path, 1200, 800, &error)) << error.toStdString();
  const QImage image(path);
  ASSERT_EQ(image.size(), QSize(1200, 800));
  int runs = 0;
  bool inMap = false;
  for (int x = 0; x < 1080; ++x) {  // left of the colour bar
    const QColor c = image.pixelColor(x, 400);
    const bool coloured = c.saturation() > 60;
    if (coloured && !inMap) ++runs;
    inMap = coloured;
  }
  EXPECT_EQ(runs, 3);
}

TEST(SweepFigure, MoreThanTwelveMapsAreNotDrawn) {
  const Made twelve = made({"buffer_length=3,4", "controller.lambda_a=0.5,0.7", "seed=1:12:1"}, [](std::size_t) { return 0.1; });
  EXPECT_FALSE(sweepFigureUnavailable(twelve.plan).has_value());
  const Made thirteen = made({"buffer_length=3,4", "controller.lambda_a=0.5,0.7", "seed=1:13:1"}, [](std::size_t) { return 0.1; });
  const auto why = sweepFigureUnavailable(thirteen.plan);
  ASSERT_TRUE(why.has_value());
  EXPECT_TRUE(why->contains("13 maps")) << why->toStdString();
  EXPECT_TRUE(why->contains("sweep.csv")) << why->toStdString();
  const Made fourKeys = made({"buffer_length=3,4", "controller.lambda_a=0.5,0.7", "seed=1:3:1", "noise_amplitude=0,0.01"},
                             [](std::size_t) { return 0.1; });
  QCustomPlot plot;
  drawSweep(plot, fourKeys.plan, fourKeys.result);
  EXPECT_EQ(plot.axisRectCount(), 6);  // 3 seeds × 2 noise amplitudes
}

}  // namespace
}  // namespace fpi::ui
