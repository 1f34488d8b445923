# swaylab_ui: Qt Widgets + QCustomPlot. Depends on every module above; nothing depends on it.
add_library(swaylab_ui STATIC
  src/acquisition_session.cpp
  src/live_view.cpp
  src/main_window.cpp
  include/swaylab/ui/acquisition_session.h
  include/swaylab/ui/live_view.h
  include/swaylab/ui/main_window.h
)
target_include_directories(swaylab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swaylab_ui PUBLIC swaylab_storage swaylab_devices swaylab_core
  Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
set_target_properties(swaylab_ui PROPERTIES AUTOMOC ON)
