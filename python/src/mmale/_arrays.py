"""numpy arrays in and out of the C functions: inputs are converted to
C-contiguous arrays of the C element type and their shapes checked before
any call (a C function reads as many entries as its sizes say, so a short
array must never reach it); outputs are allocated here."""
from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

Shape = Sequence[Optional[int]]


def _check_shape(name: str, array: np.ndarray, shape: Shape) -> None:
    if array.ndim != len(shape) or any(want is not None and have != want
                                       for have, want in zip(array.shape, shape)):
        expected = "(" + ", ".join("*" if n is None else str(n) for n in shape) + ("," if len(shape) == 1 else "") + ")"
        raise ValueError(f"argument '{name}' has shape {array.shape}, expected {expected}")


def real_array(name: str, value, shape: Shape) -> np.ndarray:
    """`value` as a C-contiguous float64 array of the given shape (None:
    any length in that dimension). Booleans, integers and reals are
    accepted; anything else (complex, strings, objects) is a TypeError."""
    array = np.asarray(value)
    if array.dtype.kind not in "biuf":
        raise TypeError(f"argument '{name}' must hold real numbers, not {array.dtype}")
    array = np.ascontiguousarray(array, dtype=np.float64)
    _check_shape(name, array, shape)
    return array


def index_array(name: str, value, shape: Shape, dtype=np.int64) -> np.ndarray:
    """`value` as a C-contiguous integer array (int64 unless `dtype` says
    otherwise); reals are refused rather than truncated."""
    array = np.asarray(value)
    if array.dtype.kind not in "iu":
        raise TypeError(f"argument '{name}' must hold integers, not {array.dtype}")
    info = np.iinfo(dtype)
    if array.size and (array.min() < info.min or array.max() > info.max):
        raise ValueError(f"argument '{name}' has entries outside the range of {np.dtype(dtype).name}")
    array = np.ascontiguousarray(array, dtype=dtype)
    _check_shape(name, array, shape)
    return array


def buffer(ffi, array: np.ndarray):
    """A cffi pointer to the data of a C-contiguous float64, int64 or int32
    array (valid while the array lives)."""
    ctype = {np.dtype(np.float64): "double[]", np.dtype(np.int64): "int64_t[]",
             np.dtype(np.int32): "int32_t[]"}[array.dtype]
    return ffi.from_buffer(ctype, array)
