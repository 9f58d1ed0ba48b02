// Offscreen tests of screenshot mode (ui/screenshot.h): a screenshot shows the finished
// window with every dock, the buffer view's last cycle included, every time — not only when
// the view's timer happened to look at the run before the window was grabbed.

#include "gui_test_support.h"

#include <cstdint>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QImage>
#include <QStyle>
#include <QStyleOptionComboBox>
#include <QTemporaryDir>
#include <QTest>

#include <qcustomplot.h>

#include "core/presets.h"
#include "ui/buffer_view.h"
#include "ui/language.h"
#include "ui/main_window.h"
#include "ui/parameter_panel.h"
#include "ui/presentation.h"
#include "ui/screenshot.h"

using namespace fpi;
using namespace fpi::ui;

namespace {

Scenario shortPreset(const char* name, double duration_s) {
  Scenario s = scenarioFromJson(presetJson(name));
  s.duration_s = duration_s;
  validate(s);
  return s;
}

// Pixels of the fitted buffer's colour (ui/buffer_figure.cpp: F = O is drawn in blue
// 0, 114, 178, which the figure's empty state "No cycle computed yet" does not use) in
// `area` of `image`.
int fittedBufferPixels(const QImage& image, const QRect& area) {
  int n = 0;
  const QRect inside = area.intersected(image.rect());
  for (int y = inside.top(); y <= inside.bottom(); ++y)
    for (int x = inside.left(); x <= inside.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - 0) <= 8 && std::abs(c.green() - 114) <= 8 && std::abs(c.blue() - 178) <= 8) ++n;
    }
  return n;
}

}  // namespace

class ScreenshotTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QVERIFY(fpi::test::isolateSettings(settingsDir_)); }
  void fiftyScreenshotsInARowShowTheBufferViewsLastCycle();
  void twinScreenshotShowsTheBufferView();
  void aPresentationScreenshotShowsEveryChoiceWhole();

 private:
  void takeAndCheck(const Scenario& s, const std::vector<ControllerChoice>& controllers, int times);
  QTemporaryDir settingsDir_;
};

void ScreenshotTest::takeAndCheck(const Scenario& s, const std::vector<ControllerChoice>& controllers, int times) {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  // A run of 300 cycles ends well within the buffer view's first look at it (100 ms).
  const std::int64_t lastCycle = s.cycleCount() - 1;
  for (int i = 0; i < times; ++i) {
    const QString path = dir.filePath(QStringLiteral("shot-%1.png").arg(i));
    std::int64_t shown = -2;
    bool settled = false;
    QRect plotArea;
    const int status = runScreenshot(*qApp, s, QStringLiteral("test"), controllers, path, kScreenshotSize, std::nullopt,
                                     [&](MainWindow& w) {
                                       BufferView* view = w.bufferView();
                                       shown = view->shownCycle();
                                       settled = view->isSettled();
                                       plotArea = QRect(view->plot()->mapTo(&w, QPoint(0, 0)), view->plot()->size());
                                     });
    QCOMPARE(status, 0);
    QVERIFY2(settled, qPrintable(QStringLiteral("screenshot %1: the buffer view had not settled").arg(i)));
    QVERIFY2(shown == lastCycle,
             qPrintable(QStringLiteral("screenshot %1: the buffer view showed cycle %2, not the last, %3")
                            .arg(i)
                            .arg(shown)
                            .arg(lastCycle)));
    const QImage image(path);
    QVERIFY2(!image.isNull(), qPrintable(path));
    QVERIFY(!plotArea.isEmpty());
    const qreal dpr = static_cast<qreal>(image.width()) / kScreenshotSize.width();
    const QRect scaled(QPoint(qRound(plotArea.x() * dpr), qRound(plotArea.y() * dpr)), plotArea.size() * dpr);
    const int blue = fittedBufferPixels(image, scaled);
    QVERIFY2(blue > 200, qPrintable(QStringLiteral("screenshot %1: %2 pixels of the fitted buffer in the buffer view")
                                         .arg(i)
                                         .arg(blue)));
    QFile::remove(path);
  }
}

void ScreenshotTest::fiftyScreenshotsInARowShowTheBufferViewsLastCycle() {
#if defined(FPI_TEST_ASAN) || defined(FPI_TEST_TSAN)
  // Under a sanitizer, 20 (a screenshot takes 0.5-0.8 s there): the sanitizer sees a race
  // when it happens, the plain build's fifty look for a rare ordering.
  takeAndCheck(shortPreset("paper-L5-adaptive", 0.3), {}, 20);
#else
  takeAndCheck(shortPreset("paper-L5-adaptive", 0.3), {}, 50);
#endif
}

void ScreenshotTest::twinScreenshotShowsTheBufferView() {
  takeAndCheck(shortPreset("paper-L5-adaptive", 0.3), {ControllerChoice::Adaptive, ControllerChoice::NonAdaptive}, 5);
}

// Seen in `--screenshot … --presentation 2 --lang hu`: the deformation's box cut its choice
// ("absztrakt forgatá"), in English too ("abstract-rotati"). Every choice of every key's box
// in the parameter panel fits its field, in both languages, and so does every preset's name
// (the longest were cut too: "paper-dt10ms-noise-adapti").
void ScreenshotTest::aPresentationScreenshotShowsEveryChoiceWhole() {
  for (const char* language : {"en", "hu"}) {
    QVERIFY(setLanguage(QString::fromLatin1(language)));
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    PresentationSettings presentation;
    presentation.scale = 2.0;
    QStringList cut;
    int boxes = 0;
    const int status = runScreenshot(*qApp, shortPreset("paper-L5-adaptive", 0.3), QStringLiteral("test"), {},
                                     dir.filePath(QStringLiteral("talk.png")), QSize(1920, 1080), presentation,
                                     [&](MainWindow& w) {
                                       for (QComboBox* box : w.parameterPanel()->findChildren<QComboBox*>()) {
                                         if (!box->isVisibleTo(&w)) continue;
                                         ++boxes;
                                         QStyleOptionComboBox option;
                                         option.initFrom(box);
                                         const int room = box->style()
                                                              ->subControlRect(QStyle::CC_ComboBox, &option,
                                                                               QStyle::SC_ComboBoxEditField, box)
                                                              .width();
                                         // Every choice of every box, the presets' too
                                         // ("paper-dt10ms-noise-nonadaptive").
                                         for (int i = 0; i < box->count(); ++i)
                                           if (box->fontMetrics().horizontalAdvance(box->itemText(i)) > room)
                                             cut << QStringLiteral("%1: '%2' (%3 px in %4)")
                                                        .arg(box->objectName(), box->itemText(i))
                                                        .arg(box->fontMetrics().horizontalAdvance(box->itemText(i)))
                                                        .arg(room);
                                       }
                                     });
    QVERIFY(setLanguage(QStringLiteral("en")));
    QCOMPARE(status, 0);
    QVERIFY(boxes >= 3);
    QVERIFY2(cut.isEmpty(), qPrintable(QLatin1String(language) + QStringLiteral(": ") + cut.join(QStringLiteral("; "))));
  }
}

QTEST_MAIN(ScreenshotTest)
#include "test_screenshot.moc"
