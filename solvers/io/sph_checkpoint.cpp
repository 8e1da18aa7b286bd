#include "kinsph/solvers/io/sph_checkpoint.hpp"

#include <cstdio>
#include <type_traits>

#include "kinsph/core/errors.hpp"

namespace kinsph::io {

namespace {

std::string hex(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

// The store's arrays are saved by their member-table names, as "sph.store.<name>".
std::string store_key(const char* name) { return std::string("sph.store.") + name; }

template <class A>
constexpr bool holds_reals = std::is_same_v<typename std::remove_cvref_t<A>::value_type, double>;

template <class A>
std::vector<double> to_vector(const A& a) {
  return std::vector<double>(a.begin(), a.end());
}

}  // namespace

std::string sph_signature(const SphSolver& solver) {
  const SphOptions& o = solver.options();
  const DoiModel& m = solver.model();
  std::string s = "N=" + std::to_string(o.N) + ";H=" + hex(o.H) + ";width=" + to_string(o.width) +
                  ";kernel=" + to_string(o.kernel) + ";search=" + to_string(o.search) +
                  ";integrator=" + to_string(o.integrator) + ";dt=" + hex(o.dt) + ";tol=" + hex(o.tol) +
                  ";seed=" + std::to_string(o.seed) + ";init=" + o.init + ";mean-field=" + to_string(o.mean_field) +
                  ";pilot=" + to_string(o.pilot) + ";U=" + hex(m.U) + ";flow=" + m.flow.name();
  if (m.flow.is_constant()) {
    const Eigen::Matrix3d k = m.flow.kappa(0.0);
    s += ";kappa=";
    for (int i = 0; i < 9; ++i) {
      if (i) s += ',';
      s += hex(k(i / 3, i % 3));
    }
  }
  // Last and only when set, so that checkpoints written without it keep their signature.
  if (o.source_cap > 0.0) s += ";source-cap=" + hex(o.source_cap);
  if (o.step_multiple > 0) s += ";step-multiple=" + std::to_string(o.step_multiple);
  // The share of the stable step (auto steps) and so rkc's stages.
  if (o.step_safety != SphOptions{}.step_safety) s += ";step-safety=" + hex(o.step_safety);
  return s;
}

void put_sph_state(const SphSolver& solver, CheckpointData& data) {
  const SphState st = solver.state();
  data.text["sph.signature"] = sph_signature(solver);
  st.store.for_each_array([&](const char* name, ArrayRole role, const auto& array) {
    if (role == ArrayRole::derived) return;  // cos(2h): recomputed from h on restore, bitwise the same
    if constexpr (holds_reals<decltype(array)>) data.reals[store_key(name)] = to_vector(array);
    else data.integers[store_key(name)] = std::vector<std::uint64_t>(array.begin(), array.end());
  });
  data.reals["sph.t"] = {st.t};
  data.reals["sph.dt_next"] = {st.dt_next};
  data.reals["sph.drift_matrix"] = std::vector<double>(st.drift_matrix.data(), st.drift_matrix.data() + 9);
  data.integers["sph.counters"] = {st.steps, st.rejected, st.fsal_valid ? 1u : 0u, st.warned_step ? 1u : 0u};
  data.integers["sph.stages"] = {st.kx.size()};
  for (std::size_t s = 0; s < st.kx.size(); ++s) {
    const std::string k = "sph.rates." + std::to_string(s) + ".";
    data.reals[k + "x"] = to_vector(st.kx[s]);
    data.reals[k + "y"] = to_vector(st.ky[s]);
    data.reals[k + "z"] = to_vector(st.kz[s]);
  }
}

void restore_sph_state(SphSolver& solver, const CheckpointData& data) {
  const std::string expected = sph_signature(solver);
  const std::string& recorded = data.text_at("sph.signature");
  if (recorded != expected)
    throw InvalidArgument("checkpoint", "checkpoint '" + data.source + "' was written by a solver with " + recorded +
                                            ", not the one being restored (" + expected +
                                            "; allowed: the same model and options)");
  const std::size_t n = solver.options().N;
  SphState st = solver.state();  // right shapes; every evolving field is overwritten below
  // Format 1 also stored saved positions x0, y0, z0, which no solver read: they are ignored.
  st.store.for_each_free_array([&](const char* name, ArrayRole, auto& array) {
    if constexpr (holds_reals<decltype(array)>) {
      const auto& v = data.reals_at(store_key(name), n);
      array.assign(v.begin(), v.end());
    } else {
      const auto& ids = data.integers_at(store_key(name), n);
      for (std::size_t k = 0; k < n; ++k) {
        if (ids[k] >= n) throw_invalid("state.store.id", ids[k], "a permutation of 0..N-1");
        array[k] = static_cast<std::uint32_t>(ids[k]);
      }
    }
  });
  const auto& widths = data.reals_at(store_key("h"), n);
  st.store.set_widths([&](std::size_t k) { return widths[k]; });
  st.t = data.real_at("sph.t");
  st.dt_next = data.real_at("sph.dt_next");
  const auto& drift = data.reals_at("sph.drift_matrix", 9);
  std::copy(drift.begin(), drift.end(), st.drift_matrix.data());
  const auto& counters = data.integers_at("sph.counters", 4);
  st.steps = counters[0];
  st.rejected = counters[1];
  st.fsal_valid = counters[2] != 0;
  st.warned_step = counters[3] != 0;
  const std::size_t stages = st.kx.size();
  if (data.integer_at("sph.stages") != stages)
    throw InvalidArgument("checkpoint", "checkpoint '" + data.source + "' holds " +
                                            std::to_string(data.integer_at("sph.stages")) +
                                            " rate stages (allowed: " + std::to_string(stages) + ")");
  for (std::size_t s = 0; s < stages; ++s) {
    const std::string k = "sph.rates." + std::to_string(s) + ".";
    const auto& x = data.reals_at(k + "x", n);
    const auto& y = data.reals_at(k + "y", n);
    const auto& z = data.reals_at(k + "z", n);
    st.kx[s].assign(x.begin(), x.end());
    st.ky[s].assign(y.begin(), y.end());
    st.kz[s].assign(z.begin(), z.end());
  }
  solver.restore(st);
}

}  // namespace kinsph::io
