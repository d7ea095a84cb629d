"""tessera.Delaunay and tessera.Voronoi with weights=: the regular triangulation (checked by
the library's exact validator and by brute force on the power distance), its hidden points,
and the power cells (they partition the region; hidden points' cells are empty)."""

import numpy as np
import pytest

import tessera

from conftest import canonical


def weighted(n, d, seed, top):
    rng = np.random.default_rng(seed)
    return rng.random((n, d)), rng.random(n) * top


def power(x, points, weights):
    """Power distances of x to every weighted point."""
    return ((points - x) ** 2).sum(axis=1) - weights


@pytest.mark.parametrize("d", [2, 3])
def test_regular_triangulation_is_valid_and_hides_points(d):
    points, w = weighted(400, d, 1, 0.01)
    dt = tessera.Delaunay(points, weights=w)
    assert dt.weighted
    assert dt.validate() == []
    np.testing.assert_array_equal(dt.weights, w)
    hidden = dt.hidden
    assert len(hidden) > 0
    assert not np.isin(hidden, dt.simplices).any()
    used = np.unique(dt.simplices)
    assert len(used) + len(hidden) == len(points)
    # A hidden point is hidden by the simplex that contains it: its power distance to the
    # simplex's orthogonal sphere is positive, so some vertex has a smaller power distance
    # at the point than the point's own -w.
    for h in hidden[:20]:
        best = power(points[h], points, w)[used].min()
        assert best < -w[h]


@pytest.mark.parametrize("d", [2, 3])
def test_equal_weights_give_the_delaunay_triangulation(d):
    points, _ = weighted(300, d, 2, 0)
    plain = tessera.Delaunay(points)
    dt = tessera.Delaunay(points, weights=np.full(len(points), 0.5))
    assert canonical(dt.simplices) == canonical(plain.simplices)
    assert len(dt.hidden) == 0


@pytest.mark.parametrize("d", [2, 3])
def test_nearest_vertex_is_the_least_power_distance(d):
    points, w = weighted(200, d, 3, 0.02)
    dt = tessera.Delaunay(points, weights=w)
    queries = np.random.default_rng(4).random((100, d))
    near = dt.nearest_vertex(queries)
    for q, v in zip(queries, near):
        pd = power(q, points, w)
        assert pd[v] == pytest.approx(pd.min(), abs=1e-12)
    with pytest.raises(NotImplementedError):
        dt.nearest_vertices(queries, 3)


@pytest.mark.parametrize("d", [2, 3])
def test_changes_keep_it_regular(d):
    points, w = weighted(200, d, 5, 0.01)
    dt = tessera.Delaunay(points, weights=w)
    extra, we = weighted(50, d, 6, 0.01)
    dt.add_points(extra, weights=we)
    assert dt.npoints == 250
    dt.set_weight(3, 0.05)
    dt.remove(7)
    dt.move(9, *([0.5] * d))
    assert dt.validate() == []
    with pytest.raises(ValueError):
        dt.add_points(extra)  # weights are needed
    with pytest.raises(ValueError):
        tessera.Delaunay(points).set_weight(0, 1.0)


@pytest.mark.parametrize("d", [2, 3])
def test_power_cells_partition_the_box(d):
    points, w = weighted(500, d, 7, 0.01)
    box = (0, 0, 1, 1) if d == 2 else (0, 0, 0, 1, 1, 1)
    vor = tessera.Voronoi(points, weights=w, clip=box)
    measure = vor.areas if d == 2 else vor.volumes
    assert measure.sum() == pytest.approx(1.0, rel=1e-12)
    hidden = vor.hidden
    assert len(hidden) > 0
    assert (measure[hidden] == 0).all()
    # The centroid of every non-empty cell is in the power cell of its site.
    for i in np.flatnonzero(measure > 1e-6)[:50]:
        pd = power(vor.centroids[i], points, w)
        assert pd[i] <= pd.min() + 1e-12
    with pytest.raises(NotImplementedError):
        _ = vor.ridge_points


def test_weighted_2d_cells_default_to_the_grown_box():
    points, w = weighted(100, 2, 8, 0.01)
    vor = tessera.Voronoi(points, weights=w)
    assert vor.clip is not None
    x0, y0, x1, y1 = vor.clip
    assert vor.areas.sum() == pytest.approx((x1 - x0) * (y1 - y0), rel=1e-12)


def test_bad_weights():
    points, w = weighted(10, 2, 9, 0.01)
    with pytest.raises(ValueError, match="weights"):
        tessera.Delaunay(points, weights=w[:5])
    bad = w.copy()
    bad[3] = np.nan
    with pytest.raises(ValueError, match="weight"):
        tessera.Delaunay(points, weights=bad)
    with pytest.raises(ValueError, match="incremental"):
        tessera.Delaunay(points, weights=w, algorithm="lawson_flip")
