#pragma once
// The buffer figure: the controller's buffers at one cycle (measured W, fitted F = O,
// desired D, deformed X against the buffer index 1 … L), the cycle's q̈ᴰᵉˢ, q̈ᴰᵉᶠ and φ,
// and the rotation seen in its plane (e1, e2) of docs/method.md §3, drawn to scale (with the
// angles magnified beside it when they are too small to see). The same code draws the
// window's buffer view (ui/buffer_view.h) and the headless export buffer.<format>.
//
// GUI thread only, with a QApplication alive (headless: QT_QPA_PLATFORM=offscreen).

#include <string_view>

#include <QString>

#include "core/buffer_replay.h"
#include "ui/figures.h"

class QCustomPlot;

namespace fpi::ui {

// File stem of the exported figure.
inline constexpr std::string_view kBufferFigureName = "buffer";
QString bufferFigureTitle();  // "Buffers of the controller"

struct BufferFigureInput {
  const CycleBuffers* cycle = nullptr;  // none: no cycle computed yet
  double cycleTime_s = 1e-3;
  int plantKind = 0;                    // for the units (m or rad)
  QString runLabel;                     // the run's name when several are overlaid
  QString note;                         // a line under the title ("following the run", …)
};

// Angles below this (rad) are too small to see at the picture's scale: they are drawn
// magnified as well, and the picture says so.
inline constexpr double kVisibleAngle_rad = 0.03;

// Clears `plot` and draws the figure into it (one plot layout: title, buffers, values and
// the rotation's plane, legend). Wider than 1.3 × its height, the values and the plane
// stand beside the buffers; otherwise below them. `fontScale` scales every text. Does
// not replot.
void drawBufferFigure(QCustomPlot& plot, const BufferFigureInput& in, double penWidth = kLivePenWidth,
                      double fontScale = 1.0);

// Draws the figure at width × height pixels and writes it to `path` (as saveFigure).
bool saveBufferFigure(const BufferFigureInput& in, ImageFormat format, const QString& path, int width = 1200,
                      int height = 800, QString* error = nullptr);

}  // namespace fpi::ui
