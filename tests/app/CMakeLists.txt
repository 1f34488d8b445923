swaylab_test(tst_app_cli tst_cli.cpp Qt6::Core)
add_dependencies(tst_app_cli swaylab-cli)
swaylab_test(tst_app_crash_recovery tst_crash_recovery.cpp swaylab_storage)
add_dependencies(tst_app_crash_recovery swaylab-cli)
