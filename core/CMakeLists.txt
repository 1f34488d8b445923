# swaylab_core: pure C++20 analysis on Eigen, with FFTW 3 for the Fourier transforms. No Qt, no I/O,
# no threads.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
add_library(swaylab_core STATIC
  src/conventions.cpp
  src/dsp.cpp
  src/dsp_reference.cpp
  src/fft.cpp
  src/geometry.cpp
  src/cop.cpp
  src/anthropometry.cpp
  src/com.cpp
  src/imu.cpp
  src/measures.cpp
  src/sway_dynamics.cpp
  src/diffusion.cpp
  src/quality.cpp
  src/text.cpp
  src/measure_catalog.cpp
  src/feature_names.cpp
  src/analysis.cpp
  src/simulation.cpp
  src/los.cpp
  src/stance_checks.cpp
  ${SWAYLAB_COMMIT_SOURCE}
)
add_dependencies(swaylab_core swaylab_commit)
target_include_directories(swaylab_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(swaylab_core PUBLIC Eigen3::Eigen PRIVATE PkgConfig::FFTW3)
target_compile_features(swaylab_core PUBLIC cxx_std_20)
# No fused multiply-adds the source does not write, so that a result does not depend on the CPU
# (GCC contracts a*b + c into one FMA wherever the target has it, as arm64 always does).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(swaylab_core PRIVATE -ffp-contract=off)
endif()
