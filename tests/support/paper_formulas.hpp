#pragma once
// The paper's nine formulas, eqs. (3)-(11), typed in once for every test that
// holds a computed matrix against them (omega about x*, phi about y*', kappa
// about z; row i is new axis i in old coordinates).

#include <array>
#include <string>

namespace dc::test {

inline const std::array<std::string, 9> paper_formulas{
    "cos(phi)*cos(kappa)",
    "cos(omega)*sin(kappa) + sin(omega)*sin(phi)*cos(kappa)",
    "sin(omega)*sin(kappa) - cos(omega)*sin(phi)*cos(kappa)",
    "-cos(phi)*sin(kappa)",
    "cos(omega)*cos(kappa) - sin(omega)*sin(phi)*sin(kappa)",
    "sin(omega)*cos(kappa) + cos(omega)*sin(phi)*sin(kappa)",
    "sin(phi)",
    "-sin(omega)*cos(phi)",
    "cos(omega)*cos(phi)"};

}  // namespace dc::test
