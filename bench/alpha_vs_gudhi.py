#!/usr/bin/env python3
"""The alpha filtration and its persistence: tessera's Python module against GUDHI's
(Debian python3-gudhi), one library and one input per process, as issue 18 asks:
GUDHI's AlphaComplex(points[, weights]).create_simplex_tree() + persistence(), against
tessera.AlphaComplex(points[, weights], threads=1) + persistence(). Both times include building the
triangulation from the points.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/alpha_vs_gudhi.py \
        --lib tessera|gudhi --input bunny|N [--weighted]

N points uniform in the unit cube (weights uniform in [0, 1e-4) with --weighted, as in
bench_alpha); bunny: ../shared/data/points3/bunny_5000.txt. Prints one JSON object in
Google Benchmark's form (one benchmark: its wall time in ms, and how much the peak resident
set grew over the call, in MiB), which scripts/bench stores.
GUDHI is used here and in python/tests only, as the reference.
"""

import argparse
import json
import os
import resource
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def points(which, weighted):
    if which == "bunny":
        path = os.path.join(HERE, "..", "..", "shared", "data", "points3", "bunny_5000.txt")
        xyz = np.loadtxt(path, skiprows=1)
    else:
        rng = np.random.default_rng(12345)
        xyz = rng.random((int(which), 3))
    weights = np.random.default_rng(6789).random(len(xyz)) * 1e-4 if weighted else None
    return xyz, weights


def run_tessera(xyz, weights):
    import tessera
    start = time.perf_counter()
    complex_ = tessera.AlphaComplex(xyz, weights=weights, threads=1)
    pairs = complex_.persistence()
    elapsed = time.perf_counter() - start
    return elapsed, len(complex_.filtration[0]), len(pairs), tessera.__version__


def run_gudhi(xyz, weights):
    import gudhi
    start = time.perf_counter()
    alpha = gudhi.AlphaComplex(points=xyz, weights=None if weights is None else list(weights))
    tree = alpha.create_simplex_tree()
    pairs = tree.persistence()
    elapsed = time.perf_counter() - start
    return elapsed, tree.num_simplices(), len(pairs), gudhi.__version__


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--lib", choices=["tessera", "gudhi"], required=True)
    parser.add_argument("--input", required=True, help="bunny, or a number of uniform points")
    parser.add_argument("--weighted", action="store_true")
    args = parser.parse_args()
    xyz, weights = points(args.input, args.weighted)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    elapsed, simplices, pairs, version = (run_tessera if args.lib == "tessera" else run_gudhi)(xyz, weights)
    growth = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024
    name = f"{args.lib}/{args.input}{'/weighted' if args.weighted else ''}"
    print(json.dumps({
        "about": {"library": args.lib, "version": version, "points": len(xyz)},
        "benchmarks": [{"name": name, "real_time": 1e3 * elapsed, "time_unit": "ms", "peak_growth_mib": growth,
                        "simplices": simplices, "persistence_pairs": pairs}],
    }))


if __name__ == "__main__":
    main()
