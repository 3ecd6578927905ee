"""The loaded libmixture (located and version-checked at import, see
mmale._locate): ``ffi``, ``lib``, ``call``, which raises MixtureError, and
``string`` for the library's C strings."""
from .. import _mixture_cdef
from .._capi import CLibrary
from ..errors import MixtureError, NotConvergedError

LIBRARY = CLibrary("mixture", _mixture_cdef, MixtureError, {"MIXTURE_ERROR_NOT_CONVERGED": NotConvergedError})
ffi = LIBRARY.ffi
lib = LIBRARY.lib
call = LIBRARY.call
string = LIBRARY.string
