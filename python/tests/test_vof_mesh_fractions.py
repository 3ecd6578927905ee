"""Meshes from arrays and exact initial volume fractions (eq. 68)."""
import math

import numpy as np
import pytest

from mmale.errors import VofError
from mmale.vof import Mesh, disk_fractions, ellipse_fractions, level_set_fractions, polygon_fractions

from geometry import clip_halfplane, polygon_area, square


def mixed_mesh() -> Mesh:
    # A unit square, two triangles on its right, and on top of them a
    # pentagon with the hanging node 4 on its bottom edge.
    nodes = [[0, 0], [1, 0], [2, 0], [0, 1], [1, 1], [2, 1], [0, 2], [2, 2]]
    offsets = [0, 4, 7, 10, 15]
    connectivity = [0, 1, 4, 3, 1, 2, 5, 1, 5, 4, 3, 4, 5, 7, 6]
    return Mesh(nodes, offsets, connectivity)


def test_mixed_mesh_sizes_volumes_and_neighbours():
    mesh = mixed_mesh()
    assert (mesh.n_nodes, mesh.n_elements, mesh.n_owned_elements, mesh.n_connectivity) == (8, 4, 4, 15)
    assert mesh.n_boundary_edges == 7
    np.testing.assert_array_equal(mesh.element_volumes(), [1.0, 0.5, 0.5, 2.0])
    # edge I of element e runs from local node I to I + 1; -1: boundary
    np.testing.assert_array_equal(mesh.edge_neighbours(), [-1, 2, 3, -1, -1, -1, 2, 1, 3, 0, 0, 2, -1, -1, -1])


def test_invalid_arrays_are_refused_before_libvof():
    nodes = [[0, 0], [1, 0], [1, 1], [0, 1]]
    with pytest.raises(ValueError, match="'offsets' must start at 0.*len\\(connectivity\\) = 4"):
        Mesh(nodes, [0, 5], [0, 1, 2, 3])
    with pytest.raises(ValueError, match="'offsets' must start at 0"):
        Mesh(nodes, [0, 3, 2, 4], [0, 1, 2, 3])
    with pytest.raises(TypeError, match="'connectivity' must hold integers"):
        Mesh(nodes, [0, 4], [0.0, 1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"'nodes' has shape \(4, 3\), expected \(\*, 2\)"):
        Mesh([[0, 0, 0]] * 4, [0, 4], [0, 1, 2, 3])


def test_rectangle_mesh_layout():
    mesh = Mesh.rectangle(3, 2, x=(1.0, 4.0), y=(-1.0, 1.0))
    assert (mesh.n_nodes, mesh.n_elements, mesh.n_boundary_edges) == (12, 6, 10)
    np.testing.assert_array_equal(mesh.nodes[[0, 3, 4, 11]], [[1, -1], [4, -1], [1, 0], [4, 1]])
    np.testing.assert_array_equal(mesh.element_volumes(), np.ones(6))
    # element i + nx j: element 4 (i = 1, j = 1) has elements 1 below, 5 right, 3 left
    neighbours = mesh.edge_neighbours().reshape(6, 4)
    np.testing.assert_array_equal(neighbours[4], [1, 5, -1, 3])


def test_moved_mesh_keeps_topology():
    mesh = Mesh.rectangle(2, 2)
    nodes = mesh.nodes
    nodes[4] += [0.1, -0.05]  # the centre node
    moved = mesh.moved(nodes)
    np.testing.assert_array_equal(moved.nodes, nodes)
    assert moved.element_volumes().sum() == pytest.approx(1.0, rel=1e-15)
    np.testing.assert_array_equal(moved.edge_neighbours(), mesh.edge_neighbours())
    with pytest.raises(ValueError, match=r"'nodes' has shape \(8, 2\), expected \(9, 2\)"):
        mesh.moved(nodes[:8])


def fig6_region():
    # Fig. 6 of the paper: the dark material 5 x + 4 y <= 20 in the first
    # quadrant, a triangle, on a 5 x 5 mesh of unit squares.
    return [[0.0, 0.0], [4.0, 0.0], [0.0, 5.0]]


def test_polygon_fractions_are_exact():
    mesh = Mesh.rectangle(5, 5, x=(0, 5), y=(0, 5))
    fractions = polygon_fractions(mesh, fig6_region())
    expected = [polygon_area(clip_halfplane(square(e % 5, e // 5), [5, 4], 20)) for e in range(25)]
    np.testing.assert_allclose(fractions, expected, rtol=0, atol=1e-15)
    assert fractions[3] == pytest.approx(0.6, abs=1e-15)  # element 4 of the paper: (1 + 0.2) / 2
    assert fractions @ mesh.element_volumes() == pytest.approx(10.0, rel=1e-15)
    # either orientation of the region
    np.testing.assert_array_equal(polygon_fractions(mesh, fig6_region()[::-1]), fractions)


def test_disk_and_ellipse_fractions_are_exact():
    mesh = Mesh.rectangle(20, 20, x=(-1, 1), y=(-1, 1))
    volumes = mesh.element_volumes()
    disk = disk_fractions(mesh, [0.05, -0.1], 0.6)
    assert disk @ volumes == pytest.approx(math.pi * 0.36, rel=1e-14)
    centres = mesh.nodes[mesh.connectivity].reshape(-1, 4, 2).mean(axis=1)
    distance = np.hypot(*(centres - [0.05, -0.1]).T)
    # away from the cut elements exactly 1 and 0 (element half-diagonal 0.0707)
    assert np.all(disk[distance < 0.6 - 0.08] == 1.0) and np.all(disk[distance > 0.6 + 0.08] == 0.0)
    ellipse = ellipse_fractions(mesh, [0.0, 0.1], [0.8, 0.3], rotation=0.4)
    assert ellipse @ volumes == pytest.approx(math.pi * 0.8 * 0.3, rel=1e-14)
    assert np.all((0.0 <= ellipse) & (ellipse <= 1.0))


def test_level_set_fractions():
    mesh = Mesh.rectangle(10, 10)
    fractions, estimate = level_set_fractions(mesh, lambda x, y: (x - 0.5) ** 2 + (y - 0.5) ** 2 - 0.16,
                                              tolerance=1e-8)
    exact = disk_fractions(mesh, [0.5, 0.5], 0.4)
    assert 0 < estimate <= 1e-8
    np.testing.assert_allclose(fractions, exact, rtol=0, atol=1e-8)
    # a straight level set is cut exactly by the linear interpolant
    half, _ = level_set_fractions(mesh, lambda x, y: x + y - 1.0)
    np.testing.assert_allclose(half @ mesh.element_volumes(), 0.5, rtol=1e-14)


def test_level_set_exception_propagates():
    mesh = Mesh.rectangle(2, 2)

    def phi(x, y):
        if x > 0.7:
            raise KeyError("from phi")
        return x - 0.5

    with pytest.raises(KeyError, match="from phi"):
        level_set_fractions(mesh, phi)


def test_invalid_mesh_error_carries_libvofs_message():
    with pytest.raises(VofError) as raised:
        Mesh([[0, 0], [1, 0], [1, 1], [0, 1]], [0, 4], [0, 3, 2, 1])  # clockwise
    error = raised.value
    assert (error.function, error.status) == ("vof_mesh_create", 6)
    assert "element 0 is inverted" in error.message and error.message in str(error)
    assert error.status_text.startswith("invalid mesh")
    with pytest.raises(VofError, match="radius"):
        disk_fractions(Mesh.rectangle(1, 1), [0.5, 0.5], -1.0)
