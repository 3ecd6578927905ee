"""Where the installed libraries and programs are.

A library ``NAME`` (``vof`` or ``mixture``) is searched in this order:

1. ``VOF_LIBRARY`` / ``MIXTURE_LIBRARY``: the path of the shared library
   file itself;
2. ``MMALE_PREFIX``: the install prefix (``cmake --install ... --prefix``);
   the library is ``PREFIX/lib/libNAME.so.MAJOR`` (also ``lib64`` and the
   Debian multiarch directory ``lib/x86_64-linux-gnu``);
3. ``pkg-config --variable=libdir NAME`` (honours ``PKG_CONFIG_PATH``),
   if pkg-config is installed and knows NAME;
4. the dynamic loader's default search for the SONAME ``libNAME.so.MAJOR``
   (``LD_LIBRARY_PATH``, ``/etc/ld.so.cache``, ``/lib``, ``/usr/lib``).

A setting of steps 1-3 that does not lead to an existing file is an error
naming it; the search does not fall through to a library elsewhere.

A program (``mmale``, ``mixture-element-test``) is searched in
``MMALE_PREFIX/bin``, then in the ``bin`` directory beside the directory
of the located libvof (steps 1-3 above), then on ``PATH``; with
``MMALE_PREFIX`` set only ``MMALE_PREFIX/bin`` is used.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sysconfig
from dataclasses import dataclass
from pathlib import Path

from ._vof_cdef import SONAME_MAJOR as VOF_SONAME_MAJOR
from .errors import LibraryNotFoundError, ProgramNotFoundError

PREFIX_VARIABLE = "MMALE_PREFIX"


@dataclass(frozen=True)
class LibraryLocation:
    """What to hand to dlopen (a path, or a bare SONAME for the loader's own
    search) and how it was found (for messages)."""

    target: str
    how: str


def _library_dirs(prefix: Path) -> list[Path]:
    dirs = [prefix / "lib", prefix / "lib64"]
    multiarch = sysconfig.get_config_var("MULTIARCH")
    if multiarch:
        dirs.append(prefix / "lib" / multiarch)
    return dirs


def _pkg_config_libdir(name: str) -> str | None:
    """``pkg-config --variable=libdir NAME``, or None if pkg-config is not
    installed or does not know NAME."""
    executable = shutil.which("pkg-config")
    if executable is None:
        return None
    result = subprocess.run([executable, "--variable=libdir", name], capture_output=True, text=True)
    if result.returncode != 0 or not result.stdout.strip():
        return None
    return result.stdout.strip()


def locate_library(name: str, major: int) -> LibraryLocation:
    """The shared library ``libNAME.so.MAJOR`` by the search order of this
    module. Raises LibraryNotFoundError if a setting points nowhere."""
    soname = f"lib{name}.so.{major}"
    variable = f"{name.upper()}_LIBRARY"
    explicit = os.environ.get(variable)
    if explicit:
        if not Path(explicit).is_file():
            raise LibraryNotFoundError(f"{variable}={explicit}: no such file")
        return LibraryLocation(explicit, f"{variable}={explicit}")
    prefix = os.environ.get(PREFIX_VARIABLE)
    if prefix:
        dirs = _library_dirs(Path(prefix))
        for directory in dirs:
            if (directory / soname).is_file():
                return LibraryLocation(str(directory / soname), f"{PREFIX_VARIABLE}={prefix}")
        tried = ", ".join(str(d / soname) for d in dirs)
        raise LibraryNotFoundError(f"{PREFIX_VARIABLE}={prefix}: {soname} not found (tried {tried})")
    libdir = _pkg_config_libdir(name)
    if libdir is not None:
        path = Path(libdir) / soname
        if not path.is_file():
            raise LibraryNotFoundError(f"pkg-config gives libdir {libdir} for {name}, which has no {soname}")
        return LibraryLocation(str(path), f"pkg-config {name}")
    return LibraryLocation(soname, f"the dynamic loader's search for {soname}")


def locate_program(name: str) -> Path:
    """The installed program NAME by the search order of this module.
    Raises ProgramNotFoundError saying where it looked."""
    prefix = os.environ.get(PREFIX_VARIABLE)
    if prefix:
        candidate = Path(prefix) / "bin" / name
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return candidate
        raise ProgramNotFoundError(f"{PREFIX_VARIABLE}={prefix}: no executable {candidate}")
    tried = []
    library = Path(locate_library("vof", VOF_SONAME_MAJOR).target)
    if library.is_absolute():  # a bare SONAME says nothing about a directory
        candidate = library.resolve().parent.parent / "bin" / name
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return candidate
        tried.append(str(candidate))
    found = shutil.which(name)
    if found is not None:
        return Path(found)
    tried.append(f"{name} on PATH")
    raise ProgramNotFoundError(f"{name} not found (tried {', '.join(tried)}); set {PREFIX_VARIABLE}")
