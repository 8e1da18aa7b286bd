"""SPH and Brownian dynamics against the spectral oracle in shear, all through Python."""
import math

import numpy as np

import kinsph

U, PE = 4.0, 1.0  # the paper's Fig. 8 case (sub-nematic U, weak shear)


def oracle(t_end, every):
    # docs/reproduction.md: at this U, Pe the oracle converges by L = 16 (L = 16 -> 24 changes it by 6e-15).
    return kinsph.Spectral(U=U, flow=kinsph.Flow.shear(PE), L=16).run(t_end, every=every)


def test_sph_follows_the_oracle_within_the_papers_error():
    # Fig. 8's (801, 0.6) run at the paper's Euler Dt = 0.05; the paper estimates its converged curves'
    # error at 3% (the gate of `kinsph reproduce fig8`): max |d<uu>_xx| <= 3% of max <uu>_xx.
    ref = oracle(10.0, 0.1)
    sph = kinsph.SPH(U=U, flow=kinsph.Flow.shear(PE), N=801, H=0.6, dt=0.05, quiet=True).run(10.0, every=0.1)
    np.testing.assert_array_equal(sph.t, ref.t)
    xx, xx_ref = sph.uu[:, 0, 0], ref.uu[:, 0, 0]
    assert np.max(np.abs(xx - xx_ref)) <= 0.03 * np.max(xx_ref)


def test_bd_follows_the_oracle_within_its_sampling_error():
    # <u_x^2> of N rods has std sqrt((<u_x^4> - <u_x^2>^2)/N) (from the rods' own fourth moment);
    # each output is held to 5 of those. Weak order 2 at dt = 2e-3: O(dt^2) ~ 1e-5 bias.
    N = 20000
    ref = oracle(2.0, 0.25)
    bd = kinsph.BD(U=U, flow=kinsph.Flow.shear(PE), N=N, dt=2e-3, seed=11)
    for k, t in enumerate(ref.t[1:], start=1):
        bd.advance_to(t)
        xx, xxxx = bd.second_moment()[0, 0], bd.fourth_moment()[0, 0]
        sigma = math.sqrt((xxxx - xx * xx) / N)
        assert abs(xx - ref.uu[k, 0, 0]) < 5 * sigma, f"t = {t}"


def test_three_sph_runs_extrapolated_in_n_beat_the_finest_one():
    # Fixed Wendland widths at 200 neighbours (H^2 = 100/N), Euler with the step following the
    # widths, Fibonacci start: the error is a H^2 + b H^4 + a small part set by the neighbour count,
    # and kinsph.extrapolate's quadratic model removes the first two (docs/benchmarks.md). Asked: 3x
    # below the finest run's error, the bound of tests/test_cli_extrapolate.cpp (measured 7.9x here in
    # the Fig. 8 shear with the C2 kernel, 10.7x in the mixed flow there with its default C4 kernel).
    ref = oracle(3.0, 0.1)
    Ns = [500, 1000, 2000]
    runs = [kinsph.SPH(U=U, flow=kinsph.Flow.shear(PE), N=n, H=math.sqrt(100.0 / n), width="fixed",
                       kernel="wendland", init="fibonacci", dt="auto", quiet=True).run(3.0, every=0.1).uu
            for n in Ns]
    x = kinsph.extrapolate(runs, Ns)
    assert x.shape == runs[0].shape

    def rms(a):
        return math.sqrt(np.mean(np.sum((a - ref.uu) ** 2, axis=(1, 2))))

    assert rms(x) < rms(runs[2]) / 3
    # Two runs take the pair model, and bad arguments are refused by name.
    assert rms(kinsph.extrapolate(runs[1:], Ns[1:], model="pair")) < rms(runs[2])
    for bad, kw, name in [((runs, Ns[:2]), {}, "N"), ((runs, Ns), {"model": "cubic"}, "model"),
                          ((runs[:1], Ns[:1]), {}, "uu"), ((runs[1:], Ns[1:]), {}, "model"),
                          ((runs, Ns), {"model": "pair"}, "model")]:
        try:
            kinsph.extrapolate(*bad, **kw)
        except kinsph.InvalidArgument as e:
            assert e.parameter == name, (kw, e.parameter)
            continue
        raise AssertionError(f"not refused: {kw}")
