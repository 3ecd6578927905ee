"""Runs the large-settlement strip footing (make_ale_footing.py) with the
Lagrangian and the ALE mesh motion at the given mesh levels, writes the
load-settlement curves q/s_u against delta/B (footing_curves.csv), plots
them (footing_curves.png, if gnuplot is installed), prints the table and,
with --check, asserts for the finest level given:
  - the ALE run reaches delta = B with no inverted element (Q_min > 0);
  - ALE and Lagrangian agree within 1 % in q/s_u while the Lagrangian mesh
    still runs with usable elements (its Q_min >= 0.3);
  - q/s_u at delta/B = 0.1 (small settlement: the mechanism has formed,
    the elastic settlement q B / E_u is about 0.05 B) within 3 % of 2 + pi.
usage: large_settlement_footing.py MMALE OUTPUT_DIR LEVEL [LEVEL ...] [--check]"""
import csv
import math
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
S_U, HALF_B = 1.0e3, 0.5
PRANDTL = 2.0 + math.pi


def run(mmale, directory, level, motion):
    case = os.path.join(directory, f"{motion}_{level}.toml")
    with open(case, "w") as f:
        subprocess.run([sys.executable, os.path.join(HERE, "make_ale_footing.py"), str(level), motion], stdout=f,
                       check=True)
    out = os.path.join(directory, f"{motion}_{level}")
    finished = subprocess.run([mmale, case, "--quiet", "--output", out]).returncode == 0
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    curve = [(-float(r["footing_settlement"]) / (2 * HALF_B), -float(r["footing_force_y"]) / (S_U * HALF_B),
              float(r["quality_min"])) for r in rows]
    return finished, curve


def at(curve, d):
    for (d0, q0, _), (d1, q1, _) in zip(curve, curve[1:]):
        if d0 <= d <= d1:
            return q0 + (q1 - q0) * (d - d0) / (d1 - d0)
    if curve and abs(d - curve[-1][0]) <= 1e-9:  # the end point, up to the round-off of the settlement
        return curve[-1][1]
    return float("nan")


def agreement(ale, lagrangian, quality=0.3):
    """Largest relative difference ALE - Lagrangian while the Lagrangian
    mesh's Q_min >= quality, and the settlement up to which it holds."""
    worst, last = 0.0, 0.0
    for d, q, qmin in lagrangian[1:]:
        if qmin < quality:
            break
        last = d
        difference = (at(ale, d) - q) / q
        worst = difference if abs(difference) > abs(worst) else worst
    return worst, last


def plot(directory, levels):
    if shutil.which("gnuplot") is None:
        return
    lines = []
    for level in levels:
        for motion, style in (("ale", "lines lw 2"), ("lagrangian", "lines dt 2")):
            lines.append(f"'{motion}_{level}.dat' using 1:2 with {style} title '{motion}, level {level}'")
    script = "\n".join([
        "set terminal pngcairo size 900,600 noenhanced",
        "set output 'footing_curves.png'", "set xlabel 'delta / B'", "set ylabel 'q / s_u'", "set key bottom right",
        "set grid", f"set arrow from 0,{PRANDTL} to 1,{PRANDTL} nohead dt 3",
        f"set label '2 + pi' at 0.85,{PRANDTL - 0.25}", "plot [0:1] [0:] " + ", ".join(lines)])
    subprocess.run(["gnuplot"], input=script, text=True, cwd=directory, check=True)


def main():
    args = [a for a in sys.argv[1:] if a != "--check"]
    mmale, directory, levels = args[0], args[1], [int(a) for a in args[2:]]
    os.makedirs(directory, exist_ok=True)
    results = {}
    with open(os.path.join(directory, "footing_curves.csv"), "w") as f:
        f.write("level,motion,delta_over_B,q_over_s_u,quality_min\n")
        for level in levels:
            for motion in ("lagrangian", "ale"):
                finished, curve = run(mmale, directory, level, motion)
                results[level, motion] = finished, curve
                with open(os.path.join(directory, f"{motion}_{level}.dat"), "w") as data:
                    for d, q, qmin in curve:
                        f.write(f"{level},{motion},{d:.6g},{q:.6g},{qmin:.4g}\n")
                        data.write(f"{d:.6g} {q:.6g}\n")
    plot(directory, levels)
    print("level  method      reaches  Q_min   q/s_u at delta/B = 0.05    0.1    0.25    0.5    1.0")
    for (level, motion), (finished, curve) in results.items():
        values = " ".join(f"{at(curve, d):6.3f}" for d in (0.05, 0.1, 0.25, 0.5, 1.0))
        print(f"{level:5d}  {motion:10s}  {curve[-1][0]:7.3f}  {min(c[2] for c in curve):5.3f}            {values}")
    for level in levels:
        worst, last = agreement(results[level, "ale"][1], results[level, "lagrangian"][1])
        small = at(results[level, "ale"][1], 0.1)
        print(f"level {level}: ALE - Lagrangian within {100 * worst:+.2f} % up to delta/B = {last:.3f} "
              f"(Lagrangian Q_min >= 0.3); q/s_u(0.1) = {small:.3f}, {100 * (small / PRANDTL - 1):+.2f} % of 2 + pi")
    if "--check" in sys.argv:
        level = max(levels)
        finished, curve = results[level, "ale"]
        assert finished and curve[-1][0] >= 1.0 - 1e-9, f"the ALE run stops at delta/B = {curve[-1][0]:.3f}"
        assert min(c[2] for c in curve) > 0.0, "the ALE mesh has a degenerate element"
        worst, last = agreement(curve, results[level, "lagrangian"][1])
        assert last > 0.05 and abs(worst) <= 0.01, f"ALE - Lagrangian {100 * worst:+.2f} % (to delta/B = {last:.3f})"
        small = at(curve, 0.1)
        assert abs(small / PRANDTL - 1) <= 0.03, f"q/s_u(0.1) = {small:.3f}, not within 3 % of 2 + pi"


if __name__ == "__main__":
    main()
