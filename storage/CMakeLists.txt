# swaylab_results: the JSON form of a result and file digests, without Qt (used by the lean
# `swaylab-cli analyze` and by swaylab_storage).
add_library(swaylab_results STATIC src/results_text.cpp src/sha256.cpp)
target_include_directories(swaylab_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swaylab_results PUBLIC swaylab_core)
swaylab_optimize_hot(swaylab_results)

# swaylab_storage: the study (SQLite registry through Qt Sql) and one HDF5 file per trial.
add_library(swaylab_storage STATIC
  src/trial_file.cpp
  src/atomic_file.cpp
  src/study.cpp
  src/results_json.cpp
  src/journal.cpp
  src/exports.cpp
)
target_include_directories(swaylab_storage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(swaylab_storage PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(swaylab_storage PRIVATE ${HDF5_DEFINITIONS})
# zlib: the trial writer deflates HDF5 chunks itself, in parallel (see Writer::writeQueuedChunks).
find_package(ZLIB REQUIRED)
target_link_libraries(swaylab_storage PUBLIC swaylab_core swaylab_results swaylab_devices Qt6::Core Qt6::Sql PRIVATE ${HDF5_C_LIBRARIES} Eigen3::Eigen ZLIB::ZLIB)
