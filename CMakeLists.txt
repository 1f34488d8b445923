cmake_minimum_required(VERSION 3.25)
project(SwayLab VERSION 0.1.0 DESCRIPTION "Open-source posturography workstation" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SWAYLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWAYLAB_BUILD_TESTS "Build the Qt Test suite" ON)
option(SWAYLAB_BUILD_BENCH "Build the Google Benchmark executables in tests/bench" ON)
option(SWAYLAB_BUILD_GUI "Build the Qt Widgets workstation" ON)
option(SWAYLAB_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
option(SWAYLAB_STDLIB_CHECKS "libstdc++'s bounds and precondition checks (_GLIBCXX_ASSERTIONS; with \
SWAYLAB_SANITIZE also ASan's annotations of std::vector, _GLIBCXX_SANITIZE_VECTOR)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SWAYLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SWAYLAB_STDLIB_CHECKS)
  add_compile_definitions(_GLIBCXX_ASSERTIONS)
  # No std::vector crosses into Qt, HDF5 or Eigen code built without the annotations, which is the
  # condition under which they give no false container-overflow reports.
  if(SWAYLAB_SANITIZE)
    add_compile_definitions(_GLIBCXX_SANITIZE_VECTOR)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Sql Test SerialPort Concurrent Svg LinguistTools)
find_package(QCustomPlotQt6 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
qt_standard_project_setup()
# Every program links SwayLab's own libraries statically and the rest from the system: an
# installed program needs no RPATH (and the static swaylab-cli has none to rewrite).
set(CMAKE_SKIP_INSTALL_RPATH ON)

# The software version recorded in every result and trial file.
set(SWAYLAB_VERSION_STRING "${PROJECT_VERSION}")
configure_file(core/version.h.in ${CMAKE_BINARY_DIR}/generated/swaylab/core/version.h @ONLY)
# The git commit, at every build, into one small generated source of swaylab_core.
set(SWAYLAB_COMMIT_SOURCE ${CMAKE_BINARY_DIR}/generated/swaylab_commit.cpp)
set(SWAYLAB_GIT_COMMIT "" CACHE STRING "The commit to record when building outside a git checkout")
add_custom_target(swaylab_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${SWAYLAB_COMMIT_SOURCE}
          -DVERSION=${SWAYLAB_VERSION_STRING} -DSWAYLAB_GIT_COMMIT=${SWAYLAB_GIT_COMMIT}
          -P ${CMAKE_SOURCE_DIR}/scripts/git-commit.cmake
  BYPRODUCTS ${SWAYLAB_COMMIT_SOURCE}
  COMMENT "Recording the git commit")

add_subdirectory(core)
add_subdirectory(devices)
add_subdirectory(storage)
add_subdirectory(ui)  # the report library always; the widgets with SWAYLAB_BUILD_GUI
add_subdirectory(app)
add_subdirectory(resources)
if(SWAYLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(SWAYLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The Debian package (cpack -G DEB; scripts/package): the install rules above, stripped programs
# with their debug symbols in swaylab-dbgsym, the Depends computed from the shared libraries.
set(CPACK_PACKAGE_NAME swaylab)
set(CPACK_PACKAGE_VENDOR "The SwayLab developers")
set(CPACK_PACKAGE_CONTACT "The SwayLab developers <swaylab@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "posturography workstation: balance tests on a force plate and a trunk IMU")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://github.com/swaylab/swaylab")
set(CPACK_PACKAGE_INSTALL_DIRECTORY "/usr")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Strips the programs in swaylab and keeps their symbols in swaylab-dbgsym (.ddeb); not with
# CPACK_STRIP_FILES, which would strip them before the split.
set(CPACK_DEBIAN_DEBUGINFO_PACKAGE ON)
# The synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY; CPack indents these lines (an empty one: " .").
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "SwayLab runs clinical balance tests (quiet stance, Romberg, mCTSIB, tandem,
single-leg stance, limits of stability) on a force plate and a trunk-worn IMU,
and analyses balance recordings in batches: the centre of pressure, the
centre of mass and the published sway measures, review against normative
data, trends and a PDF report.

swaylab is the workstation; swaylab-cli does everything headless.")
# Plugins the programs load at run time, which the shared-library scan cannot see: the SQLite
# driver of the study registry, and (recommended: a clinic network's registry on a server,
# docs/clinic-network.md) the PostgreSQL driver. (The xcb platform and the SVG icon engine come
# with libqt6gui6 and libqt6svg6.)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libqt6sql6-psql")
include(CPack)
