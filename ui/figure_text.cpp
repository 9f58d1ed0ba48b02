// Text that fits its room in a figure, and the figures' legends (ui/figure_text.h,
// ui/figures.h).
#include "ui/figure_text.h"

#include <algorithm>

#include "ui/figures.h"

namespace fpi::ui {
namespace figure_parts {

QString elideAtWord(const QString& text, const QFontMetricsF& metrics, double width) {
  if (metrics.horizontalAdvance(text) <= width) return text;
  const QString ellipsis = QStringLiteral("…");
  for (qsizetype at = text.lastIndexOf(QLatin1Char(' ')); at > 0; at = text.lastIndexOf(QLatin1Char(' '), at - 1)) {
    const QString head = text.left(at).trimmed() + ellipsis;
    if (metrics.horizontalAdvance(head) <= width) return head;
  }
  return metrics.elidedText(text, Qt::ElideRight, static_cast<int>(width));
}

}  // namespace figure_parts

using namespace figure_parts;

QString legendEntryText(const QCPAbstractLegendItem* item) {
  if (auto* channel = dynamic_cast<const ChannelLegendItem*>(item)) return channel->entryText();
  if (auto* plottable = qobject_cast<const QCPPlottableLegendItem*>(item))
    return const_cast<QCPPlottableLegendItem*>(plottable)->plottable()->name();
  return {};
}

QString elideAtWord(const QString& text, const QFont& font, double width) {
  return elideAtWord(text, QFontMetricsF(font), width);
}

void setLegendCompact(QCustomPlot& plot, bool compact) {
  if (plot.legend) plot.legend->setProperty(ChannelLegendItem::kCompactLegendProp, compact);
}
bool isLegendCompact(const QCustomPlot& plot) {
  return plot.legend && plot.legend->property(ChannelLegendItem::kCompactLegendProp).toBool();
}

void wrapLegendToWidth(QCPLegend& legend, int width) {
  for (int wrap = std::max(legend.itemCount(), 1); wrap >= 1; --wrap) {
    legend.setWrap(wrap);
    legend.setFillOrder(legend.fillOrder(), /*rearrange=*/true);
    if (legend.minimumOuterSizeHint().width() <= width) return;
  }
}

QString wrapAtWords(const QString& text, const QFont& font, double width, int maxLines) {
  const QFontMetricsF metrics(font);
  if (metrics.horizontalAdvance(text) <= width || maxLines <= 1) return elideAtWord(text, metrics, width);
  const QStringList words = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
  QStringList lines;
  QString line;
  for (qsizetype i = 0; i < words.size(); ++i) {
    const QString candidate = line.isEmpty() ? words[i] : line + QLatin1Char(' ') + words[i];
    if (line.isEmpty() || metrics.horizontalAdvance(candidate) <= width) {
      line = candidate;
      continue;
    }
    lines << line;
    if (lines.size() == maxLines - 1) {  // the last line takes the rest, cut after a word
      QStringList rest = words.mid(i);
      lines << elideAtWord(rest.join(QLatin1Char(' ')), metrics, width);
      return lines.join(QLatin1Char('\n'));
    }
    line = words[i];
  }
  lines << elideAtWord(line, metrics, width);
  return lines.join(QLatin1Char('\n'));
}

}  // namespace fpi::ui
