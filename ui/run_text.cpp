#include "ui/run_text.h"

#include <QCoreApplication>
#include <QRegularExpression>

#include "core/channels.h"

namespace fpi::ui {

namespace {
QString translated(const char* english) { return QCoreApplication::translate("fpi::ui::RunText", english); }
}  // namespace

QString reasonText(StopCause cause, int channel) {
  switch (cause) {
    case StopCause::None: return {};
    case StopCause::QLimit: return translated(QT_TRANSLATE_NOOP("fpi::ui::RunText", "|q| > 1e6"));
    case StopCause::BufferNorm: return translated(QT_TRANSLATE_NOOP("fpi::ui::RunText", "buffer norm ≥ R"));
    case StopCause::NonFinite:
      if (channel >= 0 && static_cast<std::size_t>(channel) < kChannelCount) {
        const std::string_view label = kChannels[static_cast<std::size_t>(channel)].label;
        return translated(QT_TRANSLATE_NOOP("fpi::ui::RunText", "non-finite value of %1"))
            .arg(QString::fromUtf8(label.data(), static_cast<qsizetype>(label.size())));
      }
      return translated(QT_TRANSLATE_NOOP("fpi::ui::RunText", "non-finite value"));
    case StopCause::StoppedByUser: return translated(QT_TRANSLATE_NOOP("fpi::ui::RunText", "stopped by the user"));
    case StopCause::Interrupted: return translated(QT_TRANSLATE_NOOP("fpi::ui::RunText", "interrupted"));
  }
  return {};
}

QString reasonText(const RunOutcome& o) {
  if (o.cause == StopCause::None) return QString::fromStdString(o.reason);
  return reasonText(o.cause, o.channel);
}

QString withShortWords(const QString& message) {
  static const QRegularExpression longWord(QStringLiteral("\\S{61,}"));
  QString out;
  qsizetype from = 0;
  for (auto it = longWord.globalMatch(message); it.hasNext();) {
    const QRegularExpressionMatch m = it.next();
    out += message.mid(from, m.capturedStart() - from);
    out += m.captured().left(28) + QChar(0x2026) + m.captured().right(28);
    from = m.capturedEnd();
  }
  return from == 0 ? message : out + message.mid(from);
}

}  // namespace fpi::ui
