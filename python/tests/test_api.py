"""Shapes and dtypes of everything returned, the particle views, the flows and the threads."""
import math
import threading
import time

import numpy as np
import pytest

import kinsph

SHEAR = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])


def small_sph(**kw):
    return kinsph.SPH(U=4.0, flow=kinsph.Flow.shear(1.0), N=200, H=0.6, dt=0.02, quiet=True, **kw)


@pytest.mark.parametrize(
    "make",
    [small_sph, lambda: kinsph.Spectral(U=4.0, flow=kinsph.Flow.shear(1.0), L=8),
     lambda: kinsph.BD(U=4.0, flow=kinsph.Flow.shear(1.0), N=500, dt=0.01)],
    ids=["sph", "spectral", "bd"],
)
def test_run_result_has_the_documented_shapes_and_dtypes(make):
    s = make()
    r = s.run(0.3, every=0.1)
    n = 4  # t = 0, 0.1, 0.2, 0.3
    assert len(r) == n
    for name, shape in [("t", (n,)), ("uu", (n, 3, 3)), ("S", (n,)), ("director", (n, 3)),
                        ("stress", (n, 3, 3)), ("stress_viscous", (n, 3, 3))]:
        a = getattr(r, name)
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == shape, name
    np.testing.assert_array_equal(r.t, [0.0, 1 * 0.1, 2 * 0.1, 0.3])  # k * every, the last clipped to t_end
    # tr<uu> = 1 is conserved by every method up to rounding; <uu> is symmetric.
    np.testing.assert_allclose(np.trace(r.uu, axis1=1, axis2=2), 1.0, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(r.uu, np.transpose(r.uu, (0, 2, 1)))
    # The last row is the solver's state now.
    assert s.time == r.t[-1]
    np.testing.assert_array_equal(r.uu[-1], s.second_moment())
    assert r.S[-1] == s.order_parameter()
    np.testing.assert_array_equal(r.director[-1], s.director())
    np.testing.assert_array_equal(r.stress[-1], s.stress())
    np.testing.assert_array_equal(r.stress_viscous[-1], s.stress("viscous"))
    np.testing.assert_allclose(s.stress("elastic") + s.stress("viscous"), s.stress(), rtol=0, atol=1e-15)
    assert s.second_moment().shape == (3, 3) and s.fourth_moment().shape == (9, 9)
    psi = s.density_at(np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]))
    assert psi.shape == (2,) and psi.dtype == np.float64 and np.all(psi > 0)


def test_particle_views_share_memory_are_read_only_and_keep_the_solver_alive():
    s = small_sph()
    s.advance_to(0.1)
    x, y, z, h, psi = s.x, s.y, s.z, s.h, s.psi
    for a in (x, y, z, h, psi):
        assert a.shape == (200,) and a.dtype == np.float64 and not a.flags.writeable
        with pytest.raises(ValueError):
            a[0] = 0.0
    # No copy: two views of one array point at the same memory.
    assert s.x.__array_interface__["data"][0] == x.__array_interface__["data"][0]
    np.testing.assert_allclose(x * x + y * y + z * z, 1.0, rtol=0, atol=1e-14)
    assert np.all((h > 0) & (h <= np.pi / 4)) and np.all(psi > 0)
    # The views alone keep the solver alive.
    copy = np.array(x)
    del s
    np.testing.assert_array_equal(x, copy)


def test_a_live_view_stops_the_solver_until_it_is_gone():
    s = small_sph()
    x = s.x
    assert s.live_views == 1
    with pytest.raises(RuntimeError, match="views"):
        s.advance_to(0.1)
    assert s.time == 0.0
    x_copy = np.array(x)
    del x
    assert s.live_views == 0
    s.advance_to(0.1)
    assert not np.array_equal(np.array(s.x), x_copy)


def test_flows_give_the_documented_kappa():
    np.testing.assert_array_equal(kinsph.Flow.shear(2.0).kappa(), 2.0 * SHEAR)
    np.testing.assert_array_equal(kinsph.Flow.elongation(1.5).kappa(), np.diag([-1.5, -1.5, 3.0]))
    np.testing.assert_array_equal(kinsph.Flow.planar(1.5).kappa(), np.diag([0.0, -1.5, 1.5]))
    np.testing.assert_array_equal(kinsph.Flow.rest().kappa(), np.zeros((3, 3)))
    up = kinsph.Flow.start_up(SHEAR, t_on=1.0)
    stop = kinsph.Flow.cessation(SHEAR, t_off=1.0)
    step = kinsph.Flow.step_rate(SHEAR, 3 * SHEAR, t_step=1.0)
    for t, on in [(0.5, False), (1.0, True), (2.0, True)]:
        np.testing.assert_array_equal(up.kappa(t), SHEAR if on else 0 * SHEAR)
        np.testing.assert_array_equal(stop.kappa(t), 0 * SHEAR if on else SHEAR)
        np.testing.assert_array_equal(step.kappa(t), 3 * SHEAR if on else SHEAR)
    assert kinsph.Flow.shear(1.0).is_constant and not up.is_constant


def test_a_python_callable_flow_runs_bitwise_as_the_built_in_one():
    built_in = kinsph.Spectral(U=4.0, flow=kinsph.Flow.start_up(SHEAR, 0.2), L=8).run(0.5, every=0.1)
    from_python = kinsph.Spectral(U=4.0, flow=kinsph.Flow.from_function(lambda t: SHEAR if t >= 0.2 else 0 * SHEAR),
                                  L=8).run(0.5, every=0.1)
    np.testing.assert_array_equal(from_python.uu, built_in.uu)
    custom = kinsph.Spectral(U=4.0, flow=kinsph.Flow.custom(SHEAR), L=8).run(0.5, every=0.1)
    shear = kinsph.Spectral(U=4.0, flow=kinsph.Flow.shear(1.0), L=8).run(0.5, every=0.1)
    np.testing.assert_array_equal(custom.uu, shear.uu)


def test_results_do_not_depend_on_the_thread_count():
    runs = []
    for n in (1, 2):
        kinsph.set_threads(n)
        assert kinsph.threads() == n
        runs.append(kinsph.SPH(U=4.0, flow=kinsph.Flow.shear(1.0), N=3000, H=0.3, dt=0.01, quiet=True).run(0.05, 0.05).uu)
    kinsph.set_threads(2)
    np.testing.assert_array_equal(runs[0], runs[1])


def test_the_gil_is_released_during_advance_to():
    # A Python thread stamps the time while the main thread is inside advance_to. Holding the GIL,
    # advance_to would let it run only after returning; released, it stamps from the start on, so
    # some stamp falls in the first half of the call.
    s = kinsph.Spectral(U=8.0, flow=kinsph.Flow.shear(21.0), L=32)
    stamps, started, done = [], threading.Event(), threading.Event()

    def stamp():
        started.set()
        while not done.is_set():
            stamps.append(time.perf_counter())

    worker = threading.Thread(target=stamp)
    worker.start()
    started.wait()
    t0 = time.perf_counter()
    s.advance_to(0.5)
    t1 = time.perf_counter()
    done.set()
    worker.join()
    assert any(t0 < t < t0 + 0.5 * (t1 - t0) for t in stamps)


def test_ensemble_points_match_separate_solvers():
    flows = [kinsph.Flow.shear(1.0), kinsph.Flow.elongation(0.5), kinsph.Flow.planar(1.0)]
    e = kinsph.Ensemble(flows, U=4.0, method="spectral", L=8)
    e.advance_to(0.5)
    assert len(e) == 3 and e.time == 0.5
    uu, stress = e.second_moments(), e.stresses()
    assert uu.shape == (3, 3, 3) and stress.shape == (3, 3, 3) and uu.dtype == np.float64
    for k, f in enumerate(flows):
        s = kinsph.Spectral(U=4.0, flow=f, L=8)
        s.advance_to(0.5)
        np.testing.assert_array_equal(uu[k], s.second_moment())  # ensemble.hpp: bitwise M separate runs
        np.testing.assert_array_equal(stress[k], s.stress())


def test_every_public_name_has_a_docstring():
    for name in dir(kinsph):
        if name.startswith("_"):
            continue
        obj = getattr(kinsph, name)
        assert obj.__doc__ and obj.__doc__.strip(), name
        for member, value in vars(obj).items() if isinstance(obj, type) else []:
            if not member.startswith("_") and callable(value):
                assert value.__doc__ and value.__doc__.strip(), f"{name}.{member}"


def test_planar_elongation_stretches_along_z_and_compresses_along_y():
    # E = Pe diag(0, -1, 1): without the mean field (U = 0) the rods gather at the stretching axis z
    # and leave the compression axis y, x in between; the mirror symmetries of E keep <uu> diagonal.
    s = kinsph.Spectral(U=0.0, flow=kinsph.Flow.planar(2.0), L=16)
    s.advance_to(5.0)
    uu = s.second_moment()
    assert uu[2, 2] > uu[0, 0] > uu[1, 1]
    np.testing.assert_allclose(uu - np.diag(np.diag(uu)), 0.0, rtol=0, atol=1e-14)


def test_dt_auto_follows_the_stable_step_as_the_widths_shrink():
    # Elongation sharpens psi, so the adaptive widths and with them the stable step shrink: every
    # step of dt="auto" stays at step_safety x the estimate at the widths of its start, so the
    # step count over [0, 0.5] exceeds that of the first step alone.
    kw = dict(U=7.5, flow=kinsph.Flow.elongation(2.0), N=200, H=0.5, integrator="heun", init="fibonacci", quiet=True)
    s = kinsph.SPH(dt="auto", step_safety=0.5, **kw)
    assert s.options.auto_step and s.options.step_safety == 0.5
    first = 0.5 * s.stable_step
    s.advance_to(0.5)
    assert s.stable_step < 0.5 * (first / 0.5)  # the limit fell by more than 2 over the run
    assert s.steps > 0.5 / first * 1.5
    with pytest.raises(kinsph.InvalidArgument, match="dt"):
        kinsph.SPH(dt="fast", **kw)


def test_step_multiple_makes_each_intervals_step_count_a_multiple():
    # With step_multiple m >= 1, dt="auto" cuts each output interval into equal steps whose number is
    # the fewest multiple of m within the limit (0, the default: full steps and a shortened last one) (tests/test_step_plan.cpp holds the counts and
    # the extrapolation they serve). Fixed widths at rest: the limit is the same at every step.
    kw = dict(U=0.0, flow=kinsph.Flow.rest(), N=200, H=0.3, width="fixed", kernel="wendland", init="fibonacci",
              dt="auto", quiet=True)
    limit = kinsph.SPH(**kw).options.step_safety * kinsph.SPH(**kw).stable_step
    s = kinsph.SPH(step_multiple=3, **kw)
    assert s.options.step_multiple == 3
    s.advance_to(3.7 * limit)
    assert s.steps == 6  # ceil(3.7 / 3) = 2 groups of 3
    with pytest.raises(kinsph.InvalidArgument, match="step_multiple"):
        kinsph.SPH(step_multiple=-1, **kw)


def test_sph_pair_is_2_fine_minus_coarse_of_the_two_runs_alone():
    # SPHPair (kinsph run --pair): the runs at N and 2N (H / sqrt 2, step multiples 1 and 2) made
    # alone and combined in NumPy give its trajectory bit for bit; tests/test_extrapolated_sph_solver.cpp
    # holds the order the pair gains against the oracle.
    kw = dict(U=3.0, flow=kinsph.Flow.shear(1.0), width="fixed", kernel="wendland", init="fibonacci", dt="auto",
              quiet=True)
    pair = kinsph.SPHPair(N=300, H=0.5, **kw)
    assert pair.method == "sph-pair"
    assert pair.fine_options.N == 600 and pair.fine_options.H == 0.5 / math.sqrt(2.0)
    assert pair.coarse_options.step_multiple == 1 and pair.fine_options.step_multiple == 2
    uu = pair.run(0.5, every=0.1).uu
    coarse = kinsph.SPH(N=300, H=0.5, step_multiple=1, **kw).run(0.5, every=0.1).uu
    fine = kinsph.SPH(N=600, H=0.5 / math.sqrt(2.0), step_multiple=2, **kw).run(0.5, every=0.1).uu
    assert np.array_equal(uu, 2 * fine - coarse)
    assert pair.steps == 2 * pair.coarse_steps  # fixed widths: the limits halve with N
    # As `kinsph run --pair`: the Fibonacci start by default, a sampled one refused.
    assert kinsph.SPHPair(N=100, quiet=True).coarse_options.init == "fibonacci"
    with pytest.raises(kinsph.InvalidArgument, match="init"):
        kinsph.SPHPair(N=100, init="isotropic", quiet=True)


def test_source_cap_is_the_cli_option_and_refused_with_adaptive_widths():
    # The same run as `kinsph run --width fixed --source-cap 150`: in elongation the merged sums
    # give a trajectory within a per cent or two of the plain one (tests/test_source_cap.cpp holds
    # the accuracy bound); here only that the keyword reaches the solver and is checked.
    kw = dict(U=7.5, flow=kinsph.Flow.elongation(2.0), N=500, H=0.45, width="fixed", kernel="wendland",
              init="fibonacci", dt="auto", quiet=True)
    plain = kinsph.SPH(**kw).run(0.5, every=0.1).uu
    capped = kinsph.SPH(source_cap=150, **kw)
    assert capped.options.source_cap == 150
    merged = capped.run(0.5, every=0.1).uu
    assert 0 < np.max(np.abs(merged - plain)) < 0.05
    with pytest.raises(kinsph.InvalidArgument, match="source_cap"):
        kinsph.SPH(source_cap=150, **dict(kw, width="adaptive"))


def test_rkc_takes_a_fixed_step_and_its_stages_follow_the_widths():
    # integrator="rkc" (tests/test_sph_driver.cpp holds its order and error constant): at a step
    # several times Euler's limit it takes more than two stages and stays close to Heun's run at
    # the limit; dt="auto" is refused, as on the command line.
    kw = dict(U=4.0, flow=kinsph.Flow.shear(1.0), N=600, H=0.15, width="fixed", kernel="wendland", init="fibonacci",
              quiet=True)
    limit = kinsph.SPH(dt="auto", **kw).stable_step
    fast = kinsph.SPH(integrator="rkc", dt=6 * limit, **kw).run(0.3, every=0.1).uu
    slow = kinsph.SPH(integrator="heun", dt="auto", **kw).run(0.3, every=0.1).uu
    assert np.max(np.abs(fast - slow)) < 1e-3
    with pytest.raises(kinsph.InvalidArgument, match="dt"):
        kinsph.SPH(integrator="rkc", dt="auto", **kw)
