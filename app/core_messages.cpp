#include "app/core_messages.h"

#include <QCoreApplication>
#include <QRegularExpression>
#include <QStringList>

#include "ui/language.h"

namespace fpi::app {
namespace {

// The context of these forms in translations/fpilab_hu.ts.
constexpr const char* kContext = "fpi::app::CoreMessages";

struct Form {
  const char* english;  // as core composes it; %1, %2 … stand for the parts that vary
  bool lastIsMessage = false;  // the last part is itself a message (what the context names)
  int coreTextPart = 0;        // this part (from 1) is a text of core's tables: a rule, "an integer >= 3"
};

// Every form of core's messages that the command line prints (tests/cli/test_cli.cpp,
// CliMessages, has a command line for each). The most particular first: a form is tried
// only when none before it matched.
const Form kForms[] = {
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "unknown preset '%1' (valid presets: %2)")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--compare: unknown controller '%1' (valid: %2)")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--compare names '%1' twice")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--set expects KEY=VALUE with a non-empty KEY, got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--set expects KEY=VALUE, got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--sweep expects KEY=START:STOP:STEP or KEY=V1,V2,..., got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--over expects KEY=START:STOP:STEP or KEY=V1,V2,..., got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--tune expects KEY=LO:HI, got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "a box is LO:HI, got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "LO must be a finite number, got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "HI must be a finite number, got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "LO must be less than HI, got %1")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "%1 is not a number: it cannot be tuned")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "the seed chooses the noise: it cannot be tuned (vary it with --over)")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "the box %1 holds 0, which %2 must not be")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "given twice: give one box per key")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "also varied by --over: a key is tuned or varied, not both")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "at most %1 keys can be tuned at once, got %2")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--over gives %1 variants; at most %2 are supported")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--objective: unknown metric '%1' (valid: %2)")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--robust must be worst or mean, got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "the range %1 is empty")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "the range %1 has more than 1000000 values")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "STEP must not be 0")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "a range is START:STOP:STEP, got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "START must be a finite number, got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "STOP must be a finite number, got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "STEP must be a finite number, got '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "no values given")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "empty value in '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "unknown key '%1' (valid keys in %2: %3)")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "unknown key '%1' (valid keys: %2)")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "cannot read scenario file '%1': it is a directory")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "cannot read scenario file '%1' (is it a directory?)")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "cannot read scenario file '%1'")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "%1 is not a parameter of %2 (its parameters: %3)")},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--sweep combination %1: %2"), true},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--over combination %1: %2"), true},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--tune corner %1, --over %2: %3"), true},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--tune corner %1: %2"), true},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--sweep %1: %2"), true},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--over %1: %2"), true},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--tune %1: %2"), true},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "--set %1: %2"), true},
    {QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "%1 must be %2, got %3"), false, 2},
};

// What a value must be, where core composes it (the fixed rules are texts of core's tables).
const char* const kRules[] = {
    QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "an integer >= %1"),
    QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "an integer <= %1"),
    QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "an integer from %1 to %2"),
    QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "one of %1"),
    QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "true or false"),
    QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "a list (a JSON array)"),
    QT_TRANSLATE_NOOP("fpi::app::CoreMessages", "an object"),
};

// The form as a pattern: its text literally, each %n a part (the shortest that fits, so
// that a context's key stops at the first ": ").
QRegularExpression patternOf(const QString& form) {
  QString pattern = QStringLiteral("^");
  static const QRegularExpression place(QStringLiteral("%[1-9]"));
  qsizetype at = 0;
  for (auto it = place.globalMatch(form); it.hasNext();) {
    const auto m = it.next();
    pattern += QRegularExpression::escape(form.mid(at, m.capturedStart() - at)) + QStringLiteral("(.+?)");
    at = m.capturedEnd();
  }
  pattern += QRegularExpression::escape(form.mid(at)) + QStringLiteral("$");
  return QRegularExpression(pattern, QRegularExpression::DotMatchesEverythingOption);
}

QString ruleText(const QString& english) {
  for (const char* rule : kRules) {
    const auto m = patternOf(QString::fromLatin1(rule)).match(english);
    if (!m.hasMatch()) continue;
    QString text = QCoreApplication::translate(kContext, rule);
    for (int i = 1; i <= m.lastCapturedIndex(); ++i) text = text.arg(m.captured(i));
    return text;
  }
  return ui::coreText(english.toStdString());
}

QString translated(const QString& english) {
  for (const Form& f : kForms) {
    const QString form = QString::fromLatin1(f.english);
    const auto m = patternOf(form).match(english);
    if (!m.hasMatch()) continue;
    QString text = QCoreApplication::translate(kContext, f.english);
    for (int i = 1; i <= m.lastCapturedIndex(); ++i) {
      const QString part = m.captured(i);
      text = text.arg(f.lastIsMessage && i == m.lastCapturedIndex() ? translated(part)
                      : i == f.coreTextPart                         ? ruleText(part)
                                                                    : part);
    }
    return text;
  }
  return english;
}

}  // namespace

QString coreMessage(const std::string& english) {
  const QString text = QString::fromStdString(english);
  return ui::currentLanguage() == QLatin1String("en") ? text : translated(text);
}

}  // namespace fpi::app
