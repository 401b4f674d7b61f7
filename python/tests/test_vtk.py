# SPDX-License-Identifier: GPL-3.0-or-later
"""The VTK files of a run (output.vtk, docs/vtk.md) opened with VTK's own reader (python3-vtk9):
the counts the geometry implies, every cell's faces turning outwards (VTK's own face lists), the
volumes of the rail (the 60E1 section's documented area times the field line's length), the band
RMS arrays the roots of the run's field, and the animation's frames as the .pvd lists them.
(tests/output/test_vtk.cpp reads the files back without VTK.)"""
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from conftest import SHORT_FLAT  # noqa: F401  (the shortened case of flat_run)

vtk = pytest.importorskip("vtk", reason="VTK's Python bindings (Debian: python3-vtk9) are not installed: "
                                        "the VTK files are checked by tests/output/test_vtk.cpp only")
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

SECTION_VERTICES = 18        # the simplified 60E1 polygon (docs/bem2d.md)
AREA_60E1_M2 = 76.74e-4      # its area (docs/bem2d.md; EN 13674-1: 76.70 cm^2)
WHEEL_SEGMENTS = 36
RAILS = 2                    # sound.both_rails = true (the default)
RAIL, SLEEPER, WHEEL = 0, 1, 2


def read_vtu(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    assert reader.GetErrorCode() == 0, path
    return reader.GetOutput()


def point_array(grid, name):
    a = grid.GetPointData().GetArray(name)
    assert a is not None, f"no point array {name}"
    return vtk_to_numpy(a)


@pytest.fixture(scope="module")
def flat_folder(flat_run, tmp_path_factory):
    folder = tmp_path_factory.mktemp("vtk_flat")
    flat_run.write(folder)
    return folder


@pytest.fixture(scope="module")
def flat_grid(flat_folder):
    return read_vtu(flat_folder / "vibration.vtu")


def test_counts_are_those_of_the_geometry(flat_run, flat_grid):
    f = flat_run.field
    rail, sleepers, wheels = len(f.rail_x_m), len(f.sleeper_x_m), f.wheel_ms.shape[0]
    assert flat_grid.GetNumberOfPoints() == RAILS * (rail * SECTION_VERTICES + 8 * sleepers +
                                                     wheels * (2 + 2 * WHEEL_SEGMENTS))
    assert flat_grid.GetNumberOfCells() == RAILS * ((rail - 1) * (SECTION_VERTICES - 2) + sleepers +
                                                    wheels * WHEEL_SEGMENTS)
    types = {flat_grid.GetCellType(i) for i in range(flat_grid.GetNumberOfCells())}
    assert types == {vtk.VTK_WEDGE, vtk.VTK_HEXAHEDRON}


def cell_volumes(grid):
    sizes = vtk.vtkCellSizeFilter()
    sizes.SetInputData(grid)
    sizes.Update()
    return vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Volume"))


def test_cell_volumes_are_positive_and_the_rails_that_of_the_section(flat_run, flat_grid):
    volume = cell_volumes(flat_grid)
    component = vtk_to_numpy(flat_grid.GetCellData().GetArray("component"))
    assert volume.min() > 0
    x = np.asarray(flat_run.field.rail_x_m)
    length = x[-1] - x[0]
    assert volume[component == RAIL].sum() == pytest.approx(RAILS * AREA_60E1_M2 * length, rel=1e-3)
    rail_x = vtk_to_numpy(flat_grid.GetPoints().GetData())[point_array(flat_grid, "component") == RAIL, 0]
    assert rail_x.max() - rail_x.min() == pytest.approx(length, rel=1e-12)


def test_every_face_turns_outwards(flat_grid):
    """VTK's own faces of each cell: the normal of each (right-hand rule) points away from the cell."""
    points = vtk_to_numpy(flat_grid.GetPoints().GetData())
    for c in range(flat_grid.GetNumberOfCells()):
        cell = flat_grid.GetCell(c)
        ids = [cell.GetPointId(i) for i in range(cell.GetNumberOfPoints())]
        centre = points[ids].mean(axis=0)
        for k in range(cell.GetNumberOfFaces()):
            face = cell.GetFace(k)
            p = points[[face.GetPointId(i) for i in range(face.GetNumberOfPoints())]]
            normal = np.cross(p[1] - p[0], p[2] - p[0])
            assert np.dot(normal, p.mean(axis=0) - centre) > 0, (c, k)


def test_band_rms_are_the_roots_of_the_fields_mean_squares(flat_run, flat_grid):
    f = flat_run.field
    component = point_array(flat_grid, "component")
    entity = point_array(flat_grid, "field_point")
    rail = component == RAIL
    total = np.zeros(flat_grid.GetNumberOfPoints())
    for b, label in enumerate(f.band_labels):
        values = point_array(flat_grid, f"v_rms_m_per_s_{label}Hz")
        np.testing.assert_allclose(values[rail], np.sqrt(f.rail_ms[entity[rail], b]), rtol=1e-12)
        sleeper = component == SLEEPER
        np.testing.assert_allclose(values[sleeper], np.sqrt(f.sleeper_ms[entity[sleeper], b]), rtol=1e-12)
        total += values ** 2
    overall = point_array(flat_grid, "v_rms_m_per_s_overall")
    np.testing.assert_allclose(overall ** 2, total, rtol=1e-12)
    np.testing.assert_allclose(overall[rail] ** 2, f.rail_ms[entity[rail]].sum(axis=1), rtol=1e-12)


def test_the_animation_is_the_pvd_of_its_frames(flat_run, flat_folder, flat_grid):
    collection = ET.parse(flat_folder / "vibration.pvd").getroot()
    assert collection.get("type") == "Collection"
    sets = collection.find("Collection").findall("DataSet")
    assert len(sets) == 50                                       # output.vtk_frames
    times = [float(s.get("timestep")) for s in sets]
    assert times == sorted(times)
    duration = flat_run.solution.steps * flat_run.solution.dt_s
    assert times[-1] - times[0] == pytest.approx(duration, rel=0.02)
    for s in (sets[0], sets[len(sets) // 2], sets[-1]):
        grid = read_vtu(flat_folder / s.get("file"))
        assert grid.GetNumberOfPoints() == flat_grid.GetNumberOfPoints()
        assert grid.GetPointData().GetVectors().GetName() == "displacement_m"
        u = point_array(grid, "displacement_m")
        assert u.shape == (grid.GetNumberOfPoints(), 3)
        assert not u[:, :2].any()                               # vertical motion only
    first = point_array(read_vtu(flat_folder / sets[0].get("file")), "displacement_m")
    assert not first.any()                                       # from the run's start
    last = point_array(read_vtu(flat_folder / sets[-1].get("file")), "displacement_m")
    assert np.abs(last[:, 2]).max() > 1e-6                       # the rail has moved under the wheel


def test_a_frequency_domain_run_has_the_bands_without_an_animation(urban_frequency_run, tmp_path):
    files = urban_frequency_run.write(tmp_path)
    assert "vibration.vtu" in files and "vibration.pvd" not in files
    grid = read_vtu(tmp_path / "vibration.vtu")
    f = urban_frequency_run.field
    entity = point_array(grid, "field_point")
    rail = point_array(grid, "component") == RAIL
    label = f.band_labels[len(f.band_labels) // 2]
    np.testing.assert_allclose(point_array(grid, f"v_rms_m_per_s_{label}Hz")[rail],
                               np.sqrt(f.rail_ms[entity[rail], f.band_labels.index(label)]), rtol=1e-12)
    assert min(cell_volumes(grid)) > 0
    assert math.isfinite(point_array(grid, "v_rms_m_per_s_overall").max())
