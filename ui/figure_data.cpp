// Filling a figure with runs (ui/figures.h): the data of each curve, the ranges of the
// axes, the status line and the marks where a run diverged.
#include "ui/figure_data.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <QCoreApplication>
#include <QPainter>
#include <QPixmap>
#include <QVariant>

#include <qcustomplot.h>

#include "ui/event_markers.h"
#include "ui/figure_text.h"
#include "ui/run_text.h"

namespace fpi::ui {
namespace figure_parts {

int runOf(const QObject* o) {
  const QVariant v = o->property(kRunProp);
  return v.isValid() ? v.toInt() : -1;
}

void updateStatusLine(QCustomPlot& plot) {
  auto* line = dynamic_cast<RunsLine*>(plot.findChild<QCPTextElement*>(QLatin1String(kStatusName)));
  if (!line) return;
  const QStringList labels = plot.property(kLabelsProp).toStringList();
  const QStringList status = plot.property(kStatusProp).toStringList();
  const QVariantList divergedRuns = plot.property(kDivergedProp).toList();
  const int runs = static_cast<int>(labels.size());
  QStringList parts;
  std::vector<RunsLine::Entry> entries;
  bool anyDiverged = false;
  const QColor normal(60, 60, 60), alarm = kVermillion.darker(115);
  const double width = std::max(2.0, 2.0 * plot.property(kPenWidthProp).toDouble());
  for (int i = 0; i < runs; ++i) {
    const bool diverged = divergedRuns.value(i).toBool();
    QString text = status.value(i);
    if (text.isEmpty() && runs < 2) continue;
    if (!labels.value(i).isEmpty()) text = text.isEmpty() ? labels[i] : labels[i] + QStringLiteral(" — ") + text;
    if (text.isEmpty()) continue;
    anyDiverged = anyDiverged || diverged;
    parts << text;
    entries.push_back({text, runs > 1 ? QPen(familyColor(i, 0, runs), width) : QPen(Qt::NoPen), diverged ? alarm : normal});
  }
  line->setEntries(std::move(entries), parts.isEmpty() ? QStringLiteral(" ") : parts.join(QStringLiteral("     ·     ")),
                   anyDiverged ? alarm : normal);
}

namespace {

QCPRange padded(QCPRange r) {
  const double span = r.upper - r.lower;
  const double size = std::max(std::abs(r.lower), std::abs(r.upper));
  if (!(span > 1e-12 * size) || span <= 0) {  // constant (φ ≡ 0 without adaptation)
    const double half = size > 0 ? 0.1 * size : 1.0;
    return {r.center() - half, r.center() + half};
  }
  return {r.lower - 0.05 * span, r.upper + 0.05 * span};
}

}  // namespace

void updateRanges(QCustomPlot& plot, const FigureSpec& fs) {
  std::vector<QCPAbstractPlottable*> drawn;
  for (int i = 0; i < plot.plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot.plottable(i);
    if (runOf(p) < 0 || p->interface1D() == nullptr || p->interface1D()->dataCount() == 0) continue;
    if (fitsAxes(plot, p)) drawn.push_back(p);
  }
  QCPRange keys, values;
  bool haveKeys = false, haveValues = false;
  for (const QCPAbstractPlottable* p : drawn) {
    bool found = false;
    QCPRange k, v;
    if (const QVariant kr = p->property(kKeyRangeProp), vr = p->property(kValueRangeProp); kr.isValid() && vr.isValid()) {
      k = kr.value<QCPRange>(), v = vr.value<QCPRange>();  // kept up to date by fill(): no rescan
      found = true;
    } else {
      v = p->getValueRange(found);
    }
    if (found) {
      values = haveValues ? QCPRange(std::min(values.lower, v.lower), std::max(values.upper, v.upper)) : v;
      haveValues = true;
    }
    if (!p->property(kKeyRangeProp).isValid()) k = p->getKeyRange(found);
    if (found) {
      keys = haveKeys ? QCPRange(std::min(keys.lower, k.lower), std::max(keys.upper, k.upper)) : k;
      haveKeys = true;
    }
  }
  if (fs.parametric) {
    plot.xAxis->setRange(haveKeys ? padded(keys) : QCPRange(-1, 1));
  } else {
    double duration = 0;
    for (const QVariant& d : plot.property(kDurationProp).toList()) duration = std::max(duration, d.toDouble());
    plot.xAxis->setRange(0, duration > 0 ? duration : 1.0);
  }
  plot.yAxis->setRange(haveValues ? padded(values) : QCPRange(-1, 1));

  // Each divergence note sits on the side of its line with more room in the shown range.
  const QCPRange shown = plot.xAxis->range();
  for (int i = 0; i < plot.itemCount(); ++i) {
    auto* note = qobject_cast<QCPItemText*>(plot.item(i));
    if (!note || !note->property(kDivergenceNoteProp).isValid()) continue;
    const bool rightOfLine = note->property(kDivergenceNoteProp).toDouble() < shown.lower + 0.6 * shown.size();
    note->setPositionAlignment(Qt::AlignTop | (rightOfLine ? Qt::AlignLeft : Qt::AlignRight));
  }
}

}  // namespace figure_parts

using namespace figure_parts;

bool fitsAxes(QCustomPlot& plot, const QCPAbstractPlottable* p) {
  const int run = runOf(p);
  if (run < 0 || p->property(kNominalProp).toBool()) return true;
  const QVariantList diverged = plot.property(kDivergedProp).toList();
  if (!diverged.value(run).toBool()) return true;
  // A healthy twin: a run that did not diverge and draws more than a constant here (the
  // non-adaptive φ ≡ 0 leaves the axes to the adaptive run, diverged or not).
  for (int i = 0; i < plot.plottableCount(); ++i) {
    const QCPAbstractPlottable* q = plot.plottable(i);
    const int r = runOf(q);
    if (r < 0 || r == run || q->property(kNominalProp).toBool() || diverged.value(r).toBool()) continue;
    const QVariant range = q->property(kValueRangeProp);
    if (range.isValid() && range.value<QCPRange>().size() > 0) return false;
  }
  return true;
}

namespace {

// A diverged run gets a vertical line where it stopped, so the early end cannot be missed.
void markDivergence(QCustomPlot& plot, int index, const RunRecord& run, const QString& label, const QFont& font) {
  if (run.outcome.status != RunStatus::Diverged || !run.outcome.divergedAt_s) return;
  const double t = *run.outcome.divergedAt_s;
  const QColor colour = runColor(index);

  auto* line = new QCPItemStraightLine(&plot);
  line->setProperty(kRunProp, index);
  line->setPen(QPen(colour, 1.0, Qt::DashDotLine));
  line->point1->setCoords(t, 0);
  line->point2->setCoords(t, 1);
  line->setClipToAxisRect(true);

  // The note sits below the notes of earlier runs, on the side of the line with more room
  // (updateRanges chooses it once the range is known).
  auto* note = new QCPItemText(&plot);
  note->setProperty(kRunProp, index);
  note->setProperty(kDivergenceNoteProp, t);
  note->position->setTypeX(QCPItemPosition::ptPlotCoords);
  note->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
  note->position->setCoords(t, 0.02 + 0.06 * index);
  note->setPositionAlignment(Qt::AlignTop | Qt::AlignLeft);
  note->setPadding(QMargins(6, 2, 6, 2));
  const QString when =
      QCoreApplication::translate("fpi::ui::Figures", "diverged at t = %1 s").arg(QString::number(t, 'g', 6));
  note->setText(label.isEmpty() ? when : label + QLatin1Char(' ') + when);
  note->setFont(font);
  note->setColor(colour);
  note->setBrush(QBrush(Qt::white));
  note->setClipToAxisRect(true);
}

// The rows of a graph (QCPGraphData) or a curve (QCPCurveData, whose sort key is the row
// number, so appended rows always come after).
template <class Data>
void store(QCPAbstractPlottable* p, const QVector<Data>& points, bool replace) {
  using Plottable = std::conditional_t<std::is_same_v<Data, QCPCurveData>, QCPCurve, QCPGraph>;
  auto* plottable = qobject_cast<Plottable*>(p);
  if (!plottable) return;
  if (replace)
    plottable->data()->set(points, /*alreadySorted=*/true);
  else
    plottable->data()->add(points, /*alreadySorted=*/true);
}

// A dot of the curve's colour, drawn once into a pixmap: tens of thousands of them are
// blitted in a few milliseconds where as many painted discs took a fifth of a second.
// Vector exports get painted discs instead (savePlot).
QCPScatterStyle dotStyle(const QColor& colour, double diameter) {
  const int side = static_cast<int>(std::ceil(diameter)) + 2;
  QPixmap pixmap(side, side);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(Qt::NoPen);
  painter.setBrush(colour);
  painter.drawEllipse(QPointF(side / 2.0, side / 2.0), diameter / 2, diameter / 2);
  painter.end();
  QCPScatterStyle style(pixmap);
  style.setSize(diameter);
  return style;
}

void fill(QCustomPlot& plot, Figure f, int index, const RunRecord& run, std::size_t fromRow, bool replace) {
  if (plot.property(kFigureProp).toInt() != static_cast<int>(f) + 1) {
    qWarning("fpi::ui: figure data for a plot that was set up for another figure");
    return;
  }
  QStringList labels = plot.property(kLabelsProp).toStringList();
  if (index < 0 || index >= labels.size()) {
    qWarning("fpi::ui: figure data for run %d of %d", index, int(labels.size()));
    return;
  }
  const FigureSpec& fs = spec(f);
  const Recording& rec = run.recording;
  const std::size_t rows = rec.size();
  fromRow = replace ? 0 : std::min(fromRow, rows);

  int nominalSource = plot.property(kNominalSourceProp).isValid() ? plot.property(kNominalSourceProp).toInt() : index;
  bool nominalMoves = false;
  if (index != nominalSource && plot.property(kDivergedProp).toList().value(nominalSource).toBool()) {
    for (int i = 0; i < plot.plottableCount(); ++i)
      if (QCPAbstractPlottable* p = plot.plottable(i); p->property(kNominalProp).toBool()) {
        nominalMoves = static_cast<std::size_t>(p->interface1D()->dataCount()) < rows;
        break;
      }
    if (nominalMoves) nominalSource = index;
  }
  plot.setProperty(kNominalSourceProp, nominalSource);

  // A decimated recording (a long run) holds a few rows per time bucket, far apart in time:
  // joined by lines they would draw chords across the phase portrait. Its points are
  // true states of the run, so they are drawn as dots.
  const bool sampled = rows > 1 && std::llround((rec[C::t].back() - rec[C::t].front()) / run.scenario.cycleTime_s) + 1 >
                                       static_cast<long long>(rows);

  for (int i = 0; i < plot.plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot.plottable(i);
    const bool nominal = p->property(kNominalProp).toBool();
    if (nominal ? index != nominalSource : runOf(p) != index) continue;
    if (auto* curve = qobject_cast<QCPCurve*>(p)) {
      curve->setLineStyle(sampled ? QCPCurve::lsNone : QCPCurve::lsLine);
      curve->setScatterStyle(sampled ? dotStyle(p->pen().color(), nominal ? 2.5 : 3.5)
                                     : QCPScatterStyle(QCPScatterStyle::ssNone));
    }
    const bool replaceHere = replace || (nominal && nominalMoves);
    const std::size_t from = replaceHere ? 0 : fromRow;
    const SeriesSpec& s = fs.series[p->property(kSeriesProp).toUInt()];
    const std::vector<double>& key = rec[s.key];
    const std::vector<double>& value = rec[s.kind == Value::TrackingError ? C::qN : s.value];
    const std::vector<double>& subtrahend = rec[C::q];
    auto valueAt = [&](std::size_t r) {
      return s.kind == Value::TrackingError ? value[r] - subtrahend[r] : value[r];
    };
    // The ranges grow with the appended points only (O(new points) per append).
    QCPRange keys, values;
    bool have = !replaceHere && p->property(kKeyRangeProp).isValid() && p->property(kValueRangeProp).isValid();
    if (have) keys = p->property(kKeyRangeProp).value<QCPRange>(), values = p->property(kValueRangeProp).value<QCPRange>();
    auto extend = [&](double k, double v) {
      if (!have) {
        keys = {k, k}, values = {v, v};
        have = true;
        return;
      }
      keys.lower = std::min(keys.lower, k), keys.upper = std::max(keys.upper, k);
      values.lower = std::min(values.lower, v), values.upper = std::max(values.upper, v);
    };
    if (fs.parametric) {
      QVector<QCPCurveData> points;
      points.reserve(static_cast<qsizetype>(rows - from));
      for (std::size_t r = from; r < rows; ++r) {
        const double k = key[r], v = valueAt(r);
        if (std::isfinite(k) && std::isfinite(v)) {
          points.append(QCPCurveData(static_cast<double>(r), k, v));
          extend(k, v);
        }
      }
      store(p, points, replaceHere);
    } else {
      QVector<QCPGraphData> points;
      points.reserve(static_cast<qsizetype>(rows - from));
      for (std::size_t r = from; r < rows; ++r) {
        const double k = key[r], v = valueAt(r);
        if (std::isfinite(k) && std::isfinite(v)) {
          points.append(QCPGraphData(k, v));
          extend(k, v);
        }
      }
      store(p, points, replaceHere);
    }
    p->setProperty(kKeyRangeProp, have ? QVariant::fromValue(keys) : QVariant());
    p->setProperty(kValueRangeProp, have ? QVariant::fromValue(values) : QVariant());
  }

  QStringList status = plot.property(kStatusProp).toStringList();
  status[index] = statusText(run);
  plot.setProperty(kStatusProp, status);
  QVariantList durations = plot.property(kDurationProp).toList();
  // A run that diverged covers only its computed cycles: alone, it is shown up to just past
  // the point where it stopped rather than as a sliver at the start of its duration.
  durations[index] = run.outcome.status == RunStatus::Diverged && run.outcome.divergedAt_s
                         ? std::max(1.05 * *run.outcome.divergedAt_s, 10 * run.scenario.cycleTime_s)
                         : run.scenario.duration_s;
  plot.setProperty(kDurationProp, durations);
  QVariantList diverged = plot.property(kDivergedProp).toList();
  diverged[index] = run.outcome.status == RunStatus::Diverged;
  plot.setProperty(kDivergedProp, diverged);

  updateStatusLine(plot);
  for (int i = plot.itemCount() - 1; i >= 0; --i)
    if (runOf(plot.item(i)) == index) plot.removeItem(i);
  const QString noteLabel = labels.size() > 1 ? labels[index] : QString();
  const QFont noteFont = plot.legend ? plot.legend->font() : plot.font();
  if (!fs.parametric) markDivergence(plot, index, run, noteLabel, noteFont);
  if (!fs.parametric && index == 0) markEvents(plot, run.scenario, noteFont);  // the variants share them
  if (index == 0) {  // the variants share the plant, and so its units
    plot.xAxis->setLabel(axisLabel(fs.keyQuantity, fs.keyUnitOf, run.scenario.plant.kind));
    plot.yAxis->setLabel(axisLabel(fs.valueQuantity, fs.valueUnitOf, run.scenario.plant.kind));
  }
  if (f == Figure::Rotation) {  // a flat φ ≡ 0 is no drawing fault: the legend says why
    const bool none = !run.scenario.controller.adaptive;
    for (int i = 0; i < plot.plottableCount(); ++i) {
      QCPAbstractPlottable* p = plot.plottable(i);
      if (runOf(p) != index) continue;
      const QString base = p->property(kBaseNameProp).toString();
      p->setName(none ? base + QCoreApplication::translate("fpi::ui::Figures", " ≡ 0: no rotation without adaptation")
                      : base);
    }
  }
  updateRanges(plot, fs);
}

}  // namespace

int plottableRun(const QCPAbstractPlottable* p) { return p ? runOf(p) : -1; }
int plottableChannel(const QCPAbstractPlottable* p) {
  const QVariant v = p ? p->property(kSeriesProp) : QVariant();
  return v.isValid() ? static_cast<int>(v.toUInt()) : -1;
}
bool plottableIsNominal(const QCPAbstractPlottable* p) { return p && p->property(kNominalProp).toBool(); }

int itemRun(const QCPAbstractItem* item) { return item ? runOf(item) : -1; }

QString statusText(const RunRecord& run) {
  auto num = [](double x) { return QString::number(x, 'g', 6); };
  const RunOutcome& o = run.outcome;
  switch (o.status) {
    case RunStatus::Running: {  // still computing, or stopped early (the reason says by whom)
      const auto& t = run.recording[C::t];
      const QString at = num(t.empty() ? 0.0 : t.back()), of = num(run.scenario.duration_s);
      if (const QString why = reasonText(o); !why.isEmpty())
        return QCoreApplication::translate("fpi::ui::Figures", "stopped at t = %1 s of %2 s (%3)").arg(at, of, why);
      return QCoreApplication::translate("fpi::ui::Figures", "running: t = %1 s of %2 s").arg(at, of);
    }
    case RunStatus::Ok:
      return QCoreApplication::translate("fpi::ui::Figures", "completed, T = %1 s (%2 cycles)")
          .arg(num(run.scenario.duration_s))
          .arg(o.steps);
    case RunStatus::Diverged: {
      QString s = QCoreApplication::translate("fpi::ui::Figures", "diverged at t = %1 s")
                      .arg(num(o.divergedAt_s.value_or(0.0)));
      if (const QString why = reasonText(o); !why.isEmpty()) s += QStringLiteral(": ") + why;
      return s;
    }
  }
  return {};
}

void setFigureData(QCustomPlot& plot, Figure f, int index, const RunRecord& run) {
  fill(plot, f, index, run, 0, /*replace=*/true);
}

void appendFigureData(QCustomPlot& plot, Figure f, int index, const RunRecord& run, std::size_t fromRow) {
  fill(plot, f, index, run, fromRow, /*replace=*/false);
}

}  // namespace fpi::ui
