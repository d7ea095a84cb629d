"""tessera.Delaunay: scipy's results on general-position input, valid results on degenerate
input, the dynamic operations and the queries."""

import threading

import numpy as np
import pytest

import tessera
from conftest import canonical, circle, edge_set, grid, lattice_circle, uniform

scipy_spatial = pytest.importorskip("scipy.spatial")


# ---- agreement with scipy on random general-position points

@pytest.mark.parametrize("n,seed", [(10, 1), (100, 2), (1000, 3), (20000, 4)])
def test_same_triangles_as_scipy(n, seed):
    p = uniform(n, seed)
    ours, theirs = tessera.Delaunay(p), scipy_spatial.Delaunay(p)
    assert canonical(ours.simplices) == canonical(theirs.simplices)
    assert edge_set(ours.convex_hull) == edge_set(theirs.convex_hull)
    assert ours.validate() == []


def test_arrays_shapes_and_types():
    p = uniform(500, 5)
    tri = tessera.Delaunay(p)
    assert tri.simplices.dtype == np.int32 and tri.simplices.shape == (tri.nsimplex, 3)
    assert tri.neighbors.dtype == np.int32 and tri.neighbors.shape == tri.simplices.shape
    assert tri.convex_hull.dtype == np.int32 and tri.convex_hull.shape[1] == 2
    assert tri.vertex_to_simplex.shape == (500,)
    assert tri.points.shape == (500, 2) and np.array_equal(tri.points, p)
    assert tri.npoints == 500 and tri.ndim == 2 and tri.dimension == 2
    # Cached arrays are shared, so they are read-only.
    with pytest.raises(ValueError):
        tri.simplices[0, 0] = 1


def test_counter_clockwise_and_neighbour_convention():
    p = uniform(2000, 6)
    tri = tessera.Delaunay(p)
    s, nb = tri.simplices, tri.neighbors
    a, b, c = p[s[:, 0]], p[s[:, 1]], p[s[:, 2]]
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    assert np.all(cross > 0)
    # scipy's convention: neighbors[i, j] is across the edge opposite vertex simplices[i, j].
    for i in range(0, len(s), 7):
        for j in range(3):
            t = nb[i, j]
            edge = set(s[i]) - {s[i, j]}
            if t == -1:
                assert tuple(sorted(edge)) in edge_set(tri.convex_hull)
            else:
                assert edge <= set(s[t]) and s[i, j] not in s[t]
                assert i in nb[t]


def test_neighbors_match_scipy_after_relabelling():
    p = uniform(800, 7)
    ours, theirs = tessera.Delaunay(p), scipy_spatial.Delaunay(p)

    def described(tri):
        out = {}
        for i, row in enumerate(tri.simplices.tolist()):
            for j, v in enumerate(row):
                t = tri.neighbors[i, j]
                out[(tuple(sorted(row)), v)] = None if t == -1 else tuple(sorted(tri.simplices[t]))
        return out

    assert described(ours) == described(theirs)


def test_vertex_neighbor_vertices_match_scipy():
    p = uniform(3000, 8)
    ours, theirs = tessera.Delaunay(p), scipy_spatial.Delaunay(p)
    (ip, ix), (jp, jx) = ours.vertex_neighbor_vertices, theirs.vertex_neighbor_vertices
    assert len(ip) == len(jp) == 3001
    for k in range(3000):
        assert set(ix[ip[k]:ip[k + 1]]) == set(jx[jp[k]:jp[k + 1]])


def test_vertex_to_simplex():
    p = uniform(1000, 9)
    tri = tessera.Delaunay(p)
    v2s = tri.vertex_to_simplex
    assert np.all(v2s >= 0)
    assert all(k in tri.simplices[v2s[k]] for k in range(1000))


def test_find_simplex_matches_scipy():
    p = uniform(5000, 10)
    ours, theirs = tessera.Delaunay(p), scipy_spatial.Delaunay(p)
    q = np.random.default_rng(11).random((20000, 2)) * 1.2 - 0.1
    a, b = ours.find_simplex(q), theirs.find_simplex(q)
    # Away from edges (scipy's answer is tolerance-based there), the same triangle.
    t = theirs.transform[b]
    lam = np.einsum("ijk,ik->ij", t[:, :2], q - t[:, 2])
    lam = np.column_stack([lam, 1 - lam.sum(axis=1)])
    clear = (b == -1) | (lam.min(axis=1) > 1e-9)
    assert np.array_equal(a[clear] == -1, b[clear] == -1)
    inside = clear & (b >= 0)
    assert np.array_equal(np.sort(ours.simplices[a[inside]], 1), np.sort(theirs.simplices[b[inside]], 1))
    # Every answer contains its point (closed triangle), exactly enough for doubles.
    hit = a >= 0
    s = ours.simplices[a[hit]]
    for u, v in [(0, 1), (1, 2), (2, 0)]:
        pu, pv, x = p[s[:, u]], p[s[:, v]], q[hit]
        cross = (pv[:, 0] - pu[:, 0]) * (x[:, 1] - pu[:, 1]) - (pv[:, 1] - pu[:, 1]) * (x[:, 0] - pu[:, 0])
        assert np.all(cross >= -1e-15)


def test_transform_gives_barycentric_coordinates():
    p = uniform(500, 19)
    tri = tessera.Delaunay(p)
    q = np.random.default_rng(20).random((1000, 2))
    idx = tri.find_simplex(q)
    t = tri.transform[idx[idx >= 0]]
    c = np.einsum("ijk,ik->ij", t[:, :2], q[idx >= 0] - t[:, 2])
    weights = np.column_stack([c, 1 - c.sum(axis=1)])
    assert np.all(weights > -1e-12)
    rebuilt = np.einsum("ij,ijk->ik", weights, p[tri.simplices[idx[idx >= 0]]])
    assert np.allclose(rebuilt, q[idx >= 0], atol=1e-12)


def test_find_simplex_shapes_and_special_points():
    p = grid(5)
    tri = tessera.Delaunay(p)
    assert tri.find_simplex(np.array([0.5, 0.5])).shape == ()
    assert tri.find_simplex(np.zeros((3, 4, 2))).shape == (3, 4)
    assert tri.find_simplex([[10.0, 10.0], [-1, 2]]).tolist() == [-1, -1]
    # On vertices and edges: a triangle having the point.
    q = np.vstack([p, p[p[:, 0] < 4] + [0.5, 0.0], p[p[:, 1] < 4] + [0.0, 0.5]])
    idx = tri.find_simplex(q)
    assert np.all(idx >= 0)
    for k, t in enumerate(idx):
        s = tri.simplices[t]
        xs, ys = p[s, 0], p[s, 1]
        assert xs.min() <= q[k, 0] <= xs.max() and ys.min() <= q[k, 1] <= ys.max()


# ---- degenerate inputs: valid results (scipy joggles, fails or returns flat simplices)

def check_valid(tri, n):
    assert tri.validate() == []
    assert tri.simplices.min(initial=0) >= 0 and tri.simplices.max(initial=0) < n
    return tri


@pytest.mark.parametrize("points", [
    grid(30),
    grid(7) * 1e-200,
    grid(7) * 1e200,
    grid(10) + 1e6,
    circle(200),
    lattice_circle(),
    np.vstack([lattice_circle(), [[0.0, 0.0]]]),
    np.vstack([uniform(300, 1), uniform(300, 1)]),     # every point twice
    np.vstack([grid(6), grid(6)[::-1]]),
], ids=["grid", "grid-1e-200", "grid-1e200", "grid-near-1e6", "circle", "lattice-circle",
        "lattice-circle-center", "duplicated", "grid-duplicated"])
def test_degenerate_inputs_are_valid(points):
    tri = check_valid(tessera.Delaunay(points), len(points))
    distinct = len(np.unique(points, axis=0))
    hull = len(tri.convex_hull)
    # Euler: f = 2n - 2 - k with the hull's k vertices (collinear ones on it included).
    assert tri.nsimplex == 2 * distinct - 2 - hull


def test_grid_triangles_have_positive_area():
    p = grid(50)
    tri = tessera.Delaunay(p)
    s = tri.simplices
    a, b, c = p[s[:, 0]], p[s[:, 1]], p[s[:, 2]]
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    assert np.all(cross > 0) and len(s) == 2 * 49 * 49


def test_duplicates_are_coplanar_rows():
    base = uniform(50, 12)
    p = np.vstack([base, base[[3, 7, 7]]])
    tri = tessera.Delaunay(p)
    assert tri.coplanar.tolist() == [[50, tri.vertex_to_simplex[3], 3], [51, tri.vertex_to_simplex[7], 7],
                                     [52, tri.vertex_to_simplex[7], 7]]
    assert tri.vertex_of_input[50:].tolist() == [3, 7, 7]
    assert tri.vertex_to_simplex[50:].tolist() == [-1, -1, -1]
    assert canonical(tri.simplices) == canonical(tessera.Delaunay(base).simplices)


def test_collinear_and_tiny_inputs():
    line = np.column_stack([np.arange(10.0), 2 * np.arange(10.0)])
    for points, dimension in [(np.empty((0, 2)), -1), ([[1.0, 2.0]], 0), ([[1.0, 2.0]] * 3, 0),
                              ([[0.0, 0.0], [1.0, 1.0]], 1), (line, 1), (line[::-1], 1)]:
        tri = tessera.Delaunay(points)
        assert tri.dimension == dimension
        assert tri.simplices.shape == (0, 3) and tri.neighbors.shape == (0, 3)
        assert tri.validate() == []
        assert np.all(tri.find_simplex([[0.5, 1.0], [0.0, 0.0]]) == -1)
    tri = tessera.Delaunay(line)
    indptr, indices = tri.vertex_neighbor_vertices
    assert [sorted(indices[indptr[k]:indptr[k + 1]]) for k in (0, 4, 9)] == [[1], [3, 5], [8]]
    assert len(tessera.Delaunay([[0, 0], [1, 0], [0, 1]]).simplices) == 1


def test_algorithms_agree():
    p = np.vstack([uniform(400, 13), grid(8) / 8])
    reference = canonical(tessera.Delaunay(p).simplices)
    for name in ["lawson_flip", "divide_and_conquer", "lifting_map"]:
        assert canonical(tessera.Delaunay(p, algorithm=name).simplices) == reference
    assert canonical(tessera.Delaunay(p, seed=99).simplices) == reference


def test_input_conversions():
    p = uniform(100, 14)
    reference = canonical(tessera.Delaunay(p).simplices)
    assert canonical(tessera.Delaunay(p.tolist()).simplices) == reference
    assert canonical(tessera.Delaunay(p.astype(np.float32).astype(np.float64)).simplices) == \
        canonical(tessera.Delaunay(p.astype(np.float32)).simplices)
    assert canonical(tessera.Delaunay(np.asfortranarray(p)).simplices) == reference
    wide = np.zeros((100, 4))
    wide[:, ::2] = p
    assert canonical(tessera.Delaunay(wide[:, ::2]).simplices) == reference   # strided
    assert tessera.Delaunay(grid(4).astype(np.int64)).validate() == []


# ---- dynamic operations

def test_add_points_equals_a_fresh_build():
    p = uniform(1000, 15)
    tri = tessera.Delaunay(p[:600])
    simplices_before = tri.simplices
    tri.add_points(p[600:900])
    tri.add_points(p[900:])
    assert canonical(tri.simplices) == canonical(tessera.Delaunay(p).simplices)
    assert tri.npoints == 1000 and np.array_equal(tri.points, p)
    assert len(simplices_before) < len(tri.simplices)  # the old array is still valid
    assert tri.validate() == []


def test_remove_and_move():
    p = uniform(500, 16)
    tri = tessera.Delaunay(p)
    removed = [3, 77, 123, 499]
    for i in removed:
        tri.remove(i)
    keep = np.setdiff1d(np.arange(500), removed)
    fresh = tessera.Delaunay(p[keep])
    assert canonical(tri.simplices) == canonical(keep[fresh.simplices])
    assert tri.vertex_of_input[removed].tolist() == [-1] * 4
    assert tri.vertex_to_simplex[removed].tolist() == [-1] * 4
    tri.move(10, 0.5, 0.5)
    moved = p.copy()
    moved[10] = [0.5, 0.5]
    fresh = tessera.Delaunay(moved[keep])
    assert canonical(tri.simplices) == canonical(keep[fresh.simplices])
    assert tri.validate() == []


def test_remove_down_to_collinear():
    p = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.0, 1.0]])
    tri = tessera.Delaunay(p)
    tri.remove(3)
    assert tri.dimension == 1 and tri.simplices.shape == (0, 3) and tri.validate() == []


# ---- nearest vertices

def test_nearest_vertex_matches_brute_force():
    p = uniform(2000, 17)
    tri = tessera.Delaunay(p)
    q = np.random.default_rng(18).random((300, 2)) * 1.4 - 0.2
    d = ((q[:, None, :] - p[None, :, :]) ** 2).sum(axis=2)
    assert np.array_equal(tri.nearest_vertex(q), d.argmin(axis=1))
    assert tri.nearest_vertex(q[0]) == d[0].argmin()
    k5 = tri.nearest_vertices(q, 5)
    assert k5.shape == (300, 5)
    assert np.array_equal(k5, np.argsort(d, axis=1, kind="stable")[:, :5])
    assert tri.nearest_vertices(q[0], 3).tolist() == np.argsort(d[0], kind="stable")[:3].tolist()
    small = tessera.Delaunay(p[:3])
    assert small.nearest_vertices(q[:2], 5)[:, 3:].tolist() == [[-1, -1], [-1, -1]]
    assert len(small.nearest_vertices(q[0], 5)) == 3


def test_nearest_vertex_ties_take_the_smallest_id():
    p = grid(5)
    tri = tessera.Delaunay(p)
    # (0.5, 0.5) is equidistant from vertices 0, 1, 5, 6.
    assert tri.nearest_vertex([0.5, 0.5]) == 0


# ---- the GIL is released: threads build in parallel and share objects safely

def test_threads():
    sets = [uniform(20000, 100 + k) for k in range(4)]
    results = [None] * 4

    def build(k):
        results[k] = canonical(tessera.Delaunay(sets[k]).simplices)

    threads = [threading.Thread(target=build, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in range(4):
        assert results[k] == canonical(scipy_spatial.Delaunay(sets[k]).simplices)

    shared = tessera.Delaunay(uniform(5000, 200))
    queries = np.random.default_rng(3).random((5000, 2))
    expected = shared.find_simplex(queries)
    answers = []

    def query():
        answers.append(shared.find_simplex(queries))

    threads = [threading.Thread(target=query) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(a, expected) for a in answers)


def test_threads_changing_and_querying_one_object():
    # Queries and changes from several threads at once: each call sees one state (the
    # object's mutex), so nothing crashes, and the end result is valid.
    tri = tessera.Delaunay(uniform(3000, 300))
    queries = np.random.default_rng(4).random((3000, 2))
    errors = []

    def change(seed):
        rng = np.random.default_rng(seed)
        try:
            for _ in range(30):
                tri.add_points(rng.random((20, 2)))
                tri.move(int(rng.integers(3000)), *rng.random(2))
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    def query():
        try:
            for _ in range(30):
                assert np.all(tri.find_simplex(queries) >= -1)
                tri.vertex_neighbor_vertices
                tri.coplanar
                tri.nearest_vertex(queries[:5])
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=change, args=(k,)) for k in range(2)] + \
        [threading.Thread(target=query) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == [] and tri.validate() == []
