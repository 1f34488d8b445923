# swaylab_core: pure C++20 + Eigen analysis. No Qt, no I/O, no threads.
add_library(swaylab_core STATIC
  src/conventions.cpp
  src/dsp.cpp
  src/fft.cpp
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
# Fourier transforms are SwayLab's own (src/fft.cpp): FFTW's planner set-up (~2 ms, plus 1–8 ms per
# transform size) cost more than a whole `swaylab-cli analyze` run.
target_link_libraries(swaylab_core PUBLIC Eigen3::Eigen)
target_compile_features(swaylab_core PUBLIC cxx_std_20)
swaylab_optimize_hot(swaylab_core)
# No fused multiply-adds the source does not write: the results must not depend on the compiler or
# the -march (the vector FFT passes, where AVX-512 brings FMA, are bit-identical to the scalar ones).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(swaylab_core PRIVATE -ffp-contract=off)
endif()
