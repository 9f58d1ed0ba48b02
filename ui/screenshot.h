#pragma once
// Screenshot mode (--screenshot): open the main window at a fixed size, let the
// run finish, grab the whole window into a PNG file.

#include <functional>
#include <optional>

#include <QSize>
#include <QString>

#include "core/comparison.h"
#include "core/scenario.h"
#include "ui/presentation.h"

class QApplication;
class QObject;
class QWidget;

namespace fpi::ui {

class BufferView;
class MainWindow;

// The size of the window in screenshot mode (logical pixels; the image has this size
// times the screen's device pixel ratio, 1 on the offscreen platform).
inline constexpr QSize kScreenshotSize{1600, 1000};

// Renders `window` (QWidget::grab) into the PNG file `path`, written under a temporary
// name and renamed when complete. False with *error (naming the path) on failure.
bool grabToPng(QWidget& window, const QString& path, QString* error);

// Calls `then` (in `context`'s thread) once `view` has settled (BufferView::isSettled: it
// looked at the ended run and drew its last cycle, replayed if need be) — at once when it
// already has. Nothing here depends on how long the replay takes.
void whenSettled(BufferView& view, QObject* context, std::function<void()> then);

// Runs the window on `scenario` at `size` until its run has finished and every dock shows
// it (the buffer view included: whenSettled), then grabs it into `path`; with
// `presentation`, in presentation mode at that size. `beforeGrab`, when given, sees the
// window just before it is grabbed. Returns the process exit status (0, or 1 with a
// message on stderr).
int runScreenshot(QApplication& app, const Scenario& scenario, const QString& sourceDescription,
                  const std::vector<ControllerChoice>& controllers,
                  const QString& path, QSize size = kScreenshotSize,
                  const std::optional<PresentationSettings>& presentation = std::nullopt,
                  const std::function<void(MainWindow&)>& beforeGrab = {});

}  // namespace fpi::ui
