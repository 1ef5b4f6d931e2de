#pragma once
// Strong-stability-preserving Runge-Kutta schemes in Shu-Osher form (Shu & Osher 1988):
//   U^(s+1) = alpha_s U^n + (1 - alpha_s) (U^(s) + dt L(U^(s), t^n + c_s dt)).
// SSP-RK3 is the default integrator (scheme.md 7); SSP-RK2 (Heun) is the cheaper option.
#include <array>
#include <span>
#include <stdexcept>
#include <string>

namespace houle {

struct SspStage {
  double alpha;       ///< weight of the step's initial state U^n
  double time_offset; ///< c_s: the stage's right-hand side is evaluated at t^n + c_s dt
};

inline constexpr std::array<SspStage, 3> kSspRk3{{{0.0, 0.0}, {0.75, 1.0}, {1.0 / 3.0, 0.5}}};
inline constexpr std::array<SspStage, 2> kSspRk2{{{0.0, 0.0}, {0.5, 1.0}}};

inline std::span<const SspStage> ssp_stages(const std::string& name) {
  if (name == "rk3") return kSspRk3;
  if (name == "rk2") return kSspRk2;
  throw std::invalid_argument("unknown integrator '" + name + "' (valid: rk3, rk2)");
}

} // namespace houle
