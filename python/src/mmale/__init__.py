"""Python interface of the mmale project over its installed C libraries and
programs.

- mmale.vof: libvof (volume of fluid on unstructured 2D meshes);
- mmale.mixture: libmixture (mixture rules' element step and constitutive
  models) and the installed element-test driver;
- mmale.case: runs the installed solver ``mmale`` on a case file;
- mmale.results: reads mmale's PVD, VTU, VTP and CSV files into numpy arrays.

Importing ``mmale`` itself loads no library: mmale.vof and mmale.mixture
load theirs when imported. Units are SI where the libraries fix them; stress
components are {xx, yy, zz, xy}, positive in tension (eq. 3 of Aubram,
Savidis & Rackwitz 2015), pressures positive in compression.
"""

__version__ = "0.1.0"
