#!/usr/bin/env python3
"""The level table and the front slopes of docs/benchmarks.md ("Time to accuracy") from the
fronts that time_to_accuracy writes (pareto_<case>.csv), so that the tables are the grid's own
numbers, not a transcription.

  bench/time_to_accuracy/level_table.py DIR [LEVEL ...]   (default levels 1e-2 3e-3 1e-3 3e-4)

Per case and level: SPH's cheapest run of any form that reaches the level (as time_to_accuracy's
own table) and BD's, their ratio, and BD's front read at the level by a power law between its two
runs around it (its N is continuous, its cost ∝ N and its error ≈ C/√N there) against SPH's
cheapest run ("≤" where BD's cheapest run is already below the level). SPH's front joins
different configurations, so it is not interpolated.
"""
import csv
import math
import os
import sys

CASES = ["elongation", "shear", "planar", "mixed", "biaxial", "tumbling"]
FORMS = {"sph": "", "sph-rx": "pair", "sph-rx3": "triple", "sph-rxlog": "triple"}


def runs_of(path):
    with open(path) as f:
        for r in csv.DictReader(f):
            r["wall_s"], r["cpu_s"], r["uu_error_rms"] = float(r["wall_s"]), float(r["cpu_s"]), float(r["uu_error_rms"])
            r["N"] = int(r["N"])
            yield r


def describe(r):
    """A run as the docs name it: form (by its coarse N), kernel, widths, neighbours, integrator."""
    n = r["N"]
    form = {"sph": "", "sph-rx": f"pair ({n}, {2 * n}), ",
            "sph-rx3": f"triple ({n}, {2 * n}, {4 * n}) in 1/N, 1/N², ",
            "sph-rxlog": f"triple ({n}, {2 * n}, {4 * n}) in (a + b ln N)/N, "}[r["method"]]
    parts = []
    if r["kernel"] == "wendland-c4":
        parts.append("C4")
    width = r["width"]
    if width.startswith("fixed"):
        parts.append("fixed")
        if "+cap" in width:
            parts.append("cap " + width.split("+cap")[1])
    elif r["pilot"] == "bingham":
        parts.append("Bingham pilot")
    else:
        parts.append(f"adaptive, {r['pilot']} pilot")
    if r["method"] == "sph":
        parts.insert(0, f"N = {n}")
    parts.append(f"nb {float(r['neighbours']):.0f}")
    integrator = {"euler": "Euler", "heun": "Heun", "rkc": "RKC", "rk4": "RK4", "adaptive": "adaptive"}[r["integrator"]]
    parts.append(integrator + (f", dt {float(r['dt']):g}" if r["integrator"] == "rkc" else ""))
    if r["steps"] == "ratio" and r["method"] != "sph":
        parts.append("steps in ratio")
    return form + ", ".join(parts) + f" ({sci(r['uu_error_rms'])})"


def cheapest(runs, level):
    hits = [r for r in runs if r["uu_error_rms"] <= level]
    return min(hits, key=lambda r: r["wall_s"]) if hits else None


def front_time(front, level):
    """(time, at_most) on a front sorted by time with falling error, by a power law between the two
    points around the level; (nan, False) if never reached."""
    if not front or front[-1]["uu_error_rms"] > level:
        return math.nan, False
    if front[0]["uu_error_rms"] <= level:
        return front[0]["wall_s"], True
    k = next(i for i, r in enumerate(front) if r["uu_error_rms"] <= level)
    a, b = front[k - 1], front[k]
    f = math.log(level / a["uu_error_rms"]) / math.log(b["uu_error_rms"] / a["uu_error_rms"])
    return a["wall_s"] * (b["wall_s"] / a["wall_s"]) ** f, False


def slope(front):
    if len(front) < 2:
        return math.nan
    xs = [math.log(r["wall_s"]) for r in front]
    ys = [math.log(r["uu_error_rms"]) for r in front]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def rods(n):
    """10⁵, 3·10⁵, or the number itself."""
    sup = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
    k = int(math.floor(math.log10(n)))
    m = n / 10 ** k
    if m in (1, 2, 3, 5):
        return ("" if m == 1 else f"{m:.0f}·") + "10" + str(k).translate(sup)
    return str(n)


def sci(e):
    """9.3e-3, as the docs write errors."""
    m, x = f"{e:.1e}".split("e")
    return f"{m}e{int(x)}"


def g3(x):
    return f"{x:.3g}"


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    directory = sys.argv[1]
    levels = [float(v) for v in sys.argv[2:]] or [1e-2, 3e-3, 1e-3, 3e-4]
    print("| case | error ≤ | SPH | SPH run | BD | BD run | BD ÷ SPH | BD's front at the level, ÷ SPH |")
    print("|---|---|---:|---|---:|---|---:|---|")
    slopes = []
    for case in CASES:
        path = os.path.join(directory, f"pareto_{case}.csv")
        if not os.path.exists(path):
            continue
        fronts = {}
        for r in runs_of(path):
            fronts.setdefault(r["method"], []).append(r)
        sph = [r for m in FORMS for r in fronts.get(m, [])]
        bd = fronts.get("bd", [])
        for i, level in enumerate(levels):
            s, b = cheapest(sph, level), cheapest(bd, level)
            cells = [case if i == 0 else "", f"{level:.0e}".replace("e-0", "e-")]
            cells += [f"{g3(s['wall_s'])} ({g3(s['cpu_s'])})", describe(s)] if s else ["not reached", ""]
            cells += [f"{g3(b['wall_s'])} ({g3(b['cpu_s'])})", f"N = {rods(b['N'])} ({sci(b['uu_error_rms'])})"] if b \
                else ["not reached", ""]
            cells.append(g3(b["wall_s"] / s["wall_s"]) if s and b else "")
            tb, mb = front_time(bd, level)
            if math.isnan(tb):
                cells.append("")
            else:
                bound = "≤ " if mb else ""
                cells.append(bound + g3(tb) + (f", {bound}{g3(tb / s['wall_s'])}" if s else ""))
            print("| " + " | ".join(cells) + " |")
        slopes.append((case, [slope(fronts.get(m, [])) for m in ("sph", "sph-rx", "sph-rx3", "sph-rxlog", "sph-all", "bd")]))
    print()
    print("| case | SPH single runs | pairs | triples in 1/N, 1/N² | triples in (a + b ln N)/N | SPH, all forms | BD |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for case, s in slopes:
        print(f"| {case} | " + " | ".join("" if math.isnan(v) else f"{v:.2f}".replace("-", "−") for v in s) + " |")


if __name__ == "__main__":
    main()
