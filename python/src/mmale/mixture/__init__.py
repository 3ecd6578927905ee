"""libmixture through its installed C API (mixture.h): materials by model
name and parameters, their stress update, and the multi-material element
step with pressure equilibrium.

Importing this module loads libmixture (see mmale._locate for where it is
looked for) and refuses a version older than the declarations' (0.4.0).
Errors of libmixture raise mmale.errors.MixtureError with the library's
message. The element-test driver is no part of the C API: it is the
installed program mixture-element-test, run by mmale.element_test.
"""
from ._lib import LIBRARY as _LIBRARY
from .element import ElementStep, element_step
from .material import Material, MaterialStep, Parameter, StateVariable, models

#: The file of the loaded libmixture and its version "MAJOR.MINOR.PATCH".
library_path = _LIBRARY.path
library_version = _LIBRARY.version

__all__ = ["ElementStep", "Material", "MaterialStep", "Parameter", "StateVariable", "element_step",
           "library_path", "library_version", "models"]
