#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "kinsph/solvers/sph/integrator_kind.hpp"
#include "kinsph/kernels/kernel_kind.hpp"
#include "kinsph/search/search.hpp"
#include "kinsph/core/initial_states.hpp"
#include "kinsph/core/name_table.hpp"

namespace kinsph {

enum class WidthMode { adaptive, fixed };
/// Where the Maier–Saupe mean field S comes from: the kernel moments of Eq. 10 (the paper) or
/// the raw particle moments (1/N) Σ u u.
enum class MeanFieldSource { kernel_moments, particle_moments };
/// Pilot density of the adaptive rule (see SphSolver::evaluate_rates): a pass at the uniform H
/// (`fixed`) or at the previous widths (`previous`), both at the current positions, or no pass
/// at all — the density of the previous evaluation (`lagged`), or √(ψ_B ψ_iso) of the Bingham ψ_B
/// with the particles' second moment (`bingham`, solvers/sph/moment_pilot.hpp: no pass, no lag,
/// widths ∝ ψ^(−1/4)).
enum class PilotWidths { fixed, previous, lagged, bingham };

inline constexpr NameTable<WidthMode, 2> width_names{"width", {{{WidthMode::adaptive, "adaptive"}, {WidthMode::fixed, "fixed"}}}};
inline constexpr NameTable<MeanFieldSource, 2> mean_field_names{
    "mean-field", {{{MeanFieldSource::kernel_moments, "kernel"}, {MeanFieldSource::particle_moments, "particles"}}}};
inline constexpr NameTable<PilotWidths, 4> pilot_names{
    "pilot",
    {{{PilotWidths::previous, "previous"}, {PilotWidths::fixed, "fixed"}, {PilotWidths::lagged, "lagged"},
      {PilotWidths::bingham, "bingham"}}}};

WidthMode parse_width_mode(std::string_view name);          // InvalidArgument("width")
const char* to_string(WidthMode mode);
MeanFieldSource parse_mean_field(std::string_view name);    // InvalidArgument("mean-field")
const char* to_string(MeanFieldSource source);
PilotWidths parse_pilot_widths(std::string_view name);     // InvalidArgument("pilot")
const char* to_string(PilotWidths pilot);

struct SphOptions {
  std::size_t N = 289;
  double H = 0.6;                       // mean width (adaptive) or the width (fixed), in (0, π/4]
  WidthMode width = WidthMode::adaptive;
  KernelKind kernel = KernelKind::cusp;
  SearchKind search = SearchKind::cells;
  IntegratorKind integrator = IntegratorKind::euler;
  double dt = 0.03;                     // fixed step (rkc: its stages follow the widths), or the first trial step of `adaptive`
  /// Step rule instead of `dt`: before every step, step_safety × SphSolver::stable_step() at the
  /// current widths and drift (so the step follows the widths as they change), and the first trial
  /// step of `adaptive`. The steps land on every advance_to target (step_multiple says how).
  bool auto_step = false;
  double step_safety = 0.8;             // in (0, 1]: 0.8 of the limit damps the particle noise (stable_step.hpp); rkc: its stages hold dt at this share of their interval
  /// With auto_step: 0, full steps at the limit and the last one before an advance_to target
  /// shortened to land on it; m ≥ 1, each interval to a target cut into equal steps whose number
  /// is the fewest multiple of m within the limit. The runs of an extrapolation at N, 2N, 4N with
  /// 1, 2, 4: where their limits are in the ratio 1 : ½ : ¼ (fixed widths at one neighbour count,
  /// H² ∝ 1/N, the Brownian term setting the limit) their step counts are then exactly 2× and 4×
  /// the coarsest run's, and Euler's O(dt) error is the same series in 1/N as the kernel's bias,
  /// which the extrapolation removes with it. With 0 their full steps are in that ratio and only
  /// the shortened ones are not: fewer steps, nearly as consistent (docs/benchmarks.md).
  std::uint32_t step_multiple = 0;      // in [0, 2^20]
  double tol = 1e-6;                    // local error tolerance of `adaptive` (RMS over particles)
  std::uint64_t seed = 1;
  std::string init = "isotropic";       // a name of initial_state_names (core/initial_states.hpp)
  MeanFieldSource mean_field = MeanFieldSource::kernel_moments;
  PilotWidths pilot = PilotWidths::previous;
  /// 0 (off) or ≥ 1, with fixed widths, a kernel smooth at its centre (not cusp) and a fixed-step
  /// integrator: where a particle's neighbour count (from its previous ψ) is at least twice this
  /// cap, the sums take runs of ⌊count/cap⌋ consecutive particles of the locality order as one
  /// source at their normalised mean with their total mass (a cell list serves the merged sources
  /// whatever `search`). Why: in a peaked state a fixed width holds many times its neighbour count
  /// (2046 pairs per particle at 200 neighbours in uniaxial elongation, U = 7.5), work that buys
  /// little accuracy: a merged source differs from its members by a second moment ≈ k·spacing²/6,
  /// a few per cent of the kernel's there. Every particle still moves with its own velocity. The
  /// runs are rebuilt at every evaluation, so Heun and RK4 keep their orders only down to the
  /// merge's own error. The store's ψ (Python's `.psi`) is then the merged sums' estimate.
  double source_cap = 0.0;

  /// Throws InvalidArgument naming the first bad field.
  void validate() const;
};

}  // namespace kinsph
