"""tessera.Delaunay and tessera.ConvexHull on 3D points: scipy's tetrahedra on general-position
input, valid results on degenerate input (grids, cospherical, duplicated, coplanar,
collinear points), the queries, insertion and the errors."""

import threading

import numpy as np
import pytest

import tessera
from conftest import canonical, edge_set

scipy_spatial = pytest.importorskip("scipy.spatial")


def uniform3(n, seed):
    return np.random.default_rng(seed).random((n, 3))


def grid3(k):
    x, y, z = np.meshgrid(*(np.arange(k, dtype=float),) * 3, indexing="ij")
    return np.column_stack([x.ravel(), y.ravel(), z.ravel()])


def volumes6(points, simplices):
    """Six times the signed volumes in the library's orient3d convention (positive for its
    tetrahedra): det[a - d, b - d, c - d]."""
    a, b, c, d = (points[simplices[:, i]] for i in range(4))
    return np.linalg.det(np.stack([a - d, b - d, c - d], axis=1))


def lattice_sphere(r2):
    """Integer points exactly on the sphere x^2 + y^2 + z^2 = r2 (all exactly cospherical)."""
    r = int(np.ceil(np.sqrt(r2)))
    pts = [(x, y, z) for x in range(-r, r + 1) for y in range(-r, r + 1) for z in range(-r, r + 1)
           if x * x + y * y + z * z == r2]
    return np.array(pts, dtype=float)


def unit_scaled(points):
    """The points scaled by a power of two (exactly) to magnitudes below 1: determinants of
    data at 1e+-150 would overflow or underflow."""
    largest = np.abs(points).max(initial=0.0)
    return points if largest == 0 else np.ldexp(points, -np.frexp(largest)[1])


def check_valid(tri, n):
    assert tri.validate() == []
    s = tri.simplices
    assert s.shape[1] == 4 and s.min(initial=0) >= 0 and s.max(initial=0) < n
    assert np.all(volumes6(unit_scaled(tri.points), s) > 0)  # no flat tetrahedra
    return tri


# ---- agreement with scipy on random general-position points

@pytest.mark.parametrize("n,seed", [(5, 1), (10, 2), (100, 3), (1000, 4), (20000, 5)])
def test_same_tetrahedra_as_scipy(n, seed):
    p = uniform3(n, seed)
    ours, theirs = tessera.Delaunay(p), scipy_spatial.Delaunay(p)
    assert ours.dimension == 3 and ours.ndim == 3
    assert canonical(ours.simplices) == canonical(theirs.simplices)
    assert canonical(ours.convex_hull) == canonical(theirs.convex_hull)
    assert ours.validate() == []


def test_arrays_shapes_types_and_orientation():
    p = uniform3(800, 6)
    tri = tessera.Delaunay(p)
    s, nb = tri.simplices, tri.neighbors
    assert s.dtype == np.int32 and s.shape == (tri.nsimplex, 4)
    assert nb.dtype == np.int32 and nb.shape == s.shape
    assert tri.convex_hull.dtype == np.int32 and tri.convex_hull.shape[1] == 3
    assert tri.points.shape == (800, 3) and np.array_equal(tri.points, p)
    assert tri.npoints == 800 and tri.vertex_to_simplex.shape == (800,)
    assert np.all(volumes6(p, s) > 0)
    with pytest.raises(ValueError):
        tri.simplices[0, 0] = 1  # cached, shared: read-only
    # neighbors[i, j] is across the facet opposite simplices[i, j]; -1 across hull triangles.
    hull = canonical(tri.convex_hull)
    for i in range(0, len(s), 5):
        for j in range(4):
            t = nb[i, j]
            facet = set(s[i].tolist()) - {s[i, j]}
            if t == -1:
                assert tuple(sorted(facet)) in hull
            else:
                assert facet <= set(s[t].tolist()) and s[i, j] not in s[t] and i in nb[t]
    # Hull triangles are counter-clockwise seen from outside: every point is on their inner
    # side, i.e. "below" them in the orient3d convention.
    h = tri.convex_hull
    a, b, c = p[h[:, 0]], p[h[:, 1]], p[h[:, 2]]
    normal = np.cross(b - a, c - a)
    assert np.all(np.einsum("ij,ij->i", normal, p.mean(axis=0) - a) < 0)
    assert "tetrahedra" in repr(tri)


def test_neighbors_and_vertex_neighbors_match_scipy():
    p = uniform3(600, 7)
    ours, theirs = tessera.Delaunay(p), scipy_spatial.Delaunay(p)

    def described(tri):
        out = {}
        for i, row in enumerate(tri.simplices.tolist()):
            for j, v in enumerate(row):
                t = tri.neighbors[i, j]
                out[(tuple(sorted(row)), v)] = None if t == -1 else tuple(sorted(tri.simplices[t]))
        return out

    assert described(ours) == described(theirs)
    (ip, ix), (jp, jx) = ours.vertex_neighbor_vertices, theirs.vertex_neighbor_vertices
    assert len(ip) == 601
    for k in range(600):
        assert sorted(ix[ip[k]:ip[k + 1]]) == sorted(set(jx[jp[k]:jp[k + 1]]))


def test_vertex_to_simplex():
    tri = tessera.Delaunay(uniform3(500, 8))
    v2s = tri.vertex_to_simplex
    assert np.all(v2s >= 0)
    assert all(k in tri.simplices[v2s[k]] for k in range(500))


def test_find_simplex_matches_scipy():
    p = uniform3(3000, 9)
    ours, theirs = tessera.Delaunay(p), scipy_spatial.Delaunay(p)
    q = np.random.default_rng(10).random((5000, 3)) * 1.2 - 0.1
    a, b = ours.find_simplex(q), theirs.find_simplex(q)
    # Away from facets (scipy's answer is tolerance-based there), the same tetrahedron.
    t = theirs.transform[b]
    lam = np.einsum("ijk,ik->ij", t[:, :3], q - t[:, 3])
    lam = np.column_stack([lam, 1 - lam.sum(axis=1)])
    clear = (b == -1) | (lam.min(axis=1) > 1e-9)
    assert np.array_equal(a[clear] == -1, b[clear] == -1)
    inside = clear & (b >= 0)
    assert np.array_equal(np.sort(ours.simplices[a[inside]], 1), np.sort(theirs.simplices[b[inside]], 1))
    # Our barycentric transform: every answer contains its point.
    hit = a >= 0
    c = np.einsum("ijk,ik->ij", ours.transform[a[hit], :3], q[hit] - ours.transform[a[hit], 3])
    weights = np.column_stack([c, 1 - c.sum(axis=1)])
    assert np.all(weights > -1e-9)
    assert ours.find_simplex(q[0]).shape == ()
    assert ours.find_simplex(q[:6].reshape(2, 3, 3)).shape == (2, 3)


def test_find_simplex_on_vertices_edges_and_facets():
    p = grid3(4)
    tri = tessera.Delaunay(p)
    q = np.vstack([p, p[p[:, 0] < 3] + [0.5, 0, 0], p[(p[:, 0] < 3) & (p[:, 1] < 3)] + [0.5, 0.5, 0],
                   [[10.0, 0, 0], [-0.5, 1, 1]]])
    idx = tri.find_simplex(q)
    assert np.all(idx[:-2] >= 0) and idx[-2:].tolist() == [-1, -1]
    for k, t in enumerate(idx[:-2]):
        corners = p[tri.simplices[t]]
        assert np.all(corners.min(axis=0) <= q[k]) and np.all(q[k] <= corners.max(axis=0))
    assert all(k in tri.simplices[idx[k]] for k in range(len(p)))


# ---- degenerate input: valid results (scipy returns flat tetrahedra, or raises)

def test_grid_20():
    p = grid3(20)
    tri = check_valid(tessera.Delaunay(p), len(p))
    assert tri.dimension == 3
    assert np.all(tri.vertex_to_simplex >= 0)  # every point a vertex
    assert len(np.unique(tri.simplices)) == len(p)
    # The cubes are filled exactly: the volumes add up to the grid's.
    assert volumes6(p, tri.simplices).sum() / 6 == pytest.approx(19.0 ** 3, rel=1e-12)
    assert len(tri.convex_hull) == 6 * 2 * 19 * 19
    assert tri.coplanar.shape == (0, 3)


@pytest.mark.parametrize("points", [
    lattice_sphere(50),
    np.vstack([lattice_sphere(50), [[0.0, 0.0, 0.0]]]),
    lattice_sphere(3) * 1e-150,
    grid3(5) * 1e150,
    grid3(6) + 1e6,
    np.vstack([uniform3(300, 11), uniform3(300, 11)]),
    np.vstack([grid3(4), grid3(4)[::-1]]),
], ids=["lattice-sphere", "lattice-sphere-center", "sphere-1e-150", "grid-1e150", "grid-near-1e6",
        "duplicated", "grid-duplicated"])
def test_degenerate_inputs_are_valid(points):
    tri = check_valid(tessera.Delaunay(points), len(points))
    distinct = np.unique(points, axis=0)
    assert tri._core.vertex_count() == len(distinct)
    # The tetrahedra fill the hull.
    scaled = unit_scaled(tri.points)
    hull = scipy_spatial.ConvexHull(np.unique(scaled, axis=0))
    assert volumes6(scaled, tri.simplices).sum() / 6 == pytest.approx(hull.volume, rel=1e-9)


def test_points_on_a_sphere():
    # Rounded onto the unit sphere: nearly cospherical, all on the hull.
    n = 2000
    k = np.arange(n) + 0.5
    phi, theta = np.arccos(1 - 2 * k / n), np.pi * (1 + 5 ** 0.5) * k
    p = np.column_stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)])
    tri = check_valid(tessera.Delaunay(p), n)
    assert len(np.unique(tri.convex_hull)) == n


def test_duplicates_are_coplanar_rows():
    base = uniform3(60, 12)
    p = np.vstack([base, base[[3, 7, 7]]])
    tri = tessera.Delaunay(p)
    assert tri.coplanar.tolist() == [[60, tri.vertex_to_simplex[3], 3], [61, tri.vertex_to_simplex[7], 7],
                                     [62, tri.vertex_to_simplex[7], 7]]
    assert tri.vertex_of_input[60:].tolist() == [3, 7, 7]
    assert tri.vertex_to_simplex[60:].tolist() == [-1, -1, -1]
    assert canonical(tri.simplices) == canonical(tessera.Delaunay(base).simplices)
    assert tri.validate() == []


def test_coplanar_points_give_the_planar_triangulation():
    xy = np.random.default_rng(13).random((300, 2))
    flat = np.column_stack([xy, np.full(300, 0.25)])
    tri = tessera.Delaunay(flat)
    assert tri.dimension == 2 and tri.plane_axis == 2 and tri.validate() == []
    s = tri.simplices
    assert s.shape == (tri.nsimplex, 3) and tri.neighbors.shape == s.shape
    assert canonical(s) == canonical(tessera.Delaunay(xy).simplices)
    assert edge_set(tri.convex_hull) == edge_set(tessera.Delaunay(xy).convex_hull)
    # Counter-clockwise in the projection normal to plane_axis.
    a, b, c = xy[s[:, 0]], xy[s[:, 1]], xy[s[:, 2]]
    assert np.all((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]) > 0)
    # Queries: on the plane a triangle containing the point, off it -1.
    q = np.column_stack([np.random.default_rng(14).random((200, 2)) * 0.8 + 0.1, np.full(200, 0.25)])
    idx = tri.find_simplex(q)
    ref = tessera.Delaunay(xy).find_simplex(q[:, :2])
    assert np.all(idx >= 0)
    assert np.array_equal(np.sort(s[idx], 1), np.sort(tessera.Delaunay(xy).simplices[ref], 1))
    assert tri.find_simplex([[0.5, 0.5, 0.3], [5.0, 5.0, 0.25]]).tolist() == [-1, -1]
    assert tri.nearest_vertex([xy[17, 0], xy[17, 1], 3.0]) == 17
    (ip, ix) = tri.vertex_neighbor_vertices
    (jp, jx) = tessera.Delaunay(xy).vertex_neighbor_vertices
    assert all(set(ix[ip[k]:ip[k + 1]]) == set(jx[jp[k]:jp[k + 1]]) for k in range(300))
    with pytest.raises(ValueError, match="dimension 2"):
        tri.transform


def test_tilted_plane_grid():
    # Integer points on the plane x + 2y + 3z = 6 (exactly coplanar, many cocircular).
    pts = np.array([(x, y, (6 - x - 2 * y) / 3) for x in range(-6, 7) for y in range(-6, 7)
                    if (6 - x - 2 * y) % 3 == 0], dtype=float)
    tri = tessera.Delaunay(pts)
    assert tri.dimension == 2 and tri.validate() == []
    assert tri.simplices.shape[1] == 3 and np.all(tri.vertex_to_simplex >= 0)
    assert np.all(tri.find_simplex(pts) >= 0)
    with pytest.raises(Exception):
        scipy_spatial.Delaunay(pts)  # QH6154: initial simplex is flat


def test_adding_a_point_off_the_plane_gives_dimension_3():
    flat = np.column_stack([uniform3(50, 15)[:, :2], np.zeros(50)])
    tri = tessera.Delaunay(flat)
    assert tri.dimension == 2
    tri.add_points([[0.5, 0.5, 1.0]])
    assert tri.dimension == 3 and tri.simplices.shape[1] == 4 and tri.npoints == 51
    check_valid(tri, 51)
    assert canonical(tri.simplices) == canonical(tessera.Delaunay(np.vstack([flat, [[0.5, 0.5, 1.0]]])).simplices)


def test_collinear_coincident_and_empty_inputs():
    t = np.arange(10.0)
    line = np.column_stack([t, 2 * t, -t + 1])
    for points, dimension in [(np.empty((0, 3)), -1), ([[1.0, 2.0, 3.0]], 0), ([[1.0, 2.0, 3.0]] * 3, 0),
                              ([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]], 1), (line, 1), (line[::-1], 1)]:
        tri = tessera.Delaunay(points)
        assert tri.dimension == dimension
        assert tri.simplices.shape == (0, 4) and tri.neighbors.shape == (0, 4)
        assert tri.convex_hull.shape == (0, 3)
        assert tri.validate() == []
        assert np.all(tri.find_simplex([[0.5, 1.0, 0.5], [0.0, 0.0, 1.0]]) == -1)
    tri = tessera.Delaunay(line[[3, 0, 9, 5, 1, 2, 4, 6, 8, 7]])
    indptr, indices = tri.vertex_neighbor_vertices
    # Input 1 is line point 0 (one neighbour: line point 1, input 4), input 3 is point 5.
    assert sorted(indices[indptr[1]:indptr[2]]) == [4]
    assert sorted(indices[indptr[3]:indptr[4]]) == [6, 7]
    with pytest.raises(Exception):
        scipy_spatial.Delaunay(line)
    assert tessera.Delaunay([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]).nsimplex == 1


# ---- dynamic operations and queries

def test_add_points_equals_a_fresh_build():
    p = uniform3(1000, 16)
    tri = tessera.Delaunay(p[:500])
    before = tri.simplices
    tri.add_points(p[500:800])
    tri.add_points(p[800:])
    assert canonical(tri.simplices) == canonical(tessera.Delaunay(p).simplices)
    assert tri.npoints == 1000 and np.array_equal(tri.points, p)
    assert len(before) < len(tri.simplices)  # the old array is still valid
    assert tri.validate() == []


def test_nearest_vertex_matches_brute_force():
    p = uniform3(2000, 17)
    tri = tessera.Delaunay(p)
    q = np.random.default_rng(18).random((300, 3)) * 1.4 - 0.2
    d = ((q[:, None, :] - p[None, :, :]) ** 2).sum(axis=2)
    assert np.array_equal(tri.nearest_vertex(q), d.argmin(axis=1))
    assert tri.nearest_vertex(q[0]) == d[0].argmin()
    k5 = tri.nearest_vertices(q, 5)
    assert k5.shape == (300, 5)
    assert np.array_equal(k5, np.argsort(d, axis=1, kind="stable")[:, :5])
    assert tri.nearest_vertices(q[0], 3).tolist() == np.argsort(d[0], kind="stable")[:3].tolist()
    small = tessera.Delaunay(p[:4])
    assert small.nearest_vertices(q[:2], 6)[:, 4:].tolist() == [[-1, -1], [-1, -1]]
    # Ties: the smallest id (the cube's center is equidistant from its 8 corners).
    assert tessera.Delaunay(grid3(3)).nearest_vertex([0.5, 0.5, 0.5]) == 0


def test_threads():
    sets = [uniform3(10000, 100 + k) for k in range(3)]
    results = [None] * 3

    def build(k):
        results[k] = canonical(tessera.Delaunay(sets[k]).simplices)

    threads = [threading.Thread(target=build, args=(k,)) for k in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in range(3):
        assert results[k] == canonical(scipy_spatial.Delaunay(sets[k]).simplices)


def test_threads_argument_gives_the_same_tetrahedra():
    # Enough points for parallel rounds; the result does not depend on the threads.
    points = uniform3(30000, 7)
    one = tessera.Delaunay(points, threads=1)
    two = tessera.Delaunay(points, threads=2)
    assert one._core.parallel_insertions() == 0
    assert two._core.parallel_insertions() > len(points) // 3
    assert canonical(one.simplices) == canonical(two.simplices)


# ---- ConvexHull in 3D

@pytest.mark.parametrize("points", [uniform3(1000, 31), np.random.default_rng(32).normal(size=(5000, 3)),
                                    uniform3(8, 33)], ids=["uniform", "gaussian", "eight"])
def test_convex_hull_matches_scipy(points):
    ours, theirs = tessera.ConvexHull(points), scipy_spatial.ConvexHull(points)
    assert ours.vertices.tolist() == sorted(theirs.vertices.tolist())
    assert canonical(ours.simplices) == canonical(theirs.simplices)
    assert ours.volume == pytest.approx(theirs.volume, rel=1e-12)
    assert ours.area == pytest.approx(theirs.area, rel=1e-12)
    # Equations: outward unit normals; every point inside.
    assert np.allclose(np.linalg.norm(ours.equations[:, :3], axis=1), 1.0)
    assert np.all(points @ ours.equations[:, :3].T + ours.equations[:, 3] <= 1e-12)
    # neighbors[k, j] is the facet across the edge opposite simplices[k, j].
    s, nb = ours.simplices, ours.neighbors
    for k in range(len(s)):
        for j in range(3):
            edge = set(s[k].tolist()) - {s[k, j]}
            assert edge <= set(s[nb[k, j]].tolist()) and nb[k, j] != k
    assert ours.simplices.shape == (ours.nsimplex, 3)


def test_convex_hull_of_a_grid():
    p = grid3(6)
    hull = tessera.ConvexHull(p)
    corners = [i for i, q in enumerate(p) if set(q.tolist()) <= {0.0, 5.0}]
    assert hull.vertices.tolist() == corners  # extreme points only
    assert hull.volume == pytest.approx(125.0, rel=1e-14) and hull.area == pytest.approx(150.0, rel=1e-14)
    assert scipy_spatial.ConvexHull(p).volume == pytest.approx(hull.volume, rel=1e-12)


def test_flat_convex_hulls():
    square = np.array([[0, 0, 1], [2, 0, 1], [2, 2, 1], [0, 2, 1], [1, 0, 1], [1, 1, 1]], dtype=float)
    hull = tessera.ConvexHull(square)
    assert hull.vertices.tolist() == [0, 1, 2, 3]
    assert hull.volume == 0.0 and hull.area == pytest.approx(8.0)  # both sides of the square
    assert hull.simplices.shape[1] == 3
    line = tessera.ConvexHull([[0, 0, 0], [3, 3, 3], [1, 1, 1]])
    assert line.vertices.tolist() == [0, 1] and line.simplices.shape == (0, 3)
    assert line.volume == 0.0 and line.area == 0.0


# ---- errors

@pytest.mark.parametrize("cls", [tessera.Delaunay, tessera.ConvexHull])
def test_not_finite_names_the_entry(cls):
    for bad in [np.nan, np.inf, -np.inf]:
        p = uniform3(10, 1)
        p[7, 2] = bad
        with pytest.raises(ValueError, match=r"points\[7, 2\].*not a finite number"):
            cls(p)


def test_errors():
    with pytest.raises(ValueError, match=r"shape \(n, 2\) or \(n, 3\), got \(5, 4\)"):
        tessera.Delaunay(np.zeros((5, 4)))
    p = uniform3(10, 2)
    p[4, 1] = 1e-200
    with pytest.raises(ValueError, match=r"points\[4, 1\].*too small"):
        tessera.Delaunay(p)
    tri = tessera.Delaunay(uniform3(100, 3))
    with pytest.raises(ValueError, match=r"xi\[2, 1\].*not a finite"):
        tri.find_simplex([[0.5, 0.5, 0.5], [0.1, 0.1, 0.1], [0.2, np.nan, 0.2]])
    with pytest.raises(ValueError, match=r"xi\[1, 0\]"):
        tri.find_simplex([[0.5, 0.5, 0.5], [1e300, 0.5, 0.5]])
    with pytest.raises(ValueError, match="shape"):
        tri.find_simplex(np.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"xi\[0, 2\]"):
        tri.nearest_vertex([0.5, 0.5, np.inf])
    with pytest.raises(ValueError, match="k must be"):
        tri.nearest_vertices([0.5, 0.5, 0.5], -1)
    with pytest.raises(ValueError, match=r"points\[1, 0\]"):
        tri.add_points([[0.5, 0.5, 0.5], [np.nan, 0.5, 0.5]])
    with pytest.raises(ValueError, match="shape"):
        tri.add_points([[0.5, 0.5]])
    with pytest.raises(ValueError, match="3D points take 3 coordinates"):
        tri.move(3, 0.5, 0.5)
    with pytest.raises(ValueError, match="no point 1000000 to remove"):
        tri.remove(10**6)
    with pytest.raises(ValueError, match="2D only"):
        tessera.Delaunay(uniform3(10, 4), algorithm="lawson_flip")
    with pytest.raises(ValueError, match="unknown algorithm"):
        tessera.Delaunay(uniform3(10, 4), algorithm="qhull")
    assert tri.validate() == []


def test_threads_give_the_same_triangulation():
    # The parallel build gives the unique triangulation; its simplices may be listed in
    # another order (in 2D too, from 4096 points a round).
    p = uniform3(60000, 5)
    one, two = tessera.Delaunay(p, threads=1), tessera.Delaunay(p, threads=2)
    assert canonical(one.simplices) == canonical(two.simplices)
    assert one.validate() == [] and two.validate() == []
    flat = np.random.default_rng(6).random((30000, 2))
    one, two = tessera.Delaunay(flat, threads=1), tessera.Delaunay(flat, threads=2)
    assert canonical(one.simplices) == canonical(two.simplices)
    assert one.validate() == [] and two.validate() == []
    with pytest.raises(ValueError, match="threads"):
        tessera.Delaunay(p, threads=-2)
    with pytest.raises(TypeError):
        tessera.Delaunay(p, threads=1.5)


# ---- removal and moving

def test_remove_and_move_give_the_fresh_triangulation():
    p = uniform3(800, 31)
    tri = tessera.Delaunay(p)
    removed = [0, 5, 77, 123, 400, 799]
    for i in removed:
        tri.remove(i)
    keep = np.setdiff1d(np.arange(800), removed)
    fresh = tessera.Delaunay(p[keep])
    assert canonical(tri.simplices) == canonical(keep[fresh.simplices])
    assert tri.vertex_of_input[removed].tolist() == [-1] * len(removed)
    assert tri.vertex_to_simplex[removed].tolist() == [-1] * len(removed)
    tri.move(10, 0.5, 0.25, 0.75)
    moved = p.copy()
    moved[10] = [0.5, 0.25, 0.75]
    fresh = tessera.Delaunay(moved[keep])
    assert canonical(tri.simplices) == canonical(keep[fresh.simplices])
    assert tri.validate() == []
    with pytest.raises(ValueError, match="point 5 is already removed"):
        tri.remove(5)


def test_removal_on_a_grid_down_to_a_plane():
    """Cospherical holes and flat links everywhere; the last layer left is a plane."""
    p = grid3(4)
    tri = tessera.Delaunay(p)
    for i in np.flatnonzero(p[:, 2] > 0):
        tri.remove(int(i))
        assert tri.validate() == []
    assert tri.dimension == 2 and len(tri.simplices) == 18
