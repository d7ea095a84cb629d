"""Shared generators and helpers of the Python tests."""

import numpy as np


def canonical(simplices):
    """A triangle set as a set of sorted vertex triples: independent of order and rotation."""
    return set(map(tuple, np.sort(np.asarray(simplices), axis=1).tolist()))


def edge_set(pairs):
    return set(map(tuple, np.sort(np.asarray(pairs), axis=1).tolist()))


def uniform(n, seed):
    return np.random.default_rng(seed).random((n, 2))


def grid(k):
    x, y = np.meshgrid(np.arange(k, dtype=float), np.arange(k, dtype=float))
    return np.column_stack([x.ravel(), y.ravel()])


def circle(n):
    """n points on the unit circle, cocircular up to rounding (exactly, for the four on the axes)."""
    t = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
    return np.column_stack([np.cos(t), np.sin(t)])


def lattice_circle():
    """Integer points exactly on the circle x^2 + y^2 = 25^2 (all exactly cocircular)."""
    r = 25
    pts = {(x, y) for x in range(-r, r + 1) for y in range(-r, r + 1) if x * x + y * y == r * r}
    return np.array(sorted(pts), dtype=float)
