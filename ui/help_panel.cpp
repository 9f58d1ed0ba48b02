#include "ui/help_panel.h"

#include <QFile>

#include "core/channels.h"
#include "core/keys.h"
#include "core/plant_kinds.h"
#include "core/rules.h"
#include "ui/language.h"

namespace fpi::ui {

namespace {

QString utf8(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

QString channelTable() {
  QString t =
      QStringLiteral("<table><tr><th>%1</th><th>%2</th><th>%3</th><th>%4</th></tr>")
          .arg(HelpPanel::tr("Column"), HelpPanel::tr("Symbol"), HelpPanel::tr("Unit"), HelpPanel::tr("Meaning"));
  for (const ChannelInfo& c : kChannels)
    t += QStringLiteral("<tr><td><code>%1</code></td><td>%2</td><td>%3</td><td>%4</td></tr>")
             .arg(utf8(c.csvName).toHtmlEscaped(), utf8(c.label).toHtmlEscaped(), utf8(c.unit).toHtmlEscaped(),
                  coreText(c.description).toHtmlEscaped());
  return t + QStringLiteral("</table>");
}

// Every key of the scenario file, from the table of keys (core/keys.h).
QString keyTableHtml() {
  QString t = QStringLiteral("<table><tr><th>%1</th><th>%2</th><th>%3</th><th>%4</th><th>%5</th><th>%6</th></tr>")
                  .arg(HelpPanel::tr("Key"), HelpPanel::tr("Symbol"), HelpPanel::tr("Unit"), HelpPanel::tr("Values"),
                       HelpPanel::tr("Default"), HelpPanel::tr("Meaning"));
  const Scenario defaults;
  for (const KeyRow& row : keyTable()) {
    QString values;
    switch (row.type) {
      case ValueType::Number: values = coreText(ruleText(row.rule)); break;
      case ValueType::Integer: values = HelpPanel::tr("an integer >= %1").arg(row.minimum); break;
      case ValueType::Boolean: values = QStringLiteral("true, false"); break;
      case ValueType::Choice: {
        QStringList c;
        for (const auto& v : row.choices) c << QString::fromStdString(v);
        values = c.join(QStringLiteral(", "));
        break;
      }
      case ValueType::List: values = HelpPanel::tr("a list"); break;
    }
    QString def;
    if (row.defaultValue) {
      Scenario s = defaults;
      if (!row.kindName.empty()) {
        const int kind = findPlantKind(row.kindName);
        resetToKind(s.plant, kind, false);
        resetToKind(s.model, kind, true);
      }
      def = QString::fromStdString(describe(row.defaultValue(s), false));
    }
    QString key = QStringLiteral("<code>%1</code>").arg(QString::fromStdString(row.key).toHtmlEscaped());
    if (!row.kindName.empty()) key += QStringLiteral("<br><small>%1</small>").arg(QString::fromStdString(row.kindName));
    if (!row.nominalKind.empty())
      key += QStringLiteral("<br><small>%1</small>").arg(QString::fromStdString(row.nominalKind));
    QString meaning = coreText(row.help).toHtmlEscaped();
    if (row.eventable) meaning += QStringLiteral(" <i>%1</i>").arg(HelpPanel::tr("An event may change it."));
    t += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td><td>%6</td></tr>")
             .arg(key, QString::fromStdString(row.symbol).toHtmlEscaped(), QString::fromStdString(row.unit).toHtmlEscaped(),
                  values.toHtmlEscaped(), def.toHtmlEscaped(), meaning);
  }
  return t + QStringLiteral("</table>");
}

// The plant kinds and their restoring forces g(q, q̇).
QString plantKindsHtml() {
  QString t = QStringLiteral("<table><tr><th>%1</th><th>%2</th></tr>")
                  .arg(HelpPanel::tr("Kind"), HelpPanel::tr("Restoring force"));
  for (int k = 0; k < plantKindCount(); ++k)
    t += QStringLiteral("<tr><td><code>%1</code> — %2</td><td>%3</td></tr>")
             .arg(QString::fromUtf8(plantKind(k).name), coreText(plantKind(k).title).toHtmlEscaped(),
                  QString::fromUtf8(plantKind(k).formula).toHtmlEscaped());
  return t + QStringLiteral("</table>");
}

}  // namespace

QString HelpPanel::html() {
  // The page in the current language (help_hu.html), else the English one.
  QFile file(QStringLiteral(":/fpisim/help_%1.html").arg(currentLanguage()));
  if (!file.exists()) file.setFileName(QStringLiteral(":/fpisim/help.html"));
  QString page = file.open(QIODevice::ReadOnly)
                     ? QString::fromUtf8(file.readAll())
                     : QStringLiteral("<p>%1</p>").arg(tr("The help text is missing from this build."));
  page.replace(QStringLiteral("<!--CHANNELS-->"), channelTable());
  page.replace(QStringLiteral("<!--KEYS-->"), keyTableHtml());
  page.replace(QStringLiteral("<!--PLANT-KINDS-->"), plantKindsHtml());
  return page;
}

HelpPanel::HelpPanel(QWidget* parent) : QTextBrowser(parent) {
  setObjectName(QStringLiteral("helpPanel"));
  setOpenExternalLinks(true);
  setOpenLinks(true);
  setHtml(html());
}

}  // namespace fpi::ui
