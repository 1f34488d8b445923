# Thin entry points: wiring only.
# swaylab-cli is lean (core + readers + the JSON writer: no Qt, HDF5 or SQLite) and runs `analyze`
# itself; every other command goes to swaylab-cli-full beside it (see cli_main.cpp).
add_library(swaylab_cli_common STATIC cli_args.cpp cli_common.cpp cli_analyze.cpp)
target_include_directories(swaylab_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swaylab_cli_common PUBLIC swaylab_readers swaylab_results swaylab_core)
swaylab_optimize_hot(swaylab_cli_common)
find_package(Threads REQUIRED)
target_link_libraries(swaylab_cli_common PUBLIC Threads::Threads)

add_executable(swaylab-cli cli_main.cpp)
target_link_libraries(swaylab-cli PRIVATE swaylab_cli_common)
# A fully static, position-dependent program: no dynamic loader, no shared library to map and
# relocate at every start (a page fault costs ~11 µs on the CI machine; `--version` took 5.5 ms with
# shared libraries, 1.3 ms static). Not with the sanitizers, whose runtime must be shared.
if(NOT SWAYLAB_SANITIZE)
  set_target_properties(swaylab-cli PROPERTIES POSITION_INDEPENDENT_CODE OFF)
  target_link_options(swaylab-cli PRIVATE -static -no-pie)
endif()
target_compile_definitions(swaylab-cli PRIVATE SWAYLAB_FULL_CLI_EXE="swaylab-cli-full")
add_dependencies(swaylab-cli swaylab-cli-full)

add_executable(swaylab-cli-full cli_full_main.cpp cli_commands.cpp)
target_link_libraries(swaylab-cli-full PRIVATE swaylab_cli_common swaylab_storage swaylab_devices swaylab_core Qt6::Core)
# `swaylab-cli report` runs this program (next to swaylab-cli), so the analysis commands stay free
# of GUI libraries and start fast. It needs ui/ (the report library): without the GUI there is no
# report program, and `report` says it cannot run it.
target_compile_definitions(swaylab-cli-full PRIVATE SWAYLAB_REPORT_EXE="swaylab-report")
if(SWAYLAB_BUILD_GUI)
  add_executable(swaylab-report report_main.cpp)
  target_link_libraries(swaylab-report PRIVATE swaylab_report)
  add_dependencies(swaylab-cli-full swaylab-report)
  add_executable(swaylab gui_main.cpp)
  target_link_libraries(swaylab PRIVATE swaylab_ui)
endif()

include(GNUInstallDirs)
install(TARGETS swaylab-cli swaylab-cli-full RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(SWAYLAB_BUILD_GUI)
  install(TARGETS swaylab swaylab-report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${CMAKE_SOURCE_DIR}/resources/swaylab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CMAKE_SOURCE_DIR}/resources/icons/swaylab.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
