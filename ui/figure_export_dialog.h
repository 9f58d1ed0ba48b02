#pragma once
// File → Export figures…: which plot (or all six into a folder), the format, the size in
// pixels and where to save.

#include <functional>
#include <optional>

#include <QString>

#include "ui/figures.h"

class QWidget;

namespace fpi::ui {

// Writes the figure (all six into the folder `path` when `figure` is empty); false with the
// error when it cannot.
using SaveFigures =
    std::function<bool(std::optional<Figure> figure, ImageFormat format, const QString& path, int width, int height,
                       QString* error)>;

// Shows the dialog, `preselected` chosen and files suggested in `folder`; Save calls `save`
// and closes the dialog when it succeeds, or shows its error and stays.
void runFigureExportDialog(QWidget* parent, const QString& folder, std::optional<Figure> preselected,
                           const SaveFigures& save);

}  // namespace fpi::ui
