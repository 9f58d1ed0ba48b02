if(FPI_O0_OUTSIDE_THE_CYCLE)
  add_compile_options(-O0)
endif()

# Figure code shared by the window and the headless export. QCustomPlot is public: the
# API draws into a caller's QCustomPlot.
add_library(fpi_figures STATIC buffer_figure.cpp buffer_figure.h event_markers.cpp event_markers.h figures.cpp figures.h
  dashed_lines.cpp dashed_lines.h figure_data.cpp figure_data.h figure_export.cpp figure_specs.cpp figure_specs.h figure_text.cpp figure_text.h
  run_text.cpp run_text.h
  sweep_figure.cpp sweep_figure.h tune_figure.cpp tune_figure.h plot_list.cpp plot_list.h)
target_link_libraries(fpi_figures
  PUBLIC fpi_core Qt6::Core Qt6::Gui Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6
  PRIVATE Qt6::Svg Qt6::PrintSupport)
target_compile_options(fpi_figures PRIVATE -Wall -Wextra)

# Animations of a run (GIF through giflib; MP4 through FFmpeg's libraries when found) and
# the choice of figures by name, for the window and the headless export.
add_library(fpi_animation STATIC
  animation.cpp animation.h animation_encoder.h animation_gif.cpp animation_mp4.cpp
  plot_choice.cpp plot_choice.h)
target_link_libraries(fpi_animation
  PUBLIC fpi_figures Qt6::Widgets
  PRIVATE GIF::GIF QCustomPlotQt6::QCustomPlotQt6)
target_compile_options(fpi_animation PRIVATE -Wall -Wextra)
if(NOT FPI_WITH_FFMPEG STREQUAL "OFF")
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(FPI_FFMPEG QUIET IMPORTED_TARGET GLOBAL libavformat libavcodec libswscale libavutil)
  endif()
  if(FPI_FFMPEG_FOUND)
    target_link_libraries(fpi_animation PRIVATE PkgConfig::FPI_FFMPEG)
    target_compile_definitions(fpi_animation PUBLIC FPI_HAVE_FFMPEG=1)
    message(STATUS "MP4 animations: FFmpeg's libavformat ${FPI_FFMPEG_libavformat_VERSION}")
  elseif(FPI_WITH_FFMPEG STREQUAL "ON")
    message(FATAL_ERROR "FPI_WITH_FFMPEG=ON needs libavformat, libavcodec, libswscale and libavutil "
                        "(Debian: libavformat-dev libavcodec-dev libswscale-dev libavutil-dev)")
  else()
    message(STATUS "MP4 animations: off (FFmpeg's libraries not found); GIF only")
  endif()
endif()

# The interactive window (main window, parameter panel, worker thread, help).
add_library(fpi_gui STATIC
  gui_main.cpp gui_main.h
  animation_dialog.cpp animation_dialog.h
  animation_job.cpp animation_job.h
  background_job.h
  buffer_view.cpp buffer_view.h
  data_export.cpp data_export.h
  job_progress.cpp job_progress.h
  events_editor.cpp events_editor.h
  field_table.cpp field_table.h
  figure_export_dialog.cpp figure_export_dialog.h
  help_panel.cpp help_panel.h
  kick_control.cpp kick_control.h
  language.cpp language.h
  language_menu.cpp language_menu.h
  live_changes.cpp live_changes.h
  live_plot.cpp live_plot.h
  live_run.cpp live_run.h
  main_window.cpp main_window.h
  main_window_data_export.cpp
  main_window_figure_export.cpp
  main_window_files.cpp
  main_window_settings.cpp
  main_window_toolbar.cpp
  map_view.cpp map_view.h
  metrics_panel.cpp metrics_panel.h
  parameter_panel.cpp parameter_panel.h
  parameter_widgets.cpp parameter_widgets.h
  plot_panel.cpp plot_panel.h
  plot_panel_cells.cpp
  plot_panel_scale.cpp
  presentation.cpp presentation.h
  preset_match.cpp preset_match.h
  run_strip.cpp run_strip.h
  tune_dialog.cpp tune_dialog.h
  tune_names.cpp tune_names.h
  tune_run.cpp
  run_worker.cpp run_worker.h
  screenshot.h
  undo.cpp undo.h
  "${PROJECT_SOURCE_DIR}/resources/fpisim.qrc"
)
set_target_properties(fpi_gui PROPERTIES AUTOMOC ON AUTORCC ON)
target_link_libraries(fpi_gui
  PUBLIC fpi_core fpi_figures fpi_animation Qt6::Widgets
  PRIVATE Qt6::Svg Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
find_package(Threads REQUIRED)
target_link_libraries(fpi_gui PRIVATE Threads::Threads)
target_compile_options(fpi_gui PRIVATE -Wall -Wextra)

# The translations (translations/*.ts, kept up to date by tools/update-translations.sh),
# compiled by lrelease at build time and embedded under :/fpisim/i18n, so that the
# installed program needs no files of its own for them.
set(FPI_TS_FILES "${PROJECT_SOURCE_DIR}/translations/fpilab_hu.ts")
qt_add_lrelease(fpi_gui TS_FILES ${FPI_TS_FILES} QM_FILES_OUTPUT_VARIABLE fpi_qm_files OPTIONS -silent)
qt_add_resources(fpi_gui fpi_translations PREFIX /fpisim/i18n BASE "${CMAKE_CURRENT_BINARY_DIR}" FILES ${fpi_qm_files})

# Writes translations/core_strings.cpp, the texts of core for lupdate (tools/core_strings.cpp).
add_executable(fpi_core_strings "${PROJECT_SOURCE_DIR}/tools/core_strings.cpp")
target_link_libraries(fpi_core_strings PRIVATE fpi_core)
