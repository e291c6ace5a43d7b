# Untrusted, at the bottom of the graph (no GiNaC): the one owned file
# descriptor, reading a regular file within a byte limit, and file operations
# relative to an open directory.
add_library(dc_io STATIC file_descriptor.cpp regular_file.cpp directory.cpp)
target_include_directories(dc_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dc_io PRIVATE dc_warnings)
