# The simulation: plain C++20 and Eigen (plus the header-only nlohmann-json for the
# scenario file). No Qt here: a test of the core links this library alone.

# The presets of docs/method.md §8 live in resources/presets.json and are compiled in.
set(FPI_PRESETS_JSON "${PROJECT_SOURCE_DIR}/resources/presets.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${FPI_PRESETS_JSON}")
file(READ "${FPI_PRESETS_JSON}" FPI_PRESETS_TEXT)
configure_file(presets_data.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/presets_data.cpp" @ONLY)

add_library(fpi_core STATIC
  abstract_rotation.cpp
  buffer_replay.cpp
  channels.cpp
  comparison.cpp
  decimated_recording.cpp
  deformation_kinds.cpp
  disturbance.cpp
  json_values.cpp
  keys.cpp
  list_keys.cpp
  lockstep.cpp
  lockstep_sse2.cpp
  metrics.cpp
  nominal_kinds.cpp
  output_file.cpp
  plant_kinds.cpp
  presets.cpp
  rules.cpp
  scenario.cpp
  scenario_json.cpp
  simulation.cpp
  stop_cause.cpp
  sweep.cpp
  sweep_parts.cpp
  trajectory_csv.cpp
  tune.cpp
  validate.cpp
  window_filter.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/presets_data.cpp"
)
target_include_directories(fpi_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_compile_features(fpi_core PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(fpi_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
# The tune's search (core/tune.cpp): NLopt's global and local derivative-free optimisers
# (Debian: libnlopt-cxx-dev, whose pkg-config module is nlopt_cxx).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FPI_NLOPT REQUIRED IMPORTED_TARGET GLOBAL nlopt_cxx)
target_link_libraries(fpi_core PRIVATE PkgConfig::FPI_NLOPT)
# sqrt and friends need not set errno (the results are the same, the checks go away).
target_compile_options(fpi_core PRIVATE -Wall -Wextra -Wpedantic -fno-math-errno)
set_target_properties(fpi_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The lockstep sweep's kernels (core/lockstep_cycle.h): the cycle's templates on a pack of
# lanes, for SSE2 (the x86-64 baseline), AVX2 and AVX-512 F/DQ/VL (chosen at run time
# where the processor has them). No fused multiply-add in any (no contraction): each lane
# computes the single run's operations.
# The kernels' functions and loops start on 64-byte boundaries: where they fell by chance,
# choosing the deformation from a list (no change to the cycle) made the AVX2 kernel of
# van der Pol 20 % slower (28.5 → 35 ns per run-cycle); aligned it is as fast either way.
set(FPI_KERNEL_OPTIONS "-ffp-contract=off;-Wno-psabi;-falign-functions=64;-falign-loops=64")
set_source_files_properties(lockstep_sse2.cpp PROPERTIES COMPILE_OPTIONS "${FPI_KERNEL_OPTIONS}")
# FPI_LOCKSTEP_KERNELS: the wider kernels built beside SSE2. Each is the same template on
# another pack, and each takes 40-50 s to compile under a sanitizer: the ASan preset builds
# AVX-512 only (eight lanes, every lane index), the TSan preset none (its tests are about
# threads, not lanes); the default build has all three and checks each one's bits.
set(FPI_LOCKSTEP_KERNELS "avx2;avx512" CACHE STRING "Lockstep kernels built beside SSE2 (avx2, avx512; x86-64)")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(kernel_definitions "")
  if("avx2" IN_LIST FPI_LOCKSTEP_KERNELS)
    target_sources(fpi_core PRIVATE lockstep_avx2.cpp)
    set_source_files_properties(lockstep_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;${FPI_KERNEL_OPTIONS}")
    list(APPEND kernel_definitions FPI_LOCKSTEP_AVX2)
  endif()
  if("avx512" IN_LIST FPI_LOCKSTEP_KERNELS)
    target_sources(fpi_core PRIVATE lockstep_avx512.cpp)
    # -mfma: Eigen's headers refuse AVX-512 without it; with -ffp-contract=off nothing is fused
    # but the sin of core/lane_numbers.h, which fuses as the C library does (so AVX2 has it too).
    set_source_files_properties(lockstep_avx512.cpp PROPERTIES COMPILE_OPTIONS
      "-mavx512f;-mavx512dq;-mavx512vl;-mfma;${FPI_KERNEL_OPTIONS}")
    list(APPEND kernel_definitions FPI_LOCKSTEP_AVX512)
  endif()
  set_source_files_properties(lockstep.cpp PROPERTIES COMPILE_DEFINITIONS "${kernel_definitions}")
endif()
# Sanitizer builds (FPI_O0_OUTSIDE_THE_CYCLE): what reads and writes scenario files, presets,
# metrics and sweep parts compiles at -O0; the cycle (simulation, filter, rotation, plants,
# nominals, lockstep, sweeps, recordings) keeps -O1.
if(FPI_O0_OUTSIDE_THE_CYCLE)
  set_source_files_properties(channels.cpp keys.cpp metrics.cpp output_file.cpp presets.cpp rules.cpp
    scenario.cpp scenario_json.cpp json_values.cpp list_keys.cpp validate.cpp stop_cause.cpp sweep_parts.cpp
    "${CMAKE_CURRENT_BINARY_DIR}/presets_data.cpp"
    PROPERTIES COMPILE_OPTIONS -O0)
endif()
# The fuzz targets (tests/fuzz) need the core's coverage: with FPI_BUILD_FUZZERS it is
# instrumented for libFuzzer, which the sanitizer runtimes of the other programs accept.
if(FPI_BUILD_FUZZERS)
  target_compile_options(fpi_core PRIVATE -fsanitize=fuzzer-no-link)
endif()
# The control cycle crosses three translation units (simulation with the controller and
# the plant, filter, rotation); inlined across them at link time it needs 8 % fewer instructions. No
# result changes: no reassociation, and no fused multiply-add on the x86-64 baseline.
# Programs that run cycles in bulk (fpisim, the benchmarks) link the core the same way.
if(FPI_CORE_IPO)
  set_target_properties(fpi_core PROPERTIES INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
endif()
