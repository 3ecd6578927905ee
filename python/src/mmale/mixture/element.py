"""The multi-material element step of libmixture (``mixture_element_step``):
homogeneous equilibrium model (Sect. 3.3) with pressure equilibrium,
eq. (32), between the materials of an element. Conventions as in
mmale.mixture.material."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from .._arrays import buffer, real_array
from ._lib import call, ffi
from .material import Material


@dataclass(frozen=True)
class ElementStep:
    """The end of an element step.

    stresses: (n_materials, 4) each material's stress sigma^k [Pa].
    states: the materials' states, one array each.
    fractions: (n_materials,) end-of-step fractions f^k.
    extra_stress: (4,) <s> (36) [Pa]; pressure: <p> (37) [Pa];
    density: <rho> (38) [kg/m^3]; bulk_modulus: Reuss <K> (39) [Pa].
    The element stress is <s> - <p> I = sum_k f^k sigma^k.
    tangent: (4, 4) d<sigma>_i / d eps_j (Voigt eps as in MaterialStep) [Pa],
    spin_tangent: (4,) d<sigma>/dw [Pa s]; None unless requested.
    """

    stresses: np.ndarray
    states: list[np.ndarray]
    fractions: np.ndarray
    extra_stress: np.ndarray
    pressure: float
    density: float
    bulk_modulus: float
    tangent: Optional[np.ndarray]
    spin_tangent: Optional[np.ndarray]

    @property
    def stress(self) -> np.ndarray:
        """(4,) the element stress <sigma> = <s> - <p> I [Pa]."""
        return self.extra_stress - self.pressure * np.array([1.0, 1.0, 1.0, 0.0])


def element_step(materials: Sequence[Material], fractions, stresses, d, dt: float, w: float = 0.0,
                 states: Optional[Sequence] = None, bulk_moduli=None, tangent: bool = False,
                 spin_tangent: bool = False) -> ElementStep:
    """One step of a multi-material element.

    materials: n_materials Material objects; fractions: (n_materials,) f^k
    in [0, 1] summing to 1; stresses: (n_materials, 4) [Pa] at the start;
    d (4,) [1/s], w [1/s], dt [s] as in Material.integrate, shared by the
    materials except for the volume change, which is divided among them
    by pressure equilibrium; states: the start states (None, or None for a
    material: its initial state); bulk_moduli: (n_materials,) K^k [Pa] for
    the partition, or None for each material's own at its start.
    Errors of a material name its index and model.
    """
    n = len(materials)
    fractions = real_array("fractions", fractions, (n,))
    stresses = real_array("stresses", stresses, (n, 4))
    d = real_array("d", d, (4,))
    if states is None:
        states = [None] * n
    if len(states) != n:
        raise ValueError(f"argument 'states' has {len(states)} entries, expected {n}")
    start = [m.state(s) for m, s in zip(materials, states)]
    states_n = np.concatenate(start) if start else np.empty(0)
    states_np1 = np.empty_like(states_n)
    moduli = ffi.NULL if bulk_moduli is None else buffer(ffi, real_array("bulk_moduli", bulk_moduli, (n,)))
    new_stresses, new_fractions, extra = np.empty((n, 4)), np.empty(n), np.empty(4)
    scalars = ffi.new("double[3]")
    matrix = np.empty((4, 4)) if tangent else None
    spin = np.empty(4) if spin_tangent else None
    handles = ffi.new("mixture_material *[]", [m._handle for m in materials])
    call("mixture_element_step", n, handles, buffer(ffi, fractions), moduli, buffer(ffi, stresses),
         buffer(ffi, states_n) if states_n.size else ffi.NULL, buffer(ffi, d), float(w), float(dt),
         buffer(ffi, new_stresses), buffer(ffi, states_np1) if states_n.size else ffi.NULL,
         buffer(ffi, new_fractions), buffer(ffi, extra), scalars, scalars + 1, scalars + 2,
         buffer(ffi, matrix) if tangent else ffi.NULL, buffer(ffi, spin) if spin_tangent else ffi.NULL)
    bounds = np.cumsum([0] + [m.state_size for m in materials])
    return ElementStep(new_stresses, [states_np1[a:b] for a, b in zip(bounds[:-1], bounds[1:])], new_fractions,
                       extra, float(scalars[0]), float(scalars[1]), float(scalars[2]), matrix, spin)
