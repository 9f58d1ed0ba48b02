#include "ui/help_panel.h"

#include <QFile>

#include "core/channels.h"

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

}  // namespace

QString HelpPanel::html() {
  QFile file(QStringLiteral(":/fpisim/help.html"));
  QString page = file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll())
                                                : QStringLiteral("<p>The help text is missing from this build.</p>");
  page.replace(QStringLiteral("<!--CHANNELS-->"), channelTable());
  return page;
}

HelpPanel::HelpPanel(QWidget* parent) : QTextBrowser(parent) {
  setObjectName(QStringLiteral("helpPanel"));
  setOpenExternalLinks(true);
  setOpenLinks(true);
  setHtml(html());
}

}  // namespace fpi::ui
