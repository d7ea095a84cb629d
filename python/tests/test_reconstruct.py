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


def test_bad_input():
    with pytest.raises(ValueError, match="unknown curve method"):
        tessera.reconstruct(flower(10), method="cocone2d")
    with pytest.raises(NotImplementedError):
        tessera.reconstruct(np.zeros((5, 3)))
    bad = flower(10)
    bad[3, 1] = np.nan
    with pytest.raises(ValueError):
        tessera.reconstruct(bad)
