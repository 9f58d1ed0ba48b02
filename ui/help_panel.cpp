#include "ui/help_panel.h"

#include <QFile>

#include "core/channels.h"
#include "core/keys.h"
#include "core/plant_kinds.h"
#include "core/rules.h"

namespace fpi::ui {

namespace {

QString utf8(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

QString channelTable() {
  QString t = QStringLiteral("<table><tr><th>Column</th><th>Symbol</th><th>Unit</th><th>Meaning</th></tr>");
  for (const ChannelInfo& c : kChannels)
    t += QStringLiteral("<tr><td><code>%1</code></td><td>%2</td><td>%3</td><td>%4</td></tr>")
             .arg(utf8(c.csvName).toHtmlEscaped(), utf8(c.label).toHtmlEscaped(), utf8(c.unit).toHtmlEscaped(),
                  utf8(c.description).toHtmlEscaped());
  return t + QStringLiteral("</table>");
}

// Every key of the scenario file, from the table of keys (core/keys.h).
QString keyTableHtml() {
  QString t = QStringLiteral("<table><tr><th>Key</th><th>Symbol</th><th>Unit</th><th>Values</th><th>Default</th>"
                             "<th>Meaning</th></tr>");
  const Scenario defaults;
  for (const KeyRow& row : keyTable()) {
    QString values;
    switch (row.type) {
      case ValueType::Number: values = QString::fromStdString(ruleText(row.rule)); break;
      case ValueType::Integer: values = QString::fromStdString(ruleOf(row)); break;
      case ValueType::Boolean: values = QStringLiteral("true, false"); break;
      case ValueType::Choice: {
        QStringList c;
        for (const auto& v : row.choices) c << QString::fromStdString(v);
        values = c.join(QStringLiteral(", "));
        break;
      }
      case ValueType::List: values = QStringLiteral("a list"); break;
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
    if (!row.nominalKinds.empty())
      key += QStringLiteral("<br><small>%1</small>").arg(QString::fromStdString(row.nominalKinds));
    QString meaning = QString::fromStdString(row.help).toHtmlEscaped();
    if (row.eventable) meaning += QStringLiteral(" <i>An event may change it.</i>");
    t += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td><td>%6</td></tr>")
             .arg(key, QString::fromStdString(row.symbol).toHtmlEscaped(), QString::fromStdString(row.unit).toHtmlEscaped(),
                  values.toHtmlEscaped(), def.toHtmlEscaped(), meaning);
  }
  return t + QStringLiteral("</table>");
}

// The plant kinds and their restoring forces g(q, q̇).
QString plantKindsHtml() {
  QString t = QStringLiteral("<table><tr><th>Kind</th><th>Restoring force</th></tr>");
  for (int k = 0; k < plantKindCount(); ++k)
    t += QStringLiteral("<tr><td><code>%1</code> — %2</td><td>%3</td></tr>")
             .arg(QString::fromUtf8(plantKind(k).name), QString::fromUtf8(plantKind(k).title).toHtmlEscaped(),
                  QString::fromUtf8(plantKind(k).formula).toHtmlEscaped());
  return t + QStringLiteral("</table>");
}

}  // namespace

QString HelpPanel::html() {
  QFile file(QStringLiteral(":/fpisim/help.html"));
  QString page = file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll())
                                                : QStringLiteral("<p>The help text is missing from this build.</p>");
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
