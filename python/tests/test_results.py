"""The result readers on small hand-written files: what they read, and the
malformed files they refuse instead of returning garbage."""
import numpy as np
import pytest

from mmale.errors import ResultFormatError
from mmale.results import read_history, read_pvd, read_table, read_vtp, read_vtu

VTU = """<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
<UnstructuredGrid><Piece NumberOfPoints="5" NumberOfCells="2">
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
0 0 0  1 0 0  1 1 0  0 1 0  2 0.5 0
</DataArray></Points>
<Cells>
<DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3 1 4 2</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">{offsets}</DataArray>
<DataArray type="UInt8" Name="types" format="ascii">9 5</DataArray>
</Cells>
<PointData><DataArray type="Float64" Name="velocity" NumberOfComponents="3" format="{format}">
0 0 0 1 0 0 1 1 0 0 1 0 2 0 0</DataArray></PointData>
<CellData>
<DataArray type="Float64" Name="pressure" NumberOfComponents="1" format="ascii">1.5e5 nan</DataArray>
<DataArray type="Float64" Name="stress" NumberOfComponents="4" format="ascii">{stress}</DataArray>
</CellData>
</Piece></UnstructuredGrid></VTKFile>
"""
STRESS = "-1 -2 -3 0.5 -4 -5 -6 0.25"


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_vtu_is_read(tmp_path):
    grid = read_vtu(write(tmp_path, "a.vtu", VTU.format(offsets="4 7", format="ascii", stress=STRESS)))
    assert grid.points.shape == (5, 3) and grid.points[4, 1] == 0.5
    np.testing.assert_array_equal(grid.cell(0), [0, 1, 2, 3])
    np.testing.assert_array_equal(grid.cell(1), [1, 4, 2])
    np.testing.assert_array_equal(grid.types, [9, 5])
    assert grid.point_data["velocity"].shape == (5, 3)
    assert grid.cell_data["pressure"][0] == 1.5e5 and np.isnan(grid.cell_data["pressure"][1])
    np.testing.assert_array_equal(grid.cell_data["stress"][1], [-4, -5, -6, 0.25])


@pytest.mark.parametrize("offsets, data_format, stress, problem", [
    ("4 7", "binary", STRESS, "only ascii is read"),
    ("4 7", "ascii", STRESS + " 1", "has 9 values, expected 2 x 4"),
    ("4 8", "ascii", STRESS, "offsets do not describe the connectivity"),
    ("4", "ascii", STRESS, "offsets do not describe the connectivity"),
])
def test_malformed_vtu_is_refused(tmp_path, offsets, data_format, stress, problem):
    path = write(tmp_path, "bad.vtu", VTU.format(offsets=offsets, format=data_format, stress=stress))
    with pytest.raises(ResultFormatError, match=problem):
        read_vtu(path)


def test_vtu_point_number_out_of_range(tmp_path):
    text = VTU.format(offsets="4 7", format="ascii", stress=STRESS).replace("0 1 2 3 1 4 2", "0 1 2 3 1 5 2")
    with pytest.raises(ResultFormatError, match="point number is out of range"):
        read_vtu(write(tmp_path, "bad.vtu", text))


def test_vtp_segments(tmp_path):
    text = """<VTKFile type="PolyData"><PolyData>
<Piece NumberOfPoints="4" NumberOfVerts="0" NumberOfLines="2" NumberOfStrips="0" NumberOfPolys="0">
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">0 0 0 1 1 0 2 0 0 3 1 0</DataArray></Points>
<Lines><DataArray type="Int64" Name="connectivity" format="ascii">0 1 3 2</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">2 4</DataArray></Lines>
<CellData><DataArray type="Int32" Name="material" format="ascii">1 0</DataArray></CellData>
</Piece></PolyData></VTKFile>"""
    lines = read_vtp(write(tmp_path, "a.vtp", text))
    np.testing.assert_array_equal(lines.segments()[1], [[3, 1, 0], [2, 0, 0]])
    np.testing.assert_array_equal(lines.cell_data["material"], [1, 0])
    assert lines.cell_data["material"].dtype == np.int64
    with pytest.raises(ResultFormatError, match="NumberOfPolys is not 0"):
        read_vtp(write(tmp_path, "b.vtp", text.replace('NumberOfPolys="0"', 'NumberOfPolys="1"')))
    with pytest.raises(ResultFormatError, match="not a VTK PolyData file"):
        read_vtp(write(tmp_path, "c.vtu", VTU.format(offsets="4 7", format="ascii", stress=STRESS)))


def test_pvd(tmp_path):
    path = write(tmp_path, "case.pvd", """<?xml version="1.0"?>
<VTKFile type="Collection" version="0.1"><Collection>
<DataSet timestep="0" group="" part="0" file="case_0000.vtu"/>
<DataSet timestep="0" group="" part="1" file="case_interfaces_0000.vtp"/>
<DataSet timestep="2.5" group="" part="0" file="case_0001.vtu"/>
</Collection></VTKFile>""")
    collection = read_pvd(path)
    assert collection.times() == [0.0, 2.5] and collection.times(1) == [0.0]
    assert collection.paths(1) == [tmp_path / "case_interfaces_0000.vtp"]
    with pytest.raises(ResultFormatError, match="DataSet"):
        read_pvd(write(tmp_path, "bad.pvd", '<VTKFile type="Collection"><Collection><DataSet part="0" '
                                            'file="x.vtu"/></Collection></VTKFile>'))
    with pytest.raises(ResultFormatError, match="not XML"):
        read_pvd(write(tmp_path, "broken.pvd", "<VTKFile"))


def test_tables(tmp_path):
    table = read_history(write(tmp_path, "history.csv", "time,u_top,quality_min\n0,0,1\n0.5,-1e-3,nan\n"))
    assert list(table) == ["time", "u_top", "quality_min"]
    np.testing.assert_array_equal(table["u_top"], [0.0, -1e-3])
    assert np.isnan(table["quality_min"][1])
    with pytest.raises(ResultFormatError, match=r"history.csv:3: 2 fields, the header has 3"):
        read_table(write(tmp_path, "history.csv", "time,a,b\n0,1,2\n1,2\n"))
    with pytest.raises(ResultFormatError, match=r":2: could not convert"):
        read_table(write(tmp_path, "t.csv", "time,a\n0,x\n"))
    with pytest.raises(ResultFormatError, match="not 'time'"):
        read_history(write(tmp_path, "h.csv", "t,a\n0,1\n"))
    with pytest.raises(ResultFormatError, match="repeated column names"):
        read_table(write(tmp_path, "r.csv", "a,a\n0,1\n"))
