# Trusted: points on the unit sphere as exact vectors, the construction by
# rotations, and the rule catalogue of spherical trigonometry.
add_library(dc_sphere STATIC
  vector.cpp
  construction.cpp
  rules.cpp
  rule_catalogue.cpp
  rule_proof.cpp)
target_link_libraries(dc_sphere PUBLIC dc_trig PRIVATE dc_warnings)
