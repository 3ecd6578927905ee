"""Initial volume fractions of a material region, eq. (68):
f_e = |Omega_e ∩ R| / |Omega_e| for every element (owned and halo) of a
mesh, exactly for polygons, disks and ellipses, by adaptive sub-cell
integration for a level set. Lengths in the unit of the mesh coordinates,
angles in radians."""
from __future__ import annotations

from typing import Callable

import numpy as np

from .._arrays import buffer, real_array
from ..errors import VofError
from ._lib import call, ffi
from .mesh import Mesh


def polygon_fractions(mesh: Mesh, polygon) -> np.ndarray:
    """(n_elements,) fractions of the polygon region R with the (n, 2)
    vertices `polygon` (n >= 3, closing vertex not repeated, either
    orientation, even-odd rule), by exact clipping."""
    polygon = real_array("polygon", polygon, (None, 2))
    fractions = np.empty(mesh.n_elements)
    call("vof_mesh_volume_fractions_polygon", mesh._handle, polygon.shape[0], buffer(ffi, polygon),
         buffer(ffi, fractions))
    return fractions


def disk_fractions(mesh: Mesh, center, radius: float) -> np.ndarray:
    """(n_elements,) fractions of the disk of `center` (x, y) and
    `radius` > 0, exactly (arcs by circular sectors)."""
    center = real_array("center", center, (2,))
    fractions = np.empty(mesh.n_elements)
    call("vof_mesh_volume_fractions_disk", mesh._handle, buffer(ffi, center), float(radius),
         buffer(ffi, fractions))
    return fractions


def ellipse_fractions(mesh: Mesh, center, semi_axes, rotation: float = 0.0) -> np.ndarray:
    """(n_elements,) fractions of the ellipse of `center`, `semi_axes`
    (a, b) > 0 and `rotation` [rad] of the a axis counter-clockwise from the
    x axis, exactly."""
    center = real_array("center", center, (2,))
    semi_axes = real_array("semi_axes", semi_axes, (2,))
    fractions = np.empty(mesh.n_elements)
    call("vof_mesh_volume_fractions_ellipse", mesh._handle, buffer(ffi, center), buffer(ffi, semi_axes),
         float(rotation), buffer(ffi, fractions))
    return fractions


def level_set_fractions(mesh: Mesh, phi: Callable[[float, float], float],
                        tolerance: float = 1e-8) -> tuple[np.ndarray, float]:
    """Fractions of the region {(x, y): phi(x, y) < 0} by libvof's adaptive
    sub-cell integration (features smaller than about a quarter of an
    element may be missed). Returns the (n_elements,) fractions and the
    achieved error estimate (an estimate of the size of the largest error
    of an f_e, not a bound; above `tolerance` if twelve refinement levels
    did not suffice). An exception raised by `phi` is re-raised here."""
    raised: list[BaseException] = []

    def on_error(exc_type, exc, traceback) -> None:
        raised.append(exc)

    # phi returns NaN to libvof when it raises: libvof then stops with
    # VOF_ERROR_NOT_FINITE, and the original exception replaces that error.
    callback = ffi.callback("vof_level_set", lambda x, y, _: phi(x, y), error=float("nan"), onerror=on_error)
    fractions = np.empty(mesh.n_elements)
    estimate = ffi.new("double *")
    try:
        call("vof_mesh_volume_fractions_implicit", mesh._handle, callback, ffi.NULL, float(tolerance),
             buffer(ffi, fractions), estimate)
    except VofError:
        if raised:
            raise raised[0] from None
        raise
    if raised:
        raise raised[0]
    return fractions, float(estimate[0])
