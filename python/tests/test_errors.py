"""Bad input raises ValueError naming what and where; nothing crashes."""

import numpy as np
import pytest

import tessera
from conftest import uniform


@pytest.mark.parametrize("cls", [tessera.Delaunay, tessera.Voronoi, tessera.ConvexHull])
def test_not_finite_names_the_entry(cls):
    for bad, where in [(np.nan, r"points\[7, 1\]"), (np.inf, r"points\[7, 1\]"), (-np.inf, r"points\[7, 1\]")]:
        p = uniform(10, 1)
        p[7, 1] = bad
        with pytest.raises(ValueError, match=where + ".*not a finite number"):
            cls(p)


def test_out_of_range_names_the_entry():
    p = uniform(10, 2)
    p[4, 0] = 1e-200
    with pytest.raises(ValueError, match=r"points\[4, 0\].*too small"):
        tessera.Delaunay(p)


@pytest.mark.parametrize("points", [np.zeros(6), np.zeros((4, 1)), np.zeros((4, 4)), np.zeros((2, 2, 2)),
                                    [[0, 1], [2]], "abc", [["a", "b"]], None])
def test_wrong_shapes_and_types(points):
    with pytest.raises(ValueError):
        tessera.Delaunay(points)


def test_three_dimensional_voronoi_has_cells_not_ridges():
    # 3D Voronoi gives clipped cells (test_voronoi3.py); scipy's ridges are 2D only.
    vor = tessera.Voronoi(np.random.default_rng(6).random((10, 3)))
    with pytest.raises(NotImplementedError, match="3D"):
        vor.ridge_points
    with pytest.raises(ValueError, match="clip must be a box"):
        tessera.Voronoi(np.zeros((10, 3)), clip=(0, 0, 1, 1))
    with pytest.raises(ValueError, match="empty box"):
        tessera.Voronoi(np.zeros((10, 3)), clip=(0, 0, 0, 1, -1, 1))
    with pytest.raises(ValueError, match="finite"):
        tessera.Voronoi(np.zeros((10, 3)), clip=(0, 0, 0, 1, np.nan, 1))
    with pytest.raises(ValueError, match="threads"):
        tessera.Voronoi(np.zeros((10, 3)), threads=-1)


def test_queries():
    tri = tessera.Delaunay(uniform(100, 3))
    with pytest.raises(ValueError, match=r"xi\[2, 0\].*not a finite"):
        tri.find_simplex([[0.5, 0.5], [0.1, 0.1], [np.nan, 0.2]])
    with pytest.raises(ValueError, match=r"xi\[1, 0\].*with the triangulation's points"):
        tri.find_simplex([[0.5, 0.5], [1e300, 0.5]])
    with pytest.raises(ValueError, match=r"shape"):
        tri.find_simplex(np.zeros((4, 3)))
    with pytest.raises(ValueError, match=r"xi\[0, 0\]"):
        tri.nearest_vertex([[1e300, 0.5]])
    with pytest.raises(ValueError, match=r"xi\[0, 1\]"):
        tri.nearest_vertex([0.5, np.inf])
    with pytest.raises(ValueError, match="k must be"):
        tri.nearest_vertices([0.5, 0.5], -1)


def test_dynamic_operations():
    tri = tessera.Delaunay(uniform(10, 4))
    with pytest.raises(ValueError, match="no point 10 to remove"):
        tri.remove(10)
    with pytest.raises(ValueError, match="no point -1 to remove"):
        tri.remove(-1)
    with pytest.raises(TypeError):
        tri.remove(1.5)
    tri.remove(np.int64(3))
    with pytest.raises(ValueError, match="point 3 is already removed"):
        tri.remove(3)
    with pytest.raises(ValueError, match="point 3 is removed"):
        tri.move(3, 0.5, 0.5)
    with pytest.raises(ValueError, match="not a finite"):
        tri.move(4, np.nan, 0.5)
    with pytest.raises(ValueError, match=r"points\[1, 0\]"):
        tri.add_points([[0.5, 0.5], [np.nan, 0.5]])
    with pytest.raises(ValueError, match="shape"):
        tri.add_points([[0.5, 0.5, 0.5]])
    assert tri.validate() == []
    vor = tessera.Voronoi(uniform(10, 5))
    with pytest.raises(ValueError, match="cannot be changed"):
        vor.delaunay.remove(1)


def test_clip_regions():
    p = uniform(10, 6)
    for clip, message in [((0, 0, 1), "box"), ((1, 0, 0, 1), "empty box"), ((0, 0, np.nan, 1), "finite"),
                          ([[0, 0], [0, 1], [1, 0]], "convex and counter-clockwise"),
                          ([[0, 0], [1, 0], [2, 0], [1, 1]], "strictly convex"), ("x", "float64")]:
        with pytest.raises(ValueError, match=message):
            tessera.Voronoi(p, clip=clip)


def test_options():
    with pytest.raises(ValueError, match="unknown algorithm"):
        tessera.Delaunay(uniform(5, 7), algorithm="qhull")
    with pytest.raises(NotImplementedError, match="furthest_site"):
        tessera.Delaunay(uniform(5, 7), furthest_site=True)
    # Accepted for scipy's signature, and without effect.
    assert tessera.Delaunay(uniform(5, 7), incremental=True, qhull_options="Qbb Qc Qz").validate() == []


def test_version_is_the_projects():
    # One version: CMakeLists.txt's project() gives it to the extension.
    import pathlib
    import re
    cmake = (pathlib.Path(__file__).resolve().parents[2] / "CMakeLists.txt").read_text()
    assert tessera.__version__ == re.search(r"project\(Tessera VERSION ([0-9.]+)", cmake).group(1)
