#include "ui/event_markers.h"

#include <map>

#include <QCoreApplication>

#include <qcustomplot.h>

#include "core/keys.h"
#include "core/rules.h"

namespace fpi::ui {

namespace {

constexpr const char* kMarkerProp = "fpiEventMark";

QString number(double v) { return QString::number(v, 'g', 4); }

QString describe(const Disturbance& d) {
  switch (d.kind) {
    case DisturbanceKind::Step:
      return QCoreApplication::translate("fpi::ui::EventMarkers", "step %1 N").arg(number(d.amplitude));
    case DisturbanceKind::Pulse:
      return QCoreApplication::translate("fpi::ui::EventMarkers", "pulse %1 N, %2 ms")
          .arg(number(d.amplitude), number(d.width_s * 1e3));
    case DisturbanceKind::Sine:
      return QCoreApplication::translate("fpi::ui::EventMarkers", "sine %1 N, ω = %2 rad/s")
          .arg(number(d.amplitude), number(d.omega_rad_per_s));
  }
  return {};
}

}  // namespace

std::vector<std::pair<double, QStringList>> eventMarks(const Scenario& s) {
  std::map<double, QStringList> at;
  for (const Event& e : s.events) {
    if (e.t_s >= s.duration_s) continue;  // never takes effect
    for (const Assignment& a : e.set)
      at[e.t_s] << QStringLiteral("%1 = %2").arg(QString::fromStdString(a.key),
                                                 QString::fromStdString(fpi::describe(a.value, false)));
  }
  for (const Disturbance& d : s.disturbance)
    if (d.t_s < s.duration_s) at[d.t_s] << describe(d);
  return {at.begin(), at.end()};
}

void markEvents(QCustomPlot& plot, const Scenario& s, const QFont& font) {
  for (int i = plot.itemCount() - 1; i >= 0; --i)
    if (plot.item(i)->property(kMarkerProp).toBool()) plot.removeItem(i);
  const QColor colour(90, 90, 90);
  for (const auto& [t, what] : eventMarks(s)) {
    auto* line = new QCPItemStraightLine(&plot);
    line->setProperty(kMarkerProp, true);
    line->setPen(QPen(colour, 1.0, Qt::DotLine));
    line->point1->setCoords(t, 0);
    line->point2->setCoords(t, 1);
    line->setClipToAxisRect(true);
    line->setSelectable(false);

    // Read upwards along the line, hanging from the top of the plot.
    auto* label = new QCPItemText(&plot);
    label->setProperty(kMarkerProp, true);
    label->position->setTypeX(QCPItemPosition::ptPlotCoords);
    label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    label->position->setCoords(t, 0.01);
    label->setRotation(-90);
    label->setPositionAlignment(Qt::AlignRight | Qt::AlignBottom);
    label->setPadding(QMargins(3, 1, 3, 1));
    label->setText(what.join(QStringLiteral("; ")));
    QFont small = font;
    small.setPointSizeF(std::max(6.0, font.pointSizeF() * 0.85));
    label->setFont(small);
    label->setColor(colour);
    label->setBrush(QColor(255, 255, 255, 210));  // legible over dense curves
    label->setClipToAxisRect(true);
    label->setSelectable(false);
  }
}

}  // namespace fpi::ui
