# swaylab_report: normative comparison and the clinical PDF report. Qt Gui only (no widgets): used by
# `swaylab-cli report` as well as by the workstation.
add_library(swaylab_report STATIC
  src/clinical_measures.cpp
  src/measure_text.cpp
  src/norms.cpp
  src/protocol.cpp
  src/report.cpp
  src/report_data.cpp
  src/report_plots.cpp
  include/swaylab/ui/clinical_measures.h
  include/swaylab/ui/measure_text.h
  include/swaylab/ui/norms.h
  include/swaylab/ui/protocol.h
  include/swaylab/ui/report.h
)
target_include_directories(swaylab_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swaylab_report PUBLIC swaylab_storage swaylab_core Qt6::Gui)
qt_add_resources(swaylab_report swaylab_norms
  PREFIX "/"
  BASE "${CMAKE_SOURCE_DIR}/resources"
  FILES
    "${CMAKE_SOURCE_DIR}/resources/norms/bds2016.json"
    "${CMAKE_SOURCE_DIR}/resources/norms/pds2017.json"
    "${CMAKE_SOURCE_DIR}/resources/protocols/protocols.json")

if(NOT SWAYLAB_BUILD_GUI)
  return()
endif()

# swaylab_ui: Qt Widgets + QCustomPlot. Depends on every module above; nothing depends on it.
add_library(swaylab_ui STATIC
  src/acquisition_session.cpp
  src/application.cpp
  src/device_chooser.cpp
  src/first_run_dialog.cpp
  src/import_dialog.cpp
  src/guided_session.cpp
  src/live_view.cpp
  src/los_view.cpp
  src/main_window.cpp
  src/main_window_runs.cpp
  src/patient_page.cpp
  src/patients_panel.cpp
  src/protocol_panel.cpp
  src/review_tables.cpp
  src/review_view.cpp
  src/settings_dialog.cpp
  src/study_jobs.cpp
  src/trends_view.cpp
  include/swaylab/ui/acquisition_session.h
  include/swaylab/ui/device_chooser.h
  include/swaylab/ui/first_run_dialog.h
  include/swaylab/ui/import_dialog.h
  include/swaylab/ui/guided_session.h
  include/swaylab/ui/live_view.h
  include/swaylab/ui/los_view.h
  include/swaylab/ui/main_window.h
  include/swaylab/ui/patient_page.h
  include/swaylab/ui/patients_panel.h
  include/swaylab/ui/protocol_panel.h
  include/swaylab/ui/review_view.h
  include/swaylab/ui/settings_dialog.h
  include/swaylab/ui/study_jobs.h
  include/swaylab/ui/trends_view.h
  include/swaylab/ui/square_box.h
  include/swaylab/ui/plot_style.h
)
target_include_directories(swaylab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swaylab_ui PUBLIC swaylab_report swaylab_storage swaylab_devices swaylab_core
  Qt6::Widgets Qt6::PrintSupport Qt6::Concurrent Qt6::Svg QCustomPlotQt6::QCustomPlotQt6)
set_target_properties(swaylab_ui PROPERTIES AUTOMOC ON)
# Protocols and icons compiled in; qt_add_resources on a static library makes an object library
# that every executable linking swaylab_ui pulls in.
qt_add_resources(swaylab_ui swaylab_resources
  PREFIX "/"
  BASE "${CMAKE_SOURCE_DIR}/resources"
  FILES
    "${CMAKE_SOURCE_DIR}/resources/icons/swaylab.svg")
# The user guide (Help ▸ User guide, F1) and its screenshots, as docs/ has them.
file(GLOB SWAYLAB_GUIDE_PICTURES CONFIGURE_DEPENDS
  "${CMAKE_SOURCE_DIR}/docs/screenshots/*.png")
qt_add_resources(swaylab_ui swaylab_guide
  PREFIX "/guide"
  BASE "${CMAKE_SOURCE_DIR}/docs"
  FILES "${CMAKE_SOURCE_DIR}/docs/user-guide.md" ${SWAYLAB_GUIDE_PICTURES})

# Translations: resources/translations/swaylab_<lang>.ts → .qm, embedded as :/translations/.
# scripts/update-translations re-extracts the strings and applies the Italian dictionary.
qt_add_translations(swaylab_ui
  TS_FILES "${CMAKE_SOURCE_DIR}/resources/translations/swaylab_it.ts"
  RESOURCE_PREFIX "/translations"
  LUPDATE_OPTIONS -locations none)
