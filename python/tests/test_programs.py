"""The installed programs run from Python and their results read back:
mmale on two verification cases against closed-form values, and libmixture's
element-test driver against the Python stress updates."""
import math

import numpy as np
import pytest

from mmale import mixture, vof
from mmale.case import check_case, run_case
from mmale.element_test import run_element_test
from mmale.errors import MmaleError, ProgramError
from mmale.results import read_vtp, read_vtu

from conftest import CASES, ELEMENT_TESTS


@pytest.fixture(scope="module")
def undrained(tmp_path_factory):
    return run_case(CASES / "undrained_compression.toml", tmp_path_factory.mktemp("undrained"))


def biot_gassmann():
    # data/cases/undrained_compression.toml, as in tests/solver/check_mmale_case.py
    n, k_s, k_f, e, nu = 0.4, 3.6e10, 2.2e9, 5.0e7, 0.3
    k_dr, g = e / (3 * (1 - 2 * nu)), e / (2 * (1 + nu))
    zeta = 1 - k_dr / k_s
    m = 1 / ((zeta - n) / k_s + n / k_f)
    k_u = k_dr + zeta * zeta * m
    return k_u, g, zeta * m / k_u


def test_undrained_compression_fields_are_skemptons(undrained):
    k_u, _, skempton_b = biot_gassmann()
    collection = undrained.collection()
    assert collection.times() == [0.0, 5.0, 10.0] and collection.times(part=1) == []
    for time, path in zip(collection.times()[1:], collection.paths()[1:]):
        grid = read_vtu(path)
        assert grid.points.shape == (4, 3) and list(grid.types) == [9]
        p, u = grid.cell_data["pressure"][0], grid.cell_data["sand.pore_pressure"][0]
        assert u / p == pytest.approx(skempton_b, rel=1e-6)
        # the sides move in by 5e-6 m/s each: log volumetric strain
        assert p == pytest.approx(-k_u * 2 * math.log(1 - 5e-6 * time), rel=1e-6)
        np.testing.assert_allclose(grid.point_data["displacement"][3], [-5e-6 * time, -5e-6 * time, 0.0],
                                   rtol=1e-9)


def test_undrained_compression_history_is_the_reaction(undrained):
    k_u, g, _ = biot_gassmann()
    history = undrained.history()
    np.testing.assert_allclose(history["time"], np.arange(11.0), rtol=0, atol=1e-12)
    time = history["time"][1:]
    strain = np.log(1 - 5e-6 * time)  # eps_xx = eps_yy, eps_zz = 0
    sigma_xx = k_u * 2 * strain + 2 * g * (strain - 2 * strain / 3)
    height = 1 - 5e-6 * time
    np.testing.assert_allclose(history["right_force_x"][1:], sigma_xx * height, rtol=1e-6)
    np.testing.assert_allclose(history["mass_sand"], history["mass_sand"][0], rtol=1e-13)
    assert history["mass_sand"][0] == pytest.approx(0.6 * 2650 + 0.4 * 1000, rel=1e-15)


def test_multi_material_run_vtu_and_vtp(tmp_path):
    run = run_case(CASES / "gmsh_oedometer.toml", tmp_path / "out")
    collection = run.collection()
    assert collection.times(0) == collection.times(1) == [0.0, 0.5, 1.0]
    start, end = read_vtu(collection.paths(0)[0]), read_vtu(collection.paths(0)[-1])
    # the disk of radius 0.3 lies inside the mesh: its exact area
    assert start.cell_data["volume_fraction_inclusion"] @ start.cell_data["volume"] == \
        pytest.approx(math.pi * 0.09, rel=1e-13)
    # oedometric stress in every element, p = 100 kPa
    np.testing.assert_allclose(end.cell_data["stress"][:, 1], -1e5, rtol=1e-6)
    np.testing.assert_allclose(end.cell_data["stress"][:, 0], 0.3 / 0.7 * -1e5, rtol=1e-6)
    # the interfaces at t = 0 are libvof's nested dissection of the initial
    # fractions (Youngs, automatic order; materials in alphabetical order)
    names = sorted(n[len("volume_fraction_"):] for n in start.cell_data if n.startswith("volume_fraction_"))
    assert names == ["inclusion", "left", "right"]
    fractions = np.column_stack([start.cell_data[f"volume_fraction_{n}"] for n in names])
    mesh = vof.Mesh(start.points[:, :2], np.concatenate([[0], start.offsets]), start.connectivity)
    cuts = vof.materials(mesh, fractions)
    interfaces = read_vtp(collection.paths(1)[0])
    segments, materials = interfaces.segments()[:, :, :2], interfaces.cell_data["material"]
    assert len(segments) == int(cuts.n_cuts.sum()) > 0
    for segment, material in zip(segments, materials):
        misfit = min(np.abs(segment @ cuts.normals[e, s] - cuts.line_constants[e, s]).max()
                     for e in range(mesh.n_elements) for s in range(cuts.n_cuts[e])
                     if cuts.cut_materials[e, s] == material)
        assert misfit < 1e-12


def test_invalid_case_raises_with_mmales_message(tmp_path):
    case = tmp_path / "broken.toml"
    case.write_text('[mesh]\ntype = "rectangle"\nnx = 1\n')
    with pytest.raises(MmaleError) as raised:
        run_case(case, tmp_path / "out")
    assert raised.value.returncode == 1
    assert "missing required key" in raised.value.stderr and "missing required key" in str(raised.value)
    with pytest.raises(MmaleError, match="missing required key"):
        check_case(case)
    assert "undrained" in check_case(CASES / "undrained_compression.toml")


def test_element_test_driver_is_the_material_step(tmp_path):
    test = tmp_path / "elastic_path.txt"
    test.write_text("model = linear_elastic\nparameter.young_modulus = 5e7\nparameter.poisson_ratio = 0.3\n"
                    "parameter.density = 2000\nstress = -1e5 -2e5 -1.5e5 3e4\n"
                    "stage = increments=4 duration=2 xx=strain:-0.001 yy=strain:0.002 zz=strain:0 "
                    "xy=strain:0.001\n")
    table = run_element_test(test, tmp_path / "out")
    material = mixture.Material("linear_elastic", young_modulus=5e7, poisson_ratio=0.3, density=2000.0)
    stress = np.array([-1e5, -2e5, -1.5e5, 3e4])
    d = np.array([-0.001, 0.002, 0.0, 0.001 / 2]) / 2.0  # gamma_xy = 2 eps_xy, over 2 s
    for row in range(1, 5):
        stress = material.integrate(stress, d, 0.5).stress
        np.testing.assert_allclose([table[f"sigma_{c}"][row] for c in ("xx", "yy", "zz", "xy")], stress,
                                   rtol=1e-10)
    assert table["gamma_xy"][-1] == pytest.approx(0.001, rel=1e-12)


def test_drained_triaxial_reaches_the_critical_state(tmp_path):
    table = run_element_test(ELEMENT_TESTS / "drained_triaxial_loose.txt", tmp_path)
    np.testing.assert_allclose(table["sigma_xx"], -1e5, rtol=1e-6)  # constant cell pressure
    np.testing.assert_allclose(table["sigma_zz"], -1e5, rtol=1e-6)
    sin_phi = math.sin(math.radians(33.1))
    assert table["q_over_p"][-1] == pytest.approx(6 * sin_phi / (3 - sin_phi), rel=5e-3)
    assert table["eps_yy"][-1] == pytest.approx(-0.4, rel=1e-12)


def test_element_test_failure_carries_the_drivers_message(tmp_path):
    test = tmp_path / "bad.txt"
    test.write_text("model = linear_elastic\nparameter.young_modulus = -5\nparameter.poisson_ratio = 0.3\n"
                    "parameter.density = 1\nstage = increments=1 xx=strain:0 yy=strain:1e-3 zz=strain:0 "
                    "xy=strain:0\n")
    with pytest.raises(ProgramError) as raised:
        run_element_test(test, tmp_path / "out")
    assert raised.value.returncode != 0
    assert "parameter 'young_modulus' is -5" in raised.value.stderr  # libmixture's message, relayed
    assert raised.value.stderr.strip() in str(raised.value)
