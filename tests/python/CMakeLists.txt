# pytest over the module fpilab of the build tree, with the interpreter it was built for
# (Debian's python3, python3-pytest); the tests that compare with fpisim need it built.
set(fpilab_test_env
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "PYTHONDONTWRITEBYTECODE=1"
  "FPI_TEST_DATA_DIR=${FPI_TEST_DATA_DIR}")
if(TARGET fpisim)
  list(APPEND fpilab_test_env "FPISIM=$<TARGET_FILE:fpisim>")
endif()
foreach(suite fpilab dask)
  add_test(NAME python.${suite}
           COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py")
  set_tests_properties(python.${suite} PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT "${fpilab_test_env}")
endforeach()
