swaylab_test(tst_app_cli tst_cli.cpp Qt6::Core Qt6::Sql)
add_dependencies(tst_app_cli swaylab-cli)
swaylab_separate_tests(tst_app_cli DATA bdsImportAndAnalyze)
swaylab_test(tst_app_crash_recovery tst_crash_recovery.cpp swaylab_storage)
add_dependencies(tst_app_crash_recovery swaylab-cli)
swaylab_test(tst_app_faults tst_faults.cpp swaylab_storage)
add_dependencies(tst_app_faults swaylab-cli)
swaylab_separate_tests(tst_app_faults MACHINE realFullDiskNeverReportsWhatWasNotStored)
if(TARGET swaylab)
  swaylab_test(tst_app_gui_launch tst_gui_launch.cpp Qt6::Core)
  target_compile_definitions(tst_app_gui_launch PRIVATE SWAYLAB_GUI="$<TARGET_FILE:swaylab>")
  add_dependencies(tst_app_gui_launch swaylab swaylab-cli)
endif()
# Recording from tools/serial-emulator (Python) over a pseudo-terminal.
swaylab_test(tst_app_serial_record tst_serial_record.cpp swaylab_storage)
add_dependencies(tst_app_serial_record swaylab-cli)
# The CLI contract again with every study's registry on a throw-away PostgreSQL 15 server.
add_test(NAME tst_app_cli_postgresql COMMAND tst_app_cli)
set_tests_properties(tst_app_cli_postgresql PROPERTIES LABELS postgresql TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;SWAYLAB_TEST_REGISTRY=postgresql;SWAYLAB_SEPARATE_TESTS=bdsImportAndAnalyze"
  SKIP_REGULAR_EXPRESSION "SKIP   : TestCli::initTestCase")
# Several workstations on one study with its registry on a throw-away PostgreSQL 15 server.
swaylab_test(tst_app_clinic_network tst_clinic_network.cpp swaylab_storage Qt6::Sql)
add_dependencies(tst_app_clinic_network swaylab-cli)
set_tests_properties(tst_app_clinic_network PROPERTIES LABELS postgresql SKIP_REGULAR_EXPRESSION "SKIP   : ")
