"""Reads a VTU file as ParaView would need it: well-formed XML, one cell
type and offset per cell, and the named cell field with values in [0, 1].
usage: check_vtu.py FILE N_CELLS FIELD"""
import sys
import xml.etree.ElementTree as ET

path, n_cells, field = sys.argv[1], int(sys.argv[2]), sys.argv[3]
piece = ET.parse(path).getroot().find("UnstructuredGrid/Piece")
assert int(piece.get("NumberOfCells")) == n_cells, "wrong cell count"
arrays = {a.get("Name"): a.text.split() for a in piece.iter("DataArray") if a.get("Name")}
assert len(arrays["offsets"]) == n_cells and len(arrays["types"]) == n_cells
values = [float(v) for v in arrays[field]]
assert len(values) == n_cells, "field size"
assert all(0.0 <= v <= 1.0 for v in values), "fraction outside [0, 1]"
assert 0.0 < sum(values) < n_cells, "no interface in the field"
print(f"{path}: {n_cells} cells, {field} in [0, 1], sum {sum(values):.6f}")
