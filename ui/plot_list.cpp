#include "ui/plot_list.h"

#include <QCoreApplication>

#include "ui/figures.h"

namespace fpi::ui {

QStringList plotNames() {
  QStringList names;
  for (Figure f : kFigures) names << QString::fromLatin1(figureName(f).data(), static_cast<qsizetype>(figureName(f).size()));
  names << QStringLiteral("buffer");  // the buffer view (ui/buffer_view.h)
  return names;
}

std::optional<QStringList> parsePlotList(const QString& text, QString* error) {
  return parsePlotList(text, plotNames(), error);
}

std::optional<QStringList> parsePlotList(const QString& text, const QStringList& valid, QString* error) {
  auto fail = [error](const QString& why) -> std::optional<QStringList> {
    if (error) *error = why;
    return std::nullopt;
  };
  const QString validText = valid.join(QStringLiteral(", "));
  QStringList chosen;
  for (const QString& raw : text.split(QLatin1Char(','))) {
    const QString name = raw.trimmed().toLower();
    if (name.isEmpty())
      return fail(QCoreApplication::translate("fpisim", "empty plot name in '%1' (valid: %2)").arg(text, validText));
    if (!valid.contains(name))
      return fail(QCoreApplication::translate("fpisim", "unknown plot '%1' (valid: %2)").arg(raw.trimmed(), validText));
    if (chosen.contains(name))
      return fail(QCoreApplication::translate("fpisim", "plot '%1' named twice").arg(name));
    chosen << name;
  }
  return chosen;
}

}  // namespace fpi::ui
