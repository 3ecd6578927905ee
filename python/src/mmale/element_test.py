"""The element-test driver of libmixture. It is no function of the C API
(mixture.h) but the installed program ``mixture-element-test``
(data/element_tests/README.md): this module runs it and reads its CSV."""
from __future__ import annotations

from pathlib import Path
from typing import Optional, Union

from ._programs import run_program
from .results import Table, read_table

PathLike = Union[str, Path]


def run_element_test(test_file: PathLike, output_dir: PathLike, *, plot: bool = False,
                     executable: Optional[PathLike] = None) -> Table:
    """Runs ``mixture-element-test --output-dir DIR [--no-plot] TEST_FILE``
    and returns its ``DIR/<test>.csv``: columns stage, increment, time [s],
    eps_xx ... gamma_xy, eps_v, sigma_xx ... sigma_xy [Pa], p, q [Pa],
    q_over_p, then the model's effective-stress and state columns; signs as
    in mixture.h (tension positive). A failure raises ProgramError with
    the driver's message."""
    test_file, output_dir = Path(test_file), Path(output_dir)
    output_dir.mkdir(parents=True, exist_ok=True)
    arguments = ["--output-dir", output_dir] + ([] if plot else ["--no-plot"]) + [test_file]
    run_program("mixture-element-test", arguments, None if executable is None else Path(executable))
    return read_table(output_dir / f"{test_file.stem}.csv")
