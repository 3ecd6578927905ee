"""Materials of libmixture against closed-form results computed here:
Hooke's law, the Jaumann rotation, the von Mises yield surface,
Gassmann's modulus, pressure equilibrium of the element step."""
import math

import numpy as np
import pytest

from mmale import mixture
from mmale.errors import MixtureError

E, NU = 5.0e7, 0.3
K, G = E / (3 * (1 - 2 * NU)), E / (2 * (1 + NU))
LAME = K - 2 * G / 3
ONE = np.array([1.0, 1.0, 1.0, 0.0])


def elastic(**more):
    return mixture.Material("linear_elastic", young_modulus=E, poisson_ratio=NU, density=2000.0, **more)


def test_models_are_listed():
    assert {"linear_elastic", "von_mises", "drucker_prager", "newtonian_fluid", "hypoplastic", "void"} <= \
        set(mixture.models())


def test_linear_elastic_increment_is_hookes_law():
    material = elastic()
    stress_n = np.array([-1.0e5, -2.0e5, -1.5e5, 3.0e4])
    d = np.array([2.0e-4, -6.0e-4, 1.0e-4, 1.5e-4])  # tensor components, 1/s
    dt = 0.5
    step = material.integrate(stress_n, d, dt, tangent=True)
    eps = d * dt
    hooke = stress_n + LAME * eps[:3].sum() * ONE + 2 * G * eps  # sigma_xy + 2 G eps_xy
    np.testing.assert_allclose(step.stress, hooke, rtol=1e-13)
    voigt = np.zeros((4, 4))
    voigt[:3, :3] = LAME
    voigt[range(3), range(3)] += 2 * G
    voigt[3, 3] = G  # multiplies the engineering shear strain
    np.testing.assert_allclose(step.tangent, voigt, rtol=1e-13)
    assert step.state.shape == (0,) and material.state_size == 0
    # inputs untouched
    np.testing.assert_array_equal(stress_n, [-1.0e5, -2.0e5, -1.5e5, 3.0e4])


def test_jaumann_rotation_of_the_stress():
    stress = np.array([-3.0e5, -1.0e5, -2.0e5, 5.0e4])
    w, dt = 0.3, 0.2
    step = elastic().integrate(stress, np.zeros(4), dt, w=w)
    angle = -w * dt  # Q = exp(W dt), W = [[0, w], [-w, 0]]
    q = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
    planar = q @ np.array([[stress[0], stress[3]], [stress[3], stress[1]]]) @ q.T
    np.testing.assert_allclose(step.stress, [planar[0, 0], planar[1, 1], stress[2], planar[0, 1]], rtol=1e-13)


def test_equivalent_elastic_parameters():
    by_moduli = mixture.Material("linear_elastic", bulk_modulus=K, shear_modulus=G, density=2000.0)
    d = np.array([1e-3, -2e-3, 0.0, 5e-4])
    np.testing.assert_allclose(by_moduli.integrate(np.zeros(4), d, 1.0).stress,
                               elastic().integrate(np.zeros(4), d, 1.0).stress, rtol=1e-12)
    assert elastic().bulk_modulus(np.zeros(4)) == pytest.approx(K, rel=1e-15)
    assert elastic().density() == 2000.0


def test_von_mises_returns_onto_the_yield_surface():
    yield_stress = 2.0e5
    material = mixture.Material("von_mises", young_modulus=E, poisson_ratio=NU, yield_stress=yield_stress,
                                density=1800.0)
    parameters = material.parameters()
    assert parameters["hardening_modulus"].value == 0.0 and parameters["hardening_modulus"].default == 0.0
    assert math.isnan(parameters["yield_stress"].default) and parameters["yield_stress"].unit == "Pa"
    d = np.array([-4e-3, 6e-3, -1e-3, 2e-3])
    step = material.integrate(np.zeros(4), d, 1.0)
    s = step.stress - step.stress[:3].mean() * ONE
    q = math.sqrt(1.5 * (s[:3] @ s[:3] + 2 * s[3] ** 2))
    assert q == pytest.approx(yield_stress, rel=1e-12)
    # the volume change stays elastic: p = -K tr(eps)
    assert -step.stress[:3].mean() == pytest.approx(-K * d[:3].sum(), rel=1e-12)
    offset = material.state_variables()["equivalent_plastic_strain"].offset
    assert step.state[offset] > 0


def test_project_state_scales_back_onto_the_yield_surface():
    material = mixture.Material("von_mises", young_modulus=E, poisson_ratio=NU, yield_stress=1.0e5, density=1.0)
    outside = np.array([-3.0e5, 1.0e5, -1.0e5, 0.0])  # q = sqrt(3) * 2e5 / ... beyond 1e5
    stress, state, correction = material.project_state(outside)
    s = stress - stress[:3].mean() * ONE
    assert math.sqrt(1.5 * (s[:3] @ s[:3] + 2 * s[3] ** 2)) == pytest.approx(1.0e5, rel=1e-12)
    assert stress[:3].mean() == pytest.approx(outside[:3].mean(), rel=1e-14) and 0 < correction <= 2
    inside = np.array([-1.0e4, -2.0e4, -1.5e4, 0.0])
    same, _, none = material.project_state(inside)
    assert none == 0.0 and np.array_equal(same, inside)
    np.testing.assert_array_equal(outside, [-3.0e5, 1.0e5, -1.0e5, 0.0])  # not modified in place


def test_saturated_granular_modulus_and_density_are_gassmanns():
    n, k_s, k_f, rho_s, rho_f = 0.4, 3.6e10, 2.2e9, 2650.0, 1000.0
    sand = mixture.Material("saturated_granular:linear_elastic", {
        "porosity": n, "grain_bulk_modulus": k_s, "fluid_bulk_modulus": k_f, "grain_density": rho_s,
        "fluid_density": rho_f, "skeleton.young_modulus": E, "skeleton.poisson_ratio": NU})
    variables = sand.state_variables()
    assert variables["effective_stress"].components == 4 and variables["porosity"].components == 1
    state = sand.initial_state()
    assert state[variables["porosity"].offset] == n
    zeta = 1 - K / k_s
    m = 1 / ((zeta - n) / k_s + n / k_f)
    assert sand.bulk_modulus(np.zeros(4), state) == pytest.approx(K + zeta ** 2 * m, rel=1e-12)
    assert sand.density(state) == pytest.approx((1 - n) * rho_s + n * rho_f, rel=1e-15)


def test_state_of_the_hypoplastic_model():
    sand = mixture.Material("hypoplastic", density=1600.0, initial_void_ratio=0.7)
    variables = sand.state_variables()
    state = sand.initial_state()
    assert state[variables["void_ratio"].offset] == 0.7 and sand.state_size == 5
    stress = np.array([-1e5, -1e5, -1e5, 0.0])
    d = np.array([0.0, -1e-3, 0.0, 0.0])
    step = sand.integrate(stress, d, 1.0, state=state)
    np.testing.assert_array_equal(step.stress, sand.integrate(stress, d, 1.0).stress)  # None: initial state
    # the void ratio follows the volume change: 1 + e = (1 + e0) exp(tr(d) dt)
    assert step.state[0] == pytest.approx(1.7 * math.exp(-1e-3) - 1, rel=1e-12)
    with pytest.raises(ValueError, match=r"'state' has shape \(4,\), expected \(5,\)"):
        sand.integrate(stress, d, 1.0, state=state[:4])


def test_single_material_element_step_is_the_material_step():
    material = elastic()
    stress = np.array([[-1e5, -1e5, -1e5, 0.0]])
    d = np.array([1e-3, -3e-3, 0.0, 1e-3])
    element = mixture.element_step([material], [1.0], stress, d, 1.0, w=0.1, tangent=True, spin_tangent=True)
    alone = material.integrate(stress[0], d, 1.0, w=0.1, tangent=True)
    np.testing.assert_array_equal(element.stresses[0], alone.stress)
    np.testing.assert_array_equal(element.tangent, alone.tangent)
    np.testing.assert_allclose(element.stress, alone.stress, rtol=1e-15, atol=1e-9)
    assert element.density == 2000.0 and element.bulk_modulus == pytest.approx(K, rel=1e-15)


def test_two_materials_share_the_volume_change_in_pressure_equilibrium():
    stiff = mixture.Material("linear_elastic", bulk_modulus=2e9, shear_modulus=1e9, density=2500.0)
    soft = mixture.Material("linear_elastic", bulk_modulus=2e8, shear_modulus=1e8, density=1800.0)
    fractions = np.array([0.3, 0.7])
    d = np.array([-1e-4, -1e-4, -1e-4, 0.0])  # isotropic compression
    step = mixture.element_step([stiff, soft], fractions, np.zeros((2, 4)), d, 1.0)
    pressures = -step.stresses[:, :3].mean(axis=1)
    assert pressures[0] == pytest.approx(pressures[1], rel=1e-10)  # eq. (32)
    assert step.pressure == pytest.approx(step.fractions @ pressures, rel=1e-12)
    assert step.fractions.sum() == pytest.approx(1.0, abs=1e-15)
    assert step.fractions[1] < 0.7  # the soft material takes more of the compression
    np.testing.assert_allclose(step.stress, step.fractions @ step.stresses, rtol=1e-12)
    # Reuss average (39) of the end-of-step moduli
    assert step.bulk_modulus == pytest.approx(1 / (step.fractions @ [1 / 2e9, 1 / 2e8]), rel=1e-12)


def test_errors_carry_the_library_message():
    with pytest.raises(MixtureError) as raised:
        mixture.Material("linear_elastic", young_modulus=E, poisson_ratio=0.7, density=1.0)
    error = raised.value
    assert error.status == 4 and error.function == "mixture_material_create"
    assert "poisson_ratio" in error.message and error.message in str(error)
    assert error.status_text == "a material parameter is missing, unknown or out of range"
    with pytest.raises(MixtureError, match="no_such_model"):
        mixture.Material("no_such_model")
    with pytest.raises(MixtureError) as raised:
        elastic().integrate(np.zeros(4), np.zeros(4), dt=0.0)
    assert raised.value.status == 2 and "dt" in raised.value.message
    with pytest.raises(MixtureError) as raised:
        mixture.element_step([elastic(), elastic()], [0.5, 0.6], np.zeros((2, 4)), np.zeros(4), 1.0)
    assert raised.value.status == 2 and raised.value.message
    with pytest.raises(ValueError, match="given twice: density"):
        mixture.Material("void", {"density": 1.0}, density=1.0)
