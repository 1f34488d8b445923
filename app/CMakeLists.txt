# Thin entry points: wiring only.
add_executable(swaylab-cli cli_main.cpp cli_args.cpp cli_commands.cpp)
target_link_libraries(swaylab-cli PRIVATE swaylab_storage swaylab_devices swaylab_core Qt6::Core)
# `swaylab-cli report` runs this program (next to swaylab-cli), so the analysis commands stay free
# of GUI libraries and start fast.
add_executable(swaylab-report report_main.cpp)
target_link_libraries(swaylab-report PRIVATE swaylab_report)
target_compile_definitions(swaylab-cli PRIVATE SWAYLAB_REPORT_EXE="swaylab-report")
add_dependencies(swaylab-cli swaylab-report)

if(SWAYLAB_BUILD_GUI)
  add_executable(swaylab gui_main.cpp)
  target_link_libraries(swaylab PRIVATE swaylab_ui)
endif()

include(GNUInstallDirs)
install(TARGETS swaylab-cli swaylab-report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(SWAYLAB_BUILD_GUI)
  install(TARGETS swaylab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${CMAKE_SOURCE_DIR}/resources/swaylab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CMAKE_SOURCE_DIR}/resources/icons/swaylab.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
