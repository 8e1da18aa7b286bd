#include "kinsph/solvers/accuracy/extrapolated_sph_solver.hpp"

#include <cmath>
#include <string>

#include "kinsph/core/errors.hpp"

namespace kinsph {

SphOptions extrapolation_partner(SphOptions o) {
  if (o.N > (std::size_t{1} << 30)) throw_invalid("N", static_cast<double>(o.N), "at most 2^30 (the pair's fine run has 2N)");
  o.N *= 2;
  o.H /= std::sqrt(2.0);
  if (o.auto_step) {
    const std::uint32_t coarse = o.step_multiple == 0 ? 1 : o.step_multiple;
    if (coarse > (1u << 19))
      throw_invalid("step_multiple", static_cast<double>(o.step_multiple), "at most 2^19 (the pair's fine run takes twice it)");
    o.step_multiple = 2 * coarse;
  } else {
    o.dt /= 2;  // dt ∝ H²: the fine run's stability limit is half the coarse run's
  }
  return o;
}

namespace {

// The coarse run's options, checked with its partner's before either run allocates anything.
SphOptions coarse_with_equal_steps(SphOptions o) {
  (void)extrapolation_partner(o);
  if (o.init != "fibonacci")
    throw_invalid("init", o.init,
                  "fibonacci for a pair (a sampled start gives both runs the same first N samples, and 2 X(2N) - X(N) is "
                  "then the mean of the other N: sqrt(2) times the noise of the run at 2N)");
  if (o.auto_step && o.step_multiple == 0) o.step_multiple = 1;
  return o;
}

}  // namespace

ExtrapolatedSphSolver::ExtrapolatedSphSolver(const DoiModel& model, const SphOptions& coarse)
    : coarse_(model, coarse_with_equal_steps(coarse)), fine_(model, extrapolation_partner(coarse)) {}

void ExtrapolatedSphSolver::advance_to(double t_target) {
  for (SphSolver* run : {&coarse_, &fine_}) {
    try {
      run->advance_to(t_target);
    } catch (const RuntimeFailure& e) {
      throw RuntimeFailure("the pair's run at N = " + std::to_string(run->options().N) + ": " + e.what());
    }
  }
}

Eigen::Matrix3d ExtrapolatedSphSolver::second_moment() const {
  return 2 * fine_.second_moment() - coarse_.second_moment();
}

FourthMoment ExtrapolatedSphSolver::fourth_moment() const {
  return 2 * fine_.fourth_moment() - coarse_.fourth_moment();
}

std::vector<double> ExtrapolatedSphSolver::density_at(std::span<const Eigen::Vector3d> points) const {
  std::vector<double> fine = fine_.density_at(points);
  const std::vector<double> coarse = coarse_.density_at(points);
  for (std::size_t k = 0; k < fine.size(); ++k) fine[k] = 2 * fine[k] - coarse[k];
  return fine;
}

void ExtrapolatedSphSolver::set_on_warning(const std::function<void(const std::string&)>& on_warning) {
  const auto prefixed = [&](std::size_t N) -> std::function<void(const std::string&)> {
    if (!on_warning) return {};
    return [on_warning, N](const std::string& m) { on_warning("N = " + std::to_string(N) + ": " + m); };
  };
  coarse_.on_warning = prefixed(coarse_.options().N);
  fine_.on_warning = prefixed(fine_.options().N);
}

bool set_sph_warnings(Solver& solver, const std::function<void(const std::string&)>& on_warning) {
  if (auto* run = dynamic_cast<SphSolver*>(&solver)) {
    run->on_warning = on_warning;
    return true;
  }
  if (auto* pair = dynamic_cast<ExtrapolatedSphSolver*>(&solver)) {
    pair->set_on_warning(on_warning);
    return true;
  }
  return false;
}

}  // namespace kinsph
