# swaylab_storage: the study (registry through Qt Sql: SQLite, or PostgreSQL on a server), one HDF5 file per trial, the
# acquisition journal, the JSON form of results and the exports.
find_package(ZLIB REQUIRED)  # the journal's CRC-32
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of inputs and the trial files' seal
add_library(swaylab_storage STATIC
  src/hdf5_common.cpp
  src/trial_writer.cpp
  src/trial_reader.cpp
  src/imu_hdf5_reader.cpp
  src/atomic_file.cpp
  src/study.cpp
  src/study_patients.cpp
  src/registry_sql.cpp
  src/study_server.cpp
  src/results_text.cpp
  src/results_json.cpp
  src/journal.cpp
  src/exports.cpp
  src/work_pool.cpp
)
target_include_directories(swaylab_storage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(swaylab_storage PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(swaylab_storage PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(swaylab_storage PUBLIC swaylab_core swaylab_devices Qt6::Core Qt6::Sql Qt6::Concurrent
  PRIVATE ${HDF5_C_LIBRARIES} Eigen3::Eigen ZLIB::ZLIB OpenSSL::Crypto)
