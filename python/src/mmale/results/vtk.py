"""ASCII VTK XML files as mmale writes them (data/cases/README.md,
"Output fields"): the mesh as UnstructuredGrid (.vtu) and the reconstructed
interfaces as PolyData lines (.vtp), one Piece each, every DataArray in
format="ascii". Binary or appended data are refused, not guessed.

Arrays: a DataArray of one component is (n,), of k components (n, k);
two-component vectors come with VTK's zero third component, stresses with
the four components xx, yy, zz, xy (positive in tension) [Pa].
"""
from __future__ import annotations

import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Union

import numpy as np

from ..errors import ResultFormatError

_TYPES = {"Float32": np.float64, "Float64": np.float64, "Int8": np.int64, "Int16": np.int64, "Int32": np.int64,
          "Int64": np.int64, "UInt8": np.int64, "UInt16": np.int64, "UInt32": np.int64, "UInt64": np.int64}

Fields = Dict[str, np.ndarray]


@dataclass(frozen=True)
class UnstructuredGrid:
    """A .vtu file: points (n_points, 3) (the current node positions [m]),
    the cells as VTK's connectivity and end offsets and VTK cell types
    (9 quadrilateral, 5 triangle, 7 polygon), and the point (node) and
    cell (element) fields by name."""

    points: np.ndarray
    connectivity: np.ndarray
    offsets: np.ndarray
    types: np.ndarray
    point_data: Fields
    cell_data: Fields

    def cell(self, index: int) -> np.ndarray:
        """The point numbers of cell `index`."""
        start = self.offsets[index - 1] if index > 0 else 0
        return self.connectivity[start:self.offsets[index]]


@dataclass(frozen=True)
class PolyData:
    """A .vtp file of line cells: points (n_points, 3), the lines as
    connectivity and end offsets, and the fields (cell field ``material``:
    the material whose interface the segment is)."""

    points: np.ndarray
    connectivity: np.ndarray
    offsets: np.ndarray
    point_data: Fields
    cell_data: Fields

    def segments(self) -> np.ndarray:
        """(n_lines, 2, 3) the end points of every line; every line must
        have two points (mmale writes one segment per interface)."""
        if np.any(np.diff(np.concatenate([[0], self.offsets])) != 2):
            raise ResultFormatError("not every line of the PolyData is a two-point segment")
        return self.points[self.connectivity].reshape(-1, 2, 3)


def _array(path: Path, element, rows: int) -> np.ndarray:
    name = element.get("Name", "(unnamed)")
    if element.get("format") != "ascii":
        raise ResultFormatError(f"{path}: DataArray {name} is format={element.get('format')!r}, "
                                "only ascii is read")
    kind = element.get("type")
    if kind not in _TYPES:
        raise ResultFormatError(f"{path}: DataArray {name} has the unknown type {kind!r}")
    components = int(element.get("NumberOfComponents", "1"))
    try:
        values = np.array((element.text or "").split(), dtype=_TYPES[kind])
    except (ValueError, OverflowError) as error:
        raise ResultFormatError(f"{path}: DataArray {name}: {error}") from None
    if rows >= 0 and values.size != rows * components:
        raise ResultFormatError(f"{path}: DataArray {name} has {values.size} values, expected {rows} x "
                                f"{components}")
    return values if components == 1 else values.reshape(-1, components)


def _fields(path: Path, piece, tag: str, rows: int) -> Fields:
    section = piece.find(tag)
    if section is None:
        return {}
    fields = {}
    for element in section.findall("DataArray"):
        name = element.get("Name")
        if name is None or name in fields:
            raise ResultFormatError(f"{path}: {tag} has an unnamed or repeated DataArray {name!r}")
        fields[name] = _array(path, element, rows)
    return fields


def _named(path: Path, section, name: str) -> np.ndarray:
    for element in section.findall("DataArray"):
        if element.get("Name") == name:
            return _array(path, element, -1)
    raise ResultFormatError(f"{path}: no DataArray {name!r} in {section.tag}")


def _piece(path: Path, kind: str):
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as error:
        raise ResultFormatError(f"{path}: not XML: {error}") from None
    if root.tag != "VTKFile" or root.get("type") != kind:
        raise ResultFormatError(f"{path}: not a VTK {kind} file")
    pieces = root.findall(f"{kind}/Piece")
    if len(pieces) != 1:
        raise ResultFormatError(f"{path}: {len(pieces)} Pieces, expected 1")
    return pieces[0]


def _count(path: Path, piece, attribute: str) -> int:
    try:
        return int(piece.attrib[attribute])
    except (KeyError, ValueError):
        raise ResultFormatError(f"{path}: Piece has no valid {attribute}") from None


def _points(path: Path, piece, n_points: int) -> np.ndarray:
    element = piece.find("Points/DataArray")
    if element is None:
        raise ResultFormatError(f"{path}: no Points")
    return _array(path, element, n_points).reshape(n_points, 3)


def _topology(path: Path, section, n_cells: int, n_points: int) -> tuple[np.ndarray, np.ndarray]:
    connectivity, offsets = _named(path, section, "connectivity"), _named(path, section, "offsets")
    if offsets.shape != (n_cells,) or np.any(np.diff(np.concatenate([[0], offsets])) < 0) or \
            (n_cells and offsets[-1] != connectivity.size):
        raise ResultFormatError(f"{path}: the {section.tag} offsets do not describe the connectivity")
    if connectivity.size and (connectivity.min() < 0 or connectivity.max() >= n_points):
        raise ResultFormatError(f"{path}: a {section.tag} point number is out of range")
    return connectivity, offsets


def read_vtu(path: Union[str, Path]) -> UnstructuredGrid:
    """Reads an ASCII .vtu file of one Piece; a file of another shape
    raises ResultFormatError naming the file and the problem."""
    path = Path(path)
    piece = _piece(path, "UnstructuredGrid")
    n_points, n_cells = _count(path, piece, "NumberOfPoints"), _count(path, piece, "NumberOfCells")
    cells = piece.find("Cells")
    if cells is None:
        raise ResultFormatError(f"{path}: no Cells")
    connectivity, offsets = _topology(path, cells, n_cells, n_points)
    types = _named(path, cells, "types")
    if types.shape != (n_cells,):
        raise ResultFormatError(f"{path}: {types.size} cell types for {n_cells} cells")
    return UnstructuredGrid(_points(path, piece, n_points), connectivity, offsets, types,
                            _fields(path, piece, "PointData", n_points), _fields(path, piece, "CellData", n_cells))


def read_vtp(path: Union[str, Path]) -> PolyData:
    """Reads an ASCII .vtp file of one Piece of lines (no vertices, strips
    or polygons); another shape raises ResultFormatError."""
    path = Path(path)
    piece = _piece(path, "PolyData")
    n_points, n_lines = _count(path, piece, "NumberOfPoints"), _count(path, piece, "NumberOfLines")
    for other in ("NumberOfVerts", "NumberOfStrips", "NumberOfPolys"):
        if int(piece.get(other, "0")) != 0:
            raise ResultFormatError(f"{path}: {other} is not 0: only lines are read")
    lines = piece.find("Lines")
    if lines is None:
        connectivity, offsets = np.empty(0, dtype=np.int64), np.empty(0, dtype=np.int64)
        if n_lines:
            raise ResultFormatError(f"{path}: {n_lines} lines but no Lines section")
    else:
        connectivity, offsets = _topology(path, lines, n_lines, n_points)
    return PolyData(_points(path, piece, n_points), connectivity, offsets,
                    _fields(path, piece, "PointData", n_points), _fields(path, piece, "CellData", n_lines))
