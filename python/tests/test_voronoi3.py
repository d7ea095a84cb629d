"""tessera.Voronoi on (n, 3) points: the cells clipped to a box, checked by their geometry and
against scipy's diagram for the cells away from the box."""

import numpy as np
import pytest

import tessera

scipy_spatial = pytest.importorskip("scipy.spatial")

BOX = (-0.1, -0.2, 0.0, 1.2, 1.1, 1.3)
BOX_VOLUME = 1.3 * 1.3 * 1.3


def uniform3(n, seed):
    return np.random.default_rng(seed).random((n, 3))


def grid3(k):
    x, y, z = np.meshgrid(*(np.arange(k, dtype=float),) * 3, indexing="ij")
    return np.column_stack([x.ravel(), y.ravel(), z.ravel()])


def measured_volume(vor, i):
    """The volume of cell i from its faces (divergence theorem, fans from the first vertex of
    each face, tetrahedra from the cell's first vertex): independent of the library's sums."""
    cell = vor.cells[i]
    loops, _ = vor.faces_of(i)
    o = cell[0]
    total = 0.0
    for loop in loops:
        p = cell[loop] - o
        a = p[0]
        for b, c in zip(p[1:-1], p[2:]):
            total += np.dot(a, np.cross(b, c)) / 6.0
    return total


@pytest.mark.parametrize("points", [uniform3(3000, 31), grid3(9) / 8, np.vstack([uniform3(300, 32)] * 2)],
                         ids=["uniform", "grid", "duplicated"])
def test_volumes_partition_the_box(points):
    vor = tessera.Voronoi(points, clip=BOX)
    n = len(points)
    distinct = vor.point_region == np.arange(n)
    assert vor.volumes.shape == (n,) and vor.centroids.shape == (n, 3) and len(vor.cells) == n
    assert vor.volumes[distinct].sum() == pytest.approx(BOX_VOLUME, rel=1e-12)
    lo, hi = np.array(BOX[:3]), np.array(BOX[3:])
    for i in range(0, n, 23):
        cell = vor.cells[i]
        assert cell.shape[1] == 3
        assert np.all(cell >= lo - 1e-12) and np.all(cell <= hi + 1e-12)
        assert measured_volume(vor, i) == pytest.approx(vor.volumes[i], rel=1e-9)
        # Cell vertices are no nearer to another site than to their own (Voronoi property).
        d = np.linalg.norm(cell[:, None, :] - points[None, :, :], axis=2)
        assert np.all(np.linalg.norm(cell - points[i], axis=1) <= d.min(axis=1) + 1e-9)


def test_default_box_is_the_grown_bounding_box():
    p = uniform3(500, 33) * [2.0, 1.0, 0.5]
    vor = tessera.Voronoi(p)
    lo, hi = p.min(axis=0), p.max(axis=0)
    margin = 0.1 * np.max(hi - lo)
    assert np.allclose(vor.clip, np.concatenate([lo - margin, hi + margin]))
    assert vor.volumes.sum() == pytest.approx(np.prod(hi - lo + 2 * margin), rel=1e-12)
    single = tessera.Voronoi([[1.0, 2.0, 3.0]])
    assert single.volumes[0] == pytest.approx(0.6 ** 3, rel=1e-12)  # margin 0.1 * max(|x|, 1)


def test_grid_cells_are_unit_cubes():
    p = grid3(6)
    vor = tessera.Voronoi(p, clip=(-0.5, -0.5, -0.5, 5.5, 5.5, 5.5))
    assert np.allclose(vor.volumes, 1.0, rtol=1e-13)
    for i in range(len(p)):
        loops, across = vor.faces_of(i)
        assert len(loops) == 6 and all(len(loop) == 4 for loop in loops)
        expected = [j for j in range(len(p)) if np.sum(np.abs(p[j] - p[i])) == 1.0]
        assert vor.neighbors_of(i).tolist() == expected
        assert sorted(across[across < 0].tolist() + expected) == sorted(across.tolist())


def test_neighbours_are_symmetric():
    p = uniform3(2000, 34)
    vor = tessera.Voronoi(p, clip=(0, 0, 0, 1, 1, 1))
    pairs = set()
    for i in range(len(p)):
        nb = vor.neighbors_of(i)
        assert np.all(np.diff(nb) > 0) and i not in nb.tolist()
        pairs.update((i, int(j)) for j in nb)
    assert all((j, i) in pairs for i, j in pairs)
    with pytest.raises(ValueError, match="no point 2000"):
        vor.neighbors_of(2000)


def test_interior_cells_match_scipy():
    # A cell with no vertex near the box is the unclipped Voronoi cell: its face neighbours
    # are scipy's ridge_points partners. Compared for pairs of such points.
    p = uniform3(3000, 35)
    vor = tessera.Voronoi(p, clip=(0, 0, 0, 1, 1, 1))
    ours = {}
    interior = np.zeros(len(p), dtype=bool)
    for i in range(len(p)):
        cell = vor.cells[i]
        interior[i] = np.all(cell > 0.05) and np.all(cell < 0.95)
        ours[i] = set(vor.neighbors_of(i).tolist())
    assert interior.sum() > 1000
    theirs = scipy_spatial.Voronoi(p)
    scipy_pairs = {(min(a, b), max(a, b)) for a, b in theirs.ridge_points.tolist() if interior[a] and interior[b]}
    our_pairs = {(i, j) for i in range(len(p)) if interior[i] for j in ours[i] if interior[j] and i < j}
    assert our_pairs == scipy_pairs
    # Each interior cell has exactly scipy's neighbours (not only among interior points).
    partners = {i: set() for i in range(len(p))}
    for a, b in theirs.ridge_points.tolist():
        partners[a].add(b)
        partners[b].add(a)
    assert all(ours[i] == partners[i] for i in np.flatnonzero(interior))
    # And its volume is that of scipy's region (a convex hull of its vertices).
    for i in np.flatnonzero(interior)[:50]:
        region = theirs.regions[theirs.point_region[i]]
        assert scipy_spatial.ConvexHull(theirs.vertices[region]).volume == pytest.approx(vor.volumes[i], rel=1e-9)


def test_scipy_like_regions_from_the_cells():
    p = np.vstack([uniform3(200, 36), uniform3(200, 36)[[7]]])
    vor = tessera.Voronoi(p, clip=(0, 0, 0, 1, 1, 1))
    assert vor.point_region[200] == 7 and vor.point_region[7] == 7
    assert vor.vertices.shape == (vor.cell_offsets[-1], 3)
    for i in (0, 7, 200):
        assert np.array_equal(vor.vertices[vor.regions[vor.point_region[i]]], vor.cells[i])
    assert np.array_equal(vor.cells[200], vor.cells[7]) and vor.volumes[200] == vor.volumes[7]
    with pytest.raises(NotImplementedError):
        vor.ridge_vertices
    with pytest.raises(ValueError, match="volumes"):
        vor.areas


def test_threads_give_identical_cells():
    p = uniform3(40000, 37)
    one = tessera.Voronoi(p, clip=(0, 0, 0, 1, 1, 1), threads=1)
    two = tessera.Voronoi(p, clip=(0, 0, 0, 1, 1, 1), threads=2)
    default = tessera.Voronoi(p, clip=(0, 0, 0, 1, 1, 1))
    for other in (two, default):
        assert np.array_equal(one.volumes, other.volumes)
        assert np.array_equal(one.cell_vertices, other.cell_vertices)
        assert np.array_equal(one.cell_offsets, other.cell_offsets)
        assert all(np.array_equal(one.neighbors_of(i), other.neighbors_of(i)) for i in range(0, len(p), 7))
    # 2D: accepted, the build is sequential.
    flat = np.random.default_rng(38).random((300, 2))
    assert np.array_equal(tessera.Voronoi(flat, clip=(0, 0, 1, 1), threads=2).areas,
                          tessera.Voronoi(flat, clip=(0, 0, 1, 1)).areas)


def test_without_geometry_the_same_volumes_and_neighbours():
    """geometry=False: the volumes, centroids and neighbours alone."""
    p = np.random.default_rng(44).random((3000, 3))
    full = tessera.Voronoi(p, clip=(0, 0, 0, 1, 1, 1))
    lean = tessera.Voronoi(p, clip=(0, 0, 0, 1, 1, 1), geometry=False)
    # Without geometry the cells are assembled from circumcenters instead of cut: the same up
    # to rounding.
    assert np.allclose(full.volumes, lean.volumes, rtol=1e-9, atol=0)
    assert np.allclose(full.centroids, lean.centroids, rtol=0, atol=1e-12)
    for i in (0, 17, 2999):
        assert np.array_equal(full.neighbors_of(i), lean.neighbors_of(i))
        assert lean.faces_of(i)[0] is None
        assert np.array_equal(np.sort(full.faces_of(i)[1]), np.sort(lean.faces_of(i)[1]))  # faces in another order
    with pytest.raises(ValueError, match="geometry=False"):
        lean.cells
    with pytest.raises(ValueError, match="geometry=False"):
        lean.regions
    with pytest.raises(ValueError, match="geometry=False is for 3D"):
        tessera.Voronoi(p[:, :2], geometry=False)
