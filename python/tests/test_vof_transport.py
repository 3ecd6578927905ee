"""Propagation and conservative remap: every conserved quantity conserved
to 1e-12 relative, boundary exchange zero for a fixed boundary, a step
without motion changing nothing, the CFL check."""
import numpy as np
import pytest

from mmale import vof
from mmale.errors import CflViolationError, VofError

CONSERVED = 1e-12


def relative(a, b):
    return abs(a - b) / abs(b)


@pytest.fixture(scope="module")
def step():
    before = vof.Mesh.rectangle(12, 12)
    x, y = before.nodes.T
    bump = 0.02 * np.sin(np.pi * x) * np.sin(np.pi * y)  # zero on the boundary
    after = before.moved(before.nodes + np.column_stack([bump, 0.5 * bump]))
    fractions = vof.disk_fractions(before, [0.45, 0.5], 0.27)
    return before, after, np.column_stack([fractions, 1 - fractions])


def test_transport_volumes(step):
    before, after, _ = step
    volumes = vof.Transport(before, after, cfl_limit=0.5).volumes()
    np.testing.assert_allclose(volumes.new_volumes, after.element_volumes(), rtol=1e-13)
    assert abs(volumes.edge_volumes.sum()) < 1e-15  # every interior edge counted twice, opposite signs
    assert 0.05 < volumes.courant.max() < 0.5 and volumes.courant.min() >= 0


def test_material_volumes_are_conserved(step):
    before, after, fractions = step
    transport = vof.Transport(before, after)
    new_fractions, repaired = transport.materials(fractions)
    old_volumes, new_volumes = before.element_volumes(), after.element_volumes()
    for k in range(2):
        assert relative(new_fractions[:, k] @ new_volumes, fractions[:, k] @ old_volumes) < CONSERVED
    assert np.all((0 <= new_fractions) & (new_fractions <= 1))
    np.testing.assert_allclose(new_fractions.sum(axis=1), 1.0, atol=1e-14)
    np.testing.assert_allclose(transport.boundary_volumes(), 0.0, atol=1e-17)
    np.testing.assert_allclose(transport.unplaced_volumes(), 0.0, atol=1e-15)
    assert repaired >= 0
    assert np.abs(new_fractions - fractions).max() > 0.05  # the interface did move


@pytest.mark.parametrize("order", [1, 2])
def test_field_remaps_are_conservative(step, order):
    before, after, fractions = step
    old_volumes, new_volumes = before.element_volumes(), after.element_volumes()
    transport = vof.Transport(before, after)
    rng = np.random.default_rng(7)
    values = rng.uniform(1.0, 3.0, size=(before.n_elements, 3))
    new_values = transport.remap_field(values, order=order)
    assert new_values.shape == values.shape
    for c in range(3):
        assert relative(new_values[:, c] @ new_volumes, values[:, c] @ old_volumes) < CONSERVED
    # per unit mass: values * density * V conserved, with the remapped density
    density = rng.uniform(1000.0, 2000.0, size=before.n_elements)
    specific = rng.uniform(-1.0, 1.0, size=before.n_elements)
    new_density = transport.remap_field(density, order=order)
    new_specific = transport.remap_field(specific, density=density, order=order)
    assert relative((new_specific * new_density) @ new_volumes, (specific * density) @ old_volumes) < CONSERVED
    # a uniform field stays uniform
    np.testing.assert_allclose(transport.remap_field(np.full(before.n_elements, 4.5), order=order), 4.5,
                               rtol=1e-14)
    # a material's field with that material's volumes
    new_fractions, _ = transport.materials(fractions)
    stress = rng.uniform(-2e5, -1e5, size=(before.n_elements, 4))
    new_stress = transport.remap_material_field(0, stress, order=order)
    for c in range(4):
        assert relative((new_stress[:, c] * new_fractions[:, 0]) @ new_volumes,
                        (stress[:, c] * fractions[:, 0]) @ old_volumes) < CONSERVED
    assert np.all(new_stress[new_fractions[:, 0] == 0] == 0)


def test_nodal_momentum_is_conserved(step):
    before, after, fractions = step
    densities = np.tile([2000.0, 1000.0], (before.n_elements, 1))
    velocity = np.random.default_rng(3).normal(size=(before.n_nodes, 2))
    still = vof.Transport(before, before)  # x+ = x-: the node masses of x-
    still.materials(fractions)
    same_velocity, old_masses = still.remap_nodal_velocity(densities, velocity)
    np.testing.assert_allclose(same_velocity, velocity, rtol=1e-13, atol=1e-15)
    transport = vof.Transport(before, after)
    transport.materials(fractions)
    new_velocity, new_masses = transport.remap_nodal_velocity(densities, velocity)
    assert relative(new_masses.sum(), old_masses.sum()) < CONSERVED
    for c in range(2):
        assert relative(new_masses @ new_velocity[:, c], old_masses @ velocity[:, c]) < CONSERVED
    uniform, _ = transport.remap_nodal_velocity(densities, np.tile([0.3, -0.7], (before.n_nodes, 1)))
    np.testing.assert_allclose(uniform, np.tile([0.3, -0.7], (before.n_nodes, 1)), rtol=1e-13)


def test_a_step_without_motion_changes_nothing(step):
    before, _, fractions = step
    transport = vof.Transport(before, before)
    np.testing.assert_array_equal(transport.volumes().edge_volumes, 0.0)
    new_fractions, _ = transport.materials(fractions, method="lvira")
    np.testing.assert_allclose(new_fractions, fractions, rtol=0, atol=1e-15)  # f V / V: round-off


def test_update_drops_the_material_transport(step):
    before, after, fractions = step
    transport = vof.Transport(before, after)
    forward, _ = transport.materials(fractions)
    transport.update(after, before)
    with pytest.raises(RuntimeError, match="call Transport.materials"):
        transport.boundary_volumes()
    back, _ = transport.materials(forward)
    old_volumes = before.element_volumes()
    assert relative(back[:, 0] @ old_volumes, fractions[:, 0] @ old_volumes) < CONSERVED


def test_cfl_violation_names_the_element(step):
    before, after, _ = step
    with pytest.raises(CflViolationError) as raised:
        vof.Transport(before, after, cfl_limit=0.01)
    error = raised.value
    assert isinstance(error, VofError) and error.status == 9
    assert "element" in error.message and error.message in str(error)


def test_meshes_of_another_topology_are_refused(step):
    before, _, _ = step
    with pytest.raises(VofError) as raised:
        vof.Transport(before, vof.Mesh.rectangle(12, 12))
    assert raised.value.status == 2 and raised.value.message
