"""tessera.Voronoi: scipy's diagram on general-position input, and the clipped cells."""

import numpy as np
import pytest

import tessera
from conftest import edge_set, grid, lattice_circle, uniform

scipy_spatial = pytest.importorskip("scipy.spatial")


def polygon_area(xy):
    x, y = xy[:, 0], xy[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def test_diagram_matches_scipy():
    p = uniform(2000, 21)
    ours, theirs = tessera.Voronoi(p), scipy_spatial.Voronoi(p)
    assert edge_set(ours.ridge_points) == edge_set(theirs.ridge_points)
    assert ours.ridge_points.shape == ours.ridge_vertices.shape == (len(theirs.ridge_points), 2)

    def ridges(vor):
        out = {}
        for (a, b), vs in zip(np.asarray(vor.ridge_points).tolist(), vor.ridge_vertices):
            ends = sorted((tuple(np.round(vor.vertices[v], 9)) if v >= 0 else (np.inf,)) for v in vs)
            out[(min(a, b), max(a, b))] = ends
        return out

    assert ridges(ours) == ridges(theirs)
    # Regions: the same Voronoi vertices (by position), unbounded exactly when scipy's are.
    for i in range(0, 2000, 13):
        mine, scipys = ours.regions[ours.point_region[i]], theirs.regions[theirs.point_region[i]]
        assert (-1 in mine) == (-1 in scipys)
        key = lambda vor, region: sorted(tuple(np.round(vor.vertices[v], 9)) for v in region if v >= 0)
        assert key(ours, mine) == key(theirs, scipys)


def test_regions_are_counter_clockwise_polygons():
    p = uniform(500, 22)
    vor = tessera.Voronoi(p, clip=(-1, -1, 2, 2))
    for i, region in enumerate(vor.regions):
        if -1 in region:
            continue
        area = polygon_area(vor.vertices[region])
        assert area > 0
        # A bounded cell inside the clip box is its own clipped cell.
        if np.all(np.abs(vor.vertices[region] - 0.5) < 1.5):
            assert area == pytest.approx(vor.areas[i], rel=1e-9)


@pytest.mark.parametrize("points", [uniform(3000, 23), grid(40) / 39, lattice_circle() / 50 + 0.5,
                                    np.vstack([uniform(200, 24), uniform(200, 24)])],
                         ids=["uniform", "grid", "lattice-circle", "duplicated"])
def test_clipped_areas_sum_to_the_box(points):
    box = (-0.1, -0.2, 1.3, 1.1)
    vor = tessera.Voronoi(points, clip=box)
    distinct = vor.point_region == np.arange(len(points))
    assert vor.areas[distinct].sum() == pytest.approx(1.4 * 1.3, rel=1e-12)
    assert vor.areas.shape == (len(points),) and vor.centroids.shape == (len(points), 2)
    assert len(vor.cells) == len(points)
    for i in range(0, len(points), 17):
        cell = vor.cells[i]
        assert cell.shape[1] == 2
        assert polygon_area(cell) == pytest.approx(vor.areas[i], rel=1e-9, abs=1e-15)
        assert np.all(cell >= np.array(box[:2]) - 1e-12) and np.all(cell <= np.array(box[2:]) + 1e-12)


def test_clip_to_a_convex_polygon():
    p = uniform(2000, 25)
    t = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    polygon = np.column_stack([0.5 + 0.6 * np.cos(t), 0.5 + 0.6 * np.sin(t)])
    vor = tessera.Voronoi(p, clip=polygon)
    assert vor.areas.sum() == pytest.approx(polygon_area(polygon), rel=1e-12)


def test_neighbors_of_are_symmetric_and_are_delaunay_edges():
    p = uniform(1000, 26)
    vor = tessera.Voronoi(p, clip=(0, 0, 1, 1))
    tri = tessera.Delaunay(p)
    edges = edge_set(np.vstack([tri.simplices[:, [0, 1]], tri.simplices[:, [1, 2]], tri.simplices[:, [2, 0]]]))
    for i in range(1000):
        for j in vor.neighbors_of(i):
            assert i in vor.neighbors_of(j)
            assert (min(i, j), max(i, j)) in edges
    with pytest.raises(ValueError, match="no point 1000"):
        vor.neighbors_of(1000)


def test_centroids_inside_their_cells():
    p = uniform(500, 27)
    vor = tessera.Voronoi(p, clip=(0, 0, 1, 1))
    for i in range(500):
        cell = vor.cells[i]
        c = vor.centroids[i]
        edges = np.roll(cell, -1, axis=0) - cell
        cross = edges[:, 0] * (c[1] - cell[:, 1]) - edges[:, 1] * (c[0] - cell[:, 0])
        assert np.all(cross >= -1e-12)


def test_duplicates_share_their_cell():
    base = uniform(100, 28)
    p = np.vstack([base, base[[5]]])
    vor = tessera.Voronoi(p, clip=(0, 0, 1, 1))
    assert vor.point_region[100] == 5
    assert np.array_equal(vor.cells[100], vor.cells[5]) and vor.areas[100] == vor.areas[5]


def test_collinear_points_give_slabs():
    p = np.column_stack([np.arange(5.0), np.zeros(5)])
    vor = tessera.Voronoi(p, clip=(-1, -1, 5, 1))
    assert vor.vertices.shape == (0, 2)
    assert edge_set(vor.ridge_points) == {(0, 1), (1, 2), (2, 3), (3, 4)}
    assert np.all(vor.ridge_vertices == -1)
    assert vor.areas.tolist() == pytest.approx([3.0, 2.0, 2.0, 2.0, 3.0])
    assert all(region == [-1] for region in vor.regions)


def test_ridge_dict_and_directions():
    p = uniform(200, 29)
    vor = tessera.Voronoi(p)
    ridges = vor.ridge_dict
    assert len(ridges) == len(vor.ridge_points)
    rays = (vor.ridge_vertices[:, 1] == -1)
    assert np.allclose(np.hypot(*vor.ridge_directions[rays].T), 1.0)
    assert np.all(vor.ridge_directions[~rays] == 0.0)


def test_cells_need_clip():
    vor = tessera.Voronoi(uniform(10, 30))
    with pytest.raises(ValueError, match="clip"):
        vor.areas
