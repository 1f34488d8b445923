# swaylab_core: pure C++20 + Eigen analysis. No Qt, no I/O, no threads.
add_library(swaylab_core STATIC
  src/conventions.cpp
  src/dsp.cpp
  src/geometry.cpp
  src/cop.cpp
  src/anthropometry.cpp
  src/com.cpp
  src/imu.cpp
  src/measures.cpp
  src/diffusion.cpp
  src/quality.cpp
  src/analysis.cpp
  src/simulation.cpp
  src/los.cpp
)
target_include_directories(swaylab_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
# FFTW (Debian libfftw3-dev) as the backend of Eigen's FFT module: 3–5× faster than the built-in kissfft
# for the long Welch segments and diffusion correlations of 1000 Hz trials.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_compile_definitions(swaylab_core PRIVATE EIGEN_FFTW_DEFAULT)
target_link_libraries(swaylab_core PUBLIC Eigen3::Eigen PRIVATE PkgConfig::FFTW3)
target_compile_features(swaylab_core PUBLIC cxx_std_20)
