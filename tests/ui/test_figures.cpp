// The six figures drawn and exported headless (QT_QPA_PLATFORM=offscreen): what a user
// sees in the files — size, curves in their colours, the title's status line — and that
// a failing export leaves nothing behind.

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <set>

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QSvgRenderer>
#include <QTemporaryDir>

#include <qcustomplot.h>

#include <unistd.h>

#include "core/decimated_recording.h"
#include "core/presets.h"
#include "core/recording.h"
#include "core/scenario.h"
#include "core/simulation.h"
#include "core/buffer_replay.h"
#include "ui/buffer_figure.h"
#include "ui/dashed_lines.h"
#include "ui/event_markers.h"
#include "ui/figures.h"

namespace fpi::ui {

// Parameterised test names and messages show the figure's name.
void PrintTo(Figure f, std::ostream* os) { *os << figureName(f); }

namespace {

RunRecord simulate(const Scenario& s) {
  RunRecord run;
  run.scenario = s;
  Simulation sim(s);
  Sample row;
  while (sim.step(row)) run.recording.append(row);
  run.outcome = sim.outcome();
  return run;
}

RunRecord presetRun(const char* preset, const std::vector<Override>& overrides = {{"duration_s", "2"}}) {
  return simulate(applyOverrides(presetScenario(preset), overrides));
}

const RunRecord& adaptiveRun() {
  static const RunRecord run = presetRun("paper-L5-adaptive");
  return run;
}
const RunRecord& nonAdaptiveRun() {
  static const RunRecord run = presetRun("paper-L5-nonadaptive");
  return run;
}
// R = 2 is below the norm of a buffer of five positions near 1: the rotation ceases to
// exist within the first second.
const RunRecord& divergedRun() {
  static const RunRecord run = presetRun("paper-L5-adaptive", {{"duration_s", "2"}, {"controller.R", "2"}});
  return run;
}

QString titleOf(QCustomPlot& plot) {
  QString text;
  for (QCPLayoutElement* e : plot.plotLayout()->elements(true))
    if (auto* t = qobject_cast<QCPTextElement*>(e)) text += t->text() + QLatin1Char('\n');
  return text;
}

QCPAbstractPlottable* plottableNamed(QCustomPlot& plot, const QString& name) {
  for (int i = 0; i < plot.plottableCount(); ++i)
    if (plot.plottable(i)->name() == name) return plot.plottable(i);
  return nullptr;
}

int dataCount(QCPAbstractPlottable* p) {
  if (auto* g = qobject_cast<QCPGraph*>(p)) return g->dataCount();
  if (auto* c = qobject_cast<QCPCurve*>(p)) return c->dataCount();
  return -1;
}

// Pixels within a small distance of `colour` (antialiased edges are mixed with white).
int pixelsNear(const QImage& image, QColor colour, int tolerance = 40) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) + std::abs(c.blue() - colour.blue()) <
          tolerance)
        ++n;
    }
  return n;
}

TEST(FigureNames, StemsExtensionsAndTitlesAreDistinct) {
  std::set<std::string_view> stems;
  std::set<QString> titles;
  for (Figure f : kFigures) {
    stems.insert(figureName(f));
    titles.insert(figureTitle(f));
  }
  EXPECT_EQ(stems, (std::set<std::string_view>{"trajectory", "phase", "accelerations", "control", "rotation", "error"}));
  EXPECT_EQ(titles.size(), kFigures.size());
  EXPECT_EQ(formatExtension(ImageFormat::Png), "png");
  EXPECT_EQ(formatExtension(ImageFormat::Svg), "svg");
  EXPECT_EQ(formatExtension(ImageFormat::Pdf), "pdf");
}

TEST(FigureData, EveryFigureGetsTheRunsRowsWithUnitsOnTheAxes) {
  const RunRecord& run = adaptiveRun();
  ASSERT_EQ(run.outcome.status, RunStatus::Ok);
  const int rows = static_cast<int>(run.recording.size());
  ASSERT_EQ(rows, 2000);
  for (Figure f : kFigures) {
    SCOPED_TRACE(std::string(figureName(f)));
    QCustomPlot plot;
    setupFigure(plot, f, {"adaptive"});
    setFigureData(plot, f, 0, run);
    ASSERT_GT(plot.plottableCount(), 0);
    for (int i = 0; i < plot.plottableCount(); ++i) EXPECT_EQ(dataCount(plot.plottable(i)), rows) << i;
    EXPECT_TRUE(plot.legend->visible());
    EXPECT_EQ(plot.legend->itemCount(), plot.plottableCount());
    EXPECT_TRUE(plot.xAxis->label().contains("(")) << plot.xAxis->label().toStdString();
    EXPECT_TRUE(plot.yAxis->label().contains("(")) << plot.yAxis->label().toStdString();
    if (f != Figure::Phase) {
      EXPECT_EQ(plot.xAxis->range().lower, 0.0);
      EXPECT_EQ(plot.xAxis->range().upper, run.scenario.duration_s);
    }
    EXPECT_TRUE(titleOf(plot).contains("completed")) << titleOf(plot).toStdString();
  }
}

TEST(FigureData, UnitsComeFromTheChannelList) {
  QCustomPlot plot;
  setupFigure(plot, Figure::Accelerations, {"adaptive"});
  EXPECT_TRUE(plot.yAxis->label().endsWith(QString::fromUtf8("(m/s²)"))) << plot.yAxis->label().toStdString();
  setupFigure(plot, Figure::Control, {"adaptive"});
  EXPECT_TRUE(plot.yAxis->label().endsWith("(N)"));
  setupFigure(plot, Figure::Rotation, {"adaptive"});
  EXPECT_TRUE(plot.yAxis->label().endsWith("(rad)"));
  setupFigure(plot, Figure::Trajectory, {"adaptive"});
  EXPECT_TRUE(plot.xAxis->label().endsWith("(s)"));
  EXPECT_TRUE(plot.yAxis->label().endsWith("(m)"));
}

// A pendulum's position is an angle and its force a torque (docs/method.md §9.1).
TEST(FigureData, UnitsFollowThePlantKind) {
  const RunRecord pendulum = presetRun("beyond-pendulum-step");
  QCustomPlot plot;
  for (auto [f, unit] : {std::pair{Figure::Trajectory, "(rad)"}, std::pair{Figure::Accelerations, "(rad/s²)"},
                         std::pair{Figure::Control, "(N·m)"}, std::pair{Figure::Error, "(rad)"}}) {
    setupFigure(plot, f, {"adaptive"});
    setFigureData(plot, f, 0, pendulum);
    EXPECT_TRUE(plot.yAxis->label().endsWith(QString::fromUtf8(unit))) << plot.yAxis->label().toStdString();
  }
  setupFigure(plot, Figure::Phase, {"adaptive"});
  setFigureData(plot, Figure::Phase, 0, pendulum);
  EXPECT_TRUE(plot.xAxis->label().endsWith("(rad)")) << plot.xAxis->label().toStdString();
  EXPECT_TRUE(plot.yAxis->label().endsWith("(rad/s)")) << plot.yAxis->label().toStdString();
  setFigureData(plot, Figure::Phase, 0, adaptiveRun());
  EXPECT_TRUE(plot.xAxis->label().endsWith("(m)"));
}

TEST(FigureData, ErrorIsNominalMinusRealisedPosition) {
  const RunRecord& run = adaptiveRun();
  QCustomPlot plot;
  setupFigure(plot, Figure::Error, {"adaptive"});
  setFigureData(plot, Figure::Error, 0, run);
  auto* graph = qobject_cast<QCPGraph*>(plot.plottable(0));
  ASSERT_NE(graph, nullptr);
  ASSERT_EQ(graph->dataCount(), static_cast<int>(run.recording.size()));
  for (int i : {0, 500, 1999}) {
    const auto row = static_cast<std::size_t>(i);
    EXPECT_EQ(graph->data()->at(i)->key, run.recording[Channel::t][row]);
    EXPECT_EQ(graph->data()->at(i)->value, run.recording[Channel::qN][row] - run.recording[Channel::q][row]);
  }
}

TEST(FigureData, NonFiniteSamplesAreDroppedAndDoNotReachTheRanges) {
  RunRecord run = adaptiveRun();
  Recording broken;
  for (std::size_t i = 0; i < run.recording.size(); ++i) {
    Sample s = run.recording.row(i);
    if (i == 100) s.q() = std::numeric_limits<double>::quiet_NaN();
    if (i == 200) s.q() = std::numeric_limits<double>::infinity();
    broken.append(s);
  }
  run.recording = broken;
  QCustomPlot plot;
  setupFigure(plot, Figure::Trajectory, {"adaptive"});
  setFigureData(plot, Figure::Trajectory, 0, run);
  QCPAbstractPlottable* q = plottableNamed(plot, "q realised");
  QCPAbstractPlottable* qN = plottableNamed(plot, QString::fromUtf8("qᴺ nominal"));
  ASSERT_NE(q, nullptr);
  ASSERT_NE(qN, nullptr);
  EXPECT_EQ(dataCount(q), static_cast<int>(run.recording.size()) - 2);
  EXPECT_EQ(dataCount(qN), static_cast<int>(run.recording.size()));
  EXPECT_TRUE(std::isfinite(plot.yAxis->range().upper));
  EXPECT_LT(plot.yAxis->range().upper, 10.0);
}

TEST(FigureData, AppendingInBatchesGivesTheSameDataAsSettingAtOnce) {
  const RunRecord& run = adaptiveRun();
  for (Figure f : {Figure::Trajectory, Figure::Phase}) {
    QCustomPlot whole, live;
    setupFigure(whole, f, {"adaptive"});
    setupFigure(live, f, {"adaptive"});
    setFigureData(whole, f, 0, run);
    RunRecord partial;
    partial.scenario = run.scenario;
    std::size_t given = 0;
    for (std::size_t end : {std::size_t{1}, std::size_t{700}, std::size_t{701}, run.recording.size()}) {
      for (std::size_t i = partial.recording.size(); i < end; ++i) partial.recording.append(run.recording.row(i));
      partial.outcome.status = end == run.recording.size() ? RunStatus::Ok : RunStatus::Running;
      partial.outcome.steps = static_cast<std::int64_t>(end);
      appendFigureData(live, f, 0, partial, given);
      given = end;
      if (end == 700) {
        EXPECT_TRUE(titleOf(live).contains("running")) << titleOf(live).toStdString();
      }
    }
    ASSERT_EQ(whole.plottableCount(), live.plottableCount());
    for (int i = 0; i < whole.plottableCount(); ++i) {
      ASSERT_EQ(dataCount(whole.plottable(i)), dataCount(live.plottable(i)));
      bool found = false;
      EXPECT_EQ(whole.plottable(i)->getValueRange(found), live.plottable(i)->getValueRange(found));
    }
    EXPECT_EQ(whole.yAxis->range(), live.yAxis->range());
    EXPECT_EQ(titleOf(whole), titleOf(live));
  }
}

TEST(FigureOverlay, EachRunIsNamedInTheLegendAndTheNominalIsDrawnOnce) {
  QCustomPlot plot;
  setupFigure(plot, Figure::Trajectory, {"adaptive", "non-adaptive"});
  setFigureData(plot, Figure::Trajectory, 0, adaptiveRun());
  setFigureData(plot, Figure::Trajectory, 1, nonAdaptiveRun());
  EXPECT_EQ(plot.plottableCount(), 3);
  QCPAbstractPlottable* a = plottableNamed(plot, "q realised (adaptive)");
  QCPAbstractPlottable* n = plottableNamed(plot, "q realised (non-adaptive)");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(n, nullptr);
  EXPECT_NE(a->pen().color(), n->pen().color());
  EXPECT_EQ(a->pen().color(), runColor(0));
  EXPECT_EQ(n->pen().color(), runColor(1));
  QCPAbstractPlottable* nominal = plottableNamed(plot, QString::fromUtf8("qᴺ nominal"));
  ASSERT_NE(nominal, nullptr);
  EXPECT_EQ(nominal->pen().style(), Qt::DashLine);
  EXPECT_EQ(nominal->pen().color(), nominalColor());
  const QString title = titleOf(plot);
  EXPECT_TRUE(title.contains(QString::fromUtf8("adaptive — completed"))) << title.toStdString();
  EXPECT_TRUE(title.contains(QString::fromUtf8("non-adaptive — completed"))) << title.toStdString();

  // Setting the figure up again starts from scratch.
  setupFigure(plot, Figure::Control, {"adaptive"});
  EXPECT_EQ(plot.plottableCount(), 1);
  EXPECT_EQ(plot.legend->itemCount(), 1);
  EXPECT_EQ(dataCount(plot.plottable(0)), 0);
  EXPECT_EQ(titleOf(plot).trimmed(), figureTitle(Figure::Control));
}

TEST(FigureStatus, ADivergedRunSaysSoAndWhenInTheTitle) {
  const RunRecord& run = divergedRun();
  ASSERT_EQ(run.outcome.status, RunStatus::Diverged);
  ASSERT_TRUE(run.outcome.divergedAt_s.has_value());
  ASSERT_LT(*run.outcome.divergedAt_s, run.scenario.duration_s);
  for (Figure f : kFigures) {
    SCOPED_TRACE(std::string(figureName(f)));
    QCustomPlot plot;
    setupFigure(plot, f, {"adaptive"});
    EXPECT_FALSE(titleOf(plot).contains("diverged"));
    setFigureData(plot, f, 0, run);
    const QString title = titleOf(plot);
    EXPECT_TRUE(title.contains(QStringLiteral("diverged at t = %1 s").arg(*run.outcome.divergedAt_s, 0, 'g', 6)))
        << title.toStdString();
    EXPECT_TRUE(title.contains(QString::fromStdString(run.outcome.reason))) << title.toStdString();
    if (f != Figure::Phase) {  // the time axis shows the computed part, just past where it stopped
      EXPECT_EQ(plot.xAxis->range().lower, 0.0);
      EXPECT_DOUBLE_EQ(plot.xAxis->range().upper,
                       std::max(1.05 * *run.outcome.divergedAt_s, 10 * run.scenario.cycleTime_s));
      EXPECT_LT(plot.xAxis->range().upper, run.scenario.duration_s);
      EXPECT_GT(plot.itemCount(), 0);  // the divergence marker
    }
  }
  EXPECT_EQ(statusText(adaptiveRun()), "completed, T = 2 s (2000 cycles)");
}

TEST(FigureStatus, ABlowUpDoesNotFlattenTheRunThatDidNotDiverge) {
  const RunRecord blownUp = presetRun("paper-L10-adaptive");  // diverges near t = 0.5 s
  ASSERT_EQ(blownUp.outcome.status, RunStatus::Diverged);
  QCustomPlot alone, overlay;
  setupFigure(alone, Figure::Error, {"adaptive"});
  setFigureData(alone, Figure::Error, 0, blownUp);
  EXPECT_GT(alone.yAxis->range().size(), 100.0);  // alone, the blow-up is shown in full
  setupFigure(overlay, Figure::Error, {"adaptive", "non-adaptive"});
  setFigureData(overlay, Figure::Error, 0, blownUp);
  setFigureData(overlay, Figure::Error, 1, nonAdaptiveRun());
  EXPECT_LT(overlay.yAxis->range().size(), 3.0);  // the twin's error (~0.5) stays readable
  EXPECT_GT(overlay.yAxis->range().size(), 0.5);
}

// The nominal is the same in both runs: when the first run diverged early, the nominal is
// drawn from its twin over the whole duration, whichever order the runs are filled in, and
// the time axis spans the twin's whole run.
TEST(FigureOverlay, ADivergedFirstRunLeavesTheNominalToItsTwin) {
  const RunRecord blownUp = presetRun("paper-L10-adaptive");  // diverges near t = 0.5 s of 2 s
  ASSERT_EQ(blownUp.outcome.status, RunStatus::Diverged);
  const RunRecord& twin = nonAdaptiveRun();
  ASSERT_EQ(twin.recording.size(), 2000u);
  const QString nominalName = QString::fromUtf8("qᴺ nominal");
  for (bool twinFirst : {false, true}) {
    SCOPED_TRACE(twinFirst ? "twin filled first" : "diverged run filled first");
    QCustomPlot plot;
    setupFigure(plot, Figure::Trajectory, {"adaptive", "non-adaptive"});
    if (twinFirst) setFigureData(plot, Figure::Trajectory, 1, twin);
    setFigureData(plot, Figure::Trajectory, 0, blownUp);
    if (!twinFirst) setFigureData(plot, Figure::Trajectory, 1, twin);
    QCPAbstractPlottable* nominal = plottableNamed(plot, nominalName);
    ASSERT_NE(nominal, nullptr);
    EXPECT_EQ(dataCount(nominal), 2000);
    EXPECT_EQ(plot.xAxis->range().upper, 2.0);
  }
  // Streaming: rows arrive in batches; the nominal moves once the first run has ended.
  QCustomPlot plot;
  setupFigure(plot, Figure::Trajectory, {"adaptive", "non-adaptive"});
  setFigureData(plot, Figure::Trajectory, 0, blownUp);
  RunRecord partial = twin;
  partial.outcome.status = RunStatus::Running;
  partial.recording = Recording{};
  for (std::size_t i = 0; i < 1200; ++i) partial.recording.append(twin.recording.row(i));
  setFigureData(plot, Figure::Trajectory, 1, partial);
  appendFigureData(plot, Figure::Trajectory, 1, twin, 1200);
  EXPECT_EQ(dataCount(plottableNamed(plot, nominalName)), 2000);
}

// φ ≡ 0 of a non-adaptive twin does not take the axes from the adaptive run's angle, even
// when the adaptive run diverged; a twin that draws a real curve does.
TEST(FigureStatus, AFlatTwinLeavesTheAxesToTheRunThatHasACurve) {
  const RunRecord blownUp = presetRun("paper-L10-adaptive");
  QCustomPlot plot;
  setupFigure(plot, Figure::Rotation, {"adaptive", "non-adaptive"});
  setFigureData(plot, Figure::Rotation, 0, blownUp);
  setFigureData(plot, Figure::Rotation, 1, nonAdaptiveRun());
  double largest = 0;
  for (double phi : blownUp.recording[Channel::phi]) largest = std::max(largest, phi);
  ASSERT_GT(largest, 0.0);
  EXPECT_GE(plot.yAxis->range().upper, largest);
  EXPECT_LT(plot.yAxis->range().upper, 2 * largest);
}

// A decimated recording keeps a few rows per time bucket, far apart in time: the phase
// portrait draws them as dots (lines between them would be chords), an exact one as a
// line; vector exports paint the dots rather than embedding an image per point.
TEST(FigureData, ThePhasePortraitOfADecimatedRunIsDrawnAsDots) {
  Scenario s = presetScenario("paper-L5-adaptive");
  s.duration_s = 120;
  RunRecord sampled;
  sampled.scenario = s;
  DecimatedRecording rows(4096);
  Simulation sim(s);
  Sample row;
  while (sim.step(row)) rows.append(row);
  rows.flush();
  sampled.recording = rows.rows();
  sampled.outcome = sim.outcome();
  ASSERT_LT(sampled.recording.size(), 10000u);

  auto phaseCurve = [](QCustomPlot& plot) {
    for (int i = 0; i < plot.plottableCount(); ++i)
      if (auto* c = qobject_cast<QCPCurve*>(plot.plottable(i)); c && c->name().contains("realised")) return c;
    return static_cast<QCPCurve*>(nullptr);
  };
  QCustomPlot exact, dotted;
  setupFigure(exact, Figure::Phase, {"adaptive"});
  setFigureData(exact, Figure::Phase, 0, adaptiveRun());
  ASSERT_NE(phaseCurve(exact), nullptr);
  EXPECT_EQ(phaseCurve(exact)->lineStyle(), QCPCurve::lsLine);
  EXPECT_EQ(phaseCurve(exact)->scatterStyle().shape(), QCPScatterStyle::ssNone);
  setupFigure(dotted, Figure::Phase, {"adaptive"});
  setFigureData(dotted, Figure::Phase, 0, sampled);
  ASSERT_NE(phaseCurve(dotted), nullptr);
  EXPECT_EQ(phaseCurve(dotted)->lineStyle(), QCPCurve::lsNone);
  EXPECT_EQ(phaseCurve(dotted)->scatterStyle().shape(), QCPScatterStyle::ssPixmap);

  QTemporaryDir dir;
  const QString svg = dir.filePath("phase.svg");
  ASSERT_TRUE(savePlot(dotted, ImageFormat::Svg, svg, 800, 600));
  QFile file(svg);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QByteArray text = file.readAll();
  EXPECT_FALSE(text.contains("<image")) << "a dot exported as an embedded image";
  EXPECT_TRUE(QSvgRenderer(text).isValid());
  EXPECT_EQ(phaseCurve(dotted)->scatterStyle().shape(), QCPScatterStyle::ssPixmap);  // restored after the export
}

// Save every figure in every format and look at what was written.
class SaveEveryFigure : public testing::TestWithParam<Figure> {};

TEST_P(SaveEveryFigure, PngSvgAndPdfAreCompleteImages) {
  const Figure f = GetParam();
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const std::vector<RunView> runs = {{&adaptiveRun(), "adaptive"}};
  const QString stem = dir.filePath(QString::fromUtf8(figureName(f).data()));
  QString error;

  ASSERT_TRUE(saveFigure(f, runs, ImageFormat::Png, stem + ".png", 900, 600, &error)) << error.toStdString();
  QImage png(stem + ".png");
  ASSERT_FALSE(png.isNull());
  EXPECT_EQ(png.size(), QSize(900, 600));
  std::set<QRgb> colours;
  int nonWhite = 0;
  for (int y = 0; y < png.height(); ++y)
    for (int x = 0; x < png.width(); ++x) {
      const QRgb c = png.pixel(x, y);
      colours.insert(c);
      if (qRed(c) < 245 || qGreen(c) < 245 || qBlue(c) < 245) ++nonWhite;
    }
  EXPECT_GT(colours.size(), 50u);
  EXPECT_GT(nonWhite, png.width() * png.height() / 50);
  EXPECT_GT(pixelsNear(png, runColor(0)), 200) << "no curve in the run's colour";

  ASSERT_TRUE(saveFigure(f, runs, ImageFormat::Svg, stem + ".svg", 900, 600, &error)) << error.toStdString();
  QSvgRenderer svg(stem + ".svg");
  EXPECT_TRUE(svg.isValid());
  QFile svgFile(stem + ".svg");
  ASSERT_TRUE(svgFile.open(QIODevice::ReadOnly));
  const QByteArray svgText = svgFile.readAll();
  EXPECT_TRUE(svgText.contains("<svg"));
  EXPECT_TRUE(svgText.contains("</svg>"));
  EXPECT_TRUE(svgText.contains(", sans-serif\""));  // a fallback for viewers without the font

  ASSERT_TRUE(saveFigure(f, runs, ImageFormat::Pdf, stem + ".pdf", 900, 600, &error)) << error.toStdString();
  QFile pdf(stem + ".pdf");
  ASSERT_TRUE(pdf.open(QIODevice::ReadOnly));
  const QByteArray pdfBytes = pdf.readAll();
  EXPECT_TRUE(pdfBytes.startsWith("%PDF"));
  EXPECT_TRUE(pdfBytes.trimmed().endsWith("%%EOF"));

  // Only the three images, no temporary left over.
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 3);
}

INSTANTIATE_TEST_SUITE_P(Figures, SaveEveryFigure, testing::ValuesIn(kFigures),
                         [](const testing::TestParamInfo<Figure>& info) { return std::string(figureName(info.param)); });

TEST(SaveFigure, OverlayShowsBothRunsInTheirColours) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("compare-trajectory.png");
  QString error;
  ASSERT_TRUE(saveFigure(Figure::Trajectory, {{&adaptiveRun(), "adaptive"}, {&nonAdaptiveRun(), "non-adaptive"}},
                         ImageFormat::Png, path, 1200, 800, &error))
      << error.toStdString();
  const QImage png(path);
  ASSERT_EQ(png.size(), QSize(1200, 800));
  EXPECT_GT(pixelsNear(png, runColor(0)), 300);
  EXPECT_GT(pixelsNear(png, runColor(1)), 300);
}

TEST(SaveFigure, ReplacesAnExistingFile) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("control.png");
  {
    QFile old(path);
    ASSERT_TRUE(old.open(QIODevice::WriteOnly));
    old.write("not an image");
  }
  QString error;
  ASSERT_TRUE(saveFigure(Figure::Control, {{&adaptiveRun(), "adaptive"}}, ImageFormat::Png, path, 640, 480, &error))
      << error.toStdString();
  EXPECT_EQ(QImage(path).size(), QSize(640, 480));
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
}

TEST(SaveFigure, MissingDirectoryFailsNamingThePath) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("no/such/dir/trajectory.png");
  for (ImageFormat format : {ImageFormat::Png, ImageFormat::Svg, ImageFormat::Pdf}) {
    QString error;
    EXPECT_FALSE(saveFigure(Figure::Trajectory, {{&adaptiveRun(), "adaptive"}}, format, path, 400, 300, &error));
    EXPECT_TRUE(error.contains(path)) << error.toStdString();
    EXPECT_FALSE(QFileInfo::exists(path));
  }
  EXPECT_TRUE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty());
}

TEST(SaveFigure, TargetThatIsADirectoryFailsAndLeavesNoPartialFile) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("phase.svg");
  ASSERT_TRUE(QDir(dir.path()).mkdir("phase.svg"));
  for (ImageFormat format : {ImageFormat::Png, ImageFormat::Svg, ImageFormat::Pdf}) {
    QString error;
    EXPECT_FALSE(saveFigure(Figure::Phase, {{&adaptiveRun(), "adaptive"}}, format, path, 400, 300, &error));
    EXPECT_TRUE(error.contains(path)) << error.toStdString();
  }
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
            QStringList{"phase.svg"});
  EXPECT_TRUE(QFileInfo(path).isDir());
}

TEST(SaveFigure, ReadOnlyDirectoryFailsAndLeavesNoPartialFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only directories";
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  ASSERT_TRUE(QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner));
  const QString path = dir.filePath("error.pdf");
  for (ImageFormat format : {ImageFormat::Png, ImageFormat::Svg, ImageFormat::Pdf}) {
    QString error;
    EXPECT_FALSE(saveFigure(Figure::Error, {{&adaptiveRun(), "adaptive"}}, format, path, 400, 300, &error));
    EXPECT_TRUE(error.contains(path)) << error.toStdString();
  }
  EXPECT_TRUE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty());
  QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
}

TEST(SaveFigure, InvalidSizeFails) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("u.png");
  QString error;
  EXPECT_FALSE(saveFigure(Figure::Control, {{&adaptiveRun(), "adaptive"}}, ImageFormat::Png, path, 0, 300, &error));
  EXPECT_TRUE(error.contains(path));
  EXPECT_FALSE(QFileInfo::exists(path));
}

// ---- event labels ----------------------------------------------------------------------

// The rect on screen of a label as QCustomPlot draws it (its corners, rotated).
QRectF boxOf(QCPItemText* t) {
  QPolygonF corners;
  for (QCPItemAnchor* a : {t->topLeft, t->topRight, t->bottomRight, t->bottomLeft}) corners << a->pixelPosition();
  return corners.boundingRect();
}

std::vector<QCPItemText*> shownEventLabels(QCustomPlot& plot) {
  std::vector<QCPItemText*> labels;
  for (int i = 0; i < plot.itemCount(); ++i)
    if (auto* t = qobject_cast<QCPItemText*>(plot.item(i)); t && t->property(kEventLabelProp).isValid() && eventLabelShown(t))
      labels.push_back(t);
  return labels;
}

// Events a teacher adds in a lecture: a kick and a damping change 10 ms apart (their lines
// a pixel or two apart), five keys at once, and a load from t = 0 (its line on the axis).
const RunRecord& eventfulRun() {
  static const RunRecord run = presetRun(
      "paper-L5-adaptive",
      {{"duration_s", "2"},
       {"events", R"([{"t_s": 1.0, "set": {"plant.b2": 20}},
                     {"t_s": 1.5, "set": {"plant.m": 3, "controller.lambda_a": 0.5, "model.k": 120,
                                           "controller.Lambda_per_s": 3, "noise_amplitude": 0.01}}])"},
       {"disturbance", R"([{"kind": "pulse", "t_s": 1.01, "width_s": 0.05, "amplitude": 400},
                          {"kind": "step", "t_s": 0, "amplitude": 5}])"}});
  return run;
}

TEST(EventLabels, NameTheKeysBySymbolAndUnitAndTheKickByItsForceAndWidth) {
  const auto marks = eventMarks(eventfulRun().scenario);
  ASSERT_EQ(marks.size(), 4u);
  EXPECT_EQ(marks[0].second, QStringList{"load 5 N"});
  EXPECT_EQ(marks[1].second, QStringList{"b₂ = 20 N·s/m"});  // van der Pol's damping, as the help writes it
  EXPECT_EQ(marks[2].second, QStringList{"kick 400 N · 50 ms"});
  ASSERT_EQ(marks[3].second.size(), 5);
  for (const QString& key : {QStringLiteral("m = 3 kg"), QStringLiteral("λₐ = 0.5"), QString::fromUtf8("k\u0302 = 120 N/m")})
    EXPECT_TRUE(marks[3].second.contains(key)) << key.toStdString() << " not in " << marks[3].second.join("; ").toStdString();
  // A pendulum's kick is a torque.
  const Scenario pendulum = applyOverrides(presetScenario("beyond-pendulum-step"),
                                           {{"disturbance", R"([{"kind": "pulse", "t_s": 1, "width_s": 0.02, "amplitude": 3}])"}});
  EXPECT_EQ(eventMarks(pendulum).back().second, QStringList{"kick 3 N·m · 20 ms"});
}

// At any size every label lies inside the plot's axis rect, two labels never overlap, and a
// label too long for the rect is shortened at a word boundary, keeping its beginning.
TEST(EventLabels, StayInsideTheAxisRectDoNotOverlapAndShortenAtWords) {
  for (const QSize size : {QSize(320, 190), QSize(480, 260), QSize(1600, 1000)}) {
    SCOPED_TRACE(QStringLiteral("%1 × %2").arg(size.width()).arg(size.height()).toStdString());
    QCustomPlot plot;
    plot.resize(size);
    plot.setViewport(QRect(QPoint(0, 0), size));  // a hidden widget gets its resize event only when shown
    setupFigure(plot, Figure::Trajectory, {"adaptive"});
    setFigureData(plot, Figure::Trajectory, 0, eventfulRun());
    plot.replot();
    const QRectF rect = plot.axisRect()->rect();
    const auto labels = shownEventLabels(plot);
    EXPECT_EQ(labels.size(), 4u);
    bool shortened = false;
    for (QCPItemText* t : labels) {
      const QRectF box = boxOf(t);
      const QString full = t->property(kEventLabelProp).toString();
      EXPECT_TRUE(rect.adjusted(-0.5, -0.5, 0.5, 0.5).contains(box))
          << t->text().toStdString() << " at " << box.x() << "," << box.y() << " " << box.width() << "×" << box.height()
          << " outside " << rect.x() << "," << rect.y() << " " << rect.width() << "×" << rect.height();
      if (t->text() != full) {
        shortened = true;
        ASSERT_TRUE(t->text().endsWith(QChar(0x2026))) << t->text().toStdString();
        const QString kept = t->text().chopped(1);
        EXPECT_TRUE(full.startsWith(kept)) << t->text().toStdString();
        EXPECT_TRUE(full.at(kept.size()) == QLatin1Char(' ') || full.at(kept.size()) == QLatin1Char(';'))
            << "cut inside a word: " << t->text().toStdString();
      }
    }
    for (std::size_t i = 0; i < labels.size(); ++i)
      for (std::size_t j = i + 1; j < labels.size(); ++j) {
        const QRectF overlap = boxOf(labels[i]).intersected(boxOf(labels[j]));
        EXPECT_TRUE(overlap.width() < 0.5 || overlap.height() < 0.5)
            << labels[i]->text().toStdString() << " overlaps " << labels[j]->text().toStdString();
      }
    // A label is whole where its text fits the rect's height, shortened where it does not;
    // the five keys of t = 1.5 s (about 300 px) are longer than the smallest plot is tall.
    bool tooLong = false;
    for (QCPItemText* t : labels) {
      const QString full = t->property(kEventLabelProp).toString();
      const double length = QFontMetricsF(t->font()).horizontalAdvance(full) + t->padding().left() + t->padding().right();
      tooLong = tooLong || length > rect.height();
      if (length + 12 < rect.height()) EXPECT_EQ(t->text(), full);
    }
    EXPECT_EQ(shortened, tooLong) << "axis rect " << rect.height() << " px tall";
    if (size.height() >= 1000) EXPECT_FALSE(shortened);
    if (size.height() < 200) EXPECT_TRUE(tooLong) << "axis rect " << rect.height() << " px tall";
  }
}

}  // namespace
}  // namespace fpi::ui

// ---- the buffer figure (ui/buffer_figure.h) -------------------------------------------

namespace {
QStringList bufferTexts(QCustomPlot& plot) {
  QStringList out;
  for (auto* e : plot.findChildren<QCPTextElement*>()) out << e->text();
  return out;
}
bool anyContains(const QStringList& list, const QString& part) {
  for (const QString& s : list)
    if (s.contains(part)) return true;
  return false;
}
}  // namespace

// docs/method.md §2 step 6: before the buffer holds L real samples X = D and no rotation is made;
// afterwards the figure draws the plane, wide (beside the buffers) or tall (below them).
TEST(BufferFigure, SaysWhenThereIsNoRotationYetAndLaysOutBySize) {
  fpi::Scenario s = fpi::presetScenario("paper-L5-adaptive");
  s.duration_s = 0.05;
  fpi::BufferReplay replay;
  const auto early = replay.at(s, 2);  // L = 5: cycles 0 … 3 hold fewer than L samples
  const auto later = replay.at(s, 40);
  ASSERT_TRUE(early && later);
  for (QSize size : {QSize(1200, 800), QSize(420, 640)}) {
    QCustomPlot plot;
    plot.resize(size);
    fpi::ui::drawBufferFigure(plot, {&*early, s.cycleTime_s, 0, {}, {}});
    plot.replot(QCustomPlot::rpImmediateRefresh);
    EXPECT_TRUE(anyContains(bufferTexts(plot), "does not hold L samples yet")) << size.width();
    EXPECT_EQ(plot.findChild<QCPAxisRect*>("bufferPlane"), nullptr);
    fpi::ui::drawBufferFigure(plot, {&*later, s.cycleTime_s, 0, {}, {}});
    plot.replot(QCustomPlot::rpImmediateRefresh);
    auto* plane = plot.findChild<QCPAxisRect*>("bufferPlane");
    ASSERT_NE(plane, nullptr);
    const QRect buffers = plot.axisRect(0)->outerRect(), drawn = plane->outerRect();
    if (size.width() > size.height()) EXPECT_GE(drawn.left(), buffers.right()) << "beside";
    else EXPECT_GE(drawn.top(), buffers.bottom()) << "below";
    // Equal scales: a unit length is as long across as up.
    const double across = plane->axis(QCPAxis::atBottom)->coordToPixel(1) - plane->axis(QCPAxis::atBottom)->coordToPixel(0);
    const double up = plane->axis(QCPAxis::atLeft)->coordToPixel(0) - plane->axis(QCPAxis::atLeft)->coordToPixel(1);
    EXPECT_NEAR(across, up, 1.0);
    EXPECT_GT(across, 50);
    EXPECT_EQ(plot.graphCount(), 4);  // W, F, D, X
  }
  // No cycle yet: says so, draws nothing, and still exports.
  QCustomPlot plot;
  plot.resize(600, 400);
  fpi::ui::drawBufferFigure(plot, {});
  EXPECT_TRUE(anyContains(bufferTexts(plot), "No cycle computed yet"));
  EXPECT_EQ(plot.graphCount(), 0);
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  QString error;
  EXPECT_TRUE(fpi::ui::saveBufferFigure({}, fpi::ui::ImageFormat::Png, dir.filePath("b.png"), 600, 400, &error))
      << error.toStdString();
  EXPECT_EQ(QImage(dir.filePath("b.png")).size(), QSize(600, 400));
}

// ---- Wide dashed lines (ui/dashed_lines.h) ------------------------------------------

namespace fpi::ui {
namespace {

// A white image with `draw` done on it, antialiased.
QImage drawnImage(const std::function<void(QCPPainter&)>& draw) {
  QImage image(640, 360, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  QCPPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing, true);
  draw(painter);
  painter.end();
  return image;
}

// How much ink: the sum of (255 − grey) over the pixels.
double inkOf(const QImage& image) {
  double ink = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) ink += 255 - qGray(image.pixel(x, y));
  return ink;
}

// The mean absolute difference of the two images' ink over 8 × 8 blocks, as a fraction of
// the first image's mean ink per block: where the ink lies, not pixel by pixel.
double blockDifference(const QImage& a, const QImage& b) {
  double difference = 0, total = 0;
  for (int by = 0; by < a.height(); by += 8)
    for (int bx = 0; bx < a.width(); bx += 8) {
      double inkA = 0, inkB = 0;
      for (int y = by; y < std::min(by + 8, a.height()); ++y)
        for (int x = bx; x < std::min(bx + 8, a.width()); ++x) {
          inkA += 255 - qGray(a.pixel(x, y));
          inkB += 255 - qGray(b.pixel(x, y));
        }
      difference += std::abs(inkA - inkB);
      total += inkA;
    }
  return total > 0 ? difference / total : 1.0;
}

QVector<QPointF> sineLine() {
  QVector<QPointF> points;
  for (int i = 0; i <= 600; ++i) points << QPointF(20 + i, 180 - 120 * std::sin(i / 60.0));
  return points;
}

// A noisy signal: every point jumps by up to ±60 px (a fixed linear congruential sequence).
QVector<QPointF> zigzagLine() {
  QVector<QPointF> points;
  std::uint32_t state = 12345;
  for (int i = 0; i <= 400; ++i) {
    state = state * 1664525u + 1013904223u;
    points << QPointF(20 + 1.5 * i, 180 + 120 * std::sin(i / 40.0) + ((state >> 8) % 121) - 60.0);
  }
  return points;
}

}  // namespace

// The dashes cut along the line and drawn as solid lines put the ink where Qt's own dashes
// put it: the same dash lengths and gaps, from the same start, along a smooth curve and a
// noisy one, for each wide non-solid style the figures use (the pen's caps on every dash).
TEST(DashedLines, WideDashesAreDrawnWhereQtDrawsThem) {
  const QVector<QPointF> nanGap = [] {
    QVector<QPointF> p = sineLine();
    p[300] = QPointF(qQNaN(), qQNaN());  // two polylines: the pattern starts again after the gap
    return p;
  }();
  struct Case {
    const char* what;
    QVector<QPointF> points;
    double tolerance;  // of the block difference
  };
  const Case cases[] = {{"sine", sineLine(), 0.06}, {"sine with a gap", nanGap, 0.06}, {"zigzag", zigzagLine(), 0.15}};
  for (const Qt::PenStyle style : {Qt::DashLine, Qt::DotLine, Qt::DashDotLine}) {
    for (const double width : {1.5, 2.0, 3.0, 4.0}) {
      const QPen pen(QColor(20, 20, 20), width, style);
      for (const Case& c : cases) {
        const QImage qt = drawnImage([&](QCPPainter& painter) {
          painter.setPen(pen);
          int start = 0;  // Qt draws each polyline between the gaps, as QCustomPlot does
          for (int i = 0; i <= c.points.size(); ++i)
            if (i == c.points.size() || std::isnan(c.points[i].x())) {
              painter.drawPolyline(c.points.constData() + start, i - start);
              start = i + 1;
            }
        });
        const QImage ours = drawnImage([&](QCPPainter& painter) {
          painter.setPen(pen);
          ASSERT_TRUE(drawsDashesAsLines(painter));
          drawDashesAsLines(painter, c.points);
        });
        const double inkQt = inkOf(qt), inkOurs = inkOf(ours);
        SCOPED_TRACE(std::string(c.what) + ", style " + std::to_string(static_cast<int>(style)) + ", width " +
                     std::to_string(width));
        EXPECT_GT(inkQt, 1000.0);
        EXPECT_NEAR(inkOurs / inkQt, 1.0, c.tolerance);
        EXPECT_LT(blockDifference(qt, ours), c.tolerance);
        // A solid line is not what the dashes are: the comparison can tell them apart.
        const QImage solid = drawnImage([&](QCPPainter& painter) {
          painter.setPen(QPen(pen.color(), width));
          painter.drawPolyline(c.points.constData(), 300);
          painter.drawPolyline(c.points.constData() + 301, static_cast<int>(c.points.size()) - 301);
        });
        if (std::string(c.what) != "zigzag") EXPECT_GT(blockDifference(qt, solid), 3 * c.tolerance);
      }
    }
  }
}

// One-pixel, solid and vector (SVG, PDF) drawing keep Qt's way; a diverged run's far-off
// points only move the pattern on (the drawing ends, and draws inside the image only).
TEST(DashedLines, OnlyWideDashesOnPixelsAreCutAndFarOffPointsEndTheirDrawing) {
  QImage image(100, 100, QImage::Format_ARGB32_Premultiplied);
  QCPPainter painter(&image);
  painter.setPen(QPen(Qt::black, 2.0, Qt::DashLine));
  EXPECT_TRUE(drawsDashesAsLines(painter));
  painter.setPen(QPen(Qt::black, 1.0, Qt::DashLine));
  EXPECT_FALSE(drawsDashesAsLines(painter));  // QCustomPlot's cosmetic pen: Qt dashes it fast
  painter.setPen(QPen(Qt::black, 2.0, Qt::SolidLine));
  EXPECT_FALSE(drawsDashesAsLines(painter));
  painter.setPen(QPen(Qt::black, 2.0, Qt::DotLine));
  painter.setMode(QCPPainter::pmVectorized);
  EXPECT_FALSE(drawsDashesAsLines(painter));
  painter.end();

  const QImage far = drawnImage([](QCPPainter& painter) {
    painter.setPen(QPen(Qt::black, 2.0, Qt::DashLine));
    drawDashesAsLines(painter, {QPointF(10, 10), QPointF(300, 10), QPointF(1e300, 1e300), QPointF(-1e300, 50),
                                QPointF(10, 200), QPointF(300, 200)});
  });
  const QImage near = drawnImage([](QCPPainter& painter) {
    painter.setPen(QPen(Qt::black, 2.0, Qt::DashLine));
    painter.drawLine(QPointF(10, 10), QPointF(300, 10));
  });
  // The first stretch is dashed (less ink than a solid line), and is drawn.
  double firstRow = 0;
  for (int y = 6; y < 15; ++y)
    for (int x = 0; x < 320; ++x) firstRow += 255 - qGray(far.pixel(x, y));
  EXPECT_GT(firstRow, 0.4 * inkOf(near));
  EXPECT_LT(firstRow, 1.2 * inkOf(near));
}

// The figures' graphs and the phase portrait's curve draw wide dashes this way: the deformed
// q̈ of three controllers (dashed) in a presentation's scaled pen.
TEST(DashedLines, TheFiguresCurvesDrawThem) {
  QCustomPlot plot;
  plot.resize(800, 500);
  setupFigure(plot, Figure::Accelerations, {"non-adaptive", "abstract rotation", "RFPT"});
  int dashed = 0;
  for (int i = 0; i < plot.graphCount(); ++i) {
    EXPECT_NE(dynamic_cast<DashedGraph*>(plot.graph(i)), nullptr) << i;
    if (plot.graph(i)->pen().style() == Qt::DashLine) ++dashed;
  }
  EXPECT_EQ(dashed, 3);  // the deformed q̈ of each controller

  // The buffer view: a buffer of L = 1000 whose desired values jump across the plot (the
  // monkey's seed 100, after a mutated scenario: 254 ms for one drawing of the view).
  Scenario s = presetScenario("paper-L5-noise-adaptive");
  s.bufferLength = 1000;
  s.duration_s = 1.1;
  BufferReplay replay;
  auto cycle = replay.at(s, 1003);
  ASSERT_TRUE(cycle);
  for (std::size_t j = 0; j < cycle->buffers.desired.size(); ++j) cycle->buffers.desired[j] = j % 2 ? 1e10 : -1e10;
  QCustomPlot buffers;
  buffers.resize(436, 773);
  drawBufferFigure(buffers, {&*cycle, s.cycleTime_s, 0, {}, {}}, 2 * kLivePenWidth, 2.0);
  int wideDashed = 0;
  for (int i = 0; i < buffers.graphCount(); ++i) {
    EXPECT_NE(dynamic_cast<DashedGraph*>(buffers.graph(i)), nullptr) << i;
    if (buffers.graph(i)->pen().style() != Qt::SolidLine && buffers.graph(i)->pen().widthF() > 1) ++wideDashed;
  }
  EXPECT_EQ(wideDashed, 2);  // D (dashed) and X (dotted)
}

}  // namespace fpi::ui

namespace fpi::ui {

// A polyline drawn longer than 40 plot sizes takes a one-pixel pen when it is drawn (the
// buffer view's solid F of a jumping buffer of L = 1000 took 465 ms at 1.5 px), and the
// buffer view draws at most about one marker per 14 px across (L = 100 000: 0.45 s).
TEST(DashedLines, ALineDrawnLongTakesOnePixelAndBufferMarkersFitAcross) {
  EXPECT_DOUBLE_EQ(drawnLength({QPointF(0, 0), QPointF(3, 4), QPointF(qQNaN(), 0), QPointF(10, 10), QPointF(10, 0)}),
                   7.0 + 10.0);  // |dx| + |dy|, nothing across the gap
  EXPECT_DOUBLE_EQ(drawnLengthLimit(QRect(0, 0, 300, 100)), 40.0 * 200);
  {
    QCustomPlot axes;
    axes.resize(400, 300);
    axes.replot(QCustomPlot::rpImmediateRefresh);  // lays out the axis rect
    const QRect rect = axes.axisRect()->rect();
    QVector<QPointF> zigzag, shortLine{QPointF(10, 10), QPointF(200, 100)};
    for (int i = 0; i < 400; ++i) zigzag << QPointF(rect.left() + i, i % 2 ? rect.top() : rect.bottom());
    ASSERT_GT(drawnLength(zigzag), drawnLengthLimit(rect));
    QImage image(400, 300, QImage::Format_ARGB32_Premultiplied);
    QCPPainter painter(&image);
    painter.setPen(QPen(Qt::black, 2.0, Qt::SolidLine));
    EXPECT_FALSE(drawsLineItself(painter, shortLine, axes.xAxis));
    EXPECT_EQ(painter.pen().widthF(), 2.0);
    EXPECT_FALSE(drawsLineItself(painter, zigzag, axes.xAxis));  // solid: QCustomPlot draws it, one pixel wide
    EXPECT_EQ(painter.pen().widthF(), 1.0);
    painter.setPen(QPen(Qt::black, 2.0, Qt::DashLine));
    EXPECT_TRUE(drawsLineItself(painter, shortLine, axes.xAxis));
    EXPECT_FALSE(drawsLineItself(painter, zigzag, axes.xAxis));  // one pixel: Qt's cosmetic dashes
    EXPECT_EQ(painter.pen().widthF(), 1.0);
    painter.end();
  }

  Scenario s = presetScenario("paper-L5-noise-adaptive");
  for (const int L : {5, 30, 1000}) {
    s.bufferLength = L;
    s.duration_s = 0.001 * (L + 5) + 0.01;
    BufferReplay replay;
    auto cycle = replay.at(s, L + 3);
    ASSERT_TRUE(cycle);
    QCustomPlot plot;
    plot.resize(436, 773);
    drawBufferFigure(plot, {&*cycle, s.cycleTime_s, 0, {}, {}}, kLivePenWidth, 1.0);
    ASSERT_EQ(plot.graphCount(), 4);
    for (int i = 0; i < plot.graphCount(); ++i) {
      const int drawn = (L + plot.graph(i)->scatterSkip()) / (plot.graph(i)->scatterSkip() + 1);
      if (L <= 30) EXPECT_EQ(plot.graph(i)->scatterSkip(), 0) << L;  // every entry marked
      EXPECT_LE(drawn * 14, 436 + 14 * 2) << L;
    }
  }
}

}  // namespace fpi::ui
