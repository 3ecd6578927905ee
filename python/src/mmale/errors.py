"""Exceptions of the package.

Library errors carry what the C API reports: the status code every function
returns, the status' static description (``vof_status_string`` /
``mixture_status_string``) and the detailed sentence of the last-error
mechanism (``vof_last_error_message`` / ``mixture_last_error_message``),
read right after the failing call on the same thread.
"""
from __future__ import annotations


class LibraryError(Exception):
    """A C function of libvof or libmixture returned a status other than 0.

    Attributes: ``function`` (C name), ``status`` (the pinned integer code),
    ``status_text`` (its static description) and ``message`` (the library's
    detailed message, e.g. naming the offending element or parameter).
    """

    library = "library"

    def __init__(self, function: str, status: int, status_text: str, message: str):
        self.function = function
        self.status = status
        self.status_text = status_text
        self.message = message
        super().__init__(f"{function}: {message or status_text} (status {status}: {status_text})")


class VofError(LibraryError):
    """Failure reported by libvof (``vof_status`` other than VOF_SUCCESS)."""

    library = "libvof"


class CflViolationError(VofError):
    """VOF_ERROR_CFL_VIOLATION: a remap step exceeds the Courant limit (74);
    the message names the worst element. A time loop splits the step."""


class MixtureError(LibraryError):
    """Failure reported by libmixture (``mixture_status`` other than
    MIXTURE_SUCCESS)."""

    library = "libmixture"


class NotConvergedError(MixtureError):
    """MIXTURE_ERROR_NOT_CONVERGED: a constitutive integration failed; a
    caller may retry with a smaller step."""


class LibraryNotFoundError(ImportError):
    """libvof or libmixture could not be located or loaded (the message says
    where the package looked)."""


class LibraryVersionError(ImportError):
    """The loaded library is older than the one the package's declarations
    were written for, or of another major version, or lacks a declared
    function."""


class ProgramNotFoundError(FileNotFoundError):
    """An installed program (``mmale``, ``mixture-element-test``) was not
    found (the message says where the package looked)."""


class ProgramError(RuntimeError):
    """An installed program exited with a status other than 0.

    Attributes: ``command`` (argument list), ``returncode``, ``stdout`` and
    ``stderr`` (the program's own error text, also in the message).
    """

    def __init__(self, command: list[str], returncode: int, stdout: str, stderr: str):
        self.command = command
        self.returncode = returncode
        self.stdout = stdout
        self.stderr = stderr
        detail = stderr.strip() or stdout.strip() or "(no output)"
        super().__init__(f"{command[0]} exited with status {returncode}: {detail}")


class MmaleError(ProgramError):
    """``mmale`` failed: exit status 1 invalid case, 2 usage error, 3 the run
    failed, 130/143 interrupted (data/cases/README.md)."""


class ResultFormatError(ValueError):
    """A result file (PVD, VTU, VTP, CSV) is not in the format ``mmale`` and
    ``mixture-element-test`` write; the message names the file and the
    problem."""
