# Figure code shared by the window and the headless export.
add_library(fpi_figures STATIC figures.cpp)
target_link_libraries(fpi_figures
  PUBLIC fpi_core Qt6::Core Qt6::Gui Qt6::Widgets
  PRIVATE Qt6::Svg Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
target_compile_options(fpi_figures PRIVATE -Wall -Wextra)

# The interactive window (main window, parameter panel, worker thread, help).
add_library(fpi_gui STATIC
  gui_main.cpp
)
set_target_properties(fpi_gui PROPERTIES AUTOMOC ON AUTORCC ON)
target_link_libraries(fpi_gui
  PUBLIC fpi_core fpi_figures Qt6::Widgets
  PRIVATE Qt6::Concurrent Qt6::Svg Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
target_compile_options(fpi_gui PRIVATE -Wall -Wextra)
