"""PVD collections (VTK XML "Collection") as mmale writes them: one
DataSet per output time and part (0: the mesh VTU, 1: the interface VTP)."""
from __future__ import annotations

import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path
from typing import List, Union

from ..errors import ResultFormatError


@dataclass(frozen=True)
class DataSet:
    """One entry: output time [s], part number and the file (resolved
    against the PVD's directory)."""

    time: float
    part: int
    path: Path


class Collection(List[DataSet]):
    """The entries of a PVD file, in file order."""

    def times(self, part: int = 0) -> list[float]:
        """The output times [s] of a part."""
        return [entry.time for entry in self if entry.part == part]

    def paths(self, part: int = 0) -> list[Path]:
        """The files of a part, by output time."""
        return [entry.path for entry in self if entry.part == part]


def read_pvd(path: Union[str, Path]) -> Collection:
    """Reads a PVD file; anything but a VTKFile of type Collection with
    DataSet entries (timestep, part, file) raises ResultFormatError."""
    path = Path(path)
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as error:
        raise ResultFormatError(f"{path}: not XML: {error}") from None
    collection = root.find("Collection")
    if root.tag != "VTKFile" or root.get("type") != "Collection" or collection is None:
        raise ResultFormatError(f"{path}: not a VTK Collection (PVD) file")
    entries = Collection()
    for item in collection.findall("DataSet"):
        try:
            entries.append(DataSet(float(item.attrib["timestep"]), int(item.get("part", "0")),
                                   path.parent / item.attrib["file"]))
        except (KeyError, ValueError) as error:
            raise ResultFormatError(f"{path}: DataSet {item.attrib}: {error!r}") from None
    return entries
