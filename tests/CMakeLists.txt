# Qt Test executables, one per unit under test, mirroring the modules. CTest sets the offscreen
# platform on every test so that nothing depends on the developer's display.
set(SWAYLAB_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Reference data (tests QSKIP when absent)")

function(swaylab_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} Qt6::Test)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    SWAYLAB_SHARED_DATA="${SWAYLAB_SHARED_DATA}"
    SWAYLAB_CLI="$<TARGET_FILE:swaylab-cli>"
    SWAYLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600)
endfunction()

# Functions of test `name` that may skip each get their own entry, `name:function`, where CTest
# reports a QSKIP as skipped (not passed): DATA ones need ../shared/data (labelled shared-data;
# scripts/run-tests fails when the data is there and one skipped anyway), MACHINE ones a facility
# the machine may lack. The main entry leaves them to it (SWAYLAB_SEPARATE_ENTRY, separate_entry.h).
function(swaylab_separate_tests name)
  cmake_parse_arguments(S "" "" "DATA;MACHINE" ${ARGN})
  foreach(f IN LISTS S_DATA S_MACHINE)
    add_test(NAME ${name}:${f} COMMAND ${name} ${f})
    set_tests_properties(${name}:${f} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600
      SKIP_REGULAR_EXPRESSION "SKIP   : ")
  endforeach()
  foreach(f IN LISTS S_DATA)
    set_tests_properties(${name}:${f} PROPERTIES LABELS shared-data)
  endforeach()
  set(all ${S_DATA} ${S_MACHINE})
  list(JOIN all "," joined)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;SWAYLAB_SEPARATE_TESTS=${joined}")
endfunction()

add_subdirectory(core)
add_subdirectory(devices)
add_subdirectory(storage)
add_subdirectory(ui)
add_subdirectory(app)
if(SWAYLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
