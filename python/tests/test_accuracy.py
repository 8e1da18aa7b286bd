"""kinsph.choose_resolution: the --accuracy preset from Python. Its promise (RMS <uu> error over
the run at most the target) against the spectral oracle, its identity with the CLI's choice, and
its errors."""
import json
import subprocess

import numpy as np
import pytest

import kinsph

# A short shear run, so that each preset costs well under a second (docs/accuracy.md fits and
# checks the models on this flow and others; here the binding, not the model, is under test).
U, PE, T_END = 4.0, 1.0, 2.0


def flow():
    return kinsph.Flow.shear(PE)


def rms_uu_error(result, oracle):
    """RMS over the output times of ||<uu> - <uu>_oracle||_F, as solvers/accuracy/uu_error.hpp."""
    assert np.array_equal(result.t, oracle.t)
    return float(np.sqrt(np.mean(np.sum((result.uu - oracle.uu) ** 2, axis=(1, 2)))))


@pytest.fixture(scope="module")
def oracle():
    return kinsph.Spectral(U=U, flow=flow(), L=32, tol=1e-10).run(T_END, every=0.1)


@pytest.mark.parametrize("method, solver_class", [("bd", kinsph.BD), ("sph", kinsph.SPH), ("spectral", kinsph.Spectral)])
def test_the_chosen_solver_meets_the_target_against_the_oracle(oracle, method, solver_class):
    target = 1e-2
    r = kinsph.choose_resolution(method, target, U=U, flow=flow(), t_end=T_END)
    assert r.method == method and not r.pair
    assert 0 < r.predicted_rms_error < target
    assert r.description.startswith(f"accuracy 0.01: {method} ")
    solver = r.solver()
    assert isinstance(solver, solver_class)
    assert solver.options.__class__ is r.options.__class__
    assert rms_uu_error(solver.run(T_END, every=0.1), oracle) <= target


def test_the_sph_pair_form_runs_an_sph_pair_that_meets_its_target(oracle):
    target = 3e-3  # the pair form's range starts at 1e-3; the automatic form picks one run here
    r = kinsph.choose_resolution("sph", target, U=U, flow=flow(), t_end=T_END, pair=True)
    assert r.pair and r.options.integrator == "euler" and r.options.auto_step
    solver = r.solver()
    assert isinstance(solver, kinsph.SPHPair)
    assert solver.coarse_options.N == r.options.N
    assert rms_uu_error(solver.run(T_END, every=0.1), oracle) <= target


def test_progress_hears_each_pilot_run():
    lines = []
    r = kinsph.choose_resolution("sph", 1e-2, U=U, flow=flow(), t_end=T_END, progress=lines.append)
    # The single form's pilot: N0, 2 N0, the step's probe at N0, 4 N0 (and reruns where a step changed).
    assert len(lines) >= 4 and all(line.startswith("sph N = ") for line in lines)
    assert any("the step's probe" in line for line in lines)
    assert f"pilot to N = {1000}" in r.description


@pytest.mark.parametrize("method", ["sph", "bd"])
def test_the_choice_is_the_clis_and_runs_bitwise_as_it_does(cli, tmp_path, method):
    summary = tmp_path / "summary.json"
    subprocess.run([cli, "run", "--method", method, "--accuracy", "0.01", "--flow", "shear", "--U", str(U), "--Pe",
                    str(PE), "--t-end", str(T_END), "--quiet", "--summary", str(summary)], check=True)
    cli_run = json.loads(summary.read_text())
    r = kinsph.choose_resolution(method, 1e-2, U=U, flow=flow(), t_end=T_END)
    assert r.options.N == cli_run["N"]
    assert r.predicted_rms_error == cli_run["accuracy_predicted_rms_error"]
    solver = r.solver()
    result = solver.run(T_END, every=0.1)  # the CLI's output times (its --every default)
    assert solver.steps == cli_run["steps"]
    # uu_final has 17 significant digits, exact for a double (S_final fewer).
    np.testing.assert_array_equal(result.uu[-1], np.array(cli_run["uu_final"]).reshape(3, 3))


def test_bad_arguments_name_themselves():
    with pytest.raises(kinsph.InvalidArgument, match="method"):
        kinsph.choose_resolution("lbm", 1e-2)
    with pytest.raises(kinsph.InvalidArgument, match="target_rms_error"):
        kinsph.choose_resolution("sph", 1e-4, U=U, flow=flow(), t_end=T_END)
    with pytest.raises(kinsph.InvalidArgument, match="pair"):
        kinsph.choose_resolution("bd", 1e-2, U=U, flow=flow(), t_end=T_END, pair=True)
    with pytest.raises(kinsph.InvalidArgument, match="progress"):
        kinsph.choose_resolution("bd", 1e-2, U=U, flow=flow(), t_end=T_END, progress=3)
    with pytest.raises(kinsph.InvalidArgument, match="t_end"):
        kinsph.choose_resolution("bd", 1e-2, U=U, flow=flow(), t_end=-1.0)
