#include "ui/tune_names.h"

#include "ui/language.h"

namespace fpi::ui::tune_names {

namespace {

QString utf8(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

}  // namespace

QString shortName(const KeyRow& row) { return row.symbol.empty() ? coreText(row.label) : utf8(row.symbol); }

QString number(double v) { return QString::number(v, 'g', 6); }

}  // namespace fpi::ui::tune_names
