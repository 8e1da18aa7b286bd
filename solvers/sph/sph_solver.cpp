#include "kinsph/solvers/sph/sph_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>

#include "kinsph/solvers/sph/chebyshev_stages.hpp"
#include "kinsph/solvers/sph/moment_pilot.hpp"
#include "kinsph/solvers/sph/stable_step.hpp"
#include "kinsph/core/errors.hpp"
#include "kinsph/core/initial_states.hpp"
#include "kinsph/core/parallel_threshold.hpp"
#include "kinsph/kernels/moments.hpp"
#include "kinsph/search/locality_order.hpp"

namespace kinsph {

namespace {

int stages_of(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::euler: return 1;
    case IntegratorKind::heun: return 2;
    case IntegratorKind::rk4: return 4;
    case IntegratorKind::adaptive: return 4;
    case IntegratorKind::rkc: return 3;  // F(Y0) and the positions of the two stages before, by id
  }
  return 1;
}

}  // namespace

SphSolver::SphSolver(DoiModel model, SphOptions options)
    : model_(std::move(model)),
      options_(std::move(options)),
      search_(make_search(options_.search)),
      estimator_(options_.kernel) {
  options_.validate();
  if (!std::isfinite(model_.U) || model_.U < 0.0) throw_invalid("U", model_.U, "a finite number >= 0");
  if (options_.width == WidthMode::adaptive) width_rule_.emplace(options_.kernel, options_.H, options_.N);

  const InitialState init = parse_initial_state(options_.init);
  if (init == InitialState::isotropic) {
    fill_uniform_random(store_, options_.N, options_.seed);
  } else if (init == InitialState::fibonacci) {
    fill_fibonacci(store_, options_.N);
  } else {
    fill_rest_nematic(store_, options_.N, model_.U, Eigen::Vector3d::Unit(initial_axis(init)), options_.seed);
  }
  store_.set_uniform_width(options_.H);
  if (width_rule_) {
    // Start from the widths the dynamics will use, so that moments observed at t = 0 are the
    // same estimate as at every later time (not the uniform-H one).
    if (options_.pilot == PilotWidths::bingham) {
      bingham_pilot_density(particle_second_moment(store_), store_, store_.psi);
      apply_adaptive_widths(*width_rule_, store_);
    } else {
      std::visit(
          [&](auto& search) {
            search.build(store_);
            estimator_.prepare(store_);
            estimator_.density(search, store_);
            apply_adaptive_widths(*width_rule_, store_);
          },
          search_);
    }
  }

  const int stages = stages_of(options_.integrator);
  kx_.assign(stages, AlignedVector<double>(options_.N));
  ky_.assign(stages, AlignedVector<double>(options_.N));
  kz_.assign(stages, AlignedVector<double>(options_.N));
  for (auto* a : {&ux0_, &uy0_, &uz0_, &h0_}) a->resize(options_.N);
  dt_next_ = options_.auto_step ? options_.step_safety * stable_step() : options_.dt;
  on_warning = [](const std::string& message) { std::cerr << "kinsph: warning: " << message << '\n'; };
}

bool SphSolver::merged_density_and_gradient() {
  // Sources (particles and ghosts) in the support of u_i: ≈ 2Nψ_i · 2π(1 − cos 2H), ψ_i of the
  // previous evaluation. A run stops early where the locality order jumps (a member more than
  // H/2 from the run's first): a merged source stays well inside every kernel that sees it.
  const std::size_t n = store_.size();
  const double H = options_.H;
  const double cap_area = 2 * std::numbers::pi * (1 - std::cos(2 * H));
  const double max_gap_sq = 0.25 * H * H;
  // The runs' positions go to run_x_/y/z first, then into a store of their count: sizing the
  // store (13 arrays) to n and back each evaluation cleared ~170 kB at N = 2000.
  run_x_.clear(), run_y_.clear(), run_z_.clear();
  merged_mass_.clear();
  query_points_.resize(n);
  // One sum tells whether every coordinate is finite, with no branch per particle: a NaN or ±inf
  // carries through it, and unit vectors cannot overflow it (huge finite ones that do take the
  // plain path too, whose build checks them).
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    query_points_[i] = {store_.x[i], store_.y[i], store_.z[i]};
    sum += store_.x[i] + store_.y[i] + store_.z[i];
  }
  // A lost position goes to the plain path, whose build names the particle (the merged store's
  // would name a merged source).
  if (!std::isfinite(sum)) return false;
  // Runs of the locality order (u and −u folded together: a member is taken on the first's side).
  const std::span<const std::uint32_t> order = locality_.sort(query_points_);
  for (std::size_t a = 0; a < n;) {
    const std::size_t j = order[a];
    // In double before the cast: ψ may be anything after a failed step, and NaN compares false.
    double ratio = 2.0 * static_cast<double>(n) * store_.psi[j] * cap_area / options_.source_cap;
    if (!(ratio >= 1.0)) ratio = 1.0;
    if (ratio > static_cast<double>(n)) ratio = static_cast<double>(n);
    const auto k = static_cast<std::size_t>(ratio);
    double sx = 0, sy = 0, sz = 0;
    std::size_t m = 0;
    for (; m < k && a + m < n; ++m) {
      const std::size_t i = order[a + m];
      // ±1 by arithmetic, not a branch: the sign of a neighbour's dot is a coin toss near the
      // equator of a girdle or a peak's fold (−1 where the dot is below 0, +1 otherwise and for NaN).
      const double dot = store_.x[i] * store_.x[j] + store_.y[i] * store_.y[j] + store_.z[i] * store_.z[j];
      const double side = 2.0 * static_cast<double>(!(dot < 0.0)) - 1.0;
      const double dx = side * store_.x[i] - store_.x[j], dy = side * store_.y[i] - store_.y[j],
                   dz = side * store_.z[i] - store_.z[j];
      if (m > 0 && dx * dx + dy * dy + dz * dz > max_gap_sq) break;
      sx += side * store_.x[i], sy += side * store_.y[i], sz += side * store_.z[i];
    }
    // A run of one is the particle itself, exactly: no renormalisation, so its self pair is at
    // distance 0 as in the plain sums.
    const double inv = m == 1 ? 1.0 : 1.0 / std::sqrt(sx * sx + sy * sy + sz * sz);
    run_x_.push_back(m == 1 ? store_.x[j] : sx * inv);
    run_y_.push_back(m == 1 ? store_.y[j] : sy * inv);
    run_z_.push_back(m == 1 ? store_.z[j] : sz * inv);
    merged_mass_.push_back(static_cast<double>(m));
    a += m;
  }
  const std::size_t M = merged_mass_.size();
  source_count_ = M;
  if (M == n) return false;  // nothing merged: the plain sums, exactly
  merged_.resize(M);
  std::copy(run_x_.begin(), run_x_.end(), merged_.x.begin());
  std::copy(run_y_.begin(), run_y_.end(), merged_.y.begin());
  std::copy(run_z_.begin(), run_z_.end(), merged_.z.begin());
  merged_.set_uniform_width(H);
  // The build reorders the merged store: carry the masses through its ids.
  for (std::size_t q = 0; q < M; ++q) merged_.id[q] = static_cast<std::uint32_t>(q);
  merged_search_.build(merged_);
  // prepare() weighs each source 1/(2M A): a merged source of m particles carries m·M/N of that.
  merged_factor_.resize(M);
  for (std::size_t q = 0; q < M; ++q)
    merged_factor_[q] = merged_mass_[merged_.id[q]] * static_cast<double>(M) / static_cast<double>(n);
  estimator_.prepare(merged_, merged_factor_);
  query_gradient_.resize(n);
  // ψ straight into the store (the sources are the merged store, not this one).
  // The runs' order is the point sums' own (locality_order of the same points): given, not sorted again.
  estimator_.density_and_gradient_at(merged_search_, merged_, query_points_, order, std::span(store_.psi.data(), n),
                                     query_gradient_);
  for (std::size_t i = 0; i < n; ++i)
    store_.gx[i] = query_gradient_[i].x(), store_.gy[i] = query_gradient_[i].y(), store_.gz[i] = query_gradient_[i].z();
  return true;
}

Eigen::Matrix3d SphSolver::mean_field_moment() const {
  return options_.mean_field == MeanFieldSource::kernel_moments ? second_moment_estimate(store_, options_.kernel)
                                                                : particle_second_moment(store_);
}

void SphSolver::evaluate_rates(double t) {
  std::visit(
      [&](auto& search) {
        if (width_rule_) {
          // Pilot density (§5.4 leaves it open). `previous` (default): the widths the particles
          // carry from the previous evaluation, at the current positions — cheap (the pilot
          // sees the same ~neighbour count as the main pass) and, against the spectral oracle in
          // the paper's Fig. 5 case, 7× more accurate in S than `fixed` (max error 7e-4 vs 5e-3
          // after t = 2), because a pilot at H over-smooths a sharp peak. Its right-hand side
          // lags the state by one evaluation, so every integrator is first order in that lag.
          // `fixed`: the width H at the current positions; the right-hand side is then a
          // function of the positions alone and Heun/RK4/BS3 keep their orders.
          // `lagged`: no pilot pass — the widths come from the density of the previous
          // evaluation (at the positions of then, one stage or step ago), which halves the pair
          // evaluations of a step. Same first-order lag as `previous`, a step's motion further.
          // `bingham`: the Bingham density with the particles' second moment, a smooth function
          // of the positions (no pass, no lag; solvers/sph/moment_pilot.hpp says why).
          if (options_.pilot == PilotWidths::bingham) {
            bingham_pilot_density(particle_second_moment(store_), store_, store_.psi);
          } else if (options_.pilot != PilotWidths::lagged) {
            if (options_.pilot == PilotWidths::fixed) store_.set_uniform_width(options_.H);
            search.build(store_);
            estimator_.prepare(store_);
            estimator_.density(search, store_);
          }
          apply_adaptive_widths(*width_rule_, store_);
        }
        // Merging reads each particle's previous ψ; the first evaluation has none and sums in full,
        // as does one where no run would merge. A merged evaluation sums over its own store and
        // search, so the particles' cell list is built only for the plain sums (~3 % of a merged
        // elongation run, serial).
        source_count_ = store_.size();
        if (!(options_.source_cap > 0.0 && store_.psi[0] > 0.0 && merged_density_and_gradient())) {
          search.build(store_);
          estimator_.prepare(store_);
          estimator_.density_and_gradient(search, store_);
        }
      },
      search_);

  // Flow and Maier–Saupe drift share one form, M·u − (u·M·u) u with M = κ + 3U S (S symmetric).
  const Eigen::Matrix3d S = mean_field_moment() - Eigen::Matrix3d::Identity() / 3.0;
  drift_matrix_ = model_.flow.kappa(t) + 3.0 * model_.U * S;
  const Eigen::Matrix3d& M = drift_matrix_;
  const std::size_t n = store_.size();
  const double m00 = M(0, 0), m01 = M(0, 1), m02 = M(0, 2), m10 = M(1, 0), m11 = M(1, 1), m12 = M(1, 2),
               m20 = M(2, 0), m21 = M(2, 1), m22 = M(2, 2);
  double* __restrict vx = store_.vx.data();
  double* __restrict vy = store_.vy.data();
  double* __restrict vz = store_.vz.data();
  const double* x = store_.x.data();
  const double* y = store_.y.data();
  const double* z = store_.z.data();
  const double* psi = store_.psi.data();
  const double* gx = store_.gx.data();
  const double* gy = store_.gy.data();
  const double* gz = store_.gz.data();
  // This and the driver's other per-particle loops do a few nanoseconds of work a particle, so
  // they take threads only from light_loop_parallel_from on, and below it enter no parallel
  // region at all (core/parallel_threshold.hpp).
  auto rate = [&](std::size_t i) {
    const double mx = m00 * x[i] + m01 * y[i] + m02 * z[i];
    const double my = m10 * x[i] + m11 * y[i] + m12 * z[i];
    const double mz = m20 * x[i] + m21 * y[i] + m22 * z[i];
    const double umu = x[i] * mx + y[i] * my + z[i] * mz;
    const double inv_psi = 1.0 / psi[i];
    vx[i] = mx - umu * x[i] - gx[i] * inv_psi;
    vy[i] = my - umu * y[i] - gy[i] * inv_psi;
    vz[i] = mz - umu * z[i] - gz[i] * inv_psi;
  };
  if (n >= light_loop_parallel_from) {
#pragma omp parallel for simd schedule(static)
    for (std::size_t i = 0; i < n; ++i) rate(i);
  } else {
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i) rate(i);
  }
}

void SphSolver::save_rates(int stage) {
  auto& kx = kx_[stage];
  auto& ky = ky_[stage];
  auto& kz = kz_[stage];
  const std::size_t n = store_.size();
  for_each_index(n, n >= light_loop_parallel_from, [&](std::size_t k) {
    const std::uint32_t p = store_.id[k];
    kx[p] = store_.vx[k];
    ky[p] = store_.vy[k];
    kz[p] = store_.vz[k];
  });
}

void SphSolver::save_start() {
  const std::size_t n = store_.size();
  for_each_index(n, n >= light_loop_parallel_from, [&](std::size_t k) {
    const std::uint32_t p = store_.id[k];
    ux0_[p] = store_.x[k];
    uy0_[p] = store_.y[k];
    uz0_[p] = store_.z[k];
    h0_[p] = store_.h()[k];
  });
}

void SphSolver::restore_start() {
  const std::size_t n = store_.size();
  for_each_index(n, n >= light_loop_parallel_from, [&](std::size_t k) {
    const std::uint32_t p = store_.id[k];
    store_.x[k] = ux0_[p];
    store_.y[k] = uy0_[p];
    store_.z[k] = uz0_[p];
  });
  store_.set_widths([&](std::size_t k) { return h0_[store_.id[k]]; });
}

void SphSolver::set_stage_positions(double dt, std::span<const double> weights, int save_stage) {
  // Stage points u0 + dt Σ w_s k_s are pulled back onto the sphere by normalisation: a retraction
  // that agrees with the exponential map to second order in dt·|k|, so it keeps each method's order.
  // With save_stage ≥ 0 the current rates are first stored as that stage (save_rates) in the same
  // loop: a slot only reads its own particle's rates, and one threaded loop is one thread wake-up
  // fewer per stage (≈ 20 µs each on this VM, a visible share of a 5 ms step at N = 10⁴).
  const std::size_t n = store_.size();
  const int stages = static_cast<int>(weights.size());
  for_each_index(n, n >= light_loop_parallel_from, [&](std::size_t k) {
    const std::uint32_t p = store_.id[k];
    if (save_stage >= 0) {
      kx_[save_stage][p] = store_.vx[k];
      ky_[save_stage][p] = store_.vy[k];
      kz_[save_stage][p] = store_.vz[k];
    }
    double px = ux0_[p], py = uy0_[p], pz = uz0_[p];
    for (int s = 0; s < stages; ++s) {
      if (weights[s] == 0.0) continue;
      const double w = dt * weights[s];
      px += w * kx_[s][p];
      py += w * ky_[s][p];
      pz += w * kz_[s][p];
    }
    const double inv = 1.0 / std::sqrt(px * px + py * py + pz * pz);
    store_.x[k] = px * inv;
    store_.y[k] = py * inv;
    store_.z[k] = pz * inv;
  });
}

double SphSolver::stable_step() const { return stable_step_of(options_.integrator); }

double SphSolver::stable_step_of(IntegratorKind integrator) const {
  const double h_min = store_.empty() ? options_.H : *std::min_element(store_.h().begin(), store_.h().end());
  // The drift M·u − (u·M·u)u contracts fastest near the leading eigenvector of sym(M), at the
  // rate μ_max − μ_min of sym(M) (the antisymmetric part only rotates: imaginary eigenvalues).
  const Eigen::Matrix3d sym = 0.5 * (drift_matrix_ + drift_matrix_.transpose());
  const Eigen::Vector3d mu = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(sym, Eigen::EigenvaluesOnly).eigenvalues();
  return stable_step_estimate(options_.kernel, integrator, h_min, mu(2) - mu(0));
}

void SphSolver::maybe_warn_step(double dt) {
  if (warned_step_ || !on_warning || options_.integrator == IntegratorKind::adaptive) return;
  const double limit = stable_step();
  if (dt > limit) {
    warned_step_ = true;
    std::ostringstream os;
    os.precision(4);
    const double h_min = *std::min_element(store_.h().begin(), store_.h().end());
    os << "dt = " << dt << " exceeds the estimated stable step " << limit << " of " << to_string(options_.integrator)
       << " for the smallest kernel width h_min = " << h_min << " (t = " << t_
       << "); the Brownian term is stiff (limit ~ h_min^2): results may be wrong. Use --dt " << 0.8 * limit
       << " or smaller, or --integrator adaptive";
    on_warning(os.str());
  }
}

void SphSolver::check_state(double dt) const {
  const std::size_t n = store_.size();
  // A step that moves a particle by more than a quarter circle resolves nothing: the kernel
  // estimate (support 2h ≤ π/2) cannot follow it. Normalisation would keep such a state finite
  // and on the sphere, so the guard looks at the first-stage displacement dt·|u̇| as well.
  // The scans (threaded from light_loop_parallel_from) report the lowest offending index, so the
  // message does not depend on the thread count.
  const auto count = static_cast<std::ptrdiff_t>(n);
  // First-stage displacement of particle id p, and whether slot k lost its position or density.
  // rkc: the step's own displacement |Y_s − Y_0| (kx_[1] holds Y_s): a long step's first-stage
  // rates carry the stiff jitter its stages damp.
  const bool chebyshev = options_.integrator == IntegratorKind::rkc;
  auto displacement = [&](std::ptrdiff_t p) {
    if (chebyshev) {
      const double dx = kx_[1][p] - ux0_[p], dy = ky_[1][p] - uy0_[p], dz = kz_[1][p] - uz0_[p];
      return std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    return dt * std::sqrt(kx_[0][p] * kx_[0][p] + ky_[0][p] * ky_[0][p] + kz_[0][p] * kz_[0][p]);
  };
  auto off_sphere = [&](std::ptrdiff_t k) {
    const double r2 = store_.x[k] * store_.x[k] + store_.y[k] * store_.y[k] + store_.z[k] * store_.z[k];
    return !std::isfinite(r2) || std::abs(r2 - 1.0) > 1e-10;
  };
  auto bad_density = [&](std::ptrdiff_t k) { return !(store_.psi[k] > 0.0) || !std::isfinite(store_.psi[k]); };
  std::ptrdiff_t fast = count, broken = count;
  // One loop for both scans (particle ids and slots both run over 0..N−1): one thread wake-up.
  auto scan = [&](std::ptrdiff_t i, std::ptrdiff_t& first_fast, std::ptrdiff_t& first_broken) {
    if (!(displacement(i) <= std::numbers::pi / 2)) first_fast = std::min(first_fast, i);
    if (off_sphere(i) || bad_density(i)) first_broken = std::min(first_broken, i);
  };
  if (n >= light_loop_parallel_from) {
#pragma omp parallel for schedule(static) reduction(min : fast, broken)
    for (std::ptrdiff_t i = 0; i < count; ++i) scan(i, fast, broken);
  } else {
    for (std::ptrdiff_t i = 0; i < count; ++i) scan(i, fast, broken);  // no team of one
  }
  if (fast < count) {
    std::ostringstream os;
    os.precision(6);
    os << "SPH run diverged at step " << steps_ + 1 << " (t = " << t_ << ", dt = " << dt << "): particle " << fast
       << (chebyshev ? " moved by |u(t + dt) - u(t)| = " : " would move by dt*|du/dt| = ") << displacement(fast)
       << " rad in one step (more than pi/2); likely cause: dt too large for the flow or Brownian rates (estimated "
          "stable step "
       << stable_step();
    if (chebyshev) os << " for two stages; this step took " << chebyshev_stages_;
    os << "). The last good state is kept.";
    throw RuntimeFailure(os.str());
  }
  if (broken < count) {
    std::ostringstream os;
    os.precision(6);
    os << "SPH run diverged at step " << steps_ + 1 << " (t = " << t_ << ", dt = " << dt << "): particle "
       << store_.id[broken] << " has "
       << (off_sphere(broken) ? "a non-finite or off-sphere position" : "density psi <= 0")
       << "; likely cause: dt too large for the Brownian/flow rates (estimated stable step " << stable_step()
       << "). The last good state is kept.";
    throw RuntimeFailure(os.str());
  }
}

double SphSolver::choose_step(double dt_max) {
  double dt = dt_max;
  if (options_.auto_step) {
    // dt_max is the remainder to the advance_to target; a step within a relative 1e-9 of the
    // limit is within it, so that a remainder equal to the limit is one step.
    const double limit = options_.step_safety * stable_step(), limited = limit * (1.0 + 1e-9);
    if (options_.step_multiple == 0) {
      if (dt_max > limited) dt = limit;
    } else {
      // Equal steps, the fewest within the limit whose number is a multiple of step_multiple, so
      // that the runs of an extrapolation keep their step counts in the ratio of their N. The plan
      // is kept for the rest of the interval while it stays within the limit (which the widths
      // and the drift move), and made again when it does not.
      const double target = t_ + dt_max;
      const double planned = planned_dt_ > 0.0 ? dt_max / planned_dt_ : 0.0;
      const double count = std::round(planned);
      if (dt_max <= 1e-12 * std::max(1.0, std::abs(t_))) {
        dt = dt_max;  // a remainder of a few ulps: one step, or t_ + dt would round back to t_
      } else if (count >= 1.0 && std::abs(planned - count) <= 1e-6 * count && dt_max / count <= limited &&
                 std::abs(target - planned_target_) <= 1e-12 * std::max(1.0, std::abs(target))) {
        dt = dt_max / count;
      } else {
        const double m = static_cast<double>(options_.step_multiple);
        dt = dt_max / (m * std::ceil(dt_max / (m * limited)));
        planned_target_ = target;
      }
      planned_dt_ = dt;
    }
  }
  maybe_warn_step(dt);
  return dt;
}

double SphSolver::step_fixed(double dt) {
  static constexpr double heun_b[] = {0.5, 0.5};
  static constexpr double rk4_b[] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  save_start();
  try {
    switch (options_.integrator) {
      case IntegratorKind::euler: {
        evaluate_rates(t_);
        dt = choose_step(dt);
        const double w[] = {1.0};
        set_stage_positions(dt, w, 0);
        break;
      }
      case IntegratorKind::heun: {
        evaluate_rates(t_);
        dt = choose_step(dt);
        const double w1[] = {1.0};
        set_stage_positions(dt, w1, 0);
        evaluate_rates(t_ + dt);
        set_stage_positions(dt, heun_b, 1);
        break;
      }
      case IntegratorKind::rk4: {
        evaluate_rates(t_);
        dt = choose_step(dt);
        const double w1[] = {0.5};
        set_stage_positions(dt, w1, 0);
        evaluate_rates(t_ + 0.5 * dt);
        const double w2[] = {0.0, 0.5};
        set_stage_positions(dt, w2, 1);
        evaluate_rates(t_ + 0.5 * dt);
        const double w3[] = {0.0, 0.0, 1.0};
        set_stage_positions(dt, w3, 2);
        evaluate_rates(t_ + dt);
        set_stage_positions(dt, rk4_b, 3);
        break;
      }
      case IntegratorKind::rkc: chebyshev_step(dt); break;
      case IntegratorKind::adaptive: break;
    }
    check_state(dt);
  } catch (...) {
    restore_start();
    throw;
  }
  t_ += dt;
  ++steps_;
  return dt;
}

void SphSolver::chebyshev_step(double dt) {
  // RKC2 (solvers/sph/chebyshev_stages.hpp). The stages stay in R³ (kx_[1], kx_[2]) and the field
  // is evaluated at their projections onto the sphere, which the store holds: an ordinary
  // Runge–Kutta method for the field extended as F(u/|u|), which keeps |u|, so only the step's
  // result is pulled back. The stages: the fewest whose real stability interval holds dt·ρ at the
  // step safety, ρ = 2 / Euler's stable step at this state's smallest width and drift
  // (solvers/sph/stable_step.hpp).
  evaluate_rates(t_);
  const ChebyshevStages k = chebyshev_stages_for(dt * real_stability_limit(IntegratorKind::euler) /
                                                 (options_.step_safety * stable_step_of(IntegratorKind::euler)));
  chebyshev_stages_ = k.s;
  const std::size_t n = store_.size();
  // kx_[0]: F(Y_0); kx_[1], kx_[2]: the positions Y_{j−1}, Y_{j−2}; all by particle id.
  auto stage = [&](int j) {
    const ChebyshevStage& w = k.stage[j];
    const double keep = 1.0 - w.mu - w.nu, own = w.mu_tilde * dt, first = w.gamma_tilde * dt;
    for_each_index(n, n >= light_loop_parallel_from, [&](std::size_t slot) {
      const std::uint32_t p = store_.id[slot];
      if (j == 1) {
        // Y_{j−1} = Y_{j−2} = Y_0: stage 1 weighs them by 0, and a value left from a failed step
        // (NaN) must not be multiplied in.
        kx_[0][p] = store_.vx[slot], ky_[0][p] = store_.vy[slot], kz_[0][p] = store_.vz[slot];
        kx_[1][p] = kx_[2][p] = ux0_[p], ky_[1][p] = ky_[2][p] = uy0_[p], kz_[1][p] = kz_[2][p] = uz0_[p];
      }
      const double px = keep * ux0_[p] + w.mu * kx_[1][p] + w.nu * kx_[2][p] + own * store_.vx[slot] + first * kx_[0][p];
      const double py = keep * uy0_[p] + w.mu * ky_[1][p] + w.nu * ky_[2][p] + own * store_.vy[slot] + first * ky_[0][p];
      const double pz = keep * uz0_[p] + w.mu * kz_[1][p] + w.nu * kz_[2][p] + own * store_.vz[slot] + first * kz_[0][p];
      const double inv = 1.0 / std::sqrt(px * px + py * py + pz * pz);
      kx_[2][p] = kx_[1][p], ky_[2][p] = ky_[1][p], kz_[2][p] = kz_[1][p];
      kx_[1][p] = px, ky_[1][p] = py, kz_[1][p] = pz;
      store_.x[slot] = px * inv;
      store_.y[slot] = py * inv;
      store_.z[slot] = pz * inv;
    });
  };
  stage(1);
  for (int j = 2; j <= k.s; ++j) {
    evaluate_rates(t_ + k.stage[j - 1].c * dt);
    stage(j);
  }
}

void SphSolver::step_adaptive(double t_limit) {
  // Bogacki–Shampine 3(2), first same as last: k1 of a step is k4 of the step before.
  static constexpr double a2[] = {0.5};
  static constexpr double a3[] = {0.0, 0.75};
  static constexpr double b3[] = {2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0};
  static constexpr double e[] = {2.0 / 9.0 - 7.0 / 24.0, 1.0 / 3.0 - 0.25, 4.0 / 9.0 - 1.0 / 3.0, -0.125};
  save_start();
  if (!fsal_valid_) {
    evaluate_rates(t_);
    save_rates(0);
    fsal_valid_ = true;
  }
  const std::size_t n = store_.size();
  for (int attempt = 0;; ++attempt) {
    if (attempt > 60) throw RuntimeFailure("adaptive integrator: step size underflow at t = " + std::to_string(t_));
    double dt = std::min(dt_next_, t_limit - t_);
    const bool lands = dt >= t_limit - t_;
    set_stage_positions(dt, a2);
    evaluate_rates(t_ + 0.5 * dt);
    set_stage_positions(dt, a3, 1);
    evaluate_rates(t_ + 0.75 * dt);
    set_stage_positions(dt, b3, 2);
    evaluate_rates(t_ + dt);
    save_rates(3);
    // RMS over particles of the embedded error |Δu_i|, against the absolute tolerance (u is a unit vector).
    double sum = 0.0;
    for (std::size_t p = 0; p < n; ++p) {
      double ex = 0, ey = 0, ez = 0;
      for (int s = 0; s < 4; ++s) {
        ex += e[s] * kx_[s][p];
        ey += e[s] * ky_[s][p];
        ez += e[s] * kz_[s][p];
      }
      sum += ex * ex + ey * ey + ez * ez;
    }
    const double err = dt * std::sqrt(sum / static_cast<double>(n)) / options_.tol;
    const bool finite = std::isfinite(err);
    const double factor = finite ? std::clamp(0.9 * std::pow(std::max(err, 1e-10), -1.0 / 3.0), 0.2, 5.0) : 0.2;
    if (finite && err <= 1.0) {
      try {
        check_state(dt);
      } catch (...) {
        restore_start();  // keep the last good state, as the fixed-step integrators do
        throw;
      }
      kx_[0].swap(kx_[3]);
      ky_[0].swap(ky_[3]);
      kz_[0].swap(kz_[3]);
      t_ = lands ? t_limit : t_ + dt;
      ++steps_;
      // Do not let a step shortened to land on an output time shrink the next one.
      dt_next_ = lands ? std::max(dt_next_, dt * factor) : dt * factor;
      return;
    }
    ++rejected_;
    dt_next_ = dt * factor;
    restore_start();
  }
}

void SphSolver::step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw_invalid("dt", dt, "a finite number > 0");
  if (options_.integrator == IntegratorKind::adaptive) {
    step_adaptive(t_ + dt);
  } else {
    step_fixed(dt);
  }
}

void SphSolver::advance_to(double t_target) {
  if (!std::isfinite(t_target) || t_target < t_)
    throw_invalid("t_target", t_target, "a finite time >= time() = " + std::to_string(t_));
  while (t_ < t_target) {
    if (options_.integrator == IntegratorKind::adaptive) {
      step_adaptive(t_target);
      continue;
    }
    const double remaining = t_target - t_;
    if (options_.auto_step) {
      // The step is chosen in step_fixed, at the widths and drift of its first evaluation.
      if (step_fixed(remaining) == remaining) t_ = t_target;
      continue;
    }
    // A step within a relative 1e-9 of the remainder lands on the target exactly.
    if (remaining <= options_.dt * (1.0 + 1e-9)) {
      step_fixed(remaining);
      t_ = t_target;
    } else {
      step_fixed(options_.dt);
    }
  }
}

SphState SphSolver::state() const {
  return {store_, t_, steps_, rejected_, dt_next_, fsal_valid_, warned_step_, drift_matrix_, kx_, ky_, kz_};
}

void SphSolver::restore(const SphState& s) {
  const std::size_t n = options_.N;
  planned_dt_ = 0.0;  // the step plan is made again at the next step, as after a checkpoint
  const ParticleStore& p = s.store;
  if (p.size() != n) throw_invalid("state.store.size()", p.size(), "the solver's N = " + std::to_string(n));
  p.for_each_array([&](const char* name, ArrayRole, const auto& array) {
    if (array.size() != n) throw_invalid(std::string("state.store.") + name + ".size()", array.size(), "N");
  });
  std::vector<char> seen(n, 0);
  for (const std::uint32_t i : p.id) {
    if (i >= n || seen[i]) throw_invalid("state.store.id", i, "a permutation of 0..N-1");
    seen[i] = 1;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double r2 = p.x[k] * p.x[k] + p.y[k] * p.y[k] + p.z[k] * p.z[k];
    if (!(std::abs(r2 - 1.0) <= 1e-10)) throw_invalid("state.store position |u|^2", r2, "1 within 1e-10");
    if (!(p.h()[k] > 0.0 && p.h()[k] <= std::numbers::pi / 4)) throw_invalid("state.store.h", p.h()[k], "(0, pi/4]");
  }
  if (!std::isfinite(s.t)) throw_invalid("state.t", s.t, "a finite number");
  if (!(s.dt_next > 0.0) || !std::isfinite(s.dt_next)) throw_invalid("state.dt_next", s.dt_next, "a finite number > 0");
  if (!s.drift_matrix.allFinite()) throw_invalid("state.drift_matrix", "non-finite", "finite entries");
  const std::size_t stages = kx_.size();
  for (const auto* k : {&s.kx, &s.ky, &s.kz}) {
    if (k->size() != stages) throw_invalid("state.stages", k->size(), std::to_string(stages) + " for this integrator");
    for (const auto& stage : *k)
      if (stage.size() != n) throw_invalid("state.stage size", stage.size(), "N");
  }
  store_ = p;
  t_ = s.t;
  steps_ = s.steps;
  rejected_ = s.rejected;
  dt_next_ = s.dt_next;
  fsal_valid_ = s.fsal_valid;
  warned_step_ = s.warned_step;
  drift_matrix_ = s.drift_matrix;
  kx_ = s.kx;
  ky_ = s.ky;
  kz_ = s.kz;
}

Eigen::Matrix3d SphSolver::second_moment() const { return second_moment_estimate(store_, options_.kernel); }

FourthMoment SphSolver::fourth_moment() const { return fourth_moment_estimate(store_, options_.kernel); }

std::vector<double> SphSolver::density_at(std::span<const Eigen::Vector3d> points) const {
  // A private copy: building a search reorders the store, and this query must not disturb the run.
  ParticleStore copy = store_;
  CellListSearch search;
  search.build(copy);
  DensityEstimator estimator(options_.kernel);
  estimator.prepare(copy);
  std::vector<double> out(points.size());
  estimator.density_at(search, copy, points, out);
  return out;
}

}  // namespace kinsph
