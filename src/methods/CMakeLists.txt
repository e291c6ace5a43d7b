# Trusted: rotation conventions and matrix products, built on the kernel.
add_library(dc_methods STATIC
  rotation.cpp
  matrix_claims.cpp
  orthogonality.cpp
  conventions.cpp
  # Which convention a table is: every candidate decided entry by entry.
  identify.cpp
  derivative.cpp
  small_angle.cpp
  # Angle-recovery formulas read off the proved matrix structure.
  inverse.cpp
  # Randomized modular test for long chains; uses only trig/modular_field.
  modular_rotation.cpp
  # The chain of a sequence with named angles, tested passive or active.
  modular_chain.cpp
  # Which decided claims answer which question of a summary.
  questions.cpp)
target_link_libraries(dc_methods PUBLIC dc_trig PRIVATE dc_warnings)
