find_package(GTest REQUIRED)
include(GoogleTest)

# The default and sanitizer presets compile the tests' own code without optimisation: the
# code under test (core/, ui/, app/ and fpisim) keeps the preset's -O2 or -O1, while the
# test programs, mostly GoogleTest and Qt Test macros, compile about three times
# faster (tests/cli/test_cli.cpp under ASan + UBSan with clang: 78 s at -O1, 23 s at -O0).
option(FPI_TESTS_O0 "Compile the test programs at -O0 (on in the default and sanitizer presets)" OFF)
if(FPI_TESTS_O0)
  add_compile_options(-O0)
endif()

set(FPI_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_executable(fpi_core_tests
  core/test_abstract_rotation.cpp
  core/test_buffer_replay.cpp
  core/test_beyond.cpp
  core/test_conformance.cpp
  core/test_decimated_recording.cpp
  core/test_deformation_kinds.cpp
  core/test_delayed_plant.cpp
  core/test_lockstep.cpp
  core/test_metrics.cpp
  core/test_nominal.cpp
  core/test_nominal_kinds.cpp
  core/test_numerical_edges.cpp
  core/test_presets.cpp
  core/test_scenario.cpp
  core/test_simulation.cpp
  core/test_splitmix64.cpp
  core/test_sweep.cpp
  core/test_sweep_parts.cpp
  core/test_trajectory_csv.cpp
  core/test_tune.cpp
  core/test_window_filter.cpp
  core/test_support.cpp
)
target_link_libraries(fpi_core_tests PRIVATE fpi_core GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(fpi_core_tests PRIVATE FPI_TEST_DATA_DIR="${FPI_TEST_DATA_DIR}")
gtest_discover_tests(fpi_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS core)

if(FPI_BUILD_GUI)
  add_subdirectory(cli)
  add_subdirectory(ui)
  add_subdirectory(slurm)
endif()
if(FPI_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The project explains itself: docs/method.md exists, and the README, help pages and the
# program's texts cite its sections, never a document that is not shipped.
if(Python3_EXECUTABLE)
  add_test(NAME docs.methodReferences
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/method_references.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.methodReferences PROPERTIES TIMEOUT 60 LABELS docs)
endif()
# The lockstep kernels' table of sin and cos (core/lane_numbers.h) is the generator's.
if(Python3_EXECUTABLE)
  add_test(NAME core.sincosTableIsGenerated
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/sincos_table.py --check
                   ${PROJECT_SOURCE_DIR}/core/sincos_table.h)
  set_tests_properties(core.sincosTableIsGenerated PROPERTIES TIMEOUT 60 LABELS core)
endif()
if(Python3_EXECUTABLE AND TARGET fpisim)
  add_test(NAME docs.readmeEventKeys
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_event_keys.py $<TARGET_FILE:fpisim>
                   ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(docs.readmeEventKeys PROPERTIES TIMEOUT 60 LABELS docs)
endif()
