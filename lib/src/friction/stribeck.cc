#include "frictune/friction/stribeck.h"

#include <stdexcept>

namespace frictune {

StribeckParameters StribeckParameters::PaperTable2() {
  StribeckParameters p;
  p.values = {7.2401, 6.0127, 0.3660, 0.9460, 0.3102, 6.2149, 1.2681, 1.7982};
  return p;
}

const std::array<std::string, StribeckParameters::kSize>& StribeckParameters::Names() {
  static const std::array<std::string, kSize> names = {
      "Fc_pos", "Fs_pos", "vs_pos", "sigma_pos", "Fc_neg", "Fs_neg", "vs_neg", "sigma_neg"};
  return names;
}

const std::array<std::string, StribeckParameters::kSize>& StribeckParameters::Units() {
  static const std::array<std::string, kSize> units = {
      "N*m", "N*m", "rad/s", "N*m*s/rad", "N*m", "N*m", "rad/s", "N*m*s/rad"};
  return units;
}

int StribeckParameters::IndexOf(const std::string& name) {
  const auto& names = Names();
  for (int i = 0; i < kSize; ++i) {
    if (names[i] == name) return i;
  }
  throw std::invalid_argument("unknown Stribeck parameter '" + name +
                              "' (expected one of Fc_pos, Fs_pos, vs_pos, sigma_pos, Fc_neg, "
                              "Fs_neg, vs_neg, sigma_neg)");
}

}  // namespace frictune
