# fpilab: the package fpilab/ (__init__.py) and its extension fpilab._core, which links the
# core library alone (no Qt). The build tree holds the package as it is installed, so that
# PYTHONPATH=<build>/python imports it (the tests do).
set(fpilab_dir "${CMAKE_CURRENT_BINARY_DIR}/fpilab")

pybind11_add_module(fpilab_core MODULE fpilab_core.cpp)
set_target_properties(fpilab_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY "${fpilab_dir}")
target_link_libraries(fpilab_core PRIVATE fpi_core)
target_compile_options(fpilab_core PRIVATE -Wall -Wextra)
if(FPI_CORE_IPO)
  set_target_properties(fpilab_core PROPERTIES INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)  # as the core (core/CMakeLists.txt)
endif()

add_custom_command(OUTPUT "${fpilab_dir}/__init__.py"
                   COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_CURRENT_SOURCE_DIR}/fpilab/__init__.py" "${fpilab_dir}/__init__.py"
                   DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fpilab/__init__.py")
add_custom_target(fpilab_package ALL DEPENDS "${fpilab_dir}/__init__.py")
add_dependencies(fpilab_core fpilab_package)

# Installed where Debian's python3 finds it: a Debian package (prefix /usr) puts modules in
# /usr/lib/python3/dist-packages, for every Python 3 version; under any other prefix
# (/usr/local by default) Debian's python3 looks in PREFIX/lib/python3.X/dist-packages.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(fpilab_default_dir "lib/python3/dist-packages")
else()
  set(fpilab_default_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
endif()
set(FPI_PYTHON_INSTALL_DIR "${fpilab_default_dir}" CACHE STRING
    "Where cmake --install puts the package fpilab, relative to the prefix (a Debian package: lib/python3/dist-packages)")
install(TARGETS fpilab_core LIBRARY DESTINATION "${FPI_PYTHON_INSTALL_DIR}/fpilab")
install(FILES fpilab/__init__.py DESTINATION "${FPI_PYTHON_INSTALL_DIR}/fpilab")
