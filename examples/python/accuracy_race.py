#!/usr/bin/env python3
"""The --accuracy presets side by side: each method chooses its resolution for a target RMS <uu>
error (kinsph.choose_resolution), runs it, and is scored against the spectral oracle, with the
wall time of choice and run together (what a user waits for a result of that error).

    PYTHONPATH=build/python python3 examples/python/accuracy_race.py [--accuracy 3e-3]
"""
import argparse
import time

import numpy as np

import kinsph

FLOWS = {
    "elongation": (7.5, lambda: kinsph.Flow.elongation(2.0), 6.0),
    "shear": (4.0, lambda: kinsph.Flow.shear(1.0), 10.0),
    "planar": (6.0, lambda: kinsph.Flow.planar(3.0), 6.0),
}


def rms_uu_error(result, oracle):
    return float(np.sqrt(np.mean(np.sum((result.uu - oracle.uu) ** 2, axis=(1, 2)))))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--accuracy", type=float, default=3e-3, help="target RMS <uu> error [3e-3]")
    p.add_argument("--flow", default="elongation", choices=sorted(FLOWS))
    p.add_argument("--small", action="store_true", help="shear to t = 2 at 1e-2 (the test suite's form)")
    a = p.parse_args()
    U, flow, t_end = FLOWS[a.flow]
    if a.small:
        a.flow, a.accuracy, (U, flow, t_end) = "shear", 1e-2, (4.0, lambda: kinsph.Flow.shear(1.0), 2.0)
    oracle = kinsph.Spectral(U=U, flow=flow(), L=32, tol=1e-10).run(t_end, every=0.1)
    print(f"{a.flow}, U = {U:g}, t <= {t_end:g}, target RMS <uu> error {a.accuracy:g}")
    print(f"{'method':9} {'predicted':>9} {'measured':>9} {'seconds':>8}  choice")
    for method in ["sph", "bd", "spectral"]:
        start = time.perf_counter()
        r = kinsph.choose_resolution(method, a.accuracy, U=U, flow=flow(), t_end=t_end)
        result = r.solver(quiet=True).run(t_end, every=0.1)
        seconds = time.perf_counter() - start
        choice = r.description.split(": ", 1)[1].split(" (")[0]
        print(f"{method:9} {r.predicted_rms_error:9.2e} {rms_uu_error(result, oracle):9.2e} {seconds:8.2f}  {choice}")


if __name__ == "__main__":
    main()
