# Command-line tests: run the real fpisim executable and check exit status, stdout,
# stderr and the files it writes.
add_executable(fpi_cli_tests test_cli.cpp test_cli_messages.cpp test_cli_full_disk.cpp test_cli_presentation.cpp test_sweep_shards.cpp test_animate_cli.cpp
  test_tune_cli.cpp
  ../core/test_support.cpp)
target_link_libraries(fpi_cli_tests PRIVATE fpi_core Qt6::Core Qt6::Gui GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
  GIF::GIF)
target_include_directories(fpi_cli_tests PRIVATE ../core)
target_compile_definitions(fpi_cli_tests PRIVATE
  FPISIM_PATH="$<TARGET_FILE:fpisim>"
  FPI_TEST_DATA_DIR="${FPI_TEST_DATA_DIR}")
add_dependencies(fpi_cli_tests fpisim)
gtest_discover_tests(fpi_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS cli)

# Unit tests of the command line's own parts: the progress reporter and the size check.
add_executable(fpi_app_tests test_progress.cpp)
target_link_libraries(fpi_app_tests PRIVATE fpi_app GTest::gtest GTest::gtest_main)
gtest_discover_tests(fpi_app_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60 LABELS cli)
