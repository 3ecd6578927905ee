"""Materials of libmixture: a constitutive model by name with its
parameters, and the stress update of one integration point.

Conventions (mixture.h): SI units (Pa, kg/m^3, s, 1/s; angle parameters in
degrees, doc/materials.md); stresses {xx, yy, zz, xy} positive in tension,
pressures positive in compression, sigma = -p I + s (eq. 3); the rate of
deformation d {xx, yy, zz, xy} in tensor components (d_xy is half the
engineering shear rate); the vorticity w = W_xy = (dv_x/dy - dv_y/dx) / 2.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Optional

import numpy as np

from .._arrays import buffer, real_array
from ._lib import call, ffi, lib, string


def _destroy(handle) -> None:
    lib.mixture_material_destroy(ffi.new("mixture_material **", handle))


def models() -> list[str]:
    """The registered single-material model names (the composite
    "saturated_granular:<skeleton>" is not listed)."""
    count = ffi.new("int32_t *")
    call("mixture_model_count", count)
    names = []
    for index in range(count[0]):
        name = ffi.new("const char **")
        call("mixture_model_name", index, name)
        names.append(string(name[0]))
    return names


@dataclass(frozen=True)
class Parameter:
    """A parameter in use: value and default (NaN if required) in `unit`."""

    value: float
    unit: str
    default: float


@dataclass(frozen=True)
class StateVariable:
    """A state variable: entries state[offset : offset + components]
    (components 1, or 4 for a tensor {xx, yy, zz, xy}), in `unit`."""

    offset: int
    components: int
    unit: str


@dataclass(frozen=True)
class MaterialStep:
    """The end of one stress update: stress (4,) [Pa], state
    (state_size,), and, on request, the tangent (4, 4) [Pa]
    D[i, j] = d sigma_i / d eps_j with eps = d dt in Voigt form
    {eps_xx, eps_yy, eps_zz, gamma_xy = 2 eps_xy} (else None)."""

    stress: np.ndarray
    state: np.ndarray
    tangent: Optional[np.ndarray]


class Material:
    """An immutable material (``mixture_material_create``).

    model: a model name (see models()) or "saturated_granular:<skeleton>".
    parameters, **more: name -> value in SI units (doc/materials.md), e.g.
        Material("linear_elastic", young_modulus=5e7, poisson_ratio=0.3,
        density=2000.0); names that are no Python identifiers
        ("skeleton.young_modulus") go in the mapping.
    Unknown, missing, repeated or out-of-range parameters raise MixtureError
    (MIXTURE_ERROR_INVALID_PARAMETER) naming the parameter.
    """

    def __init__(self, model: str, parameters: Optional[Mapping[str, float]] = None, **more: float):
        given = dict(parameters or {})
        twice = sorted(set(given) & set(more))
        if twice:
            raise ValueError(f"parameters given twice: {', '.join(twice)}")
        given.update(more)
        names = [ffi.new("char[]", name.encode()) for name in given]
        values = real_array("parameters", list(given.values()), (len(given),))
        handle = ffi.new("mixture_material **")
        call("mixture_material_create", model.encode(), len(given), ffi.new("const char *[]", names) if names
             else ffi.NULL, buffer(ffi, values) if names else ffi.NULL, handle)
        self._handle = ffi.gc(handle[0], _destroy)
        name = ffi.new("const char **")
        call("mixture_material_model_name", self._handle, name)
        self.model = string(name[0])
        size, void = ffi.new("int32_t *"), ffi.new("int32_t *")
        call("mixture_material_state_size", self._handle, size)
        call("mixture_material_is_void", self._handle, void)
        self.state_size = int(size[0])
        self.is_void = bool(void[0])

    def __repr__(self) -> str:
        return f"Material({self.model!r})"

    def parameters(self) -> dict[str, Parameter]:
        """Every parameter in use, defaults filled in (a composite's skeleton
        parameters with the prefix "skeleton.")."""
        count = ffi.new("int32_t *")
        call("mixture_material_parameter_count", self._handle, count)
        result = {}
        for index in range(count[0]):
            name, unit = ffi.new("const char **"), ffi.new("const char **")
            default, value = ffi.new("double *"), ffi.new("double *")
            call("mixture_material_parameter", self._handle, index, name, unit, default, value)
            result[string(name[0])] = Parameter(float(value[0]), string(unit[0]), float(default[0]))
        return result

    def state_variables(self) -> dict[str, StateVariable]:
        """The state variables and where they lie in a state array."""
        count = ffi.new("int32_t *")
        call("mixture_material_state_variable_count", self._handle, count)
        result = {}
        for index in range(count[0]):
            name, unit = ffi.new("const char **"), ffi.new("const char **")
            components, offset = ffi.new("int32_t *"), ffi.new("int32_t *")
            call("mixture_material_state_variable", self._handle, index, name, unit, components, offset)
            result[string(name[0])] = StateVariable(int(offset[0]), int(components[0]), string(unit[0]))
        return result

    def initial_state(self) -> np.ndarray:
        """(state_size,) the model's default initial state."""
        state = np.empty(self.state_size)
        call("mixture_material_initial_state", self._handle, buffer(ffi, state) if self.state_size else ffi.NULL)
        return state

    def state(self, state=None) -> np.ndarray:
        """`state` checked as a (state_size,) array, or the initial state if None."""
        return self.initial_state() if state is None else real_array("state", state, (self.state_size,))

    def _pointer(self, state: np.ndarray):
        return buffer(ffi, state) if self.state_size else ffi.NULL

    def integrate(self, stress, d, dt: float, w: float = 0.0, state=None, tangent: bool = False) -> MaterialStep:
        """One stress update over `dt` [s] > 0 (``mixture_material_integrate``):
        the start `stress` (4,) [Pa] and every tensor state variable rotated
        by exp(W dt) (Zaremba-Jaumann, eq. 51; angle -w dt), then the model
        integrated with the rate of deformation `d` (4,) [1/s]: the strain
        increment is d dt. `w`: vorticity [1/s]; `state`: (state_size,) at
        the start, None for the initial state. A failed integration raises
        NotConvergedError."""
        stress = real_array("stress", stress, (4,))
        d = real_array("d", d, (4,))
        state = self.state(state)
        new_stress, new_state = np.empty(4), np.empty(self.state_size)
        matrix = np.empty((4, 4)) if tangent else None
        call("mixture_material_integrate", self._handle, buffer(ffi, stress), self._pointer(state), buffer(ffi, d),
             float(w), float(dt), buffer(ffi, new_stress), self._pointer(new_state),
             buffer(ffi, matrix) if tangent else ffi.NULL)
        return MaterialStep(new_stress, new_state, matrix)

    def bulk_modulus(self, stress, state=None) -> float:
        """K [Pa] at the stress (4,) [Pa] and state: K^k of eqs. (35), (39)
        (Gassmann's K^G, eq. 40, for a saturated granular material; 0 for void)."""
        stress = real_array("stress", stress, (4,))
        state = self.state(state)
        k = ffi.new("double *")
        call("mixture_material_bulk_modulus", self._handle, buffer(ffi, stress), self._pointer(state), k)
        return float(k[0])

    def density(self, state=None) -> float:
        """rho [kg/m^3] at the state (eq. 38 for a saturated granular material)."""
        state = self.state(state)
        rho = ffi.new("double *")
        call("mixture_material_density", self._handle, self._pointer(state), rho)
        return float(rho[0])

    def project_state(self, stress, state=None) -> tuple[np.ndarray, np.ndarray, float]:
        """The stress (4,) [Pa] and state moved into the model's admissible
        set (``mixture_material_project_state``, doc/materials.md section 5),
        and the relative size of the correction (0: admissible, unchanged)."""
        stress = real_array("stress", stress, (4,)).copy()
        state = self.state(state).copy()
        correction = ffi.new("double *")
        call("mixture_material_project_state", self._handle, buffer(ffi, stress), self._pointer(state),
             correction)
        return stress, state, float(correction[0])
