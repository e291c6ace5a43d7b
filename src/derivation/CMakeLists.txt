# Untrusted: the model of a derivation file (plain data with positions), and
# the loader that reads TOML into it. The kernel links only the model.
find_package(tomlplusplus REQUIRED)

add_library(dc_derivation_model STATIC model.cpp)
target_include_directories(dc_derivation_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dc_derivation_model PUBLIC dc_expr PRIVATE dc_warnings)

add_library(dc_derivation STATIC loader.cpp)
target_link_libraries(dc_derivation PUBLIC dc_derivation_model dc_diag
                      PRIVATE dc_warnings tomlplusplus::tomlplusplus)

# The table `derivcheck identify` reads (JSON, with positions).
target_sources(dc_derivation PRIVATE matrix_table.cpp)
target_link_libraries(dc_derivation PRIVATE nlohmann_json::nlohmann_json)
