// Every coefficient the rf tables tabulate, one function of the incidence cosine per material and
// kind (a solid's Fresnel reflection; an assembly's stack reflection and transmission), shared by
// the bound tables' and the coefficient tables' tests.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "wdt/rf/materials.hpp"

namespace wdt::test {

struct CoefficientCase {
  std::string name;
  std::function<TeTm(double)> coefficients;
};

inline std::vector<CoefficientCase> every_coefficient_table(double frequency_hz) {
  std::vector<CoefficientCase> out;
  for (int m = 0; m < kMaterialCount; ++m) {
    const auto mat = static_cast<Material>(m);
    const Assembly as = material_assembly(mat, frequency_hz);
    const Complex eta = relative_permittivity(mat, frequency_hz);
    const std::string name = "material " + std::to_string(m);
    if (as.kind == AssemblyKind::kSolid) {
      out.push_back({name + " R", [eta](double t) { return fresnel_coefficients(eta, t); }});
    } else {
      out.push_back({name + " R", [as, frequency_hz](double t) { return stack_reflection(as.layers, t, frequency_hz); }});
      out.push_back(
          {name + " T", [as, frequency_hz](double t) { return stack_coefficients(as.layers, t, frequency_hz).t; }});
    }
  }
  return out;
}

}  // namespace wdt::test
