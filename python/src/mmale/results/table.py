"""CSV tables of mmale (history.csv) and mixture-element-test (<test>.csv):
a header line of column names, then one row of numbers per line (``nan``
where a value is undefined)."""
from __future__ import annotations

import csv
from pathlib import Path
from typing import Dict, Union

import numpy as np

from ..errors import ResultFormatError

#: Column name -> (n_rows,) float64 array, in the file's column order.
Table = Dict[str, np.ndarray]


def read_table(path: Union[str, Path]) -> Table:
    """Reads a CSV table of numbers; a missing header, a repeated column
    name, a row of the wrong length or a field that is no number raises
    ResultFormatError naming the file and line."""
    path = Path(path)
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    if not rows or not rows[0]:
        raise ResultFormatError(f"{path}: no header line")
    header = rows[0]
    if len(set(header)) != len(header):
        raise ResultFormatError(f"{path}:1: repeated column names in {header}")
    values = np.empty((len(rows) - 1, len(header)))
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise ResultFormatError(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
        try:
            values[line - 2] = [float(field) for field in row]
        except ValueError as error:
            raise ResultFormatError(f"{path}:{line}: {error}") from None
    return {name: values[:, column].copy() for column, name in enumerate(header)}


def read_history(path: Union[str, Path]) -> Table:
    """Reads mmale's history.csv: ``time`` [s] first, then the history
    columns (data/cases/README.md: reactions [N/m], displacements [m], ...,
    mass_NAME [kg/m], volume_NAME [m^3/m], momentum_x/_y, quality_min)."""
    table = read_table(path)
    if next(iter(table)) != "time":
        raise ResultFormatError(f"{path}: the first column is {next(iter(table))!r}, not 'time'")
    return table
