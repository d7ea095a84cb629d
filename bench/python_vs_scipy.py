#!/usr/bin/env python3
"""tessera's Python module against scipy.spatial (Qhull), same points, one run each.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_vs_scipy.py [--n 1000000]

Prints a markdown table. Each time is the whole call as a user sees it, including the
numpy results:
- Delaunay: the constructor, then .simplices and .neighbors (scipy computes both in its
  constructor; tessera makes them on first access).
- Voronoi: tessera with clip= (the cells clipped to the unit square) and .areas, against
  scipy's unclipped Voronoi (vertices, ridges, regions: it computes no cells or areas).
scipy is used here and in python/tests only, as the reference.
"""

import argparse
import platform
import time

import numpy as np
import scipy
import scipy.spatial

import tessera


def timed(f):
    start = time.perf_counter()
    result = f()
    return time.perf_counter() - start, result


def canonical(simplices):
    """Triangles as sorted vertex triples in sorted order: equal for equal triangle sets."""
    rows = np.sort(simplices, axis=1)
    return rows[np.lexsort(rows.T[::-1])]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=1_000_000, help="number of points (default 10^6)")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    points = np.random.default_rng(args.seed).random((args.n, 2))

    def tessera_delaunay():
        tri = tessera.Delaunay(points)
        return tri.simplices, tri.neighbors

    def scipy_delaunay():
        tri = scipy.spatial.Delaunay(points)
        return tri.simplices, tri.neighbors

    def tessera_voronoi():
        return tessera.Voronoi(points, clip=(0.0, 0.0, 1.0, 1.0)).areas

    def scipy_voronoi():
        vor = scipy.spatial.Voronoi(points)
        return vor.vertices, vor.ridge_points, vor.regions

    rows = []
    t_ours, (simplices, _) = timed(tessera_delaunay)
    t_scipy, (scipy_simplices, _) = timed(scipy_delaunay)
    rows.append((f"Delaunay, {args.n:,} uniform points (+ .simplices, .neighbors)", t_ours, t_scipy, ">= 15x"))
    same = np.array_equal(canonical(simplices), canonical(scipy_simplices))
    t_ours_v, areas = timed(tessera_voronoi)
    t_scipy_v, _ = timed(scipy_voronoi)
    rows.append((f"Voronoi, {args.n:,} points: tessera clipped cells + .areas, scipy unclipped",
                 t_ours_v, t_scipy_v, "faster"))

    print(f"python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
          f"tessera {tessera.__version__}; {len(simplices):,} triangles, scipy {len(scipy_simplices):,}: "
          f"{'the same triangles' if same else 'DIFFERENT triangles'}; cell areas sum to {areas.sum():.15g}\n")
    print("| call | tessera | scipy | speed-up | target |")
    print("|---|---:|---:|---:|---|")
    for name, ours, theirs, target in rows:
        print(f"| {name} | {ours:.2f} s | {theirs:.2f} s | {theirs / ours:.1f}x | {target} |")


if __name__ == "__main__":
    main()
