"""Triaxial compression of Karlsruhe fine sand (hypoplastic model of
libmixture, default constants, data/element_tests/README.md): the deviator
stress q against the axial strain, in the conventions of soil mechanics
(axial direction yy, compression positive, strain in %, stress in kPa).

- Drained (constant cell pressure 100 kPa), dense and loose sand: the
  test files of data/element_tests run by libmixture's element-test driver
  (the installed program mixture-element-test; the driver is not part of
  the C API, so it is run, not reimplemented).
- Undrained, loose sand: grains and water taken as incompressible, the
  skeleton deforms at constant volume (eps_xx = eps_zz = -eps_yy / 2), a
  purely strain-controlled path integrated here increment by increment
  through the C API (Material.integrate). q = sigma'_a - sigma'_r does not
  depend on the pore pressure.

usage: python3 triaxial.py [--output triaxial.png] [--work-dir DIR]
"""
import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from mmale import mixture  # noqa: E402
from mmale.element_test import run_element_test  # noqa: E402

TESTS = Path(__file__).resolve().parents[2] / "data" / "element_tests"


def deviator_kpa(sigma_xx, sigma_yy):
    """q = sigma_a - sigma_r in compression positive [kPa] from the
    tension-positive sigma_yy (axial) and sigma_xx (radial) [Pa]."""
    return (np.asarray(sigma_xx) - np.asarray(sigma_yy)) / 1e3


def undrained_loose(axial_strain=0.2, increments=400):
    """Isochoric (undrained) compression of the loose sand of
    drained_triaxial_loose.txt from p' = 100 kPa: axial strain [-] (compression
    positive) and q [kPa] at every increment."""
    sand = mixture.Material("hypoplastic", density=1500.0, initial_void_ratio=0.98)
    stress, state = np.array([-1e5, -1e5, -1e5, 0.0]), sand.initial_state()
    rate = axial_strain / increments  # per increment of 1 s
    d = rate * np.array([0.5, -1.0, 0.5, 0.0])
    strains, q = [0.0], [0.0]
    for step in range(1, increments + 1):
        result = sand.integrate(stress, d, 1.0, state=state)
        stress, state = result.stress, result.state
        strains.append(step * rate)
        q.append(deviator_kpa(stress[0], stress[1]))
    return np.array(strains), np.array(q)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="triaxial.png", help="PNG file to write")
    parser.add_argument("--work-dir", help="directory for the driver's CSV files (default: a temporary one)")
    arguments = parser.parse_args()

    figure, axes = plt.subplots(figsize=(6.0, 4.2))
    with tempfile.TemporaryDirectory() as scratch:
        work = Path(arguments.work_dir or scratch)
        for name, label in (("drained_triaxial_dense", "drained, dense (e0 = 0.70)"),
                            ("drained_triaxial_loose", "drained, loose (e0 = 0.98)")):
            table = run_element_test(TESTS / f"{name}.txt", work)
            axes.plot(-100 * table["eps_yy"], deviator_kpa(table["sigma_xx"], table["sigma_yy"]), label=label)
    strain, q = undrained_loose()
    axes.plot(100 * strain, q, "--", label="undrained, loose (isochoric)")
    axes.set_xlabel("axial strain $\\varepsilon_a$ [%]")
    axes.set_ylabel("deviator stress $q = \\sigma_a - \\sigma_r$ [kPa]")
    axes.set_title("Triaxial compression, Karlsruhe fine sand, p0 = 100 kPa (libmixture, hypoplastic)",
                   fontsize=9)
    axes.set_xlim(left=0)
    axes.set_ylim(bottom=0)
    axes.grid(True, lw=0.3)
    axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(arguments.output, dpi=150)
    print(f"wrote {arguments.output}")


if __name__ == "__main__":
    main()
