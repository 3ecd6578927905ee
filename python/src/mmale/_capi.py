"""Loading one of the project's C libraries in cffi's ABI mode: locate it,
dlopen it, check its version and its symbols against the declarations, and
turn the statuses its functions return into exceptions.
"""
from __future__ import annotations

import re
from pathlib import Path
from types import ModuleType

import cffi

from ._locate import locate_library
from .errors import LibraryError, LibraryNotFoundError, LibraryVersionError


def function_name(declaration: str) -> str:
    """The C name of a function declaration ``RET NAME(ARGS);``."""
    return re.match(r"[^(]*?(\w+)\s*\(", declaration).group(1)


def format_version(number: int) -> str:
    """MAJOR * 10000 + MINOR * 100 + PATCH as "MAJOR.MINOR.PATCH"."""
    return f"{number // 10000}.{number // 100 % 100}.{number % 100}"


def check_version(library: str, found: int, required: int, where: str) -> None:
    """Refuses a library of another major version or older than `required`
    (both encoded as MAJOR * 10000 + MINOR * 100 + PATCH)."""
    major = required // 10000
    if found // 10000 != major or found < required:
        raise LibraryVersionError(
            f"{library} {format_version(found)} ({where}) cannot be used: this package's declarations "
            f"were written for {library} {format_version(required)} and need a version >= "
            f"{format_version(required)} and < {major + 1}.0.0; install a suitable {library} or point "
            f"MMALE_PREFIX or {library[3:].upper()}_LIBRARY to one"
        )


def _mapped_path(stem: str) -> str | None:
    """The file of a loaded shared object whose name starts with `stem`
    (``/proc/self/maps``), for a library the loader found by its SONAME."""
    try:
        with open("/proc/self/maps") as maps:
            for line in maps:
                fields = line.split(maxsplit=5)
                if len(fields) == 6 and Path(fields[5].strip()).name.startswith(stem):
                    return fields[5].strip()
    except OSError:
        return None
    return None


class CLibrary:
    """One loaded library: ``ffi``, ``lib`` (the cffi ABI-mode handle),
    ``path`` (the file loaded), ``version`` ("MAJOR.MINOR.PATCH"), and
    ``call(function, *args)`` which raises the library's error on a status
    other than 0."""

    def __init__(self, name: str, declarations: ModuleType, error: type[LibraryError],
                 status_errors: dict[str, type[LibraryError]]):
        self.name = f"lib{name}"
        self._prefix = name
        self._error = error
        self.ffi = cffi.FFI()
        self.ffi.cdef(declarations.TYPES + "\n".join(declarations.FUNCTIONS))
        location = locate_library(name, declarations.SONAME_MAJOR)
        try:
            self.lib = self.ffi.dlopen(location.target)
        except OSError as exc:
            raise LibraryNotFoundError(f"{self.name}: cannot load {location.target} (from {location.how}): {exc}; "
                                       f"set MMALE_PREFIX or {name.upper()}_LIBRARY, or PKG_CONFIG_PATH") from exc
        self.path = location.target if Path(location.target).is_absolute() \
            else _mapped_path(f"lib{name}.so") or location.target
        try:
            number = int(getattr(self.lib, f"{name}_version_number")())
        except AttributeError as exc:
            raise LibraryVersionError(f"{self.path} has no {name}_version_number: not a {self.name} "
                                      "this package can use") from exc
        check_version(self.name, number, declarations.REQUIRED_VERSION, f"{self.path}, found by {location.how}")
        self.version = format_version(number)
        for declaration in declarations.FUNCTIONS:
            symbol = function_name(declaration)
            try:
                getattr(self.lib, symbol)
            except AttributeError as exc:
                raise LibraryVersionError(f"{self.name} {self.version} at {self.path} lacks {symbol}, "
                                          "which this package declares") from exc
        self._success = int(getattr(self.lib, f"{name.upper()}_SUCCESS"))
        # status enumerator (declared) -> exception class
        self._status_errors = {int(getattr(self.lib, status)): cls for status, cls in status_errors.items()}

    def string(self, pointer) -> str:
        """A NUL-terminated C string as str."""
        return self.ffi.string(pointer).decode("utf-8", "replace")

    def call(self, function: str, *args) -> None:
        """Calls `function`; a status other than success raises the library's
        error with the status, its description and the last-error message."""
        status = int(getattr(self.lib, function)(*args))
        if status != self._success:
            message = self.string(getattr(self.lib, f"{self._prefix}_last_error_message")())
            text = self.string(getattr(self.lib, f"{self._prefix}_status_string")(status))
            raise self._status_errors.get(status, self._error)(function, status, text, message)
