#include "ui/language.h"

#include <memory>

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace fpi::ui {

namespace {

// lupdate (6.4) does not follow "namespace fpi::ui {", so it files the tr() of
// fpi::ui::MainWindow under the context "MainWindow": look there when the full name has
// no entry.
class Translator : public QTranslator {
 public:
  QString translate(const char* context, const char* source, const char* disambiguation, int n) const override {
    QString t = QTranslator::translate(context, source, disambiguation, n);
    if (t.isNull() && context) {
      const QByteArray full(context);
      const qsizetype cut = full.lastIndexOf("::");
      if (cut >= 0) t = QTranslator::translate(full.mid(cut + 2).constData(), source, disambiguation, n);
    }
    return t;
  }
};

struct Installed {
  QString code = QStringLiteral("en");
  std::unique_ptr<QTranslator> own;  // translations/fpilab_<code>.ts
  std::unique_ptr<QTranslator> qt;   // Qt's own dialogs and buttons, when Debian's translations are installed
};

Installed& installed() {
  static Installed i;
  return i;
}

void remove(std::unique_ptr<QTranslator>& t) {
  if (t) QCoreApplication::removeTranslator(t.get());
  t.reset();
}

}  // namespace

QStringList languages() { return {QStringLiteral("en"), QStringLiteral("hu")}; }

bool isLanguage(const QString& code) { return languages().contains(code); }

QString systemLanguage() {
  return QLocale::system().language() == QLocale::Hungarian ? QStringLiteral("hu") : QStringLiteral("en");
}

QString currentLanguage() { return installed().code; }

bool setLanguage(const QString& code) {
  if (!isLanguage(code)) return false;
  Installed& now = installed();
  std::unique_ptr<QTranslator> own, qt;
  if (code != QLatin1String("en")) {
    own = std::make_unique<Translator>();
    if (!own->load(QStringLiteral(":/fpisim/i18n/fpilab_%1.qm").arg(code))) return false;
    qt = std::make_unique<QTranslator>();
    if (!qt->load(QStringLiteral("qtbase_%1").arg(code), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
      qt.reset();
  }
  remove(now.own);
  remove(now.qt);
  now.own = std::move(own);
  now.qt = std::move(qt);
  if (now.qt) QCoreApplication::installTranslator(now.qt.get());
  if (now.own) QCoreApplication::installTranslator(now.own.get());
  now.code = code;
  return true;
}

QString savedLanguage() {
  const QString code =
      QSettings(QStringLiteral("FPI Lab"), QStringLiteral("fpisim")).value(QStringLiteral("ui/language")).toString();
  return isLanguage(code) ? code : QString();
}

void saveLanguage(const QString& code) {
  QSettings(QStringLiteral("FPI Lab"), QStringLiteral("fpisim")).setValue(QStringLiteral("ui/language"), code);
}

QString coreText(std::string_view english) {
  if (english.empty()) return {};
  const std::string s(english);
  return QCoreApplication::translate(kCoreContext, s.c_str());
}

}  // namespace fpi::ui
