# Two thin entry points: wiring only.
add_executable(swaylab-cli cli_main.cpp cli_args.cpp cli_commands.cpp)
target_link_libraries(swaylab-cli PRIVATE swaylab_storage swaylab_devices swaylab_core Qt6::Core)

if(SWAYLAB_BUILD_GUI)
  add_executable(swaylab gui_main.cpp)
  target_link_libraries(swaylab PRIVATE swaylab_ui)
endif()
