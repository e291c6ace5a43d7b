# Trusted: our parser (text -> GiNaC), the deterministic printer, limits.
add_library(dc_expr STATIC
  bounded_expand.cpp
  lexer.cpp
  parser.cpp
  printer.cpp
  source_position.cpp
  syntax.cpp
  symbol_table.cpp)
target_include_directories(dc_expr PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dc_expr PUBLIC dc_algebra PRIVATE dc_warnings)
# The lexer's header is internal: on this target's include path only, and guarded.
target_include_directories(dc_expr PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_compile_definitions(dc_expr PRIVATE DC_EXPR_INTERNAL)
