#pragma once
// The window's plots by name, as the command line names them (--plots LIST): the six
// figures by their file stems (figureName: "trajectory", "phase", …), then any other plot
// the window shows. One list and one parser for every option that picks plots.

#include <optional>

#include <QString>
#include <QStringList>

namespace fpi::ui {

// Every plot name, in the window's order.
QStringList plotNames();

// "trajectory,phase" → {"trajectory", "phase"}: comma-separated names of plotNames(), in
// the order given, each once, blanks around a name ignored. nullopt with *error naming the
// entry that is not a plot (and the valid names), an empty entry, or a repeated one.
std::optional<QStringList> parsePlotList(const QString& text, QString* error = nullptr);
// The same over the names `valid` (a choice of fewer plots: those an animation draws).
std::optional<QStringList> parsePlotList(const QString& text, const QStringList& valid, QString* error = nullptr);

}  // namespace fpi::ui
