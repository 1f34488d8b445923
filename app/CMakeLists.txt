# Thin entry points: wiring only. swaylab-cli is one program for every command; swaylab is the GUI.
add_executable(swaylab-cli cli_main.cpp cli_args.cpp cli_common.cpp cli_analyze.cpp cli_commands.cpp
  cli_report.cpp cli_study.cpp)
target_link_libraries(swaylab-cli PRIVATE swaylab_report swaylab_storage swaylab_devices swaylab_core
  Qt6::Core Qt6::Gui Qt6::Concurrent)

if(SWAYLAB_BUILD_GUI)
  add_executable(swaylab gui_main.cpp)
  target_link_libraries(swaylab PRIVATE swaylab_ui)
endif()

include(GNUInstallDirs)
install(TARGETS swaylab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(SWAYLAB_BUILD_GUI)
  install(TARGETS swaylab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# Manual pages from the programs' own --help (help2man, scripts/manpage.cmake).
find_program(HELP2MAN help2man REQUIRED)
set(pages ${CMAKE_CURRENT_BINARY_DIR}/swaylab-cli.1.gz)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/swaylab-cli.1.gz
  COMMAND ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:swaylab-cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/swaylab-cli.1.gz
          "-DNAME=SwayLab posturography, headless" -DCOMMANDS=ON -P ${CMAKE_SOURCE_DIR}/scripts/manpage.cmake
  DEPENDS swaylab-cli ${CMAKE_SOURCE_DIR}/scripts/manpage.cmake VERBATIM)
if(SWAYLAB_BUILD_GUI)
  list(APPEND pages ${CMAKE_CURRENT_BINARY_DIR}/swaylab.1.gz)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/swaylab.1.gz
    COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
            ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:swaylab> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/swaylab.1.gz
            "-DNAME=SwayLab posturography workstation" -P ${CMAKE_SOURCE_DIR}/scripts/manpage.cmake
    DEPENDS swaylab ${CMAKE_SOURCE_DIR}/scripts/manpage.cmake VERBATIM)
endif()
add_custom_target(swaylab_manpages ALL DEPENDS ${pages})
install(FILES ${pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
