"""Running a case file with the installed solver ``mmale``
(data/cases/README.md) and finding its results."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Union

from ._programs import run_program
from .errors import MmaleError
from .results import Collection, Table, read_history, read_pvd

PathLike = Union[str, Path]


@dataclass(frozen=True)
class CaseRun:
    """A finished run: its output directory, the case name (the case
    file's stem, which names the PVD and VTU files) and mmale's console
    output."""

    output_dir: Path
    name: str
    stdout: str
    stderr: str

    @property
    def pvd_path(self) -> Path:
        return self.output_dir / f"{self.name}.pvd"

    def collection(self) -> Collection:
        """The PVD collection: the VTU (part 0) and interface VTP (part 1,
        with several materials) files by output time."""
        return read_pvd(self.pvd_path)

    def history(self) -> Table:
        """history.csv: ``time`` [s] and one column per history quantity,
        one row per accepted step."""
        return read_history(self.output_dir / "history.csv")


def run_case(case_file: PathLike, output_dir: PathLike, *, executable: Optional[PathLike] = None,
             timeout: Optional[float] = None) -> CaseRun:
    """Runs ``mmale CASE --output DIR --quiet``. The installed mmale is
    found as described in mmale._locate unless `executable` is given. A run
    that exits with a status other than 0 (1 invalid case, 2 usage, 3 run
    failed, 130/143 interrupted) raises MmaleError with mmale's stderr."""
    case_file, output_dir = Path(case_file), Path(output_dir)
    result = run_program("mmale", [case_file, "--output", output_dir, "--quiet"],
                         None if executable is None else Path(executable), MmaleError, timeout)
    return CaseRun(output_dir, case_file.stem, result.stdout, result.stderr)


def check_case(case_file: PathLike, *, executable: Optional[PathLike] = None) -> str:
    """``mmale --check CASE``: validates the case file, mesh and materials
    without running; returns mmale's summary, raises MmaleError if invalid."""
    return run_program("mmale", ["--check", case_file], None if executable is None else Path(executable),
                       MmaleError).stdout
