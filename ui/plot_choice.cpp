#include "ui/plot_choice.h"

#include <algorithm>

#include <QCoreApplication>
#include <QStringList>

namespace fpi::ui {
namespace {

QString nameOf(Figure f) {
  return QString::fromLatin1(figureName(f).data(), static_cast<qsizetype>(figureName(f).size()));
}

}  // namespace

QString validPlotNames() {
  QStringList names;
  for (Figure f : kFigures) names << nameOf(f);
  names << QStringLiteral("all");
  return names.join(QStringLiteral(", "));
}

QString plotListText(const std::vector<Figure>& figures) {
  QStringList names;
  for (Figure f : figures) names << nameOf(f);
  return names.join(QLatin1Char(','));
}

std::optional<std::vector<Figure>> parsePlotList(const QString& list, QString* error) {
  auto fail = [&](const QString& why) -> std::optional<std::vector<Figure>> {
    if (error) *error = why;
    return std::nullopt;
  };
  std::vector<Figure> out;
  if (list.trimmed().isEmpty())
    return fail(QCoreApplication::translate("PlotChoice", "no plot named (valid: %1)").arg(validPlotNames()));
  for (const QString& raw : list.split(QLatin1Char(','))) {
    const QString name = raw.trimmed().toLower();
    std::vector<Figure> named;
    if (name == QLatin1String("all")) named.assign(kFigures.begin(), kFigures.end());
    for (Figure f : kFigures)
      if (name == nameOf(f)) named.push_back(f);
    if (named.empty())
      return fail(QCoreApplication::translate("PlotChoice", "unknown plot '%1' (valid: %2)")
                      .arg(raw.trimmed(), validPlotNames()));
    for (Figure f : named) {
      if (std::find(out.begin(), out.end(), f) != out.end())
        return fail(QCoreApplication::translate("PlotChoice", "plot '%1' named twice").arg(nameOf(f)));
      out.push_back(f);
    }
  }
  return out;
}

}  // namespace fpi::ui
