# swaylab_readers: the file readers (text, C3D) and the reader registry: core types only, no Qt, so
# that the lean `swaylab-cli analyze` starts in a millisecond.
add_library(swaylab_readers STATIC src/text_reader.cpp src/reader.cpp src/c3d_reader.cpp src/c3d_writer.cpp)
target_include_directories(swaylab_readers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swaylab_readers PUBLIC swaylab_core)
swaylab_optimize_hot(swaylab_readers)

# swaylab_devices: acquisition and import. Depends on core types, Qt Core and SerialPort; no widgets.
add_library(swaylab_devices STATIC
  src/ring_buffer.cpp
  src/device.cpp
  src/simulator_device.cpp
  src/serial_device.cpp
  src/wbb_device.cpp
  src/replay_device.cpp
  include/swaylab/devices/replay_device.h
  include/swaylab/devices/wbb_device.h
  include/swaylab/devices/serial_device.h
  include/swaylab/devices/device.h
  include/swaylab/devices/simulator_device.h
)
target_include_directories(swaylab_devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swaylab_devices PUBLIC swaylab_readers swaylab_core Qt6::Core Qt6::SerialPort)
set_target_properties(swaylab_devices PROPERTIES AUTOMOC ON)
