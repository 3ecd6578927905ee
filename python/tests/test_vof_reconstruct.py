"""Interface reconstruction: volume matching, the exactness of ELVIRA and
LVIRA for a straight interface, Youngs on a mesh against Youngs on a
Cartesian block, nested dissection of three materials."""
import math

import numpy as np
import pytest

from mmale import vof
from mmale.errors import VofError

from geometry import clip_halfplane, polygon_area, square

NORMAL = np.array([5.0, 4.0]) / math.sqrt(41.0)  # eq. (65)
D = 20.0 / math.sqrt(41.0)
# Mixed elements of Fig. 6 whose 3 x 3 block lies inside the 5 x 5 mesh
# (0-based numbers i + 5 j; the paper's 8, 9, 12, 13, 17).
INTERIOR_MIXED = [7, 8, 11, 12, 16]


@pytest.fixture(scope="module")
def fig6():
    mesh = vof.Mesh.rectangle(5, 5, x=(0, 5), y=(0, 5))
    return mesh, vof.polygon_fractions(mesh, [[0, 0], [4, 0], [0, 5]])


def check_volume_matching(interfaces, fractions, size=1.0):
    for e, f in enumerate(fractions):
        element = square(e % 5, e // 5, size)
        if 0 < f < 1:
            n, d = interfaces.normals[e], interfaces.line_constants[e]
            assert np.hypot(*n) == pytest.approx(1.0, abs=1e-15)
            area = polygon_area(clip_halfplane(element, n, d))
            assert area == pytest.approx(f * size * size, abs=1e-12 * size * size), f"element {e}"
            # the segment lies on the line, material to its right
            a, b = interfaces.segments[e]
            assert abs(a @ n - d) < 1e-12 * size and abs(b @ n - d) < 1e-12 * size
            assert np.cross(b - a, n) > 0  # the right-hand normal of b - a points into the material
        else:
            np.testing.assert_array_equal(interfaces.normals[e], [0.0, 0.0])
            assert interfaces.line_constants[e] == 0.0
            np.testing.assert_array_equal(interfaces.segments[e], [element[0], element[0]])


def test_youngs_cartesian_matches_volumes_and_side_fractions(fig6):
    _, fractions = fig6
    result = vof.youngs_cartesian(fractions.reshape(5, 5))
    check_volume_matching(result, fractions)
    for e in np.flatnonzero((fractions > 0) & (fractions < 1)):
        element = square(e % 5, e // 5)
        for side in range(4):  # bottom, right, top, left
            p, q = element[side], element[(side + 1) % 4]
            g_p, g_q = p @ result.normals[e] - result.line_constants[e], q @ result.normals[e] - result.line_constants[e]
            inside = 1.0 if max(g_p, g_q) <= 0 else 0.0 if min(g_p, g_q) >= 0 else \
                (-g_p if g_p < 0 else -g_q) / abs(g_p - g_q)
            assert result.side_fractions[e, side] == pytest.approx(inside, abs=1e-12), (e, side)
    pure = (fractions == 0) | (fractions == 1)
    np.testing.assert_array_equal(result.side_fractions[pure], np.repeat(fractions[pure], 4).reshape(-1, 4))
    # first order: the slope is not reproduced (Table 1 of the paper)
    assert np.abs(result.normals[INTERIOR_MIXED] - NORMAL).max() > 1e-3


def test_youngs_cartesian_scales_with_the_spacing(fig6):
    _, fractions = fig6
    unit = vof.youngs_cartesian(fractions.reshape(5, 5))
    scaled = vof.youngs_cartesian(fractions.reshape(5, 5), spacing=(2.0, 2.0), origin=(0.0, 0.0))
    check_volume_matching(scaled, fractions, size=2.0)
    np.testing.assert_allclose(scaled.normals, unit.normals, atol=1e-14)
    np.testing.assert_allclose(scaled.line_constants, 2.0 * unit.line_constants, atol=1e-13)


def test_elvira_reproduces_the_straight_interface(fig6):
    _, fractions = fig6
    result = vof.elvira_cartesian(fractions.reshape(5, 5))
    check_volume_matching(result, fractions)
    np.testing.assert_allclose(result.normals[INTERIOR_MIXED], np.tile(NORMAL, (5, 1)), atol=1e-12)
    np.testing.assert_allclose(result.line_constants[INTERIOR_MIXED], D, atol=1e-12)


def test_lvira_on_a_mesh_reproduces_the_straight_interface(fig6):
    mesh, fractions = fig6
    result = vof.lvira(mesh, fractions)
    check_volume_matching(result, fractions)
    np.testing.assert_allclose(result.normals[INTERIOR_MIXED], np.tile(NORMAL, (5, 1)), atol=1e-9)


def test_youngs_on_a_mesh_is_stencil_63_away_from_the_boundary(fig6):
    mesh, fractions = fig6
    general = vof.youngs(mesh, fractions)
    cartesian = vof.youngs_cartesian(fractions.reshape(5, 5))
    check_volume_matching(general, fractions)
    np.testing.assert_allclose(general.normals[INTERIOR_MIXED], cartesian.normals[INTERIOR_MIXED], atol=1e-12)
    np.testing.assert_allclose(general.line_constants[INTERIOR_MIXED], cartesian.line_constants[INTERIOR_MIXED],
                               atol=1e-12)


def test_fractions_out_of_range_name_the_element(fig6):
    mesh, fractions = fig6
    bad = fractions.copy()
    bad[7] = 1.5
    with pytest.raises(VofError) as raised:
        vof.youngs(mesh, bad)
    assert raised.value.status == 2 and "7" in raised.value.message
    with pytest.raises(ValueError, match=r"'fractions' has shape \(24,\), expected \(25,\)"):
        vof.lvira(mesh, fractions[:24])


@pytest.mark.parametrize("method", ["youngs", "lvira"])
@pytest.mark.parametrize("order", [None, [2, 0, 1]])
def test_nested_dissection_matches_every_material_volume(method, order):
    mesh = vof.Mesh.rectangle(8, 8)
    disk = vof.disk_fractions(mesh, [0.45, 0.6], 0.2)
    layer = vof.polygon_fractions(mesh, [[0, 0], [1, 0], [1, 0.36], [0, 0.42]])
    # the disk lies just above the layer: they do not overlap
    fractions = np.column_stack([disk, layer, np.clip(1 - disk - layer, 0, None)])
    result = vof.materials(mesh, fractions, method=method, order=order)
    present = (fractions > 1e-15).sum(axis=1)
    np.testing.assert_array_equal(result.n_cuts, present - 1)
    assert result.n_cuts.max() == 2  # elements with all three materials
    for e in range(mesh.n_elements):
        remaining = mesh.nodes[mesh.connectivity[4 * e:4 * e + 4]]
        placed = result.cut_materials[e, :result.n_cuts[e] + 1]
        assert sorted(placed) == sorted(np.flatnonzero(fractions[e] > 1e-15))
        assert np.all(result.cut_materials[e, result.n_cuts[e] + 1:] == -1)
        if order is not None:  # the global order, restricted to the materials present
            assert list(placed) == [k for k in order if k in placed]
        for s, k in enumerate(placed):
            if s < result.n_cuts[e]:
                n, d = result.normals[e, s], result.line_constants[e, s]
                area = polygon_area(clip_halfplane(remaining, n, d))
                remaining = clip_halfplane(remaining, -n, -d)
            else:
                area = polygon_area(remaining)
            assert area == pytest.approx(fractions[e, k] / 64, abs=1e-14), (e, k)


def test_unknown_interface_method():
    mesh = vof.Mesh.rectangle(2, 2)
    with pytest.raises(ValueError, match="'elvira' is not one of"):
        vof.materials(mesh, np.tile([0.5, 0.5], (4, 1)), method="elvira")
