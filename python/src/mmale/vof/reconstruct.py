"""Interface reconstruction (Sect. 5.3): Youngs (eq. 63, Alg. 5), ELVIRA,
LVIRA, and nested dissection for more than two materials.

Every interface is the line n . x = d of eq. (62) with the unit normal n
pointing out of the material: the material is {x : n . x <= d}. Elements
that are not mixed (f == 0 or f == 1) get n = (0, 0), d = 0 and a
zero-length segment at their first node.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from .._arrays import buffer, index_array, real_array
from ._lib import call, ffi, lib
from .mesh import Mesh


@dataclass(frozen=True)
class Interfaces:
    """One straight interface per element.

    normals: (n, 2) unit normals n, out of the material.
    line_constants: (n,) d of n . x = d, in global coordinates.
    segments: (n, 2, 2) the interface inside each element, [element, end,
        (x, y)]; the material lies to the right of the direction from end 0
        to end 1.
    side_fractions: (n, 4) for the Cartesian Youngs method only (else None):
        the fraction of the bottom, right, top and left edge inside the
        material (Fig. 4, Alg. 5).
    """

    normals: np.ndarray
    line_constants: np.ndarray
    segments: np.ndarray
    side_fractions: Optional[np.ndarray] = None


@dataclass(frozen=True)
class MaterialInterfaces:
    """Nested dissection of every element (``vof_reconstruct_materials``).

    n_cuts: (n_elements,) cuts of the element (materials present minus 1).
    cut_materials: (n_elements, n_materials) the materials in placement
        order, the first n_cuts[e] + 1 valid, the rest -1.
    normals: (n_elements, n_materials - 1, 2) unit normal of cut s, out of
        the material it cuts; (0, 0) for s >= n_cuts[e].
    line_constants: (n_elements, n_materials - 1) d of cut s (0 beyond).
    """

    n_cuts: np.ndarray
    cut_materials: np.ndarray
    normals: np.ndarray
    line_constants: np.ndarray


def _outputs(n: int):
    return np.empty((n, 2)), np.empty(n), np.empty((n, 2, 2))


def _mesh_method(function: str, mesh: Mesh, fractions) -> Interfaces:
    fractions = real_array("fractions", fractions, (mesh.n_elements,))
    normals, constants, segments = _outputs(mesh.n_elements)
    call(function, mesh._handle, buffer(ffi, fractions), buffer(ffi, normals), buffer(ffi, constants),
         buffer(ffi, segments))
    return Interfaces(normals, constants, segments)


def youngs(mesh: Mesh, fractions) -> Interfaces:
    """Youngs-type reconstruction on any mesh: least-squares gradient of f
    over the vertex neighbours and boundary ghosts (weights 1/distance^2;
    stencil (63) on a uniform Cartesian mesh), the line by exact volume
    matching. `fractions`: (n_elements,) in [0, 1]."""
    return _mesh_method("vof_reconstruct_youngs", mesh, fractions)


def lvira(mesh: Mesh, fractions) -> Interfaces:
    """LVIRA on any mesh: the normal minimising the L2 misfit of the
    neighbours' fractions, from the Youngs normal, to 1e-12 rad; exact for a
    straight interface whose stencil it alone cuts."""
    return _mesh_method("vof_reconstruct_lvira", mesh, fractions)


def _block(fractions, spacing, origin):
    fractions = real_array("fractions", fractions, (None, None))
    spacing = real_array("spacing", spacing, (2,))
    origin = real_array("origin", origin, (2,))
    ny, nx = fractions.shape
    return fractions, nx, ny, spacing, origin


def youngs_cartesian(fractions, spacing=(1.0, 1.0), origin=(0.0, 0.0)) -> Interfaces:
    """Youngs' method exactly as in the paper (stencil 63, alpha of eq. 64,
    the cases of Fig. 5, side fractions of Alg. 5 with the corrected
    Case IV) on a block of rectangles.

    fractions: (ny, nx) array, fractions[j, i] of the element in column i
        (left to right) and row j (bottom to top).
    spacing: (dx, dy) > 0; origin: lower-left corner of the block.

    Outputs are per element i + nx j (``fractions.ravel()`` order). Missing
    neighbours at the block boundary are zero-gradient ghosts (vof.h;
    the paper copies the element's own value into every ghost instead).
    """
    fractions, nx, ny, spacing, origin = _block(fractions, spacing, origin)
    normals, constants, segments = _outputs(nx * ny)
    sides = np.empty((nx * ny, 4))
    call("vof_reconstruct_youngs_cartesian", nx, ny, spacing[0], spacing[1], buffer(ffi, origin),
         buffer(ffi, fractions), buffer(ffi, normals), buffer(ffi, constants), buffer(ffi, segments),
         buffer(ffi, sides))
    return Interfaces(normals, constants, segments, sides)


def elvira_cartesian(fractions, spacing=(1.0, 1.0), origin=(0.0, 0.0)) -> Interfaces:
    """ELVIRA (Pilliod & Puckett 2004) on a block of rectangles: the best of
    six candidate slopes in the L2 norm over the 3 x 3 block; exact for a
    straight interface. Arguments and output order as youngs_cartesian."""
    fractions, nx, ny, spacing, origin = _block(fractions, spacing, origin)
    normals, constants, segments = _outputs(nx * ny)
    call("vof_reconstruct_elvira_cartesian", nx, ny, spacing[0], spacing[1], buffer(ffi, origin),
         buffer(ffi, fractions), buffer(ffi, normals), buffer(ffi, constants), buffer(ffi, segments))
    return Interfaces(normals, constants, segments)


def interface_method(method: str) -> int:
    """The vof_interface_method of "youngs" or "lvira"."""
    methods = {"youngs": lib.VOF_INTERFACE_YOUNGS, "lvira": lib.VOF_INTERFACE_LVIRA}
    if method not in methods:
        raise ValueError(f"interface method {method!r} is not one of {sorted(methods)}")
    return methods[method]


def material_order(order: Optional[Sequence[int]], n_materials: int):
    """A pointer to a 0-based global cut order (n_materials int32; it keeps
    its array alive), or NULL for libvof's automatic order."""
    if order is None:
        return ffi.NULL
    return buffer(ffi, index_array("order", order, (n_materials,), dtype=np.int32))


def materials(mesh: Mesh, fractions, method: str = "youngs",
              order: Optional[Sequence[int]] = None) -> MaterialInterfaces:
    """Nested dissection of n_materials >= 2 materials in every element.

    fractions: (n_elements, n_materials), each row in [0, 1] summing to 1
        within 1e-12 (a void material, if any, is one of them).
    method: "youngs" or "lvira", the normal estimate of each cut.
    order: None (automatic: by decreasing interface sharpness in each
        element) or a permutation of 0 .. n_materials - 1, the global order
        in which materials are cut.
    """
    fractions = real_array("fractions", fractions, (mesh.n_elements, None))
    n_el, n_mat = fractions.shape
    n_cuts = np.empty(n_el, dtype=np.int32)
    cut_materials = np.empty((n_el, n_mat), dtype=np.int32)
    normals = np.empty((n_el, max(n_mat - 1, 0), 2))
    constants = np.empty((n_el, max(n_mat - 1, 0)))
    call("vof_reconstruct_materials", mesh._handle, n_mat, buffer(ffi, fractions), interface_method(method),
         material_order(order, n_mat), buffer(ffi, n_cuts), buffer(ffi, cut_materials), buffer(ffi, normals),
         buffer(ffi, constants))
    return MaterialInterfaces(n_cuts, cut_materials, normals, constants)
