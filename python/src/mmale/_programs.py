"""Running an installed program of the project and turning a failure into
an exception that carries the program's own error text."""
from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Optional, Sequence

from ._locate import locate_program
from .errors import ProgramError


def run_program(name: str, arguments: Sequence[str], executable: Optional[Path] = None,
                error: type[ProgramError] = ProgramError,
                timeout: Optional[float] = None) -> subprocess.CompletedProcess:
    """Runs `executable` (default: the installed program `name`, see
    mmale._locate) with `arguments`; returns the completed process with its
    text output, or raises `error` on an exit status other than 0."""
    program = Path(executable) if executable is not None else locate_program(name)
    command = [str(program), *map(str, arguments)]
    result = subprocess.run(command, capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL)
    if result.returncode != 0:
        raise error(command, result.returncode, result.stdout, result.stderr)
    return result
