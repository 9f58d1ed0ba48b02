# Precompiled headers for the code around the core: the window, the figures, the command
# line and the tests. Every translation unit there that includes qcustomplot.h reads all of
# QtWidgets, QtGui, QtCore and QtPrintSupport (qcustomplot.h includes the module headers),
# and each test file reads GoogleTest or Qt Test: parsed once per group of targets instead
# of once per file (README, Tests, for the figures).
#
# The core (fpi_core) gets none: its compile flags and its sources stay exactly as they
# are, so every run keeps its bits. A precompiled header changes no compile option of the
# targets that use it: GCC only reads the parsed headers instead of their text, and with
# -Winvalid-pch (which CMake adds) says so when a header could not be used.
#
# GCC takes a precompiled header only where every macro that was defined when it was made
# is defined the same way (e.g. QT_SVG_LIB, which only some targets have). So each group's
# header is made by a small target of its own (fpi_pch_*) that links only what every user
# of the group links, and the users take it with REUSE_FROM:
#   fpi_pch_qt        Qt Core/Gui/Widgets/PrintSupport, QCustomPlot, Eigen: the ui/ and app/ libraries, fpisim
#   fpi_pch_qt_test   the same and Qt Test: the window tests (ui.window.*, ui.language.*)
#   fpi_pch_qt_gtest  the same and GoogleTest: the figure, animation and app unit tests
#   fpi_core_tests    GoogleTest, Eigen, nlohmann-json: its own (no Qt, no -fPIC)
#   fpi_cli_tests     GoogleTest, nlohmann-json, Qt Core: its own
# Called at the end of the top-level CMakeLists.txt, when every target exists. The window
# text tests (they link Qt Svg too) have none.

option(FPI_PRECOMPILED_HEADERS "Precompiled headers for Qt, QCustomPlot and the test frameworks (not for the core)" ON)

set(FPI_PCH_STD <algorithm> <array> <atomic> <cmath> <cstdint> <cstdio> <filesystem> <functional>
  <limits> <memory> <optional> <string> <string_view> <vector>)
set(FPI_PCH_QT ${FPI_PCH_STD} <Eigen/Core> <qcustomplot.h>)

# A target that only makes the precompiled header: one empty source, the given links.
function(fpi_pch_host name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "HEADERS;LINK")
  set(src "${PROJECT_BINARY_DIR}/pch/${name}.cpp")
  if(NOT EXISTS "${src}")
    file(WRITE "${src}" "// makes the precompiled header of ${name} (cmake/PrecompiledHeaders.cmake)\n")
  endif()
  add_library(${name} OBJECT "${src}")
  target_link_libraries(${name} PRIVATE ${arg_LINK})
  target_precompile_headers(${name} PRIVATE ${arg_HEADERS})
endfunction()

function(fpi_pch_reuse host)
  foreach(user IN LISTS ARGN)
    if(TARGET ${user})
      target_precompile_headers(${user} REUSE_FROM ${host})
    endif()
  endforeach()
endfunction()

# The window tests' header, made in tests/ui (called at the end of its CMakeLists.txt): Qt
# Test defines QT_TESTCASE_BUILDDIR as the binary directory of each target, and a header
# made elsewhere would differ in it (clang refuses it; GCC silently parses the text).
function(fpi_precompiled_headers_qt_test)
  if(NOT FPI_PRECOMPILED_HEADERS OR NOT TARGET fpi_gui_tests)
    return()
  endif()
  set(qt Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6 Eigen3::Eigen)
  fpi_pch_host(fpi_pch_qt_test HEADERS ${FPI_PCH_QT} <QtTest/QtTest> LINK ${qt} Qt6::Test)
  set(users fpi_gui_tests fpi_language_tests fpi_gui_animation_tests fpi_screenshot_tests)
  foreach(exe IN ITEMS map_view determinism stress beyond_window presentation undo buffer_view lectern monkey tune_dialog)
    list(APPEND users fpi_gui_${exe}_tests)
  endforeach()
  fpi_pch_reuse(fpi_pch_qt_test ${users})
endfunction()

function(fpi_precompiled_headers)
  if(NOT FPI_PRECOMPILED_HEADERS)
    return()
  endif()
  if(TARGET fpi_figures)
    set(qt Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6 Eigen3::Eigen)
    fpi_pch_host(fpi_pch_qt HEADERS ${FPI_PCH_QT} LINK ${qt})
    if(FPI_O0_OUTSIDE_THE_CYCLE)  # its users compile at -O0: the same __OPTIMIZE__
      target_compile_options(fpi_pch_qt PRIVATE -O0)
    endif()
    fpi_pch_reuse(fpi_pch_qt fpi_figures fpi_animation fpi_gui fpi_app fpisim)
  endif()
  if(TARGET fpi_gui_tests)
    find_package(GTest REQUIRED)  # its targets are local to tests/, where it is found first
    set(qt Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6 Eigen3::Eigen)
    fpi_pch_host(fpi_pch_qt_gtest HEADERS ${FPI_PCH_QT} <gtest/gtest.h> LINK ${qt} GTest::gtest)
    if(FPI_TESTS_O0)  # made here, used by tests compiled at -O0: the same __OPTIMIZE__
      target_compile_options(fpi_pch_qt_gtest PRIVATE -O0)
    endif()
    fpi_pch_reuse(fpi_pch_qt_gtest fpi_figures_tests fpi_sweep_figure_tests fpi_animation_tests fpi_app_tests)
  endif()
  if(TARGET fpi_core_tests)
    target_precompile_headers(fpi_core_tests PRIVATE ${FPI_PCH_STD} <Eigen/Core> <gtest/gtest.h> <nlohmann/json.hpp>)
  endif()
  if(TARGET fpi_cli_tests)  # its six files: GoogleTest, nlohmann-json, Qt Core
    target_precompile_headers(fpi_cli_tests PRIVATE ${FPI_PCH_STD} <gtest/gtest.h> <nlohmann/json.hpp> <QString>)
  endif()
endfunction()
