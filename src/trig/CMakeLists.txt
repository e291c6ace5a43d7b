# Trusted: exact coefficients, trig polynomials, the normal form, the
# independent modular check, and the decider that alone makes verdicts.
add_library(dc_trig STATIC
  budget.cpp
  surd.cpp
  trig_poly.cpp
  angles.cpp
  exact_constants.cpp
  normal_form.cpp
  square_roots.cpp
  counterexample.cpp
  structural_hash.cpp
  written_domain.cpp
  decide.cpp
  verdict.cpp
  # The modular check shares no code with the files above (docs/architecture.md, "The kernel's mathematics").
  modular_field.cpp
  modular_compiler.cpp
  modular_evaluator.cpp
  modular_check.cpp)
target_link_libraries(dc_trig PUBLIC dc_expr PRIVATE dc_warnings)
# converter.hpp is internal: on this target's include path only, and guarded.
target_include_directories(dc_trig PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_compile_definitions(dc_trig PRIVATE DC_TRIG_INTERNAL)
