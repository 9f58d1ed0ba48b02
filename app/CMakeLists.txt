if(FPI_O0_OUTSIDE_THE_CYCLE)
  add_compile_options(-O0)
endif()

add_library(fpi_app STATIC
  animate.cpp
  cli.cpp
  core_messages.cpp
  compare_export.cpp
  headless.cpp
  output_size.cpp
  paper_report.cpp
  report_beyond.cpp
  run_export.cpp
  sweep_export.cpp
  sweep_shards.cpp
  tune_export.cpp
  progress.cpp
  stop_request.cpp
)
target_link_libraries(fpi_app PUBLIC fpi_core fpi_figures fpi_animation fpi_gui Qt6::Core Qt6::Widgets)
target_compile_options(fpi_app PRIVATE -Wall -Wextra)

add_executable(fpisim main.cpp)
target_link_libraries(fpisim PRIVATE fpi_app)
install(TARGETS fpisim RUNTIME DESTINATION bin)
target_compile_definitions(fpi_app PUBLIC FPI_VERSION="${PROJECT_VERSION}")
