#!/usr/bin/env python3
"""Markdown table of the engine's headline figures (docs/engine.md), each case in its own
process, optionally against a baseline build of another commit, with runs alternated.

Usage:
    python3 bench/engine_table.py BUILD [--baseline OTHER_BUILD] [--runs N] [--only REGEX]

BUILD is a CMake build directory (e.g. build/release) holding bench/bench_delaunay2 and the
others. Every case runs N times (default 5) as a separate process; with --baseline the two
builds alternate (A, B, A, B, ...) so that a slow spell of the machine hits both. Reported:
the median in ms, the spread (max - min) / median of the N runs as the noise of that case,
the ratio to the anchor (CGAL, voro++) or to the 1-thread build, and, with a baseline, the
change of the median. --only keeps the cases whose name matches REGEX (and their anchors).
Python 3 standard library only.
"""

import json
import os
import platform
import re
import statistics
import subprocess
import sys

# name, binary, benchmark filter (an exact name), anchor case name or None
CASES = [
    ("Delaunay2 build, 10^6 uniform, 1 thread", "bench_delaunay2", "tessera_build/uniform/1000000", "CGAL Delaunay2"),
    ("CGAL Delaunay2", "bench_delaunay2", "cgal_build/uniform/1000000", None),
    ("Delaunay2 build, 10^6 uniform, 2 threads", "bench_delaunay2", "tessera_build/uniform_2threads/1000000/real_time",
     "Delaunay2 build, 10^6 uniform, 1 thread"),
    ("Delaunay2 build, 1000^2 grid", "bench_delaunay2", "tessera_build/grid/1000000", "Delaunay2 build, 10^6 uniform, 1 thread"),
    ("Delaunay2 remove 10%", "bench_delaunay2", "tessera_remove/1000000/iterations:1", "CGAL Delaunay2 remove"),
    ("CGAL Delaunay2 remove", "bench_delaunay2", "cgal_remove/1000000/iterations:1", None),
    ("Delaunay3 build, 10^6 uniform, 1 thread", "bench_delaunay3", "tessera_build/uniform/1000000", "CGAL Delaunay3"),
    ("CGAL Delaunay3", "bench_delaunay3", "cgal_build/uniform/1000000", None),
    ("Delaunay3 build, 10^6 uniform, 2 threads", "bench_delaunay3",
     "tessera_build/uniform_2threads/1000000/real_time", "Delaunay3 build, 10^6 uniform, 1 thread"),
    ("Delaunay3 build, 100^3 grid, 1 thread", "bench_delaunay3", "tessera_build/grid/1000000",
     "Delaunay3 build, 10^6 uniform, 1 thread"),
    ("Delaunay3 remove half of 10^5", "bench_dynamic3", "tessera_remove/uniform", "CGAL Delaunay3 remove"),
    ("CGAL Delaunay3 remove", "bench_dynamic3", "cgal_remove/uniform", None),
    ("Voronoi3 cells, 10^6, 2 threads", "bench_voronoi3", "tessera_total/1000000/2/real_time", "voro++"),
    ("voro++", "bench_voronoi3", "voropp/1000000/real_time", None),
]
MEMORY = [
    ("Delaunay3 peak memory, 1 thread (B/point)", ["memory_delaunay3", "1000000", "1"]),
    ("Delaunay3 peak memory, 2 threads (B/point)", ["memory_delaunay3", "1000000", "2"]),
]


def benchmark_command(build, binary, name):
    """The command line that runs the one benchmark called `name` (an exact name) of `binary`."""
    return [os.path.join(build, "bench", binary), "--benchmark_filter=^" + re.escape(name) + "$",
            "--benchmark_format=json"]


def run_benchmark(build, binary, name):
    """Google Benchmark's JSON output (context and benchmarks) of one case, in its own process."""
    out = subprocess.run(benchmark_command(build, binary, name), check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def milliseconds(bench, field="real_time"):
    """A time of one Google Benchmark result in ms."""
    return bench[field] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[bench["time_unit"]]


def run_case(build, binary, name):
    return milliseconds(run_benchmark(build, binary, name)["benchmarks"][0])


def memory_output(build, argv):
    """The output of a memory_delaunay* program: its lines, each ending in '= X bytes per point'."""
    return subprocess.run([os.path.join(build, "bench", argv[0])] + argv[1:], check=True, capture_output=True,
                          text=True).stdout


def bytes_per_point(output):
    """Every 'X bytes per point' figure of a memory_delaunay* output, in order."""
    return [float(v) for v in re.findall(r"= ([0-9.]+) bytes per point", output)]


def run_memory(build, argv):
    return bytes_per_point(memory_output(build, argv))[0]


def measure(builds, runs, fn, *args):
    """Per build, the list of `runs` results, runs alternated between the builds."""
    results = [[] for _ in builds]
    for _ in range(runs):
        for k, build in enumerate(builds):
            results[k].append(fn(build, *args))
    return results


def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def main(argv):
    if not argv or argv[0].startswith("-"):
        sys.exit(__doc__.strip())
    builds = [argv[0]]
    runs = 5
    only = None
    k = 1
    while k < len(argv):
        if argv[k] == "--baseline":
            builds.append(argv[k + 1])
            k += 2
        elif argv[k] == "--only":
            only = re.compile(argv[k + 1])
            k += 2
        elif argv[k] == "--runs":
            runs = int(argv[k + 1])
            k += 2
        else:
            sys.exit("unknown option " + argv[k])
    medians = {}
    rows = []
    cases = CASES
    if only is not None:
        wanted = {c[0] for c in CASES if only.search(c[0])}
        while True:  # the anchors, and theirs
            more = {c[3] for c in CASES if c[0] in wanted and c[3] is not None} - wanted
            if not more:
                break
            wanted |= more
        cases = [c for c in CASES if c[0] in wanted]
    for name, binary, bench, anchor in cases:
        res = measure(builds, runs, run_case, binary, bench)
        meds = [statistics.median(r) for r in res]
        medians[name] = meds
        noise = [(max(r) - min(r)) / statistics.median(r) for r in res]
        rows.append((name, meds, noise, anchor, "ms"))
    for name, args in (MEMORY if only is None or any(only.search(m[0]) for m in MEMORY) else []):
        res = measure(builds, min(runs, 3), run_memory, args)
        meds = [statistics.median(r) for r in res]
        noise = [(max(r) - min(r)) / statistics.median(r) for r in res]
        rows.append((name, meds, noise, None, "B"))

    print(f"{runs} runs per case, each its own process; {cpu_model()}, {os.cpu_count()} cores.")
    print()
    head = "| case | median | spread | ratio |"
    sep = "|---|---:|---:|---:|"
    if len(builds) == 2:
        head += " baseline median | baseline spread | change |"
        sep += "---:|---:|---:|"
    print(head)
    print(sep)
    for name, meds, noise, anchor, unit in rows:
        ratio = ""
        if anchor is not None:
            denominator = medians[anchor][0]
            ratio = f"{meds[0] / denominator:.2f} × {anchor}" if "thread" not in anchor or "2 threads" not in name \
                else f"{denominator / meds[0]:.2f} × faster than 1 thread"
        value = f"{meds[0]:.0f} ms" if unit == "ms" else f"{meds[0]:.1f}"
        line = f"| {name} | {value} | {100 * noise[0]:.0f}% | {ratio} |"
        if len(builds) == 2:
            base = f"{meds[1]:.0f} ms" if unit == "ms" else f"{meds[1]:.1f}"
            line += f" {base} | {100 * noise[1]:.0f}% | {100 * (meds[0] / meds[1] - 1):+.1f}% |"
        print(line)


if __name__ == "__main__":
    main(sys.argv[1:])
