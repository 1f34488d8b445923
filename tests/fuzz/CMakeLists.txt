# libFuzzer targets, one per reader and one for the analysis core (configure with clang and -DSWAYLAB_FUZZ=ON; see tests/fuzz/run.sh).
foreach(t text c3d serial_line trial_h5 journal analysis phone)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_text PRIVATE swaylab_devices)
target_link_libraries(fuzz_c3d PRIVATE swaylab_devices)
target_link_libraries(fuzz_phone PRIVATE swaylab_devices)
target_link_libraries(fuzz_serial_line PRIVATE swaylab_devices)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # fuzz_trial_h5 seals its inputs again
target_link_libraries(fuzz_trial_h5 PRIVATE swaylab_storage OpenSSL::Crypto)
target_link_libraries(fuzz_journal PRIVATE swaylab_storage)
target_link_libraries(fuzz_analysis PRIVATE swaylab_core)
