"""The examples of examples/python run in their small form and do what they say."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"


def run(script, *args):
    return subprocess.run([sys.executable, str(EXAMPLES / script), *args], check=True, capture_output=True,
                          text=True, env=os.environ).stdout


def test_fig8_writes_a_png_and_reports_the_error(tmp_path):
    png = tmp_path / "fig8.png"
    out = run("fig8_spectral.py", "--small", "--out", str(png))
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "N =   289" in out


def test_ensemble_prints_one_row_per_point():
    out = run("ensemble.py", "--small")
    rows = [line.split() for line in out.splitlines()[2:]]
    assert len(rows) == 3
    # Shear stress rises with the rate (the viscous part alone is (1/2)<uuuu>:E > 0 and grows with Pe).
    sxy = [float(r[1]) for r in rows]
    assert sxy[0] < sxy[1] < sxy[2]


def test_accuracy_race_meets_its_target_with_each_method():
    out = run("accuracy_race.py", "--small")
    rows = {r[0]: r for r in (line.split() for line in out.splitlines()[2:])}
    assert sorted(rows) == ["bd", "spectral", "sph"]
    for method, r in rows.items():
        predicted, measured = float(r[1]), float(r[2])
        assert 0 < predicted < 1e-2 and measured <= 1e-2, method
