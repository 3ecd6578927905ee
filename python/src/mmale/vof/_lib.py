"""The loaded libvof (located and version-checked at import, see
mmale._locate): ``ffi``, ``lib`` and ``call``, which raises VofError."""
from .. import _vof_cdef
from .._capi import CLibrary
from ..errors import CflViolationError, VofError

LIBRARY = CLibrary("vof", _vof_cdef, VofError, {"VOF_ERROR_CFL_VIOLATION": CflViolationError})
ffi = LIBRARY.ffi
lib = LIBRARY.lib
call = LIBRARY.call
