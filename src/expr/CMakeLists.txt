# Trusted: our parser (text -> GiNaC), the deterministic printer, limits.
add_library(dc_expr STATIC
  bounded_expand.cpp
  parser.cpp
  printer.cpp
  source_position.cpp
  syntax.cpp
  symbol_table.cpp)
target_include_directories(dc_expr PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dc_expr PUBLIC PkgConfig::GINAC PkgConfig::CLN PRIVATE dc_warnings)
