# Trusted: check(Derivation) -> CheckedDerivation, the only maker of claim,
# step and derivation verdicts.
add_library(dc_kernel STATIC
  check.cpp
  completeness.cpp
  corrections.cpp
  decide_claim.cpp
  model_shape.cpp
  products.cpp
  ranges.cpp
  reference.cpp
  result_maker.cpp
  spherical.cpp
  spherical_suggestions.cpp
  substitution.cpp)
target_link_libraries(dc_kernel PUBLIC dc_sphere dc_methods dc_derivation_model PRIVATE dc_warnings)
