# contrib/slurm/sweep.sbatch: its logic without Slurm, and as a job array of 4 tasks on a
# single-node Slurm that the test starts and stops (root only: skipped otherwise).
option(FPI_TEST_SLURM "Test contrib/slurm/sweep.sbatch on a single-node Slurm started by the test (root, slurm-wlm, munge)" ON)
set(sbatch_script "${PROJECT_SOURCE_DIR}/contrib/slurm/sweep.sbatch")
add_test(NAME slurm.script
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/sweep_array_test.sh" script $<TARGET_FILE:fpisim> "${sbatch_script}")
set_tests_properties(slurm.script PROPERTIES LABELS slurm TIMEOUT 120)
if(FPI_TEST_SLURM)
  add_test(NAME slurm.array
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/sweep_array_test.sh" slurm $<TARGET_FILE:fpisim> "${sbatch_script}")
  set_tests_properties(slurm.array PROPERTIES LABELS slurm TIMEOUT 400 SKIP_RETURN_CODE 77)
  if(Python3_EXECUTABLE)
    set_tests_properties(slurm.array PROPERTIES ENVIRONMENT "PYTHON=${Python3_EXECUTABLE}")  # picks free ports
  endif()
endif()
