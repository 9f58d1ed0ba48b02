#include "ui/undo.h"

#include <QAction>
#include <QSlider>
#include <QUndoCommand>
#include <QUndoStack>

#include "core/keys.h"
#include "ui/icons.h"
#include "ui/language.h"
#include "ui/parameter_panel.h"

namespace fpi::ui {

namespace {

QString utf8(const std::string& s) { return QString::fromStdString(s); }

// "λₐ", or the label when the key has no symbol ("plant kind").
QString nameOf(const KeyRow& row) {
  if (!row.symbol.empty()) return utf8(row.symbol);
  QString label = coreText(row.label);
  if (label.size() > 1 && label[1].isLower()) label[0] = label[0].toLower();
  return label;
}

QString valueText(const KeyRow& row, const KeyValue& v) {
  if (const auto* name = std::get_if<std::string>(&v))
    for (std::size_t i = 0; i < row.choiceTitles.size() && i < row.choices.size(); ++i)
      if (row.choices[i] == *name) return coreText(row.choiceTitles[i]);
  if (const double* d = std::get_if<double>(&v)) return QString::number(*d, 'g', 6);
  return utf8(describe(v, false));
}

// "add event", "remove event", "edit event" for a list that changed.
template <typename List>
void listChange(const List& from, const List& to, const QString& add, const QString& remove, const QString& edit,
                QStringList& parts) {
  if (from == to) return;
  parts << (to.size() > from.size() ? add : to.size() < from.size() ? remove : edit);
}

// The single key a step changes (for merging a drag), empty when several or a list.
std::string singleKey(const Scenario& from, const Scenario& to) {
  std::string key;
  if (from.events != to.events || from.disturbance != to.disturbance || from.nominal.terms != to.nominal.terms) return {};
  for (const KeyRow* row : keysOf(to)) {
    if (row->type == ValueType::List || !row->get) continue;
    const KeyRow* before = findKey(row->key, from);
    if (!before || describe(before->get(from)) == describe(row->get(to))) continue;
    if (!key.empty()) return {};
    key = row->key;
  }
  return key;
}

// `now` with what a step changed from `from` to `to` taken to `to`'s values, so that a
// step undone keeps what happened since (a change that took effect during the run and
// became an event of it stays). A kind changed: all of `to` (a kind resets its keys).
Scenario carried(const Scenario& now, const Scenario& from, const Scenario& to) {
  for (const KeyRow* row : keysOf(to)) {
    if (!row->isKind || !row->get) continue;
    const KeyRow* before = findKey(row->key, from);
    if (!before || describe(before->get(from)) != describe(row->get(to))) return to;
  }
  Scenario s = now;
  for (const KeyRow* row : keysOf(to)) {
    if (row->type == ValueType::List || !row->get || !row->assign) continue;
    const KeyRow* before = findKey(row->key, from);
    const KeyRow* current = findKey(row->key, s);
    if (!before || !current || describe(before->get(from)) == describe(row->get(to))) continue;
    row->assign(s, row->get(to));
  }
  if (from.events != to.events) s.events = to.events;
  if (from.disturbance != to.disturbance) s.disturbance = to.disturbance;
  if (from.nominal.terms != to.nominal.terms) s.nominal.terms = to.nominal.terms;
  return s;
}

}  // namespace

QString describeChange(const Scenario& from, const Scenario& to) {
  if (from == to) return {};
  // A kind first: choosing one resets the keys of that kind.
  for (const KeyRow* row : keysOf(to)) {
    if (!row->isKind || !row->get) continue;
    const KeyRow* before = findKey(row->key, from);
    if (!before) continue;
    const KeyValue a = before->get(from), b = row->get(to);
    if (describe(a) != describe(b))
      return ParameterHistory::tr("%1 %2 → %3").arg(nameOf(*row), valueText(*row, a), valueText(*row, b));
  }
  QStringList parts;
  for (const KeyRow* row : keysOf(to)) {
    if (row->type == ValueType::List || !row->get) continue;
    const KeyRow* before = findKey(row->key, from);
    if (!before) continue;
    const KeyValue a = before->get(from), b = row->get(to);
    if (describe(a) != describe(b))
      parts << ParameterHistory::tr("%1 %2 → %3").arg(nameOf(*row), valueText(*before, a), valueText(*row, b));
  }
  listChange(from.events, to.events, ParameterHistory::tr("add event"), ParameterHistory::tr("remove event"),
             ParameterHistory::tr("edit event"), parts);
  listChange(from.disturbance, to.disturbance, ParameterHistory::tr("add disturbance"),
             ParameterHistory::tr("remove disturbance"), ParameterHistory::tr("edit disturbance"), parts);
  listChange(from.nominal.terms, to.nominal.terms, ParameterHistory::tr("add multisine term"),
             ParameterHistory::tr("remove multisine term"), ParameterHistory::tr("edit multisine term"), parts);
  if (parts.isEmpty()) return ParameterHistory::tr("change of parameters");
  if (parts.size() <= 2) return parts.join(QStringLiteral(", "));
  return ParameterHistory::tr("%n parameters", nullptr, static_cast<int>(parts.size()));
}

// One change of the panel; the changes of one key during one slider drag merge.
class EditStep : public QUndoCommand {
 public:
  EditStep(ParameterHistory* history, Scenario before, Scenario after, int drag, const QString& name = {})
      : history_(history), before_(std::move(before)), after_(std::move(after)), drag_(drag),
        key_(drag ? singleKey(before_, after_) : std::string()) {
    setText(name.isEmpty() ? describeChange(before_, after_) : name);
  }
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* next = dynamic_cast<const EditStep*>(other);
    if (!next || drag_ == 0 || next->drag_ != drag_ || key_.empty() || next->key_ != key_) return false;
    after_ = next->after_;
    setText(describeChange(before_, after_));
    setObsolete(before_ == after_);  // dragged back to where it started
    return true;
  }
  void undo() override { history_->applyEdit(carried(history_->last_, after_, before_)); }
  void redo() override {
    if (first_) first_ = false;  // pushed after the panel changed: nothing to do
    else history_->applyEdit(carried(history_->last_, before_, after_));
  }

 private:
  ParameterHistory* history_;
  Scenario before_, after_;
  int drag_;
  std::string key_;
  bool first_ = true;
};

// A preset or a file loaded: the whole scenario, with where it came from.
class LoadStep : public QUndoCommand {
 public:
  LoadStep(ParameterHistory* history, Scenario before, QString beforeSource, Scenario after, QString afterSource)
      : history_(history), before_(std::move(before)), after_(std::move(after)), beforeSource_(std::move(beforeSource)),
        afterSource_(std::move(afterSource)) {
    setText(afterSource_.isEmpty() ? ParameterHistory::tr("load scenario") : ParameterHistory::tr("load %1").arg(afterSource_));
  }
  void undo() override { history_->applyLoad(before_, beforeSource_); }
  void redo() override {
    if (first_) first_ = false;
    else history_->applyLoad(after_, afterSource_);
  }

 private:
  ParameterHistory* history_;
  Scenario before_, after_;
  QString beforeSource_, afterSource_;
  bool first_ = true;
};

ParameterHistory::ParameterHistory(ParameterPanel* panel, Hooks hooks, QObject* parent)
    : QObject(parent), panel_(panel), hooks_(std::move(hooks)), stack_(new QUndoStack(this)) {
  undo_ = stack_->createUndoAction(this, tr("Undo"));
  undo_->setObjectName(QStringLiteral("undoAction"));
  undo_->setShortcut(QKeySequence::Undo);
  undo_->setIcon(programIcon("undo"));
  redo_ = stack_->createRedoAction(this, tr("Redo"));
  redo_->setObjectName(QStringLiteral("redoAction"));
  redo_->setIcon(programIcon("redo"));
  redo_->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  connect(panel_, &ParameterPanel::edited, this, [this] { recordEdit(); });
  connect(panel_, &ParameterPanel::dragStarted, this, [this] { ++drag_; });
  try {
    last_ = panel_->scenario();
  } catch (const ScenarioError&) {
  }
}

void ParameterHistory::sync(const Scenario& s, const QString& source) {
  last_ = s;
  if (!source.isEmpty()) lastSource_ = source;
}

void ParameterHistory::recordEdit(const QString& name) {
  if (applying_) return;
  Scenario now;
  try {
    now = panel_->scenario();
  } catch (const ScenarioError&) {
    return;  // an editor holds no number yet: the panel says so; the next edit is measured from last_
  }
  if (now == last_) return;
  bool dragging = false;
  for (const QSlider* slider : panel_->findChildren<QSlider*>()) dragging = dragging || slider->isSliderDown();
  Scenario before = last_;
  last_ = now;
  stack_->push(new EditStep(this, std::move(before), now, dragging && name.isEmpty() ? drag_ : 0, name));
}

void ParameterHistory::recordLoad(const Scenario& s, const QString& source) {
  if (applying_) return;
  Scenario before = last_;
  const QString beforeSource = lastSource_;
  last_ = s;
  lastSource_ = source;
  if (before == s) return;
  stack_->push(new LoadStep(this, std::move(before), beforeSource, s, source));
}

void ParameterHistory::applyEdit(const Scenario& s) {
  applying_ = true;
  last_ = s;
  hooks_.edit(s);
  applying_ = false;
}

void ParameterHistory::applyLoad(const Scenario& s, const QString& source) {
  applying_ = true;
  last_ = s;
  lastSource_ = source;
  hooks_.load(s, source);
  applying_ = false;
}

}  // namespace fpi::ui
