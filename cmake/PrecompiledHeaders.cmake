# Precompiled headers for the code around the core: the window, the figures, the command
# line and the tests. Every translation unit there that includes qcustomplot.h reads all of
# QtWidgets, QtGui, QtCore and QtPrintSupport (qcustomplot.h includes the module headers),
# and each test file reads GoogleTest or Qt Test: parsed once per group of targets instead
# of once per file, the build takes about half the CPU time (README, Tests).
#
# The core (fpi_core) gets none: its compile flags and its sources stay exactly as they
# are, so every run keeps its bits. A precompiled header changes no compile option of the
# targets that use it: GCC only reads the parsed headers instead of their text, and with
# -Winvalid-pch (which CMake adds) says so when a header could not be used.
#
# One header per group, shared with REUSE_FROM where the compile flags match (GCC takes a
# precompiled header only under the same predefined macros, e.g. __PIC__ and QT_*_LIB):
#   Qt libraries and fpisim           host fpi_figures
#   Qt Test programs (ui.window.*)    host fpi_gui_tests
#   GoogleTest programs with Qt       host fpi_figures_tests
#   GoogleTest programs of the core   host fpi_core_tests (no Qt, no -fPIC)
# Called at the end of the top-level CMakeLists.txt, when every target exists.

option(FPI_PRECOMPILED_HEADERS "Precompiled headers for Qt, QCustomPlot and the test frameworks (not for the core)" ON)

set(FPI_PCH_STD <algorithm> <array> <atomic> <cmath> <cstdint> <cstdio> <filesystem> <functional>
  <limits> <memory> <optional> <string> <string_view> <vector>)
set(FPI_PCH_QT ${FPI_PCH_STD} <Eigen/Core> <qcustomplot.h>)

# host: the target that compiles the header; users: targets that reuse it (where they exist).
function(fpi_precompile host)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "HEADERS;USERS")
  if(NOT TARGET ${host})
    return()
  endif()
  target_precompile_headers(${host} PRIVATE ${arg_HEADERS})
  foreach(user IN LISTS arg_USERS)
    if(TARGET ${user})
      target_precompile_headers(${user} REUSE_FROM ${host})
    endif()
  endforeach()
endfunction()

function(fpi_precompiled_headers)
  if(NOT FPI_PRECOMPILED_HEADERS)
    return()
  endif()
  fpi_precompile(fpi_figures HEADERS ${FPI_PCH_QT}
    USERS fpi_animation fpi_gui fpi_app fpisim)
  set(qt_test_programs fpi_language_tests fpi_gui_animation_tests)
  foreach(exe IN ITEMS map_view determinism stress beyond_window presentation undo buffer_view)
    list(APPEND qt_test_programs fpi_gui_${exe}_tests)
  endforeach()
  fpi_precompile(fpi_gui_tests HEADERS ${FPI_PCH_QT} <QtTest/QtTest>
    USERS ${qt_test_programs})
  fpi_precompile(fpi_figures_tests HEADERS ${FPI_PCH_QT} <gtest/gtest.h>
    USERS fpi_sweep_figure_tests fpi_animation_tests fpi_app_tests fpi_cli_tests)
  fpi_precompile(fpi_core_tests HEADERS ${FPI_PCH_STD} <Eigen/Core> <gtest/gtest.h> <nlohmann/json.hpp>)
endfunction()
