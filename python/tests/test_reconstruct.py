"""tessera.reconstruct: curves through samples of closed and open curves."""

import numpy as np
import pytest

import tessera


def flower(n):
    t = 2 * np.pi * np.arange(n) / n
    r = 1 + 0.3 * np.cos(5 * t)
    return np.column_stack([r * np.cos(t), r * np.sin(t)])


@pytest.mark.parametrize("method", ["crust", "nn-crust"])
def test_closed_curves_are_the_polygons_in_sample_order(method):
    points = np.vstack([flower(500), 0.2 * flower(200) + [5, 0]])
    result = tessera.reconstruct(points, method=method)
    assert result.closed == [True, True]
    np.testing.assert_array_equal(result.curves[0], np.arange(500))
    np.testing.assert_array_equal(result.curves[1], np.arange(500, 700))
    assert result.edges.shape == (700, 2)
    assert result.curves[0].dtype == np.int32


def test_open_arc_is_one_polyline():
    t = np.linspace(0, np.pi, 41)
    result = tessera.reconstruct(np.column_stack([np.cos(t), np.sin(t)]))
    assert result.closed == [False]
    np.testing.assert_array_equal(result.curves[0], np.arange(41))


def sphere(n):
    i = np.arange(n)
    z = 1 - (2 * i + 1) / n
    r = np.sqrt(1 - z * z)
    a = np.pi * (3 - np.sqrt(5)) * i
    return np.column_stack([r * np.cos(a), r * np.sin(a), z])


def test_sphere_surface_is_closed_and_outward():
    points = sphere(1000)
    s = tessera.reconstruct(points)
    assert len(s.indices) == 1000 and len(s.triangles) == 2 * 1000 - 4   # Euler: genus 0
    # Every directed edge once and its reverse once.
    e = np.concatenate([s.triangles[:, [0, 1]], s.triangles[:, [1, 2]], s.triangles[:, [2, 0]]])
    forward = {tuple(x) for x in e}
    assert len(forward) == len(e) and all((b, a) in forward for a, b in forward)
    v = s.vertices[s.triangles]
    volume = np.einsum("ij,ij->i", v[:, 0], np.cross(v[:, 1], v[:, 2])).sum() / 6
    assert 0.95 * 4 * np.pi / 3 < volume < 4 * np.pi / 3
    np.testing.assert_array_equal(s.vertices, points[s.indices])


def test_bad_input():
    with pytest.raises(ValueError, match="unknown curve method"):
        tessera.reconstruct(flower(10), method="cocone2d")
    with pytest.raises(ValueError, match="reconstructs curves"):
        tessera.reconstruct(sphere(50), method="crust")
    with pytest.raises(ValueError, match="coplanar"):
        tessera.reconstruct(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.0]]))
    bad = flower(10)
    bad[3, 1] = np.nan
    with pytest.raises(ValueError):
        tessera.reconstruct(bad)
