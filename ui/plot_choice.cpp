#include "ui/plot_choice.h"

#include <QCoreApplication>
#include <QStringList>

#include "ui/plot_list.h"

namespace fpi::ui {
namespace {

QString nameOf(Figure f) {
  return QString::fromLatin1(figureName(f).data(), static_cast<qsizetype>(figureName(f).size()));
}

}  // namespace

QString figureListText(const std::vector<Figure>& figures) {
  QStringList names;
  for (Figure f : figures) names << nameOf(f);
  return names.join(QLatin1Char(','));
}

std::optional<std::vector<Figure>> parseFigureList(const QString& list, QString* error) {
  if (list.trimmed().compare(QLatin1String("all"), Qt::CaseInsensitive) == 0)
    return std::vector<Figure>(kFigures.begin(), kFigures.end());
  // Only the figures an animation draws are offered (not the buffer view of presentation mode).
  QStringList drawable;
  for (Figure f : kFigures) drawable << nameOf(f);
  const auto names = parsePlotList(list, drawable, error);
  if (!names) return std::nullopt;
  std::vector<Figure> out;
  for (const QString& name : *names) {
    bool found = false;
    for (Figure f : kFigures)
      if (name == nameOf(f)) out.push_back(f), found = true;
    if (!found) {
      if (error) *error = QCoreApplication::translate("fpisim", "the plot '%1' is not one an animation can draw").arg(name);
      return std::nullopt;
    }
  }
  return out;
}

}  // namespace fpi::ui
