#pragma once
// Inside the figures (ui/figures.h), not for other includers: text that fits its room, the
// legend entries that stand for a channel in every run, and the status line naming the runs.

#include <algorithm>
#include <cmath>
#include <vector>

#include <QFontMetricsF>
#include <QPen>
#include <QString>

#include <qcustomplot.h>

namespace fpi::ui::figure_parts {

// ---------------------------------------------------------------------------------------
// Text that never loses both ends: a line too long for its room is cut after its last word
// that fits, with an ellipsis.

QString elideAtWord(const QString& text, const QFontMetricsF& metrics, double width);

// ---------------------------------------------------------------------------------------
// The legend of a plot with several runs lists its channels once: an entry stands for the
// channel in every run (it is the legend item of run 0's plottable), drawn in a neutral
// grey with the channel's line style and width; the runs are named once, in the status
// line (exports) or the window's strip of controllers. Text too wide for the plot is elided.

class ChannelLegendItem : public QCPPlottableLegendItem {
 public:
  // `text` empty: the plottable's own name; `icon` Qt::NoPen: the plottable's own icon;
  // `symbol`: the short form a crowded legend shows (setLegendCompact).
  ChannelLegendItem(QCPLegend* legend, QCPAbstractPlottable* plottable, QString text, QPen icon, QString symbol)
      : QCPPlottableLegendItem(legend, plottable), text_(std::move(text)), icon_(std::move(icon)),
        symbol_(std::move(symbol)) {}

  QString entryText() const {
    if (mParentLegend->property(kCompactLegendProp).toBool() && !symbol_.isEmpty()) return symbol_;
    return text_.isEmpty() ? mPlottable->name() : text_;
  }
  static constexpr const char* kCompactLegendProp = "fpiCompactLegend";

  QSize minimumOuterSizeHint() const override {
    const QSize natural = naturalSize();
    return {std::min(natural.width(), roomWidth()), natural.height()};
  }

 protected:
  void draw(QCPPainter* painter) override {
    painter->setFont(getFont());
    painter->setPen(QPen(getTextColor()));
    const QSize icon = mParentLegend->iconSize();
    const double padding = mParentLegend->iconTextPadding();
    const QFontMetricsF metrics(getFont());
    const double textWidth = std::max(10.0, mRect.width() - icon.width() - padding);
    const QRectF textRect(mRect.x() + icon.width() + padding, mRect.y(), textWidth, mRect.height());
    painter->drawText(textRect, Qt::AlignLeft | Qt::AlignVCenter, elideAtWord(entryText(), metrics, textWidth));
    const QRectF iconRect(mRect.x(), mRect.y() + (mRect.height() - icon.height()) / 2.0, icon.width(), icon.height());
    painter->save();
    painter->setClipRect(iconRect);
    QPen pen = mPlottable->pen();  // alone: the curve's own pen, as QCPGraph draws its icon
    if (icon_.style() != Qt::NoPen) {
      pen = icon_;  // scaled with the legend (presentation mode enlarges its icons)
      pen.setWidthF(icon_.widthF() * std::max(0.8, icon.height() / 14.0));
    }
    painter->setPen(pen);
    painter->drawLine(QLineF(iconRect.left(), iconRect.center().y(), iconRect.right(), iconRect.center().y()));
    painter->restore();
  }

 private:
  QSize naturalSize() const {
    const QFontMetrics metrics(getFont());
    const QSize icon = mParentLegend->iconSize();
    const QRect text = metrics.boundingRect(0, 0, 0, icon.height(), Qt::TextDontClip, entryText());
    return {icon.width() + mParentLegend->iconTextPadding() + text.width() + mMargins.left() + mMargins.right(),
            std::max(text.height(), icon.height()) + mMargins.top() + mMargins.bottom()};
  }
  // The widest an entry may be: the plot's width less the legend's margins.
  int roomWidth() const {
    const int width = mParentPlot ? mParentPlot->viewport().width() : 10000;
    return std::max(40, width - mParentLegend->margins().left() - mParentLegend->margins().right() - 16);
  }

  QString text_;
  QPen icon_;
  QString symbol_;
};

// ---------------------------------------------------------------------------------------
// The status line of an exported figure: one entry per run, "label — status", each after
// a swatch of the run's colour when there are several runs, so the runs are named once for
// the whole figure. Entries flow onto further lines rather than run off the image, and an
// entry wider than the image is cut after a word. Its text() holds the plain line.

class RunsLine : public QCPTextElement {
 public:
  struct Entry {
    QString text;
    QPen swatch;  // Qt::NoPen: none
    QColor colour;
  };

  RunsLine(QCustomPlot* plot, const QFont& font) : QCPTextElement(plot, QStringLiteral(" "), font) {}

  void setEntries(std::vector<Entry> entries, const QString& plain, const QColor& colour) {
    entries_ = std::move(entries);
    setText(plain);
    setTextColor(colour);
  }

  QSize minimumOuterSizeHint() const override {
    if (!active()) return QCPTextElement::minimumOuterSizeHint();
    const QFontMetricsF metrics(mFont);
    const int lines = static_cast<int>(placeAll(innerWidth()).size());
    return {mMargins.left() + mMargins.right(),
            static_cast<int>(std::ceil(lines * metrics.lineSpacing())) + mMargins.top() + mMargins.bottom()};
  }
  QSize maximumOuterSizeHint() const override {
    if (!active()) return QCPTextElement::maximumOuterSizeHint();
    return {QWIDGETSIZE_MAX, minimumOuterSizeHint().height()};
  }

 protected:
  void draw(QCPPainter* painter) override {
    if (!active()) {
      QCPTextElement::draw(painter);
      return;
    }
    const QFontMetricsF metrics(mFont);
    painter->setFont(mFont);
    const auto lines = placeAll(mRect.width());
    double y = mRect.top();
    for (const auto& line : lines) {
      double lineWidth = 0;
      for (const Placed& p : line) lineWidth = std::max(lineWidth, p.x + p.width);
      const double x0 = mRect.left() + std::max(0.0, (mRect.width() - lineWidth) / 2.0);
      for (const Placed& p : line) {
        const Entry& e = entries_[p.entry];
        double x = x0 + p.x;
        if (e.swatch.style() != Qt::NoPen) {
          painter->setPen(e.swatch);
          const double mid = y + metrics.lineSpacing() / 2.0;
          painter->drawLine(QLineF(x, mid, x + kSwatch, mid));
          x += kSwatch + kSwatchGap;
        }
        painter->setPen(e.colour);
        painter->drawText(QRectF(x, y, p.textWidth + 2, metrics.lineSpacing()), Qt::AlignLeft | Qt::AlignVCenter,
                          p.text);
      }
      y += metrics.lineSpacing();
    }
  }

 private:
  static constexpr double kSwatch = 22, kSwatchGap = 6, kEntryGap = 28;
  struct Placed {
    std::size_t entry;
    double x, width, textWidth;
    QString text;
  };

  bool active() const { return !entries_.empty() && !text().trimmed().isEmpty(); }
  double innerWidth() const {
    const int width = mParentPlot ? mParentPlot->viewport().width() : 800;
    return std::max(40, width - mMargins.left() - mMargins.right());
  }
  std::vector<std::vector<Placed>> placeAll(double width) const {
    const QFontMetricsF metrics(mFont);
    std::vector<std::vector<Placed>> lines(1);
    double x = 0;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const Entry& e = entries_[i];
      const double swatch = e.swatch.style() != Qt::NoPen ? kSwatch + kSwatchGap : 0;
      const QString shown = elideAtWord(e.text, metrics, std::max(10.0, width - swatch));
      const double textWidth = metrics.horizontalAdvance(shown);
      const double entryWidth = swatch + textWidth;
      if (!lines.back().empty() && x + kEntryGap + entryWidth > width) {
        lines.emplace_back();
        x = 0;
      }
      if (!lines.back().empty()) x += kEntryGap;
      lines.back().push_back({i, x, entryWidth, textWidth, shown});
      x += entryWidth;
    }
    return lines;
  }

  std::vector<Entry> entries_;
};

}  // namespace fpi::ui::figure_parts
