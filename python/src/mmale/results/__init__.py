"""Readers of the result files of mmale and mixture-element-test into numpy
arrays (independent of the programs; standard library and numpy only)."""
from .pvd import Collection, DataSet, read_pvd
from .table import Table, read_history, read_table
from .vtk import PolyData, UnstructuredGrid, read_vtp, read_vtu

__all__ = ["Collection", "DataSet", "PolyData", "Table", "UnstructuredGrid", "read_history", "read_pvd",
           "read_table", "read_vtp", "read_vtu"]
