swaylab_test(tst_storage_trial_file tst_trial_file.cpp swaylab_storage)
target_include_directories(tst_storage_trial_file PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(tst_storage_trial_file PRIVATE ${HDF5_C_LIBRARIES})
swaylab_test(tst_storage_study tst_study.cpp swaylab_storage)
swaylab_test(tst_storage_imu_hdf5 tst_imu_hdf5.cpp swaylab_storage)
target_include_directories(tst_storage_imu_hdf5 PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(tst_storage_imu_hdf5 PRIVATE ${HDF5_C_LIBRARIES})
swaylab_test(tst_storage_export tst_export.cpp swaylab_storage)
# Against a real PostgreSQL 15 server started by the test (labelled postgresql: scripts/run-tests
# fails a skip when the server binaries are installed).
swaylab_test(tst_storage_registry_server tst_registry_server.cpp swaylab_storage)
set_tests_properties(tst_storage_registry_server PROPERTIES LABELS postgresql SKIP_REGULAR_EXPRESSION "SKIP   : ")
