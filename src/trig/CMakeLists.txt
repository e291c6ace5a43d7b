# Trusted: exact coefficients, trig polynomials, the normal form, the
# independent modular check, and the decider that alone makes verdicts.
add_library(dc_trig STATIC
  budget.cpp
  surd.cpp
  trig_poly.cpp
  angles.cpp
  exact_constants.cpp
  normal_form.cpp
  counterexample.cpp
  structural_hash.cpp
  written_domain.cpp
  decide.cpp
  verdict.cpp
  testing_hooks.cpp
  # The modular check shares no code with the files above (DESIGN.md §4).
  modular_field.cpp
  modular_check.cpp)
target_link_libraries(dc_trig PUBLIC dc_expr PRIVATE dc_warnings)
