#include "ui/event_markers.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include <QCoreApplication>
#include <QFontMetrics>

#include <qcustomplot.h>

#include "core/keys.h"
#include "core/plant_kinds.h"
#include "core/rules.h"

namespace fpi::ui {

namespace {

constexpr const char* kMarkerProp = "fpiEventMark";
constexpr const char* kCoreContext = "fpi::keys";  // the texts of core's table (ui/language.h)

QString translated(const char* english) { return QCoreApplication::translate("fpi::ui::EventMarkers", english); }
QString coreTr(const std::string& english) {
  return english.empty() ? QString() : QCoreApplication::translate(kCoreContext, english.c_str());
}
QString number(double v) { return QString::number(v, 'g', 4); }

// A disturbance by what it does to the plant, in the plant kind's unit of force.
QString describe(const Disturbance& d, const QString& force) {
  switch (d.kind) {
    case DisturbanceKind::Step:  // a constant force from t on
      return translated(QT_TRANSLATE_NOOP("fpi::ui::EventMarkers", "load %1 %2")).arg(number(d.amplitude), force);
    case DisturbanceKind::Pulse:  // a force for a short while: a kick
      return translated(QT_TRANSLATE_NOOP("fpi::ui::EventMarkers", "kick %1 %2 · %3 ms"))
          .arg(number(d.amplitude), force, number(d.width_s * 1e3));
    case DisturbanceKind::Sine:
      return translated(QT_TRANSLATE_NOOP("fpi::ui::EventMarkers", "sine force %1 %2 · ω = %3 rad/s"))
          .arg(number(d.amplitude), force, number(d.omega_rad_per_s));
  }
  return {};
}

// A key an event sets, by its symbol and unit from the table of keys ("b₂ = 20 N·s/m").
QString describe(const Assignment& a, const Scenario& s) {
  const KeyRow* row = findKey(a.key, s);
  const QString value = QString::fromStdString(fpi::describe(a.value, false));
  if (!row) return QStringLiteral("%1 = %2").arg(QString::fromStdString(a.key), value);
  if (row->type == ValueType::Boolean && row->key == "controller.adaptive")
    return std::get<bool>(a.value) ? translated(QT_TRANSLATE_NOOP("fpi::ui::EventMarkers", "adaptation on"))
                                   : translated(QT_TRANSLATE_NOOP("fpi::ui::EventMarkers", "adaptation off"));
  const QString name = row->symbol.empty() ? coreTr(row->label) : QString::fromStdString(row->symbol);
  const QString unit = coreTr(channelUnit(row->unit, s.plant.kind));
  if (unit.isEmpty() || row->type != ValueType::Number) return QStringLiteral("%1 = %2").arg(name, value);
  return QStringLiteral("%1 = %2 %3").arg(name, value, unit);
}

// The label of an event line: its text is fitted to the axis rect each time it is drawn
// (the rect's size is known only then), shortened at a word boundary when it is longer
// than the rect is tall, and moved to the other side of its line, or below its neighbour,
// when it would overlap the label of an event close by.
class EventLabel : public QCPItemText {
 public:
  EventLabel(QCustomPlot* plot, double t, QString text) : QCPItemText(plot), t_(t), full_(std::move(text)) {}
  double time() const { return t_; }
  const QString& fullText() const { return full_; }
  bool shown = true;

 protected:
  void draw(QCPPainter* painter) override;

 private:
  double t_;
  QString full_;
};

constexpr int kMargin = 3;  // from the axis rect's top and bottom, and between stacked labels

QFontMetricsF metricsOf(const QCPItemText& l) { return QFontMetricsF(l.font()); }

// The length along the line of `text` in its box (the box of QCPItemText, rotated).
double lengthOf(const QCPItemText& l, const QString& text) {
  const QRectF r = metricsOf(l).boundingRect(QRectF(), Qt::TextDontClip | l.textAlignment(), text);
  return std::ceil(r.width()) + l.padding().left() + l.padding().right() + 2;
}
double thicknessOf(const QCPItemText& l) {
  return std::ceil(metricsOf(l).height()) + l.padding().top() + l.padding().bottom() + 2;
}

// `text` shortened to `room` pixels: whole words and "…"; a single word too long is cut
// at its end. Empty when not even "…" fits.
QString fitted(const QCPItemText& l, const QString& text, double room) {
  if (lengthOf(l, text) <= room) return text;
  const QString ellipsis(QChar(0x2026));
  QStringList words = text.split(QLatin1Char(' '));
  while (words.size() > 1) {
    words.removeLast();
    while (words.size() > 1 && (words.last() == QStringLiteral("=") || words.last() == QStringLiteral("·") ||
                                words.last().isEmpty()))
      words.removeLast();  // "b₂ = …" says less than "b₂ …"
    QString candidate = words.join(QLatin1Char(' '));
    if (candidate.endsWith(QLatin1Char(';')) || candidate.endsWith(QLatin1Char(',')))
      candidate.chop(1);
    candidate += ellipsis;
    if (lengthOf(l, candidate) <= room) return candidate;
  }
  const double pad = lengthOf(l, QString());
  const QString cut = metricsOf(l).elidedText(words.value(0), Qt::ElideRight, room - pad);
  return lengthOf(l, cut) <= room && cut != ellipsis ? cut : (lengthOf(l, ellipsis) <= room ? ellipsis : QString());
}

// Places every event label of `plot` in its axis rect, in the order of their lines.
void layoutLabels(QCustomPlot& plot) {
  std::vector<EventLabel*> labels;
  for (int i = 0; i < plot.itemCount(); ++i)
    if (auto* l = dynamic_cast<EventLabel*>(plot.item(i))) labels.push_back(l);
  if (labels.empty()) return;
  QCPAxisRect* axisRect = labels.front()->clipAxisRect();
  if (!axisRect) return;
  const QRectF rect = axisRect->rect();
  QCPAxis* x = axisRect->axis(QCPAxis::atBottom);
  std::stable_sort(labels.begin(), labels.end(), [](const EventLabel* a, const EventLabel* b) { return a->time() < b->time(); });

  struct Box {
    double left, right, bottom;
  };
  std::vector<Box> placed;
  for (EventLabel* l : labels) {
    l->shown = false;
    const double px = x ? x->coordToPixel(l->time()) : rect.left();
    if (!(px >= rect.left() && px <= rect.right())) continue;  // its line is outside the shown range
    const double w = thicknessOf(*l);
    // Left of the line (as it reads best next to the curves it explains), else right; the
    // one with the longer room wins, so a label is cut only when no side has room.
    struct Option {
      double left, top, room;
      bool leftSide;
    };
    std::optional<Option> best;
    for (const bool leftSide : {true, false}) {
      const double left = leftSide ? px - w : px;
      if (left < rect.left() || left + w > rect.right() + 0.5) continue;
      double top = rect.top() + kMargin;
      for (const Box& b : placed)
        if (b.left < left + w && left < b.right) top = std::max(top, b.bottom + kMargin);
      const double room = rect.bottom() - kMargin - top;
      if (!best || room > best->room + 0.5) best = Option{left, top, room, leftSide};
    }
    if (!best) continue;
    const QString text = fitted(*l, l->fullText(), best->room);
    if (text.isEmpty()) continue;
    l->setText(text);
    l->position->setType(QCPItemPosition::ptAbsolute);
    l->position->setCoords(px, best->top);
    // Rotated by −90°: the box's right edge is its top on screen, its bottom edge the side
    // towards the line.
    l->setPositionAlignment(Qt::AlignRight | (best->leftSide ? Qt::AlignBottom : Qt::AlignTop));
    l->shown = true;
    placed.push_back(Box{best->left, best->left + w, best->top + lengthOf(*l, text)});
  }
}

void EventLabel::draw(QCPPainter* painter) {
  if (QCustomPlot* plot = parentPlot()) layoutLabels(*plot);
  if (shown) QCPItemText::draw(painter);
}

}  // namespace

std::vector<std::pair<double, QStringList>> eventMarks(const Scenario& s) {
  std::map<double, QStringList> at;
  for (const Event& e : s.events) {
    if (e.t_s >= s.duration_s) continue;  // never takes effect
    for (const Assignment& a : e.set) at[e.t_s] << describe(a, s);
  }
  const QString force = coreTr(channelUnit("N", s.plant.kind));
  for (const Disturbance& d : s.disturbance)
    if (d.t_s < s.duration_s) at[d.t_s] << describe(d, force);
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

    // Read upwards along the line, hanging from the top of the plot (placed when drawn).
    auto* label = new EventLabel(&plot, t, what.join(QStringLiteral("; ")));
    label->setProperty(kMarkerProp, true);
    label->setProperty(kEventLabelProp, label->fullText());
    label->position->setType(QCPItemPosition::ptAbsolute);
    label->setRotation(-90);
    label->setPositionAlignment(Qt::AlignRight | Qt::AlignBottom);
    label->setPadding(QMargins(3, 1, 3, 1));
    label->setText(label->fullText());
    QFont small = font;
    small.setPointSizeF(std::max(6.0, font.pointSizeF() * 0.85));
    label->setFont(small);
    label->setColor(colour);
    label->setBrush(QColor(255, 255, 255, 210));  // legible over dense curves
    label->setClipToAxisRect(true);
    label->setSelectable(false);
  }
}

bool eventLabelShown(const QCPAbstractItem* item) {
  const auto* l = dynamic_cast<const EventLabel*>(item);
  return l && l->shown;
}

}  // namespace fpi::ui
