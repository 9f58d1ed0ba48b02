# fpilab: the package fpilab/ (__init__.py) and its extension fpilab._core, which links the
# core library alone (no Qt). The build tree holds the package as it is installed, so that
# PYTHONPATH=<build>/python imports it (the tests do).
set(fpilab_dir "${CMAKE_CURRENT_BINARY_DIR}/fpilab")

pybind11_add_module(fpilab_core MODULE fpilab_core.cpp)
set_target_properties(fpilab_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY "${fpilab_dir}")
target_link_libraries(fpilab_core PRIVATE fpi_core)
target_compile_options(fpilab_core PRIVATE -Wall -Wextra)
target_link_options(fpilab_core PRIVATE LINKER:-z,now)  # full RELRO, as fpisim (cmake/Packaging.cmake)
if(FPI_CORE_IPO)
  set_target_properties(fpilab_core PROPERTIES INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)  # as the core (core/CMakeLists.txt)
endif()

add_custom_command(OUTPUT "${fpilab_dir}/__init__.py"
                   COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_CURRENT_SOURCE_DIR}/fpilab/__init__.py" "${fpilab_dir}/__init__.py"
                   DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fpilab/__init__.py")
add_custom_target(fpilab_package ALL DEPENDS "${fpilab_dir}/__init__.py")
add_dependencies(fpilab_core fpilab_package)

# Installed where Debian's python3 finds it: a Debian package (prefix /usr, as CPack
# installs it) puts modules in /usr/lib/python3/dist-packages; under any other prefix
# (/usr/local by default) Debian's python3 looks in PREFIX/lib/python3.X/dist-packages.
# The prefix is the one of the install, not of the configure step, so it is chosen then.
set(FPI_PYTHON_MODULE_DIR "" CACHE STRING
    "Where cmake --install puts the package fpilab, relative to the prefix (empty: as Debian's python3 finds it)")
set(fpilab_versioned_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
install(CODE "
  set(fpilab_dir \"${FPI_PYTHON_MODULE_DIR}\")
  if(NOT fpilab_dir)
    if(CMAKE_INSTALL_PREFIX MATCHES \"(^|/)usr$\")  # /usr, or CPack's staging of it
      set(fpilab_dir lib/python3/dist-packages)
    else()
      set(fpilab_dir ${fpilab_versioned_dir})
    endif()
  endif()
  set(fpilab_target \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/\${fpilab_dir}/fpilab\")
  file(INSTALL \"$<TARGET_FILE:fpilab_core>\" \"${CMAKE_CURRENT_SOURCE_DIR}/fpilab/__init__.py\"
       DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${fpilab_dir}/fpilab\")
  if(CMAKE_INSTALL_DO_STRIP)  # cmake --install --strip, and CPack's CPACK_STRIP_FILES
    execute_process(COMMAND \"${CMAKE_STRIP}\" --strip-unneeded \"\${fpilab_target}/$<TARGET_FILE_NAME:fpilab_core>\")
  endif()
")
