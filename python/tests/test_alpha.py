"""tessera.AlphaComplex against GUDHI's AlphaComplex (Debian python3-gudhi, exact precision):
the same simplices with the same values, and the same persistence diagram."""

import math

import numpy as np
import pytest

import tessera

gudhi = pytest.importorskip("gudhi")


def gudhi_tree(points, weights=None):
    return gudhi.AlphaComplex(points=points, weights=weights, precision="exact").create_simplex_tree()


def close(a, b):
    return a == b or abs(a - b) <= 1e-12 * max(1.0, abs(a), abs(b))


def expect_same_filtration(ac, tree):
    theirs = {tuple(sorted(s)): v for s, v in tree.get_filtration()}
    dims, simplices, values = ac.filtration
    assert len(theirs) == len(values)
    for d, s, v in zip(dims, simplices, values):
        key = tuple(sorted(int(x) for x in s[: d + 1]))
        assert close(theirs[key], v), (key, theirs[key], v)
    # Faces before cofaces, values never decreasing.
    assert np.all(np.diff(values) >= 0)


def expect_same_persistence(ac, tree):
    theirs = sorted((d, (b, e)) for d, (b, e) in tree.persistence())
    ours = sorted(ac.persistence())
    assert len(ours) == len(theirs)
    for (d1, (b1, e1)), (d2, (b2, e2)) in zip(ours, theirs):
        assert d1 == d2 and close(b1, b2) and (close(e1, e2) or (math.isinf(e1) and math.isinf(e2)))


@pytest.mark.parametrize("dim", [2, 3])
def test_random_points_equal_gudhi(dim):
    points = np.random.default_rng(dim).random((600, dim))
    ac = tessera.AlphaComplex(points)
    tree = gudhi_tree(points)
    expect_same_filtration(ac, tree)
    expect_same_persistence(ac, tree)


def test_weighted_points_equal_gudhi():
    rng = np.random.default_rng(5)
    points = rng.random((400, 3))
    weights = rng.uniform(-0.001, 0.004, 400)
    ac = tessera.AlphaComplex(points, weights=weights)
    tree = gudhi_tree(points, list(weights))
    expect_same_filtration(ac, tree)
    expect_same_persistence(ac, tree)


def test_grid_ties_equal_gudhi():
    grid = np.array([[i % 5, i // 5 % 5, i // 25] for i in range(125)], dtype=float)
    ac = tessera.AlphaComplex(grid)
    tree = gudhi_tree(grid)
    expect_same_filtration(ac, tree)
    expect_same_persistence(ac, tree)
    assert ac.betti(10.0) == (1, 0, 0)


def test_shape_and_errors():
    points = np.random.default_rng(7).random((300, 3))
    ac = tessera.AlphaComplex(points)
    alpha = ac.optimal_alpha()
    assert alpha >= ac.alpha_solid()
    assert ac.optimal_alpha(bisection=True) >= alpha
    shape = ac.shape(alpha)
    assert shape["solid_components"] <= 1
    assert shape["facets"].shape[1] == 3
    assert shape["vertices_on_boundary"] + shape["vertices_inside"] == 300
    classes = ac.classes(alpha)
    assert [c.size for c in classes] == [ac._core.count(k) for k in range(4)]
    # Below every value: an empty shape, not an error.
    assert ac.shape(-1.0, mode="regularized")["facets"].shape == (0, 3)
    with pytest.raises(ValueError):
        ac.shape(alpha, mode="solid")
    with pytest.raises(ValueError):
        ac.optimal_alpha(0)
    with pytest.raises(ValueError):
        ac.shape(float("nan"))
    with pytest.raises(ValueError):
        tessera.AlphaComplex([[0.0, 0.0, 0.0], [1.0, float("nan"), 0.0]])


def test_manifold_shape():
    points = np.random.default_rng(3).random((2000, 3))
    ac = tessera.AlphaComplex(points)
    spectrum = ac.spectrum("regularized")
    alpha = spectrum[len(spectrum) // 20]
    plain = ac.shape(alpha, mode="regularized")
    shape = ac.shape(alpha, manifold=True)
    assert plain["non_manifold"] > 0 and shape["non_manifold"] == 0
    assert shape["split_edges"] == plain["non_manifold"] and shape["split_vertices"] > 0
    facets, copies = shape["facets"], shape["copies"]
    # The same triangles over the input ids; every directed edge once, its reverse once.
    assert sorted(map(tuple, np.sort(copies[facets], axis=1))) == sorted(map(tuple, np.sort(plain["facets"], axis=1)))
    directed = np.vstack([facets[:, [0, 1]], facets[:, [1, 2]], facets[:, [2, 0]]])
    pairs = {tuple(e) for e in directed}
    assert len(pairs) == len(directed) and all((b, a) in pairs for a, b in pairs)
    assert len(np.unique(copies)) == shape["vertices_on_boundary"] < len(copies)


def test_union_of_balls():
    # Two crossing unit balls and a far small one: the closed form of the lens.
    points = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.3, 5, 0], [0.2, 0.1, 7]])
    weights = np.array([1.0, 1.0, 0.01, 0.01])
    union = tessera.AlphaComplex(points, weights).union_of_balls()
    ball = 4 / 3 * math.pi
    lens = math.pi * (2 - 1) ** 2 * (1 + 2 + 2 - 3 + 6 - 3) / 12
    assert union["volume"] == pytest.approx(2 * ball - lens + 2 * ball * 1e-3, rel=1e-12)
    assert union["ball_volume"].sum() == pytest.approx(union["volume"], rel=1e-10)
    assert union["area"] == pytest.approx(8 * math.pi - 2 * 2 * math.pi * 0.5 + 8 * math.pi * 0.01, rel=1e-12)
    with pytest.raises(ValueError):
        tessera.AlphaComplex(points, weights).union_of_balls(float("nan"))
