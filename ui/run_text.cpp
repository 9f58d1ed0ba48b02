#include "ui/run_text.h"

#include <QCoreApplication>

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

}  // namespace fpi::ui
