#pragma once
// Second-order Runge–Kutta–Chebyshev (RKC2; Sommeijer, Shampine & Verwer 1998, Verwer,
// Hundsdorfer & Sommeijer 1990): s stages whose stability polynomial
//   P_s(z) = a_s + b_s T_s(w0 + w1 z),  w0 = 1 + ε/s²,  w1 = T_s'(w0)/T_s''(w0),
// with T_s the Chebyshev polynomial, is 1 + z + z²/2 + O(z³) (second order) and bounded by 1 on
// the real interval [−β(s), 0], β(s) = (1 + w0)/w1 ≈ 0.653 s² for the damping ε = 2/13 (away from
// z = 0 its extrema inside the interval reach a_s + b_s ≈ 1 − ε/3). The stable step thus grows as s², at s evaluations: for a
// stiff, real-spectrum diffusion term it is ≈ 0.33 s times Euler's step per evaluation.
//
// The stages, for y' = F(t, y), Y_0 = y_n:
//   Y_1 = Y_0 + μ̃_1 dt F_0,
//   Y_j = (1 − μ_j − ν_j) Y_0 + μ_j Y_{j−1} + ν_j Y_{j−2} + μ̃_j dt F(t + c_{j−1} dt, Y_{j−1})
//         + γ̃_j dt F_0,  j = 2 … s,
// y_{n+1} = Y_s. Only F_0 and the two previous stages are kept: the memory of two stages.
#include <vector>

namespace kinsph {

struct ChebyshevStage {
  double mu = 0, nu = 0, mu_tilde = 0, gamma_tilde = 0;  // the recurrence's weights (stage 1: μ̃_1 only)
  double c = 0;                                           // the stage's time, t + c dt
};

struct ChebyshevStages {
  int s = 0;           // stages (≥ 2)
  double beta = 0;     // real stability interval [−β, 0]
  std::vector<ChebyshevStage> stage;  // stage[j], j = 1 … s (stage[0] unused: Y_0)
};

inline constexpr double chebyshev_damping = 2.0 / 13.0;

/// The weights of s ≥ 2 stages at damping eps (InvalidArgument("stages") below 2 or above 10⁴).
ChebyshevStages chebyshev_stages(int s, double eps = chebyshev_damping);

/// The fewest stages s ≥ 2 whose β(s) ≥ reach (dt times the spectral radius), at most max_stages.
ChebyshevStages chebyshev_stages_for(double reach, int max_stages = 1000, double eps = chebyshev_damping);

}  // namespace kinsph
