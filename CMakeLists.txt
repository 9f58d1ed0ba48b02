cmake_minimum_required(VERSION 3.25)
project(FpiLab VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Interactive simulator of the multiple-components fixed point iteration-based adaptive controller")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Link-time optimisation of the core in Release builds with GCC (core/CMakeLists.txt).
set(FPI_CORE_IPO OFF)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT FPI_CORE_IPO LANGUAGES CXX)
endif()

option(FPI_BUILD_GUI "Build the Qt window, the figures and the fpisim executable" ON)
option(FPI_BUILD_TESTS "Build the test suite" ON)
option(FPI_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
set(FPI_WITH_FFMPEG AUTO CACHE STRING
    "MP4 animations through FFmpeg's libavformat, libavcodec, libswscale: AUTO (when found), ON (required), OFF")
set_property(CACHE FPI_WITH_FFMPEG PROPERTY STRINGS AUTO ON OFF)
option(FPI_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
# The sanitizer presets compile everything but the control cycle at -O0: the window, the
# figures, the command line and core's readers and writers of scenario files, presets and
# sweep parts (nlohmann-json's templates, the costliest code to compile under ASan). The
# code that runs cycles in bulk keeps the preset's -O1 (core/CMakeLists.txt names it).
option(FPI_O0_OUTSIDE_THE_CYCLE "Compile all but the control cycle at -O0 (on in the sanitizer presets)" OFF)

# The Python module fpilab, for Debian's python3 (the one that python3-numpy and
# python3-distributed serve) unless -DPython3_EXECUTABLE=... names another interpreter.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 interpreter that fpilab is built for and tested with")
endif()
find_package(Python3 3.10 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
set(FPI_PYTHON_FOUND OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(FPI_PYTHON_FOUND ON)
endif()
option(FPI_BUILD_PYTHON "Build the Python module fpilab (needs the Python 3 headers and pybind11)" ${FPI_PYTHON_FOUND})
if(FPI_BUILD_PYTHON AND NOT FPI_PYTHON_FOUND)
  message(FATAL_ERROR "FPI_BUILD_PYTHON needs Python 3 with its headers and pybind11 (Debian: python3-dev, pybind11-dev)")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

include(cmake/PrecompiledHeaders.cmake)  # (its functions; called when the targets exist)

add_subdirectory(core)
# moc runs as soon as the build starts, beside the core: it reads only the project's own
# headers, never a file that a library the Qt target links is still generating (by default
# a target's moc waits for every library it links to be built).
set(CMAKE_AUTOGEN_ORIGIN_DEPENDS OFF)
if(FPI_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Svg PrintSupport Concurrent Test LinguistTools)
  find_package(QCustomPlotQt6 REQUIRED)
  find_package(GIF 5 REQUIRED)  # giflib: the animated GIFs of ui/animation.h
  add_subdirectory(ui)
  add_subdirectory(app)
endif()

if(FPI_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(FPI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FPI_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
if(FPI_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Precompiled headers for the Qt and test targets (cmake/PrecompiledHeaders.cmake).
fpi_precompiled_headers()

# Desktop entry, icons, AppStream metainfo, manual page and the Debian package (CPack).
include(cmake/Packaging.cmake)
