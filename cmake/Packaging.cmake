# Installation beyond the executable (app/CMakeLists.txt installs fpisim): the desktop
# entry, the hicolor icons, the AppStream metainfo, the manual page, the copyright file and
# the Debian changelog; and the Debian package made from all of it by CPack
# (`cpack --preset default`, i.e. `cpack -G DEB` in build/default). The icons' PNG sizes,
# the manual page and the copyright file are made at build time from resources/fpisim.svg,
# `fpisim --help` (with packaging/fpisim.h2m) and LICENSE, so none of them is kept twice.

include(GNUInstallDirs)

option(FPI_INSTALL_DATA
       "Build and install the desktop entry, icons, AppStream metainfo, manual page and licence (needs help2man and rsvg-convert)"
       ON)
if(NOT FPI_BUILD_GUI OR NOT FPI_INSTALL_DATA)
  return()
endif()

set(FPI_PACKAGE_NAME fpi-lab)
set(FPI_PACKAGE_MAINTAINER "FPI Lab maintainers <maintainers@users.noreply.fpilab.example>")
set(FPI_APPSTREAM_ID org.example.fpilab)  # why this id: packaging/org.example.fpilab.metainfo.xml
set(FPI_PACKAGE_DOCDIR "${CMAKE_INSTALL_DATADIR}/doc/${FPI_PACKAGE_NAME}")
set(fpi_pkg_src "${PROJECT_SOURCE_DIR}/packaging")
set(fpi_pkg_bin "${PROJECT_BINARY_DIR}/packaging")
set_property(DIRECTORY "${PROJECT_SOURCE_DIR}" APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${PROJECT_SOURCE_DIR}/LICENSE" "${fpi_pkg_src}/changelog"
             "${fpi_pkg_src}/${FPI_APPSTREAM_ID}.metainfo.xml")

foreach(tool help2man rsvg-convert gzip)
  string(MAKE_C_IDENTIFIER "FPI_${tool}" var)
  string(TOUPPER "${var}" var)
  find_program(${var} ${tool})
  if(NOT ${var})
    message(FATAL_ERROR "${tool} is needed for the installed data (Debian: bash .ci/install-deps); "
                        "configure with -DFPI_INSTALL_DATA=OFF to build without it")
  endif()
endforeach()

# --- the versions the packaging files name must be the project's ---------------------------
string(REPLACE "." "\\." fpi_version_re "${PROJECT_VERSION}")
file(STRINGS "${fpi_pkg_src}/changelog" fpi_changelog_head LIMIT_COUNT 1)
string(REPLACE "\\;" ";" fpi_changelog_head "${fpi_changelog_head}")
if(NOT fpi_changelog_head MATCHES "^${FPI_PACKAGE_NAME} \\(${fpi_version_re}-([0-9]+)\\) ")
  message(FATAL_ERROR "packaging/changelog begins with '${fpi_changelog_head}', but the project's version "
                      "is ${PROJECT_VERSION}: add an entry '${FPI_PACKAGE_NAME} (${PROJECT_VERSION}-1) ...' on top")
endif()
set(FPI_DEBIAN_RELEASE "${CMAKE_MATCH_1}")
file(READ "${fpi_pkg_src}/${FPI_APPSTREAM_ID}.metainfo.xml" fpi_metainfo)
if(NOT fpi_metainfo MATCHES "<release version=\"([^\"]*)\"" OR NOT CMAKE_MATCH_1 STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "the newest <release> of packaging/${FPI_APPSTREAM_ID}.metainfo.xml is "
                      "'${CMAKE_MATCH_1}', but the project's version is ${PROJECT_VERSION}: add a release on top")
endif()

# The manual page is dated by the newest changelog entry, not by the day of the build. It is
# English: fpisim --help follows the locale (and LANGUAGE, which outranks LC_ALL=C.UTF-8 in
# Qt's choice), so help2man runs it in the C locale without LANGUAGE.
find_program(FPI_DPKG_PARSECHANGELOG dpkg-parsechangelog)
set(fpi_help2man_env "${CMAKE_COMMAND}" -E env --unset=LANGUAGE "LC_ALL=C.UTF-8")
if(FPI_DPKG_PARSECHANGELOG)
  execute_process(COMMAND "${FPI_DPKG_PARSECHANGELOG}" -l "${fpi_pkg_src}/changelog" -S Timestamp
                  OUTPUT_VARIABLE fpi_release_epoch OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(fpi_release_epoch MATCHES "^[0-9]+$")
    list(APPEND fpi_help2man_env "SOURCE_DATE_EPOCH=${fpi_release_epoch}")
  endif()
endif()

# --- copyright: Debian's machine-readable form of LICENSE -----------------------------------
file(READ "${PROJECT_SOURCE_DIR}/LICENSE" fpi_license)
if(NOT fpi_license MATCHES "\nCopyright \\(c\\) ([^\n]+)\n+(.+)$")
  message(FATAL_ERROR "LICENSE has no line 'Copyright (c) YEAR HOLDERS' followed by the licence's terms")
endif()
set(FPI_COPYRIGHT_HOLDERS "${CMAKE_MATCH_1}")
string(STRIP "${CMAKE_MATCH_2}" fpi_license_body)
string(REPLACE "\n" "\n " fpi_license_body " ${fpi_license_body}")
string(REPLACE "\n \n" "\n .\n" FPI_LICENSE_BODY "${fpi_license_body}")
configure_file("${fpi_pkg_src}/copyright.in" "${fpi_pkg_bin}/copyright" @ONLY)

# --- files made at build time ----------------------------------------------------------------
set(fpi_man "${fpi_pkg_bin}/fpisim.1")
add_custom_command(
  OUTPUT "${fpi_man}.gz"
  COMMAND ${fpi_help2man_env} "${FPI_HELP2MAN}" --no-info --section=1
          "--name=simulate fixed point iteration-based adaptive control of a delayed van der Pol oscillator"
          "--include=${fpi_pkg_src}/fpisim.h2m" "--output=${fpi_man}" "$<TARGET_FILE:fpisim>"
  COMMAND "${FPI_GZIP}" -9nf "${fpi_man}"
  DEPENDS fpisim "${fpi_pkg_src}/fpisim.h2m"
  COMMENT "Making the manual page fpisim.1 from fpisim --help"
  VERBATIM)

set(fpi_changelog "${fpi_pkg_bin}/changelog.Debian")
add_custom_command(
  OUTPUT "${fpi_changelog}.gz"
  COMMAND "${CMAKE_COMMAND}" -E copy "${fpi_pkg_src}/changelog" "${fpi_changelog}"
  COMMAND "${FPI_GZIP}" -9nf "${fpi_changelog}"
  DEPENDS "${fpi_pkg_src}/changelog"
  VERBATIM)

set(fpi_icon_sizes 16 22 24 32 48 64 128 256)
set(fpi_icons "")
foreach(size IN LISTS fpi_icon_sizes)
  set(png "${fpi_pkg_bin}/icons/${size}x${size}/fpisim.png")
  add_custom_command(
    OUTPUT "${png}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${fpi_pkg_bin}/icons/${size}x${size}"
    COMMAND "${FPI_RSVG_CONVERT}" --width=${size} --height=${size} "--output=${png}"
            "${PROJECT_SOURCE_DIR}/resources/fpisim.svg"
    DEPENDS "${PROJECT_SOURCE_DIR}/resources/fpisim.svg"
    VERBATIM)
  list(APPEND fpi_icons "${png}")
  install(FILES "${png}" DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps")
endforeach()

add_custom_target(fpi_install_data ALL DEPENDS "${fpi_man}.gz" "${fpi_changelog}.gz" ${fpi_icons})

# --- what `cmake --install` puts where --------------------------------------------------------
install(FILES "${PROJECT_SOURCE_DIR}/resources/fpisim.desktop" DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
install(FILES "${PROJECT_SOURCE_DIR}/resources/fpisim.svg" DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")
install(FILES "${fpi_pkg_src}/${FPI_APPSTREAM_ID}.metainfo.xml" DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo")
install(FILES "${fpi_man}.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
install(FILES "${fpi_pkg_bin}/copyright" "${fpi_changelog}.gz" DESTINATION "${FPI_PACKAGE_DOCDIR}")
install(FILES "${fpi_pkg_src}/lintian-overrides" DESTINATION "${CMAKE_INSTALL_DATADIR}/lintian/overrides"
        RENAME "${FPI_PACKAGE_NAME}")

# Full RELRO: with relro (the toolchain's default) and bindnow the executable's global
# offset table is read-only once it has started.
target_link_options(fpisim PRIVATE LINKER:-z,now)

# --- checks of the data files (ctest -L packaging) -------------------------------------------
if(FPI_BUILD_TESTS)
  find_program(FPI_DESKTOP_FILE_VALIDATE desktop-file-validate)
  find_program(FPI_APPSTREAMCLI appstreamcli)
  if(FPI_DESKTOP_FILE_VALIDATE)
    add_test(NAME packaging.desktop_entry
             COMMAND "${FPI_DESKTOP_FILE_VALIDATE}" "${PROJECT_SOURCE_DIR}/resources/fpisim.desktop")
    # Hints (e.g. two main menu categories) fail the test too.
    set_tests_properties(packaging.desktop_entry PROPERTIES LABELS packaging
                         FAIL_REGULAR_EXPRESSION ": (error|warning|hint): ")
  else()
    message(STATUS "desktop-file-validate not found: the desktop entry is not checked (Debian: desktop-file-utils)")
  endif()
  if(FPI_APPSTREAMCLI)
    add_test(NAME packaging.metainfo
             COMMAND "${FPI_APPSTREAMCLI}" validate --no-net --explain
                     "${fpi_pkg_src}/${FPI_APPSTREAM_ID}.metainfo.xml")
    set_tests_properties(packaging.metainfo PROPERTIES LABELS packaging)
  else()
    message(STATUS "appstreamcli not found: the AppStream metainfo is not checked (Debian: appstream)")
  endif()
endif()

# --- the Debian package --------------------------------------------------------------------------
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME "${FPI_PACKAGE_NAME}")
set(CPACK_PACKAGE_VENDOR "The FPI Lab authors")
set(CPACK_PACKAGE_CONTACT "${FPI_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulator of a fixed point iteration-based adaptive controller")
set(CPACK_PACKAGE_DESCRIPTION [=[
FPI Lab simulates the fixed point iteration-based adaptive controller of
J. K. Tar's school (Óbuda University) in its multiple-components form: the
controller keeps a short buffer of filtered positions and deforms it, cycle
after cycle, by an abstract rotation until the response of the real system
matches the kinematic design, although it knows the system only through an
imprecise model. The system under control is a van der Pol oscillator with a
time delay.

The window shows the run's trajectory, phase portrait, accelerations, control
force, rotation angle and tracking error as it unfolds, the adaptive
controller beside its non-adaptive twin, and a stability map over any two
parameters. Without a window, fpisim exports runs, comparisons, parameter
sweeps and a reproduction of the seed paper's simulations as CSV, JSON and
figures.]=])
set(CPACK_DEBIAN_PACKAGE_RELEASE "${FPI_DEBIAN_RELEASE}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends: computed by dpkg-shlibdeps from the binaries
if(FPI_BUILD_PYTHON)
  # The module fpilab is an extension of the interpreter it was built for, and imports
  # numpy: its dependencies are that interpreter's version, from the configure step, and
  # numpy (a Python import, which no shared-library tool sees).
  math(EXPR fpi_python_next "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}~), python3 (<< ${Python3_VERSION_MAJOR}.${fpi_python_next}), python3-numpy")
endif()
# Qt's own translations: the buttons of Qt's dialogs (Open, Cancel) in Hungarian too, when
# the window runs in Hungarian (ui/language.cpp loads them if they are installed).
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "qt6-translations-l10n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
include(CPack)
