# swaylab_devices: acquisition and import: the device interface and drivers, the file readers and
# their registry. Depends on core types, Qt Core and SerialPort; no widgets.
add_library(swaylab_devices STATIC
  src/reader.cpp
  src/text_layouts.cpp
  src/text_reader.cpp
  src/c3d_reader.cpp
  src/c3d_writer.cpp
  src/clock.cpp
  src/imu_axes.cpp
  src/phone_reader.cpp
  src/ring_buffer.cpp
  src/device.cpp
  src/device_registry.cpp
  src/simulator_device.cpp
  src/serial_protocol.cpp
  src/device_settings.cpp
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
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
target_link_libraries(swaylab_devices PUBLIC swaylab_core Qt6::Core Qt6::SerialPort PRIVATE PkgConfig::LIBZIP)
set_target_properties(swaylab_devices PROPERTIES AUTOMOC ON)
