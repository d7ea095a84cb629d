"""Proximity graphs and the largest empty circle from Python: the chain of inclusions, the tree
weight against scipy's minimum spanning tree of the complete graph, 3D, and errors."""
import numpy as np
import pytest
import scipy.sparse.csgraph
import scipy.spatial

import tessera


def edge_set(e):
    return {tuple(sorted(map(int, row))) for row in e}


@pytest.mark.parametrize("dim", [2, 3])
def test_chain_and_tree_weight(dim):
    rng = np.random.default_rng(dim)
    points = rng.random((300, dim))
    graphs = {kind: edge_set(tessera.proximity_graph(points, kind)) for kind in ["nng", "emst", "rng", "gabriel", "delaunay"]}
    assert graphs["nng"] <= graphs["emst"] <= graphs["rng"] <= graphs["gabriel"] <= graphs["delaunay"]
    mst = tessera.proximity_graph(points, "emst")
    assert mst.shape == (299, 2) and mst.dtype == np.int32
    ours = sum(np.linalg.norm(points[a] - points[b]) for a, b in mst)
    reference = scipy.sparse.csgraph.minimum_spanning_tree(scipy.spatial.distance_matrix(points, points)).sum()
    assert ours == pytest.approx(reference, rel=1e-12)
    knn = tessera.proximity_graph(points, "knn", k=3)
    assert len(edge_set(knn)) == len(knn)


def test_grid_ties_and_largest_empty_circle():
    grid = np.array([(x, y) for x in range(10) for y in range(10)], dtype=float)
    mst = tessera.proximity_graph(grid, "emst")
    assert len(mst) == 99
    assert np.allclose(np.linalg.norm(grid[mst[:, 0]] - grid[mst[:, 1]], axis=1), 1.0)
    center, radius, sites = tessera.largest_empty_circle(grid)
    assert radius == pytest.approx(np.sqrt(0.5), rel=1e-14)
    assert len(sites) == 3
    # An obtuse triangle: on the long side, where the bisector of (0, 0) and (5, 1) meets it.
    center, radius, sites = tessera.largest_empty_circle([[0, 0], [10, 0], [5, 1]])
    assert radius == pytest.approx(2.6, rel=1e-14) and center[1] == pytest.approx(0.0, abs=1e-15)
    assert len(sites) == 2


def test_largest_empty_sphere():
    # The cube's corners: the sphere through all eight, centerd in the middle.
    cube = np.array([(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
    center, radius, sites = tessera.largest_empty_circle(cube)
    assert np.allclose(center, 0.5, atol=1e-15) and radius == pytest.approx(np.sqrt(0.75), rel=1e-14)
    assert len(sites) == 4
    rng = np.random.default_rng(3)
    points = rng.random((500, 3))
    center, radius, sites = tessera.largest_empty_circle(points)
    distances = np.linalg.norm(points - center, axis=1)
    assert distances.min() == pytest.approx(radius, rel=1e-12)
    assert np.allclose(distances[sites], radius, rtol=1e-9)
    with pytest.raises(ValueError, match="shape"):
        tessera.largest_empty_circle(np.zeros((3, 4)))


def test_errors():
    with pytest.raises(ValueError, match="kind"):
        tessera.proximity_graph(np.random.default_rng(0).random((10, 2)), "mst")
    with pytest.raises(ValueError, match=r"points\[1, 0\]"):
        tessera.proximity_graph([[0, 0], [np.nan, 1], [1, 1]])
    with pytest.raises(ValueError, match="shape"):
        tessera.proximity_graph(np.zeros((5, 4)))
