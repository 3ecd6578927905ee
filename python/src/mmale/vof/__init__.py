"""libvof through its installed C API (vof.h): meshes, initial volume
fractions, interface reconstruction, propagation and conservative remap.

Importing this module loads libvof (see mmale._locate for where it is
looked for) and refuses a version older than the declarations' (0.2.0).
Errors of libvof raise mmale.errors.VofError with the library's message.
"""
from ._lib import LIBRARY as _LIBRARY
from .fractions import disk_fractions, ellipse_fractions, level_set_fractions, polygon_fractions
from .mesh import Mesh
from .reconstruct import (Interfaces, MaterialInterfaces, elvira_cartesian, lvira, materials, youngs,
                          youngs_cartesian)
from .transport import Transport, TransportVolumes

#: The file of the loaded libvof and its version "MAJOR.MINOR.PATCH".
library_path = _LIBRARY.path
library_version = _LIBRARY.version

__all__ = ["Mesh", "Interfaces", "MaterialInterfaces", "Transport", "TransportVolumes", "disk_fractions",
           "ellipse_fractions", "elvira_cartesian", "level_set_fractions", "library_path", "library_version",
           "lvira", "materials", "polygon_fractions", "youngs", "youngs_cartesian"]
