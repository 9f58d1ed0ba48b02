# Figure code shared by the window and the headless export. QCustomPlot is public: the
# API draws into a caller's QCustomPlot.
add_library(fpi_figures STATIC buffer_figure.cpp buffer_figure.h event_markers.cpp event_markers.h figures.cpp figures.h sweep_figure.cpp sweep_figure.h)
target_link_libraries(fpi_figures
  PUBLIC fpi_core Qt6::Core Qt6::Gui Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6
  PRIVATE Qt6::Svg Qt6::PrintSupport)
target_compile_options(fpi_figures PRIVATE -Wall -Wextra)

# The interactive window (main window, parameter panel, worker thread, help).
add_library(fpi_gui STATIC
  gui_main.cpp gui_main.h
  buffer_view.cpp buffer_view.h
  events_editor.cpp events_editor.h
  field_table.cpp field_table.h
  help_panel.cpp help_panel.h
  kick_control.cpp kick_control.h
  live_changes.cpp live_changes.h
  live_run.cpp live_run.h
  main_window.cpp main_window.h
  map_view.cpp map_view.h
  metrics_panel.cpp metrics_panel.h
  parameter_panel.cpp parameter_panel.h
  parameter_widgets.cpp parameter_widgets.h
  plot_panel.cpp plot_panel.h
  run_worker.cpp run_worker.h
  screenshot.h
  "${PROJECT_SOURCE_DIR}/resources/fpisim.qrc"
)
set_target_properties(fpi_gui PROPERTIES AUTOMOC ON AUTORCC ON)
target_link_libraries(fpi_gui
  PUBLIC fpi_core fpi_figures Qt6::Widgets
  PRIVATE Qt6::Svg Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
find_package(Threads REQUIRED)
target_link_libraries(fpi_gui PRIVATE Threads::Threads)
target_compile_options(fpi_gui PRIVATE -Wall -Wextra)
