# Benchmarks print figures; they are not pass/fail tests and are not part of ctest.
find_package(benchmark REQUIRED)
add_executable(fpi_bench_core bench_core.cpp)
if(FPI_CORE_IPO)
  set_target_properties(fpi_bench_core PROPERTIES INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
endif()
target_link_libraries(fpi_bench_core PRIVATE fpi_core benchmark::benchmark)

# The GUI side (issue 4): export, replot, parameter change to replot, event-loop gaps.
# Offscreen (the program sets QT_QPA_PLATFORM=offscreen itself).
if(FPI_BUILD_GUI)
  add_executable(fpi_bench_ui bench_ui.cpp)
  target_link_libraries(fpi_bench_ui PRIVATE fpi_app fpi_gui fpi_figures fpi_core Qt6::Widgets
    QCustomPlotQt6::QCustomPlotQt6 benchmark::benchmark)
endif()
