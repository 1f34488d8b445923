swaylab_test(tst_app_cli tst_cli.cpp Qt6::Core)
add_dependencies(tst_app_cli swaylab-cli)
