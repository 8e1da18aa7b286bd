#pragma once
// Richardson extrapolation across resolutions: two trajectories of one quantity at resolutions
// n₁ < n₂ whose leading error is c·n^(−p) (the same c) combine to
//   X∞ ≈ (n₂^p X₂ − n₁^p X₁) / (n₂^p − n₁^p),
// which cancels that term and leaves the next one. For SPH at a fixed neighbour count with fixed
// widths (H² = neighbours/(2N)) the kernel's smoothing bias is c·H² ∝ 1/N, so p = 1 in N; the
// Heun step's O(dt²) error at dt ∝ H² is of the same order as the next term (H⁴), which is what
// the extrapolated error then falls like (docs/benchmarks.md measures both). Adaptive widths add
// a part that does not fall with N (same section), and the extrapolation does not remove it.
#include <Eigen/Dense>
#include <span>
#include <vector>

#include "kinsph/core/name_table.hpp"

namespace kinsph {

/// Sample by sample, (n₂^p X₂ − n₁^p X₁)/(n₂^p − n₁^p). InvalidArgument("samples") unless the two
/// series have the same non-zero length, ("n") unless 0 < n₁ < n₂ (finite), ("p") unless p > 0.
std::vector<Eigen::Matrix3d> richardson_extrapolate(std::span<const Eigen::Matrix3d> coarse, double n_coarse,
                                                    std::span<const Eigen::Matrix3d> fine, double n_fine,
                                                    double p = 1.0);

/// Three resolutions n₁ < n₂ < n₃ whose error is (a + b·ln n)/n: sample by sample Σ wₖ Xₖ with
/// Σ w = 1, Σ w/n = 0 and Σ w·ln(n)/n = 0 (at (n, 2n, 4n) the weights are (1, −4, 4): the pair
/// (2n, 4n) extrapolated against the pair (n, 2n) as if the pairs' error were ∝ 1/n). Why this
/// model: an error c·n^(−p) with p near 1 is (a + b·ln n)/n to first order in 1 − p, and where the
/// pairs of `richardson_extrapolate` (p = 1) leave a share r = 2^(1−p) − 1 of the coarse run's
/// error, the doubling triple leaves r² of it — exactly, for a pure power (the weights sum to
/// (1 − 2^(1−p))² on it). A part of the error that does not fall with n passes with weight 1 if it
/// is the same in the three runs, but one that changes irregularly from run to run is amplified
/// by up to the weights' absolute sum, 9: the model pays where the pairs' error itself falls as
/// 1/n (docs/reproduction.md, Fig. 11), not where the pairs have reached such a part.
/// InvalidArgument("samples") unless the three series have the same non-zero length, ("n") unless
/// 0 < n₁ < n₂ < n₃ (finite).
std::vector<Eigen::Matrix3d> richardson_extrapolate_log(std::span<const Eigen::Matrix3d> coarse, double n_coarse,
                                                        std::span<const Eigen::Matrix3d> medium, double n_medium,
                                                        std::span<const Eigen::Matrix3d> fine, double n_fine);

/// Three resolutions n₁ < n₂ < n₃ whose error is a/n + b/n² + O(n⁻³): sample by sample Σ wₖ Xₖ
/// with Σ w = 1, Σ w/n = 0 and Σ w/n² = 0 (Romberg's second column; at (n, 2n, 4n) the weights are
/// (1, −6, 8)/3, absolute sum 5), which leaves c/(8n³) of a term c/n³ at doubling. For SPH with
/// fixed widths at a fixed neighbour count H² ∝ 1/N, so the kernel's H² and H⁴ bias are the two
/// terms, and Euler's O(dt) and O(dt²) errors at dt ∝ H² join them; what the neighbour count sets
/// (a part that does not fall with N) is left (docs/benchmarks.md, time to accuracy).
/// InvalidArgument as for richardson_extrapolate_log.
std::vector<Eigen::Matrix3d> richardson_extrapolate_quadratic(std::span<const Eigen::Matrix3d> coarse, double n_coarse,
                                                              std::span<const Eigen::Matrix3d> medium, double n_medium,
                                                              std::span<const Eigen::Matrix3d> fine, double n_fine);

/// How runs at several resolutions are combined: two in 1/n (`pair`, p = 1), or three in 1/n and
/// 1/n² (`quadratic`) or in (a + b ln n)/n (`log`).
enum class ExtrapolationModel { pair, quadratic, log };
inline constexpr NameTable<ExtrapolationModel, 3> extrapolation_model_names{
    "model",
    {{{ExtrapolationModel::pair, "pair"}, {ExtrapolationModel::quadratic, "quadratic"}, {ExtrapolationModel::log, "log"}}}};

/// The runs at n[0] < n[1] (< n[2]) combined by `model` (the functions above): what the command
/// line (`kinsph extrapolate`) and the Python binding share. InvalidArgument("n") unless there is
/// one n per run, ("runs") unless their number is the model's (2 for `pair`, 3 for the others),
/// and as the functions above.
std::vector<Eigen::Matrix3d> extrapolate_runs(std::span<const std::vector<Eigen::Matrix3d>> runs,
                                              std::span<const double> n, ExtrapolationModel model);

}  // namespace kinsph
