# Thin entry points: wiring only. swaylab-cli is one program for every command; swaylab is the GUI.
add_executable(swaylab-cli cli_main.cpp cli_args.cpp cli_common.cpp cli_analyze.cpp cli_commands.cpp
  cli_report.cpp)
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
  install(FILES ${CMAKE_SOURCE_DIR}/resources/swaylab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CMAKE_SOURCE_DIR}/resources/icons/swaylab.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
