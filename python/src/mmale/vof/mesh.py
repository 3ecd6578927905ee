"""Meshes of libvof (``vof_mesh``) from numpy arrays.

Conventions (vof.h): element e has the nodes
``connectivity[offsets[e]:offsets[e+1]]`` in counter-clockwise order
(triangles, quadrilaterals and general polygons may be mixed); every index is
0-based; coordinates are in any length unit (libvof is unit-agnostic, areas
come in its square). A mesh is immutable.
"""
from __future__ import annotations

import numpy as np

from .._arrays import buffer, index_array, real_array
from ._lib import call, ffi, lib


def _destroy(handle) -> None:
    lib.vof_mesh_destroy(ffi.new("vof_mesh **", handle))


def _frozen(array: np.ndarray) -> np.ndarray:
    array.flags.writeable = False
    return array


class Mesh:
    """A polygonal mesh (``vof_mesh_create``).

    nodes: (n_nodes, 2) node coordinates.
    offsets: (n_elements + 1,) CSR offsets into `connectivity`, offsets[0] == 0.
    connectivity: (offsets[-1],) node numbers of the elements, each
        element counter-clockwise.
    n_owned: the first n_owned elements are owned, the rest a halo
        (partitioned meshes); None: all elements are owned.

    libvof rejects (VofError, VOF_ERROR_INVALID_MESH, naming the element)
    inverted, degenerate, self-intersecting, non-manifold and duplicate
    elements and node numbers out of range.
    """

    def __init__(self, nodes, offsets, connectivity, n_owned: int | None = None):
        nodes = real_array("nodes", nodes, (None, 2))
        offsets = index_array("offsets", offsets, (None,))
        connectivity = index_array("connectivity", connectivity, (None,))
        # libvof reads the connectivity as far as the offsets say: the
        # offsets must describe exactly the array given.
        if offsets.size == 0 or offsets[0] != 0 or offsets[-1] != connectivity.size \
                or np.any(np.diff(offsets) < 0):
            raise ValueError("argument 'offsets' must start at 0, not decrease and end at "
                             f"len(connectivity) = {connectivity.size}")
        n_elements = offsets.size - 1
        handle = ffi.new("vof_mesh **")
        call("vof_mesh_create", nodes.shape[0], buffer(ffi, nodes), n_elements,
             n_elements if n_owned is None else n_owned, buffer(ffi, offsets), buffer(ffi, connectivity), 0,
             handle)
        self._adopt(handle[0], _frozen(offsets), _frozen(connectivity))

    def _adopt(self, handle, offsets: np.ndarray, connectivity: np.ndarray) -> None:
        self._handle = ffi.gc(handle, _destroy)
        self.offsets = offsets
        self.connectivity = connectivity
        sizes = ffi.new("int64_t[5]")
        call("vof_mesh_sizes", self._handle, sizes, sizes + 1, sizes + 2, sizes + 3, sizes + 4)
        (self.n_nodes, self.n_elements, self.n_owned_elements, self.n_connectivity,
         self.n_boundary_edges) = (int(v) for v in sizes)

    @classmethod
    def rectangle(cls, nx: int, ny: int, x=(0.0, 1.0), y=(0.0, 1.0)) -> "Mesh":
        """A structured mesh of nx x ny equal rectangles on [x0, x1] x [y0, y1]:
        node i + (nx + 1) j at (x_i, y_j), element i + nx j (row by row from
        the bottom left, the order of the Cartesian reconstructions)."""
        if nx < 1 or ny < 1:
            raise ValueError(f"nx and ny must be at least 1, not {nx} and {ny}")
        xs, ys = np.linspace(x[0], x[1], nx + 1), np.linspace(y[0], y[1], ny + 1)
        nodes = np.column_stack([np.tile(xs, ny + 1), np.repeat(ys, nx + 1)])
        i, j = np.meshgrid(np.arange(nx), np.arange(ny))
        first = (i + (nx + 1) * j).ravel()
        connectivity = np.column_stack([first, first + 1, first + nx + 2, first + nx + 1]).ravel()
        return cls(nodes, np.arange(0, 4 * nx * ny + 1, 4), connectivity)

    def moved(self, nodes) -> "Mesh":
        """The mesh of the same topology with new node coordinates
        (``vof_mesh_create_moved``): the x+ mesh of a remap step."""
        nodes = real_array("nodes", nodes, (self.n_nodes, 2))
        handle = ffi.new("vof_mesh **")
        call("vof_mesh_create_moved", self._handle, buffer(ffi, nodes), handle)
        mesh = Mesh.__new__(Mesh)
        mesh._adopt(handle[0], self.offsets, self.connectivity)
        return mesh

    @property
    def nodes(self) -> np.ndarray:
        """(n_nodes, 2) node coordinates (``vof_mesh_node_coordinates``)."""
        nodes = np.empty((self.n_nodes, 2))
        call("vof_mesh_node_coordinates", self._handle, buffer(ffi, nodes))
        return nodes

    def element_volumes(self) -> np.ndarray:
        """(n_elements,) element areas V_e, eq. (61)."""
        volumes = np.empty(self.n_elements)
        call("vof_mesh_element_volumes", self._handle, buffer(ffi, volumes))
        return volumes

    def edge_neighbours(self) -> np.ndarray:
        """(n_connectivity,) adj(e, I) of Alg. 4, laid out like
        `connectivity`: entry offsets[e] + I is the element across local edge I
        (from local node I to the next) of element e, -1 on the domain boundary
        (VOF_NO_ELEMENT), -2 on a free edge of a halo element
        (VOF_HALO_FRONTIER)."""
        adjacent = np.empty(self.n_connectivity, dtype=np.int64)
        call("vof_mesh_edge_neighbours", self._handle, buffer(ffi, adjacent))
        return adjacent
