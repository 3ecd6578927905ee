"""Propagation and conservative remap (Sect. 5.4, eq. 73, Alg. 6): one
remap step from the mesh x- (``before``) to the relocated mesh x+
(``after``, of the same topology, made by ``Mesh.moved``).

Transport volumes Delta V_{e,I} are positive when they leave element e.
Volumes are areas in the square of the mesh's length unit.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from .._arrays import buffer, real_array
from ._lib import call, ffi, lib
from .mesh import Mesh
from .reconstruct import interface_method, material_order


def _destroy(handle) -> None:
    lib.vof_transport_destroy(ffi.new("vof_transport **", handle))


@dataclass(frozen=True)
class TransportVolumes:
    """edge_volumes: (n_connectivity,) Delta V_{e,I}, laid out like the mesh
    connectivity, positive when leaving e. new_volumes: (n_elements,)
    V_e^+ = V_e^- - sum_I Delta V_{e,I}. courant: (n_elements,) Co_e of (74)."""

    edge_volumes: np.ndarray
    new_volumes: np.ndarray
    courant: np.ndarray


class Transport:
    """The transport volumes of one remap step (``vof_transport_create``).

    cfl_limit: in (0, 1]; a step whose Courant number (74) exceeds it, or
    whose swept regions self-intersect, raises CflViolationError naming the
    worst element.
    """

    def __init__(self, before: Mesh, after: Mesh, cfl_limit: float = 1.0):
        handle = ffi.new("vof_transport **")
        call("vof_transport_create", before._handle, after._handle, float(cfl_limit), handle)
        self._handle = ffi.gc(handle[0], _destroy)
        self.before, self.after = before, after
        self._n_materials: Optional[int] = None  # of the last successful materials()

    def update(self, before: Mesh, after: Mesh, cfl_limit: float = 1.0) -> None:
        """Re-targets the transport to the next step, reusing its storage
        (``vof_transport_update``). After a failure the transport holds no
        step until an update succeeds."""
        self._n_materials = None  # libvof drops the material transport, even on failure
        call("vof_transport_update", self._handle, before._handle, after._handle, float(cfl_limit))
        self.before, self.after = before, after

    def volumes(self) -> TransportVolumes:
        """The total transport volumes, new element volumes and Courant numbers."""
        result = TransportVolumes(np.empty(self.before.n_connectivity), np.empty(self.before.n_elements),
                                  np.empty(self.before.n_elements))
        call("vof_transport_volumes", self._handle, buffer(ffi, result.edge_volumes),
             buffer(ffi, result.new_volumes), buffer(ffi, result.courant))
        return result

    def materials(self, fractions, method: str = "youngs",
                  order: Optional[Sequence[int]] = None) -> tuple[np.ndarray, float]:
        """Propagates the volume fractions: interfaces reconstructed on x-
        (nested dissection, `method` "youngs" or "lvira", `order` as in
        reconstruct.materials), truncation volumes, eq. (73).

        fractions: (n_elements, n_materials) on x-, rows summing to 1.
        Returns the (n_elements, n_materials) fractions on x+ (in [0, 1],
        rows summing to 1 to round-off) and the total volume moved by the
        conservative repair of round-off overshoots. Remembers the material
        transport volumes for the field and velocity remaps.
        """
        fractions = real_array("fractions", fractions, (self.before.n_elements, None))
        n_mat = fractions.shape[1]
        new_fractions = np.empty_like(fractions)
        repaired = ffi.new("double *")
        call("vof_transport_materials", self._handle, n_mat, buffer(ffi, fractions), interface_method(method),
             material_order(order, n_mat), buffer(ffi, new_fractions), repaired)
        self._n_materials = n_mat
        return new_fractions, float(repaired[0])

    def _materials_done(self) -> int:
        if self._n_materials is None:
            raise RuntimeError("no material transport: call Transport.materials() first "
                               "(after creating or updating the transport)")
        return self._n_materials

    def _per_material(self, function: str) -> np.ndarray:
        volumes = np.empty(self._materials_done())
        call(function, self._handle, buffer(ffi, volumes))
        return volumes

    def boundary_volumes(self) -> np.ndarray:
        """(n_materials,) volume exchanged with the outside through the
        domain boundary in the last materials() call: entering minus leaving."""
        return self._per_material("vof_transport_boundary_volumes")

    def unplaced_volumes(self) -> np.ndarray:
        """(n_materials,) volume the repair of the last materials() call
        could not place (positive: lost); round-off normally."""
        return self._per_material("vof_transport_unplaced_volumes")

    def _field(self, values, density):
        # (n_elements,) or (n_elements, n_components)
        values = real_array("values", values, (self.before.n_elements,) + (None,) * (np.ndim(values) == 2))
        n_components = 1 if values.ndim == 1 else values.shape[1]
        density_pointer = ffi.NULL if density is None else \
            buffer(ffi, real_array("density", density, (self.before.n_elements,)))
        return values, n_components, density_pointer

    def remap_field(self, values, density=None, order: int = 2) -> np.ndarray:
        """Conservative remap of a mixture field with the total transport
        volumes. values: (n_elements,) or (n_elements, n_components) on x-;
        density None: values per unit volume (conserved: values V), else
        (n_elements,) mixture density on x- and values per unit mass
        (conserved: values density V). order: 1 donor cell, 2 limited linear.
        Returns the values on x+ in the shape of `values`."""
        values, n_components, density_pointer = self._field(values, density)
        new_values = np.empty_like(values)
        call("vof_transport_remap_field", self._handle, n_components, density_pointer, buffer(ffi, values),
             int(order), buffer(ffi, new_values))
        return new_values

    def remap_material_field(self, material: int, values, density=None, order: int = 2) -> np.ndarray:
        """Conservative remap of a field of material `material` (0-based)
        with its transport volumes (call materials() first): per unit volume
        of the material (density None; conserved: values f_k V) or per unit
        mass with its density (n_elements,) on x- (conserved: values rho_k
        f_k V). Elements without the material on x+ get 0."""
        self._materials_done()
        values, n_components, density_pointer = self._field(values, density)
        new_values = np.empty_like(values)
        call("vof_transport_remap_material_field", self._handle, int(material), n_components, density_pointer,
             buffer(ffi, values), int(order), buffer(ffi, new_values))
        return new_values

    def remap_nodal_velocity(self, densities, velocity) -> tuple[np.ndarray, np.ndarray]:
        """Remap of the nodal velocity in momentum (call materials() first).
        densities: (n_elements, n_materials) material densities on x-;
        velocity: (n_nodes, 2) on x-. Returns the (n_nodes, 2) velocity and
        the (n_nodes,) node masses on x+ (mass per unit thickness in the
        units of density times area)."""
        n_mat = self._materials_done()
        densities = real_array("densities", densities, (self.before.n_elements, n_mat))
        velocity = real_array("velocity", velocity, (self.before.n_nodes, 2))
        new_velocity, masses = np.empty_like(velocity), np.empty(self.before.n_nodes)
        call("vof_transport_remap_nodal_velocity", self._handle, buffer(ffi, densities), buffer(ffi, velocity),
             buffer(ffi, new_velocity), buffer(ffi, masses))
        return new_velocity, masses
