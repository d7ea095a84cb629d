#!/usr/bin/env python3
"""tessera's Python module against scipy.spatial (Qhull), same points, one run each.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_vs_scipy.py \
        [--n 1000000] [--n3 1000000] [--nv3 100000] [--grid 50] [--dims 2,3] [--json]

Prints a markdown table (with --json, one JSON object instead: the rows, the counts compared
and the versions; scripts/bench stores and renders it). Each time is the whole call as a user
sees it, including the numpy results:
- Delaunay: the constructor, then .simplices and .neighbors (scipy computes both in its
  constructor; tessera makes them on first access); 2D (--n points in the unit square) and
  3D (--n3 points in the unit cube; scipy takes about 45 s at 10^6).
- Voronoi (2D): tessera with clip= (the cells clipped to the unit square) and .areas,
  against scipy's unclipped Voronoi (vertices, ridges, regions: it computes no cells or
  areas).
- Voronoi (3D, --nv3 points in the unit cube): tessera's cells clipped to the cube and
  .volumes, against scipy's unclipped Voronoi (vertices, ridges, regions; no volumes); and
  tessera's geometry=False (volumes, centroids, neighbours only) against its full cells.
- The --grid^3 integer grid in 3D: both times, and the number of zero-volume tetrahedra in
  each result (exact: integer determinants).
scipy is used here and in python/tests only, as the reference.
"""

import argparse
import json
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


def zero_volume_count(points, simplices):
    """The number of tetrahedra of zero volume, exactly, for integer coordinates (int64
    determinants: exact for coordinates below about 10^5)."""
    p = points.astype(np.int64)
    a, b, c, d = (p[simplices[:, i]] for i in range(4))
    u, v, w = a - d, b - d, c - d
    det = (u[:, 0] * (v[:, 1] * w[:, 2] - v[:, 2] * w[:, 1]) - u[:, 1] * (v[:, 0] * w[:, 2] - v[:, 2] * w[:, 0])
           + u[:, 2] * (v[:, 0] * w[:, 1] - v[:, 1] * w[:, 0]))
    return int(np.count_nonzero(det == 0))


def rows_2d(args, notes, facts):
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
    rows.append(("delaunay2", f"Delaunay, {args.n:,} uniform points (+ .simplices, .neighbors)", t_ours, t_scipy,
                 ">= 15x"))
    same = np.array_equal(canonical(simplices), canonical(scipy_simplices))
    t_ours_v, areas = timed(tessera_voronoi)
    t_scipy_v, _ = timed(scipy_voronoi)
    rows.append(("voronoi2", f"Voronoi, {args.n:,} points: tessera clipped cells + .areas, scipy unclipped",
                 t_ours_v, t_scipy_v, "faster"))
    notes.append(f"2D: {len(simplices):,} triangles, scipy {len(scipy_simplices):,}: "
                 f"{'the same triangles' if same else 'DIFFERENT triangles'}; cell areas sum to {areas.sum():.15g}")
    facts.update(n=args.n, triangles=len(simplices), scipy_triangles=len(scipy_simplices), same_triangles=bool(same),
                 area_sum=float(areas.sum()))
    return rows


def rows_3d(args, notes, facts):
    points = np.random.default_rng(args.seed).random((args.n3, 3))

    def delaunay(module, p):
        def run():
            tri = module.Delaunay(p)
            return tri.simplices, tri.neighbors
        return run

    rows = []
    t_ours, (simplices, _) = timed(delaunay(tessera, points))
    t_scipy, (scipy_simplices, _) = timed(delaunay(scipy.spatial, points))
    rows.append(("delaunay3", f"Delaunay, {args.n3:,} uniform 3D points (+ .simplices, .neighbors)", t_ours, t_scipy,
                 ">= 10x"))
    same = np.array_equal(canonical(simplices), canonical(scipy_simplices))
    notes.append(f"3D: {len(simplices):,} tetrahedra, scipy {len(scipy_simplices):,}: "
                 f"{'the same tetrahedra' if same else 'DIFFERENT tetrahedra'}")
    facts.update(n3=args.n3, tetrahedra=len(simplices), scipy_tetrahedra=len(scipy_simplices),
                 same_tetrahedra=bool(same))
    del simplices, scipy_simplices

    cloud = np.random.default_rng(args.seed + 1).random((args.nv3, 3))

    def scipy_voronoi3():
        vor = scipy.spatial.Voronoi(cloud)
        return vor.vertices, vor.ridge_points, vor.regions

    t_ours_v, volumes = timed(lambda: tessera.Voronoi(cloud, clip=(0, 0, 0, 1, 1, 1)).volumes)
    t_scipy_v, _ = timed(scipy_voronoi3)
    rows.append(("voronoi3", f"Voronoi, {args.nv3:,} 3D points: tessera clipped cells + .volumes, scipy unclipped",
                 t_ours_v, t_scipy_v, "faster"))
    t_lean, lean = timed(lambda: tessera.Voronoi(cloud, clip=(0, 0, 0, 1, 1, 1), geometry=False).volumes)
    notes.append(f"3D cell volumes sum to {volumes.sum():.15g}; geometry=False (volumes, centroids, neighbours only) "
                 f"{t_lean:.2f} s against {t_ours_v:.2f} s with the cells' vertices and faces")
    facts.update(nv3=args.nv3, volume_sum=float(volumes.sum()), volumes_only_s=t_lean,
                 volumes_only_same=bool(np.allclose(lean, volumes, rtol=1e-12, atol=0)))

    k = args.grid
    x, y, z = np.meshgrid(*(np.arange(k, dtype=float),) * 3, indexing="ij")
    grid = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    t_ours, (simplices, _) = timed(delaunay(tessera, grid))
    t_scipy, (scipy_simplices, _) = timed(delaunay(scipy.spatial, grid))
    flat_ours, flat_scipy = zero_volume_count(grid, simplices), zero_volume_count(grid, scipy_simplices)
    rows.append(("grid3", f"Delaunay, {k} x {k} x {k} grid: zero-volume tetrahedra tessera {flat_ours:,} of "
                 f"{len(simplices):,}, scipy {flat_scipy:,} of {len(scipy_simplices):,}",
                 t_ours, t_scipy, "0 flat, faster"))
    facts.update(grid=k, grid_tetrahedra=len(simplices), grid_flat=flat_ours, scipy_grid_tetrahedra=len(scipy_simplices),
                 scipy_grid_flat=flat_scipy)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=1_000_000, help="number of 2D points (default 10^6)")
    parser.add_argument("--n3", type=int, default=1_000_000, help="number of 3D points (default 10^6)")
    parser.add_argument("--nv3", type=int, default=100_000, help="number of 3D Voronoi points (default 10^5)")
    parser.add_argument("--grid", type=int, default=50, help="side of the 3D integer grid (default 50)")
    parser.add_argument("--dims", default="2,3", help="which rows: 2, 3 or 2,3 (default)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    args = parser.parse_args()
    dims = {int(d) for d in args.dims.split(",")}

    rows, notes, facts = [], [], {}
    if 2 in dims:
        rows += rows_2d(args, notes, facts)
    if 3 in dims:
        rows += rows_3d(args, notes, facts)

    if args.json:
        versions = {"python": platform.python_version(), "numpy": np.__version__, "scipy": scipy.__version__,
                    "tessera": tessera.__version__}
        print(json.dumps({"versions": versions, "notes": notes, "facts": facts,
                          "rows": [{"id": i, "name": name, "tessera_s": ours, "scipy_s": theirs, "target": target}
                                   for i, name, ours, theirs, target in rows]}, indent=1))
        return

    print(f"python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
          f"tessera {tessera.__version__}; " + "; ".join(notes) + "\n")
    print("| call | tessera | scipy | speed-up | target |")
    print("|---|---:|---:|---:|---|")
    for _, name, ours, theirs, target in rows:
        print(f"| {name} | {ours:.2f} s | {theirs:.2f} s | {theirs / ours:.1f}x | {target} |")


if __name__ == "__main__":
    main()
