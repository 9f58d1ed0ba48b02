// Offscreen tests of undo and redo (ui/undo.h): a slider drag is one step that names the
// key and its values and whose undo brings the value back; a preset load is one step whose
// undo brings back the whole previous scenario; kinds and events are named steps too; an
// undo during a paced run is a live change like an edit.

#include "gui_test_support.h"

#include <QAction>
#include <QComboBox>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "core/presets.h"
#include "ui/events_editor.h"
#include "ui/field_table.h"
#include "ui/language.h"
#include "ui/parameter_panel.h"
#include "ui/parameter_widgets.h"
#include "ui/undo.h"

using namespace fpi;
using namespace fpi::ui;

namespace {

constexpr int kRunTimeout_ms = 20000;

// Drags a slider from where it is through `positions`, as a mouse does (down, moves, up).
void drag(QSlider* slider, std::initializer_list<int> positions) {
  slider->setSliderDown(true);
  for (int p : positions) slider->setValue(p);
  slider->setSliderDown(false);
}

}  // namespace

class UndoTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(fpi::test::isolateSettings(settingsDir_)); }
  void aSliderDragIsOneStepThatNamesTheChange();
  void aPresetLoadIsOneStepBackToTheWholeScenario();
  void kindsEventsAndMapCellsAreNamedSteps();
  void undoDuringAPacedRunIsALiveChange();

 private:
  QTemporaryDir settingsDir_;
};

void UndoTest::aSliderDragIsOneStepThatNamesTheChange() {
  auto w = test::makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive"), QStringLiteral("preset paper-L5-adaptive")));
  QVERIFY(test::waitForFinishedRun(*w, 0, kRunTimeout_ms));
  QUndoStack* stack = w->history()->stack();
  QCOMPARE(stack->count(), 0);  // the first scenario is where the history starts
  QAction* undo = w->history()->undoAction();
  QAction* redo = w->history()->redoAction();
  QVERIFY(!undo->isEnabled());
  QCOMPARE(undo->shortcut(), QKeySequence(QKeySequence::Undo));
  QCOMPARE(redo->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));

  auto* slider = w->findChild<QSlider*>(QStringLiteral("controller.lambda_a/slider"));
  auto* spin = w->findChild<SciSpinBox*>(QStringLiteral("controller.lambda_a"));
  QVERIFY(slider && spin);
  QCOMPARE(spin->value(), 0.9);
  const int half = (slider->minimum() + slider->maximum()) / 2;
  std::uint64_t generation = w->liveRun().generation();
  drag(slider, {slider->value() - 1, half + 100, half + 10, half});
  const double dragged = spin->value();
  QVERIFY(std::abs(dragged - 0.5) < 0.01);
  QCOMPARE(stack->count(), 1);  // four changes, one step
  QCOMPARE(undo->text(), QStringLiteral("Undo λₐ 0.9 → %1").arg(QString::number(dragged, 'g', 6)));
  QVERIFY(undo->isEnabled());
  QVERIFY(test::waitForFinishedRun(*w, generation, kRunTimeout_ms));
  QCOMPARE(w->scenario().controller.lambda_a, dragged);

  // Ctrl+Z: the value back in the panel and in the run.
  generation = w->liveRun().generation();
  QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(spin->value(), 0.9);
  QCOMPARE(slider->value(), slider->maximum() * 9 / 10);
  QVERIFY(test::waitForFinishedRun(*w, generation, kRunTimeout_ms));
  QCOMPARE(w->scenario().controller.lambda_a, 0.9);
  QCOMPARE(w->parameterPanel()->presetName(), QStringLiteral("paper-L5-adaptive"));  // the preset again
  QCOMPARE(redo->text(), QStringLiteral("Redo λₐ 0.9 → %1").arg(QString::number(dragged, 'g', 6)));
  QVERIFY(!undo->isEnabled());

  // Ctrl+Shift+Z: the dragged value again.
  generation = w->liveRun().generation();
  QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  QCOMPARE(spin->value(), dragged);
  QVERIFY(test::waitForFinishedRun(*w, generation, kRunTimeout_ms));
  QCOMPARE(w->scenario().controller.lambda_a, dragged);

  // A second drag of the same slider is a step of its own; so is a typed value.
  drag(slider, {slider->maximum()});
  QCOMPARE(stack->count(), 2);
  QCOMPARE(undo->text(), QStringLiteral("Undo λₐ %1 → 1").arg(QString::number(dragged, 'g', 6)));
  spin->setValue(0.25);
  QCOMPARE(stack->count(), 3);
  QCOMPARE(undo->text(), QStringLiteral("Undo λₐ 1 → 0.25"));
  undo->trigger();
  undo->trigger();
  QCOMPARE(spin->value(), dragged);
  // A drag back to where it started leaves no step.
  const int at = slider->value();
  drag(slider, {at + 50, at});
  QCOMPARE(stack->index(), 1);
}

void UndoTest::aPresetLoadIsOneStepBackToTheWholeScenario() {
  auto w = test::makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive"), QStringLiteral("preset paper-L5-adaptive")));
  QVERIFY(test::waitForFinishedRun(*w, 0, kRunTimeout_ms));
  auto* spin = w->findChild<SciSpinBox*>(QStringLiteral("controller.lambda_a"));
  std::uint64_t generation = w->liveRun().generation();
  spin->setValue(0.7);
  QVERIFY(test::waitForFinishedRun(*w, generation, kRunTimeout_ms));
  const Scenario edited = w->parameterPanel()->scenario();
  QCOMPARE(edited.controller.lambda_a, 0.7);

  // A preset chosen from the selector: one step, whatever it changed.
  QComboBox* presets = w->parameterPanel()->presetCombo();
  const int index = presets->findData(QStringLiteral("beyond-duffing-linear-model"));
  QVERIFY(index > 0);
  presets->setCurrentIndex(index);
  generation = w->liveRun().generation();
  emit presets->activated(index);
  QVERIFY(test::waitForFinishedRun(*w, generation, kRunTimeout_ms));
  const Scenario loaded = presetScenario("beyond-duffing-linear-model");
  QCOMPARE(w->parameterPanel()->scenario(), loaded);
  QCOMPARE(w->history()->stack()->count(), 2);
  QCOMPARE(w->history()->undoAction()->text(), QStringLiteral("Undo load preset beyond-duffing-linear-model"));

  generation = w->liveRun().generation();
  w->history()->undoAction()->trigger();
  QCOMPARE(w->parameterPanel()->scenario(), edited);  // every key, the kinds and lists too
  QVERIFY(test::waitForFinishedRun(*w, generation, kRunTimeout_ms));
  QCOMPARE(w->scenario().plant.kind, edited.plant.kind);
  QCOMPARE(w->scenario().controller.lambda_a, 0.7);
  QVERIFY(w->parameterPanel()->presetName().isEmpty());  // custom: the edited preset

  w->history()->undoAction()->trigger();  // and the edit before it
  QCOMPARE(w->parameterPanel()->scenario(), presetScenario("paper-L5-adaptive"));
  generation = w->liveRun().generation();
  w->history()->redoAction()->trigger();
  w->history()->redoAction()->trigger();
  QCOMPARE(w->parameterPanel()->scenario(), loaded);
  QVERIFY(test::waitForFinishedRun(*w, generation, kRunTimeout_ms));
  QCOMPARE(w->parameterPanel()->presetName(), QStringLiteral("beyond-duffing-linear-model"));
  QVERIFY(w->windowTitle().contains(QStringLiteral("beyond-duffing-linear-model")));

  // A new change after undo drops the steps that were undone.
  w->history()->undoAction()->trigger();
  w->findChild<SciSpinBox*>(QStringLiteral("controller.lambda_a"))->setValue(0.3);  // the panel was rebuilt
  QVERIFY(!w->history()->redoAction()->isEnabled());
}

void UndoTest::kindsEventsAndMapCellsAreNamedSteps() {
  auto w = test::makeWindow();
  QVERIFY(w->setScenario(Scenario{}));
  QVERIFY(test::waitForFinishedRun(*w, 0, kRunTimeout_ms));
  QAction* undo = w->history()->undoAction();

  auto* kind = w->findChild<QComboBox*>(QStringLiteral("plant.kind"));
  QVERIFY(kind);
  const int duffing = kind->findData(QStringLiteral("duffing"));
  kind->setCurrentIndex(duffing);
  emit kind->activated(duffing);
  QCOMPARE(undo->text(), QStringLiteral("Undo plant kind van der Pol oscillator → Duffing oscillator"));
  // In Hungarian the step is named in Hungarian, the kinds' titles too.
  QVERIFY(setLanguage(QStringLiteral("hu")));
  const QString hu = describeChange(Scenario{}, w->parameterPanel()->scenario());
  QVERIFY(setLanguage(QStringLiteral("en")));
  QCOMPARE(hu, QStringLiteral("szakasz fajtája van der Pol-oszcillátor → Duffing-oszcillátor"));
  undo->trigger();
  QCOMPARE(w->parameterPanel()->scenario().plant.kind, Scenario{}.plant.kind);
  QVERIFY(w->findChild<QComboBox*>(QStringLiteral("plant.kind")));  // the panel rebuilt for the kind

  Event e;
  e.t_s = 2.0;
  e.set = {Assignment{"plant.m", KeyValue(2.0)}};
  w->parameterPanel()->eventsEditor()->addEvent(e);
  QCOMPARE(undo->text(), QStringLiteral("Undo add event"));
  QCOMPARE(w->parameterPanel()->scenario().events.size(), std::size_t{1});
  w->parameterPanel()->eventsEditor()->removeEvent(0);
  QCOMPARE(undo->text(), QStringLiteral("Undo remove event"));
  undo->trigger();
  QCOMPARE(w->parameterPanel()->scenario().events, std::vector<Event>{e});

  w->parameterPanel()->disturbanceEditor()->addEntry(DisturbanceKind::Step);
  QCOMPARE(undo->text(), QStringLiteral("Undo add disturbance"));
  undo->trigger();
  QVERIFY(w->parameterPanel()->scenario().disturbance.empty());

    // Two keys at once (a cell of the stability map), and many.
  Scenario a, b;
  b.controller.lambda_a = 0.5;
  b.bufferLength = 8;
  QCOMPARE(describeChange(a, b), QStringLiteral("L 5 → 8, λₐ 0.9 → 0.5"));
  b.cycleTime_s = 0.002;
  QCOMPARE(describeChange(a, b), QStringLiteral("3 parameters"));
  QVERIFY(describeChange(a, a).isEmpty());
}

void UndoTest::undoDuringAPacedRunIsALiveChange() {
  auto w = test::makeWindow();
  Scenario s;
  s.duration_s = 600;  // far longer than the test: the run is in progress throughout
  w->setSpeed(1.0);
  QVERIFY(w->setScenario(s));
  QTRY_VERIFY_WITH_TIMEOUT(w->isRunActive() && w->liveRun().simulatedTime_s() > 0, 5000);
  const std::uint64_t generation = w->liveRun().generation();
  auto* spin = w->findChild<SciSpinBox*>(QStringLiteral("controller.lambda_a"));
  spin->setValue(0.5);
  QTRY_COMPARE_WITH_TIMEOUT(w->scenario().events.size(), std::size_t{1}, 5000);  // the edit became an event
  w->history()->undoAction()->trigger();
  QCOMPARE(spin->value(), 0.9);
  QTRY_COMPARE_WITH_TIMEOUT(w->scenario().events.size(), std::size_t{2}, 5000);  // … and so did its undo
  QCOMPARE(w->liveRun().generation(), generation);  // the same run goes on
  QVERIFY(w->isRunActive());
  const Assignment& back = w->scenario().events.back().set.front();
  QCOMPARE(back.key, std::string("controller.lambda_a"));
  QCOMPARE(std::get<double>(back.value), 0.9);
  w->stopRun();
}

QTEST_MAIN(UndoTest)
#include "test_undo.moc"
