"""kinsph.choose_resolution: the --accuracy preset from Python. Its promise (RMS <uu> error over
the run at most the target) against the spectral oracle, its identity with the CLI's choice and
run, and its errors."""
import json
import subprocess

import numpy as np
import pytest

import kinsph

# A short shear run, so that each preset costs well under a second (docs/accuracy.md fits and
# checks the models on this flow and others; here the binding, not the model, is under test).
U, PE, T_END = 4.0, 1.0, 2.0
# Each case: keyword arguments of choose_resolution and of `kinsph run`, the solver class it builds,
# and the option fields that must be the chosen ones in the solver.
CASES = {
    "bd": (dict(method="bd", accuracy=1e-2), ["--method", "bd", "--accuracy", "0.01"], kinsph.BD, ["N", "dt"]),
    "sph": (dict(method="sph", accuracy=1e-2), ["--method", "sph", "--accuracy", "0.01"], kinsph.SPH,
            ["N", "H", "dt", "integrator", "width", "pilot", "kernel", "init"]),
    "sph-pair": (dict(method="sph", accuracy=3e-3, pair=True), ["--method", "sph", "--accuracy", "0.003", "--pair"],
                 kinsph.SPHPair, None),
    "spectral": (dict(method="spectral", accuracy=1e-2), ["--method", "spectral", "--accuracy", "0.01"],
                 kinsph.Spectral, ["L", "tol"]),
}


def flow():
    return kinsph.Flow.shear(PE)


def rms_uu_error(result, oracle):
    """RMS over the output times of ||<uu> - <uu>_oracle||_F, as solvers/accuracy/uu_error.hpp."""
    assert np.array_equal(result.t, oracle.t)
    return float(np.sqrt(np.mean(np.sum((result.uu - oracle.uu) ** 2, axis=(1, 2)))))


@pytest.fixture(scope="module")
def oracle():
    return kinsph.Spectral(U=U, flow=flow(), L=32, tol=1e-10).run(T_END, every=0.1)


@pytest.fixture(scope="module")
def chosen():
    """Each case's choice, made once (the SPH pilots are the slow part of this file)."""
    return {name: kinsph.choose_resolution(**kw, U=U, flow=flow(), t_end=T_END) for name, (kw, _, _, _) in CASES.items()}


@pytest.mark.parametrize("case", CASES)
def test_the_chosen_solver_has_the_choice_and_meets_the_target(chosen, oracle, case):
    kw, _, solver_class, fields = CASES[case]
    r = chosen[case]
    assert r.method == kw["method"] and r.pair == kw.get("pair", False)
    assert 0 < r.predicted_rms_error < kw["accuracy"]
    assert r.description.startswith(f"accuracy {kw['accuracy']:g}: {kw['method']} ")
    solver = r.solver(quiet=True)
    assert isinstance(solver, solver_class)
    options = solver.coarse_options if r.pair else solver.options
    for field in fields or ["N", "H", "dt", "auto_step", "step_multiple", "integrator", "pilot", "init"]:
        assert getattr(options, field) == getattr(r.options, field), field
    # The preset's promise (docs/accuracy.md; its safety factor is 1.25 for SPH, 1.5 for BD).
    assert rms_uu_error(solver.run(T_END, every=0.1), oracle) <= kw["accuracy"]


@pytest.mark.parametrize("case", CASES)
def test_the_choice_is_the_clis_and_runs_bitwise_as_it_does(chosen, cli, tmp_path, case):
    _, args, _, _ = CASES[case]
    summary = tmp_path / "summary.json"
    subprocess.run([cli, "run", *args, "--flow", "shear", "--U", str(U), "--Pe", str(PE), "--t-end", str(T_END),
                    "--quiet", "--summary", str(summary)], check=True)
    cli_run = json.loads(summary.read_text())
    r = chosen[case]
    assert r.predicted_rms_error == cli_run["accuracy_predicted_rms_error"]
    if "N" in cli_run:
        assert r.options.N == cli_run["N"]
    solver = r.solver(quiet=True)
    result = solver.run(T_END, every=0.1)  # the CLI's output times (its --every default)
    assert solver.steps == cli_run["steps"]
    # uu_final has 17 significant digits, exact for a double (S_final fewer).
    np.testing.assert_array_equal(result.uu[-1], np.array(cli_run["uu_final"]).reshape(3, 3))


def test_progress_hears_each_pilot_run_and_an_exception_in_it_comes_out():
    lines = []
    kinsph.choose_resolution("sph", 1e-2, U=U, flow=flow(), t_end=T_END, progress=lines.append)
    # The single form's pilot: N0, 2 N0, the step's probe at N0, 4 N0 (and reruns where a step changed).
    assert len(lines) >= 4 and all(line.startswith("sph N = ") for line in lines)
    assert sum("the step's probe" in line for line in lines) == 1

    def fail(line):
        raise KeyError(line)

    with pytest.raises(KeyError, match="sph N = 250"):
        kinsph.choose_resolution("sph", 1e-2, U=U, flow=flow(), t_end=T_END, progress=fail)
    # The interpreter and the library are fine after it.
    assert kinsph.choose_resolution("bd", 1e-2, U=U, flow=flow(), t_end=T_END).method == "bd"


@pytest.mark.parametrize("kw, parameter", [
    (dict(method="lbm", accuracy=1e-2), "method"),
    (dict(method="sph", accuracy=1e-4), "accuracy"),
    (dict(method="bd", accuracy=2.0), "accuracy"),
    (dict(method="bd", accuracy=1e-2, pair=True), "pair"),
    (dict(method="sph", accuracy=1e-2, pair=1), "pair"),
    (dict(method="bd", accuracy=1e-2, progress=3), "progress"),
    (dict(method="bd", accuracy=1e-2, t_end=-1.0), "t_end"),
])
def test_bad_arguments_name_their_keyword(kw, parameter):
    kw = {"U": U, "flow": flow(), "t_end": T_END, **kw}
    with pytest.raises(kinsph.InvalidArgument) as e:
        kinsph.choose_resolution(**kw)
    assert e.value.parameter == parameter
