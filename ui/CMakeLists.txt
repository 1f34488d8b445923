# swaylab_ui: Qt Widgets + QCustomPlot. Depends on every module above; nothing depends on it.
add_library(swaylab_ui STATIC
  src/acquisition_session.cpp
  src/first_run_dialog.cpp
  src/guided_session.cpp
  src/live_view.cpp
  src/los_view.cpp
  src/main_window.cpp
  src/patient_page.cpp
  src/patients_panel.cpp
  src/protocol.cpp
  src/protocol_panel.cpp
  include/swaylab/ui/acquisition_session.h
  include/swaylab/ui/first_run_dialog.h
  include/swaylab/ui/guided_session.h
  include/swaylab/ui/live_view.h
  include/swaylab/ui/los_view.h
  include/swaylab/ui/main_window.h
  include/swaylab/ui/patient_page.h
  include/swaylab/ui/patients_panel.h
  include/swaylab/ui/protocol.h
  include/swaylab/ui/protocol_panel.h
  include/swaylab/ui/square_box.h
)
target_include_directories(swaylab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swaylab_ui PUBLIC swaylab_storage swaylab_devices swaylab_core
  Qt6::Widgets Qt6::PrintSupport Qt6::Concurrent Qt6::Svg QCustomPlotQt6::QCustomPlotQt6)
set_target_properties(swaylab_ui PROPERTIES AUTOMOC ON)
# Protocols, icons (and later norms and translations) compiled in; qt_add_resources on a static
# library makes an object library that every executable linking swaylab_ui pulls in.
qt_add_resources(swaylab_ui swaylab_resources
  PREFIX "/"
  BASE "${CMAKE_SOURCE_DIR}/resources"
  FILES
    "${CMAKE_SOURCE_DIR}/resources/protocols/protocols.json"
    "${CMAKE_SOURCE_DIR}/resources/icons/swaylab.svg")
