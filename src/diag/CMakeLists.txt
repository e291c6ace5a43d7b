# Untrusted: the one type of a positioned problem in an input, and its text line.
add_library(dc_diag STATIC diagnostic.cpp)
target_include_directories(dc_diag PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dc_diag PUBLIC dc_expr PRIVATE dc_warnings)
