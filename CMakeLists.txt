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

# The software version recorded in every result and trial file.
set(SWAYLAB_VERSION_STRING "${PROJECT_VERSION}")
configure_file(core/version.h.in ${CMAKE_BINARY_DIR}/generated/swaylab/core/version.h @ONLY)

add_subdirectory(core)
add_subdirectory(devices)
add_subdirectory(storage)
add_subdirectory(ui)  # the report library always; the widgets with SWAYLAB_BUILD_GUI
add_subdirectory(app)
if(SWAYLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(SWAYLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
