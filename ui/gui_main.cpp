// Placeholder until the main window lands: reports that the GUI is not built yet.
#include "ui/gui_main.h"

#include <cstdio>

#include <QApplication>

namespace fpi::ui {

int runGui(QApplication&, const Scenario&, const GuiOptions&) {
  std::fprintf(stderr, "fpisim: the interactive window is not available in this build\n");
  return 1;
}

}  // namespace fpi::ui
