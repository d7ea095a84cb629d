"""tessera.ConvexHull against scipy's (2D: volume is the area, area the perimeter)."""

import numpy as np
import pytest

import tessera
from conftest import edge_set, grid, uniform

scipy_spatial = pytest.importorskip("scipy.spatial")


@pytest.mark.parametrize("points", [uniform(1000, 31), grid(10), np.random.default_rng(32).normal(size=(5000, 2))],
                         ids=["uniform", "grid", "gaussian"])
def test_matches_scipy(points):
    ours, theirs = tessera.ConvexHull(points), scipy_spatial.ConvexHull(points)
    assert sorted(ours.vertices.tolist()) == sorted(theirs.vertices.tolist())
    assert edge_set(ours.simplices) == edge_set(theirs.simplices)
    assert ours.volume == pytest.approx(theirs.volume, rel=1e-12)
    assert ours.area == pytest.approx(theirs.area, rel=1e-12)
    # Counter-clockwise, as scipy documents for 2D.
    v = points[ours.vertices]
    w = np.roll(v, -1, axis=0)
    assert 0.5 * np.sum(v[:, 0] * w[:, 1] - w[:, 0] * v[:, 1]) > 0
    # Equations: outward unit normals; every point inside.
    assert np.allclose(np.hypot(*ours.equations[:, :2].T), 1.0)
    assert np.all(points @ ours.equations[:, :2].T + ours.equations[:, 2] <= 1e-12)
    # neighbors[k, j] is the facet opposite simplices[k, j].
    for k, (a, b) in enumerate(ours.simplices):
        assert a in ours.simplices[ours.neighbors[k, 1]] and b in ours.simplices[ours.neighbors[k, 0]]


def test_points_on_hull_edges_are_not_vertices():
    square = np.array([[0, 0], [2, 0], [2, 2], [0, 2], [1, 0], [2, 1], [1, 1]], dtype=float)
    hull = tessera.ConvexHull(square)
    assert sorted(hull.vertices.tolist()) == [0, 1, 2, 3]
    assert hull.volume == 4.0 and hull.area == 8.0


def test_degenerate_hulls():
    line = tessera.ConvexHull([[0, 0], [1, 1], [3, 3], [2, 2]])
    assert sorted(line.vertices.tolist()) == [0, 2]
    assert line.volume == 0.0 and line.area == pytest.approx(2 * np.hypot(3, 3))
    point = tessera.ConvexHull([[1, 1], [1, 1]])
    assert point.vertices.tolist() == [0] and point.simplices.shape == (0, 2)
    assert point.volume == 0.0 and point.area == 0.0
