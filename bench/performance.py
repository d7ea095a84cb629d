#!/usr/bin/env python3
"""docs/performance.md from the benchmarks: runs them, keeps their JSON, renders the tables.

Usage (scripts/bench runs this):
    scripts/bench [--only REGEX] [--runs N] [--build DIR] [--output FILE]
    scripts/bench --render-only bench/results/DATE.json [MORE.json ...] [--output FILE]
    scripts/bench --list

Every case (one Google Benchmark benchmark of one binary in build/release/bench, one
memory_delaunay* measurement, or one half of bench/python_vs_scipy.py) runs in its own
process, with --benchmark_format=json. The N runs (default 3) are rounds over all the chosen
cases, so that a slow spell of the machine hits every case alike; a time is the median of its
runs, a ratio the median of the ratios of the runs paired round by round, and the spread
(max - min) / median of a case's runs. The raw output of every run goes to
bench/results/<YYYY-MM-DD>.json (-2, -3, ... when that day has one already), written after
every case, and docs/performance.md is rendered from it and bench/performance.md.in. Cases
that were not run (not chosen by --only, not in this build, failed) are rendered as "not
run" rows, never with numbers of another run. --render-only with several results files
renders each table from the last of them that ran any of its cases (each table's numbers
come from one run; the page says which run gave which tables): after `--only` runs of
some tables, the page keeps the others' last full measurement.

--only REGEX runs the cases whose id (`--list` prints them, e.g.
bench_delaunay2:tessera_build/uniform/1000000) matches, with the cases their rows compare
against (CGAL, voro++, our 1-thread build). Missing benchmark binaries are built with
`cmake --build BUILD --target ...`; nothing else is built or configured. Python 3 standard
library only.
"""

import argparse
import datetime
import json
import os
import re
import shlex
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no __pycache__ in bench/

import engine_table  # noqa: E402  (the case runner, memory parsing, CPU model)
import predicates_table  # noqa: E402  (ns per call of bench_predicates results)

TEMPLATE = os.path.join(HERE, "performance.md.in")
RESULTS = os.path.join(HERE, "results")
OUTPUT = os.path.join(ROOT, "docs", "performance.md")
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable

# ---------------------------------------------------------------------------------------------
# Cases: what runs in one process.

CASES = {}  # id -> {"kind", "binary", "name"}


def gbench(binary, name):
    """A Google Benchmark case: the benchmark called `name` (exactly) of `binary`."""
    case_id = f"{binary}:{name}"
    CASES[case_id] = {"kind": "gbench", "binary": binary, "name": name}
    return case_id


def memory(binary, *args):
    """A memory_delaunay* run with these arguments."""
    case_id = f"{binary}:{'/'.join(args)}"
    CASES[case_id] = {"kind": "memory", "binary": binary, "args": list(args)}
    return case_id


def python_script(case_id, script, *args):
    """A Python script of bench/ that prints one JSON object, run with the build's module."""
    CASES[case_id] = {"kind": "python", "script": script, "args": list(args)}
    return case_id


def python_rows(dims):
    """bench/python_vs_scipy.py --dims `dims` (one process for all of that dimension's rows)."""
    return python_script(f"python_vs_scipy:{dims}d", "python_vs_scipy.py", "--dims", str(dims), "--json")


def gudhi_case(lib, points, weighted=False):
    """bench/alpha_vs_gudhi.py: one library, one input."""
    args = ["--lib", lib, "--input", points] + (["--weighted"] if weighted else [])
    return python_script(f"alpha_vs_gudhi:{lib}/{points}{'/weighted' if weighted else ''}", "alpha_vs_gudhi.py", *args)


def case_command(case_id, build):
    case = CASES[case_id]
    if case["kind"] == "gbench":
        return engine_table.benchmark_command(build, case["binary"], case["name"])
    if case["kind"] == "memory":
        return [os.path.join(build, "bench", case["binary"])] + case["args"]
    return [PYTHON, os.path.join(HERE, case["script"])] + case["args"]


def shown_command(case_id, build):
    """The command as a reader would type it from the repository root."""
    rel = os.path.relpath(build, ROOT)
    case = CASES[case_id]
    if case["kind"] == "python":
        return f"PYTHONPATH={rel}/python /usr/bin/python3 bench/{case['script']} " + " ".join(case["args"])
    if case["kind"] == "gbench":
        return (f"{rel}/bench/{case['binary']} --benchmark_filter='^{re.escape(case['name'])}$' "
                f"--benchmark_format=json")
    return " ".join(shlex.quote(a) for a in case_command(case_id, rel))


def run_once(case_id, build):
    """One run of a case: what is stored for it in the results file."""
    case = CASES[case_id]
    if case["kind"] == "gbench":
        out = engine_table.run_benchmark(build, case["binary"], case["name"])
        return {"context": out.get("context", {}), "benchmarks": out.get("benchmarks", [])}
    if case["kind"] == "memory":
        text = engine_table.memory_output(build, [case["binary"]] + case["args"])
        return {"stdout": text, "bytes_per_point": engine_table.bytes_per_point(text)}
    env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"))
    out = subprocess.run(case_command(case_id, build), check=True, capture_output=True, text=True, env=env).stdout
    return json.loads(out)


# ---------------------------------------------------------------------------------------------
# Values of a case's runs.

def ms(run):
    return engine_table.milliseconds(run["benchmarks"][0])


def ns_per_call(run):
    values = list(predicates_table.ns_per_call({"benchmarks": run["benchmarks"]}).values())
    return values[0] if values else None


def per_second(run):
    return run["benchmarks"][0].get("items_per_second")


def counter(name):
    return lambda run: run["benchmarks"][0].get(name)


def bytes_per_point(k):
    return lambda run: run["bytes_per_point"][k] if len(run["bytes_per_point"]) > k else None


def python_row(row_id, field):
    def value(run):
        for row in run["rows"]:
            if row["id"] == row_id:
                return row[field]
        return None
    return value


def python_fact(name):
    return lambda run: run["facts"].get(name)


def usable(run):
    if "error" in run:
        return False
    if "benchmarks" in run:
        return bool(run["benchmarks"])
    return True


def series(results, case_id, metric):
    """Per run (round), the metric's value, None where that run gave none."""
    entry = results["cases"].get(case_id)
    if entry is None:
        return None
    values = []
    for run in entry["runs"]:
        value = None
        if usable(run):
            try:
                value = metric(run)
            except (KeyError, IndexError, TypeError, ZeroDivisionError):
                value = None
        values.append(value)
    return values if any(v is not None for v in values) else None


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def spread(values):
    values = [v for v in values if v is not None]
    if len(values) < 2 or not statistics.median(values):
        return None
    return (max(values) - min(values)) / statistics.median(values)


def paired(a, b, f):
    """Median over the rounds of f(a_i, b_i); the medians' f when the rounds do not pair."""
    if a is None or b is None:
        return None
    pairs = [(x, y) for x, y in zip(a, b) if x is not None and y is not None]
    if len(a) == len(b) and pairs:
        return statistics.median(f(x, y) for x, y in pairs)
    ma, mb = median(a), median(b)
    return None if ma is None or mb is None else f(ma, mb)


# ---------------------------------------------------------------------------------------------
# Formatting.

def fmt_ms(v):
    return f"{v:.0f} ms" if v >= 100 else (f"{v:.1f} ms" if v >= 10 else f"{v:.2f} ms")


def fmt_s(v):
    return f"{v / 1000:.2f} s"


def fmt_mib(v):
    return f"{v:.0f} MiB"


def peak_mib(run):
    return run["benchmarks"][0]["peak_growth_mib"]


def fmt_bpp(v):
    return f"{v:.1f} B/point"


def fmt_ratio(v):
    return f"{v:.3f}" if v < 0.1 else f"{v:.2f}"


def fmt_spread(v):
    return "—" if v is None else f"{100 * v:.0f}%"


OPS = {"<=": (lambda a, b: a <= b, "≤"), ">=": (lambda a, b: a >= b, "≥"), "<": (lambda a, b: a < b, "<"),
       ">": (lambda a, b: a > b, ">"), "==": (lambda a, b: a == b, "=")}


def verdict(value, target):
    """'≤ 0.5 × CGAL: met' from the value and (op, bound, text)."""
    op, bound, text = target
    if value is None:
        return f"{text}: not run"
    return f"{text}: {'met' if OPS[op][0](value, bound) else 'missed'}"


# ---------------------------------------------------------------------------------------------
# Tables. A row: label, its case and metric (the value shown), an optional case shown beside
# it (the anchor: CGAL, voro++), ratios, and a target on the value itself.

class Ratio:
    """kind 'over': case / ref; 'speedup': ref / case; 'value': metric of the case alone."""

    def __init__(self, kind, ref, text, target=None, metric=None, fmt=None):
        self.kind, self.ref, self.text, self.target, self.metric = kind, ref, text, target, metric
        self.fmt = fmt or fmt_ratio

    def cases(self):
        return [self.ref] if self.ref else []


class Row:
    def __init__(self, label, case, metric=ms, fmt=fmt_ms, anchor=None, ratios=(), target=None):
        self.label, self.case, self.metric, self.fmt = label, case, metric, fmt
        self.anchor, self.ratios, self.target = anchor, list(ratios), target

    def cases(self):
        out = [self.case] + ([self.anchor] if self.anchor else [])
        for r in self.ratios:
            out += r.cases()
        return out


class Table:
    def __init__(self, key, only, first, anchor_name, rows, facts=None, columns=None):
        self.key, self.only, self.first, self.anchor_name, self.rows = key, only, first, anchor_name, rows
        self.facts, self.columns = facts, columns

    def cases(self):
        out = []
        for row in self.rows:
            for c in row.cases():
                if c not in out:
                    out.append(c)
        return out


def render_generic(table, results):
    head = f"| {table.first} | tessera | spread | {table.anchor_name} | ratio | target |"
    lines = [head, "|---|---:|---:|---:|---|---|"]
    for row in table.rows:
        ours = series(results, row.case, row.metric)
        targets = [r.target for r in row.ratios if r.target] + ([row.target] if row.target else [])
        if ours is None:
            lines.append(f"| {row.label} | not run | | | | "
                         + "; ".join(verdict(None, t) for t in targets) + " |")
            continue
        anchor = "—"
        if row.anchor:
            theirs = series(results, row.anchor, row.metric)
            anchor = "not run" if theirs is None else row.fmt(median(theirs))
        ratios, verdicts = [], []
        for r in row.ratios:
            metric = r.metric or row.metric
            mine = series(results, row.case, metric)
            if r.kind == "value":
                value = median(mine) if mine else None
            else:
                ref = series(results, r.ref, metric)
                value = paired(mine, ref, (lambda a, b: a / b) if r.kind == "over" else (lambda a, b: b / a))
            ratios.append(f"{r.fmt(value)} {r.text}" if value is not None else f"n/a ({r.text}: not run)")
            if r.target:
                verdicts.append(verdict(value, r.target))
        if row.target:
            verdicts.append(verdict(median(ours), row.target))
        lines.append(f"| {row.label} | {row.fmt(median(ours))} | {fmt_spread(spread(ours))} | {anchor} | "
                     f"{'; '.join(ratios)} | {'; '.join(verdicts)} |")
    return lines


# Predicates: tessera and CGAL per predicate and input.
PREDICATE_TARGETS = {  # issue 2: the filtered predicates; issue 15: the adaptive stage
    ("orient2d", "easy"), ("incircle", "easy"), ("orient3d", "easy"), ("insphere", "easy"),
    ("incircle", "near_degenerate"), ("insphere", "near_degenerate")}
PREDICATE_CASES = {(p, i, lib): gbench("bench_predicates", f"{p}/{i}/{lib}")
                   for p in predicates_table.PREDICATES for i in predicates_table.INPUTS for lib in ("tessera", "cgal")}


def render_predicates(table, results):
    lines = ["| predicate | input | tessera ns/call | spread | CGAL ns/call | tessera / CGAL | exact zeros | target |",
             "|---|---|---:|---:|---:|---:|---:|---|"]
    for p in predicates_table.PREDICATES:
        for i in predicates_table.INPUTS:
            ours = series(results, PREDICATE_CASES[(p, i, "tessera")], ns_per_call)
            cgal = series(results, PREDICATE_CASES[(p, i, "cgal")], ns_per_call)
            target = ("<=", 1.0, "≤ 1.0 × CGAL") if (p, i) in PREDICATE_TARGETS else None
            if ours is None:
                lines.append(f"| {p} | {i} | not run | | | | | {verdict(None, target) if target else ''} |")
                continue
            ratio = paired(ours, cgal, lambda a, b: a / b)
            zeros = median(series(results, PREDICATE_CASES[(p, i, "tessera")], counter("zero_frac")) or [])
            lines.append(f"| {p} | {i} | {predicates_table.fmt(median(ours))} | {fmt_spread(spread(ours))} | "
                         f"{predicates_table.fmt(median(cgal)) if cgal else 'not run'} | "
                         f"{fmt_ratio(ratio) if ratio is not None else 'n/a'} | "
                         f"{'' if zeros is None else f'{100 * zeros:.0f}%'} | "
                         f"{verdict(ratio, target) if target else ''} |")
    return lines


def render_python(table, results):
    lines = ["| call | tessera | spread | scipy | speed-up | target |", "|---|---:|---:|---:|---:|---|"]
    rows = [  # id, dims, label, target on the speed-up
        ("delaunay2", 2, "`Delaunay(points)` of uniform points in the unit square, then `.simplices` and `.neighbors`",
         (">=", 15.0, "≥ 15 ×")),
        ("voronoi2", 2, "`Voronoi(points, clip=(0, 0, 1, 1)).areas` against scipy's unclipped `Voronoi(points)`",
         (">", 1.0, "faster")),
        ("delaunay3", 3, "`Delaunay` of uniform points in the unit cube, then `.simplices` and `.neighbors`",
         (">=", 10.0, "≥ 10 ×")),
        ("voronoi3", 3, "`Voronoi` of uniform 3D points: tessera's clipped cells and `.volumes`, scipy's unclipped "
                        "diagram", None),
        ("grid3", 3, "`Delaunay` of the integer grid, the same", (">", 1.0, "faster")),
    ]
    for row_id, dims, label, target in rows:
        case = f"python_vs_scipy:{dims}d"
        ours = series(results, case, python_row(row_id, "tessera_s"))
        theirs = series(results, case, python_row(row_id, "scipy_s"))
        if ours is None:
            lines.append(f"| {label} | not run | | | | {verdict(None, target) if target else ''} |")
            continue
        speedup = paired(ours, theirs, lambda a, b: b / a)
        lines.append(f"| {label} | {median(ours):.2f} s | {fmt_spread(spread(ours))} | {median(theirs):.2f} s | "
                     f"{speedup:.1f} × | {verdict(speedup, target) if target else ''} |")
    case = "python_vs_scipy:3d"
    flat = series(results, case, python_fact("grid_flat"))
    if flat is None:
        lines.append("| zero-volume tetrahedra on that grid (exact integer determinants) | not run | | | | 0: not run |")
    else:
        last = last_run(results, case)["facts"]
        lines.append(f"| zero-volume tetrahedra on that grid (exact integer determinants) | "
                     f"{last['grid_flat']:,} of {last['grid_tetrahedra']:,} | | "
                     f"{last['scipy_grid_flat']:,} of {last['scipy_grid_tetrahedra']:,} | | "
                     f"{verdict(max(v for v in flat if v is not None), ('==', 0, '0'))} |")
    lean = series(results, case, python_fact("volumes_only_s"))
    full = series(results, case, python_row("voronoi3", "tessera_s"))
    label = "3D `Voronoi(..., geometry=False)`: volumes, centroids and neighbours only, against the full cells above"
    if lean is None:
        lines.append(f"| {label} | not run | | | | |")
    else:
        lines.append(f"| {label} | {median(lean):.2f} s | {fmt_spread(spread(lean))} | | "
                     f"{paired(lean, full, lambda a, b: b / a):.1f} × faster than the full cells | |")
    return lines


def last_run(results, case_id):
    for run in reversed(results["cases"].get(case_id, {}).get("runs", [])):
        if usable(run):
            return run
    return None


def facts_python(results):
    out = []
    two, three = last_run(results, "python_vs_scipy:2d"), last_run(results, "python_vs_scipy:3d")
    run = three or two
    if run:
        v = run["versions"]
        out.append(f"python {v['python']}, numpy {v['numpy']}, scipy {v['scipy']}, tessera {v['tessera']}.")
    if two:
        f = two["facts"]
        out.append(f"2D: {f['n']:,} points; tessera {f['triangles']:,} triangles, scipy {f['scipy_triangles']:,}: "
                   f"{'the same triangles' if f['same_triangles'] else 'DIFFERENT triangles'}; "
                   f"the clipped cells' areas sum to {f['area_sum']:.15g}.")
    if three:
        f = three["facts"]
        out.append(f"3D: {f['n3']:,} points; tessera {f['tetrahedra']:,} tetrahedra, scipy {f['scipy_tetrahedra']:,}: "
                   f"{'the same tetrahedra' if f['same_tetrahedra'] else 'DIFFERENT tetrahedra'}. Voronoi of "
                   f"{f['nv3']:,} points: volumes sum to {f['volume_sum']:.15g}, geometry=False gives "
                   f"{'the same volumes' if f['volumes_only_same'] else 'DIFFERENT volumes'}. Grid "
                   f"{f['grid']} × {f['grid']} × {f['grid']}.")
    return out


def facts_weighted(results):
    out = []
    hidden = []
    for label, case in (("Regular2", "bench_regular:tessera_regular2/1000000"),
                        ("CGAL RT2", "bench_regular:cgal_regular2/1000000"),
                        ("Regular3", "bench_regular:tessera_regular3/1000000"),
                        ("CGAL RT3", "bench_regular:cgal_regular3/1000000")):
        run = last_run(results, case)
        if run:
            hidden.append(f"{label} {int(run['benchmarks'][0].get('hidden', -1)):,}")
    if hidden:
        out.append("Hidden points: " + ", ".join(hidden) + ".")
    run = last_run(results, "bench_voronoi3:power_agreement/10000/iterations:1")
    if run:
        b = run["benchmarks"][0]
        out.append(f"Power cells of 10^4 of the points against voro++'s container_poly, cell by cell: largest "
                   f"relative volume difference {b.get('max_relative_volume_difference', float('nan')):.2g}, "
                   f"{int(b.get('neighbour_mismatches', -1))} cells with other neighbours, "
                   f"{int(b.get('tessera_empty_cells', -1))} empty cells here and "
                   f"{int(b.get('voropp_empty_cells', -1))} in voro++.")
    return [" ".join(out)] if out else []


def facts_voronoi3(results):
    out = []
    for label, case in (("voro++", "bench_voronoi3:voropp/1000000/real_time"),
                        ("tessera, 1 thread", "bench_voronoi3:tessera_total/1000000/1/real_time"),
                        ("tessera, 2 threads", "bench_voronoi3:tessera_total/1000000/2/real_time")):
        run = last_run(results, case)
        if run:
            b = run["benchmarks"][0]
            out.append(f"{label}: {b.get('neighbours_per_cell', float('nan')):.4f} neighbours per cell, volumes summing "
                       f"to {b.get('volume', float('nan')):.12g}.")
    return [" ".join(out)] if out else []


def facts_cdt(results):
    out = []
    ours, cgal = last_run(results, "bench_cdt2:mesh/tessera/iterations:1"), last_run(results, "bench_cdt2:mesh/cgal/iterations:1")
    if ours:
        b = ours["benchmarks"][0]
        text = (f"The mesh: tessera {b.get('triangles', 0):,.0f} triangles, {b.get('bad_left', 0):.0f} bad triangles left, "
                f"smallest angle {b.get('min_angle', float('nan')):.1f}°")
        if cgal:
            text += f"; CGAL {cgal['benchmarks'][0].get('triangles', 0):,.0f} triangles"
        out.append(text + ".")
    ours, cgal = last_run(results, "bench_cdt2:cdt/tessera/iterations:1"), last_run(results, "bench_cdt2:cdt/cgal/iterations:1")
    if ours:
        b = ours["benchmarks"][0]
        text = f"The CDT: tessera {b.get('triangles', 0):,.0f} triangles of {b.get('constraints', 0):,.0f} constraints"
        if cgal:
            text += f", CGAL {cgal['benchmarks'][0].get('triangles', 0):,.0f}"
        out.append(text + ".")
    return [" ".join(out)] if out else []


D2 = "bench_delaunay2"
D3 = "bench_delaunay3"
d2_uniform = gbench(D2, "tessera_build/uniform/1000000")
d2_grid = gbench(D2, "tessera_build/grid/1000000")
d3_uniform = gbench(D3, "tessera_build/uniform/1000000")
d3_grid = gbench(D3, "tessera_build/grid/1000000")
prox_build = gbench("bench_proximity", "delaunay_build/1000000")
v2_build = gbench("bench_voronoi2", "delaunay_build/1000000")
voropp = gbench("bench_voronoi3", "voropp/1000000/real_time")
v3_total1 = gbench("bench_voronoi3", "tessera_total/1000000/1/real_time")
mesh_cgal = gbench("bench_cdt2", "mesh/cgal/iterations:1")
r3_build1 = gbench("bench_regular", "tessera_regular3/1000000")
A = "bench_alpha"


def alpha_row(label, case, threads=1, fmt=fmt_s, target=("<=", 0.5, "≤ 0.5 × CGAL")):
    """bench_alpha: ours (tessera_alpha<weighted>/n/threads) against CGAL's one-thread run of the same points."""
    cgal = gbench(A, f"cgal_alpha<{case}/1")
    return Row(label, gbench(A, f"tessera_alpha<{case}/{threads}"), fmt=fmt, anchor=cgal,
               ratios=[Ratio("over", cgal, "× CGAL", target)])
def memory_alpha_row(label, *args):
    """memory_alpha: the complex's peak growth, and its ratio to the triangulation's in the same run."""
    return Row(label, memory("memory_alpha", *args), metric=bytes_per_point(1), fmt=fmt_bpp,
               ratios=[Ratio("value", None, "× the triangulation's", ("<=", 2.0, "≤ 2 × the triangulation's"),
                             metric=lambda run: run["bytes_per_point"][1] / run["bytes_per_point"][0])])


def gudhi_row(label, points, weighted=False, fmt=fmt_s):
    """alpha_vs_gudhi.py: tessera's Python module against GUDHI's on the same points."""
    theirs = gudhi_case("gudhi", points, weighted)
    return Row(label, gudhi_case("tessera", points, weighted), fmt=fmt, anchor=theirs,
               ratios=[Ratio("over", theirs, "× GUDHI", ("<=", 0.2, "≤ 0.2 × GUDHI"))])


voropp_poly = gbench("bench_voronoi3", "voropp_poly/1000000/real_time")
power_total1 = gbench("bench_voronoi3", "power_total/1000000/1/real_time")
power_agreement = gbench("bench_voronoi3", "power_agreement/10000/iterations:1")
queries = Ratio("value", None, "M queries/s", metric=lambda run: per_second(run) / 1e6)

TABLES = [
    Table("predicates", "^bench_predicates:", None, None, [], columns=render_predicates),
    Table("delaunay2", "^(bench_delaunay2|bench_voronoi2|memory_delaunay2):", "10^6 points", "CGAL", [
        Row("build, uniform in the unit square, 1 thread", d2_uniform, anchor=gbench(D2, "cgal_build/uniform/1000000"),
            ratios=[Ratio("over", gbench(D2, "cgal_build/uniform/1000000"), "× CGAL", ("<=", 0.5, "≤ 0.5 × CGAL"))]),
        Row("the same, 2 threads (wall time)", gbench(D2, "tessera_build/uniform_2threads/1000000/real_time"),
            ratios=[Ratio("speedup", d2_uniform, "× faster than our 1 thread", (">=", 1.6, "≥ 1.6 ×"))]),
        Row("build, 1000 × 1000 integer grid", d2_grid, anchor=gbench(D2, "cgal_build/grid/1000000"),
            ratios=[Ratio("over", d2_uniform, "× our uniform", ("<=", 1.5, "≤ 1.5 × our uniform")),
                    Ratio("over", gbench(D2, "cgal_build/grid/1000000"), "× CGAL")]),
        Row("remove 10% of the vertices, random order", gbench(D2, "tessera_remove/1000000/iterations:1"),
            anchor=gbench(D2, "cgal_remove/1000000/iterations:1"),
            ratios=[Ratio("over", gbench(D2, "cgal_remove/1000000/iterations:1"), "× CGAL", ("<=", 1.0, "≤ CGAL"))]),
        Row("build, uniform, one thread per core (bench_voronoi2: the reference of the next row)", v2_build),
        Row("clipped Voronoi cells (areas, neighbours), box", gbench("bench_voronoi2", "clip_cells_box/1000000"),
            ratios=[Ratio("over", v2_build, "× our build", ("<=", 2.0, "≤ 2 × our build"))]),
        Row("peak memory of the build, vector moved in", memory("memory_delaunay2", "1000000"),
            metric=bytes_per_point(0), fmt=fmt_bpp, target=("<=", 60.0, "≤ 60 B/point beyond the input")),
        Row("the same, points passed as a span (copied)", "memory_delaunay2:1000000", metric=bytes_per_point(1),
            fmt=fmt_bpp),
    ]),
    Table("delaunay3", "^(bench_delaunay3|bench_dynamic3|memory_delaunay3):", "10^6 points", "CGAL", [
        Row("build, uniform in the unit cube, 1 thread", d3_uniform, anchor=gbench(D3, "cgal_build/uniform/1000000"),
            ratios=[Ratio("over", gbench(D3, "cgal_build/uniform/1000000"), "× CGAL", ("<=", 0.5, "≤ 0.5 × CGAL"))]),
        Row("the same, 2 threads (wall time; CGAL: Parallel_tag)", gbench(D3, "tessera_build/uniform_2threads/1000000/real_time"),
            anchor=gbench(D3, "cgal_parallel_build/uniform_2threads/1000000/real_time"),
            ratios=[Ratio("speedup", d3_uniform, "× faster than our 1 thread", (">=", 1.6, "≥ 1.6 ×")),
                    Ratio("over", gbench(D3, "cgal_parallel_build/uniform_2threads/1000000/real_time"),
                          "× CGAL's parallel", ("<", 1.0, "faster than CGAL's parallel"))]),
        Row("build, 100 × 100 × 100 grid, 1 thread", d3_grid, anchor=gbench(D3, "cgal_build/grid/1000000"),
            ratios=[Ratio("over", d3_uniform, "× our uniform", ("<=", 2.0, "≤ 2 × our uniform")),
                    Ratio("over", gbench(D3, "cgal_build/grid/1000000"), "× CGAL")]),
        Row("the same, 2 threads (wall time)", gbench(D3, "tessera_build/grid_2threads/1000000/real_time"),
            ratios=[Ratio("speedup", d3_grid, "× faster than 1 thread")]),
        Row("peak memory, 1 thread", memory("memory_delaunay3", "1000000", "1"), metric=bytes_per_point(0),
            fmt=fmt_bpp, target=("<=", 250.0, "≤ 250 B/point")),
        Row("peak memory, 2 threads", memory("memory_delaunay3", "1000000", "2"), metric=bytes_per_point(0),
            fmt=fmt_bpp, target=("<=", 250.0, "≤ 250 B/point")),
        Row("remove half of 10^5 uniform points, random order", gbench("bench_dynamic3", "tessera_remove/uniform"),
            anchor=gbench("bench_dynamic3", "cgal_remove/uniform"),
            ratios=[Ratio("over", "bench_dynamic3:cgal_remove/uniform", "× CGAL")]),
        Row("remove half of the 40³ grid, random order", gbench("bench_dynamic3", "tessera_remove/grid"),
            anchor=gbench("bench_dynamic3", "cgal_remove/grid"),
            ratios=[Ratio("over", "bench_dynamic3:cgal_remove/grid", "× CGAL")]),
    ]),
    Table("voronoi3", "^bench_voronoi3:", "10^6 points, wall time", "voro++ (container, volume, neighbours)", [
        Row("tessera: Delaunay3 + Voronoi3 (volumes, neighbours), 1 thread", v3_total1, fmt=fmt_s, anchor=voropp,
            ratios=[Ratio("over", voropp, "× voro++", ("<=", 0.5, "≤ 0.5 × voro++"))]),
        Row("the same, 2 threads", gbench("bench_voronoi3", "tessera_total/1000000/2/real_time"), fmt=fmt_s,
            anchor=voropp, ratios=[Ratio("over", voropp, "× voro++", ("<=", 0.5, "≤ 0.5 × voro++")),
                                   Ratio("speedup", v3_total1, "× faster than 1 thread")]),
        Row("tessera: Delaunay3 alone, 1 thread", gbench("bench_voronoi3", "tessera_delaunay/1000000/1/real_time"),
            fmt=fmt_s),
        Row("tessera: Delaunay3 alone, 2 threads", gbench("bench_voronoi3", "tessera_delaunay/1000000/2/real_time"),
            fmt=fmt_s),
        Row("tessera: the cells alone, 1 thread", gbench("bench_voronoi3", "tessera_cells/1000000/1/real_time"),
            fmt=fmt_s, anchor=voropp, ratios=[Ratio("over", voropp, "× voro++")]),
        Row("tessera: the cells alone, 2 threads", gbench("bench_voronoi3", "tessera_cells/1000000/2/real_time"),
            fmt=fmt_s, anchor=voropp, ratios=[Ratio("over", voropp, "× voro++")]),
    ], facts=facts_voronoi3),
    Table("weighted", "^(bench_regular|bench_voronoi3:(voropp_poly|power_)|memory_delaunay3:.*weighted)", "10^6 points, weights in [0, 1e-4]",
          "CGAL (Regular_triangulation_2/3) / voro++ (container_poly)", [
        Row("Regular2 build, 1 thread", gbench("bench_regular", "tessera_regular2/1000000"),
            anchor=gbench("bench_regular", "cgal_regular2/1000000"), fmt=fmt_s,
            ratios=[Ratio("over", "bench_regular:cgal_regular2/1000000", "× CGAL", ("<=", 0.5, "≤ 0.5 × CGAL"))]),
        Row("Regular3 build, 1 thread", r3_build1, anchor=gbench("bench_regular", "cgal_regular3/1000000"), fmt=fmt_s,
            ratios=[Ratio("over", "bench_regular:cgal_regular3/1000000", "× CGAL", ("<=", 0.5, "≤ 0.5 × CGAL"))]),
        Row("Regular3 build, 2 threads (wall time)",
            gbench("bench_regular", "tessera_regular3_2threads/1000000/real_time"), fmt=fmt_s,
            ratios=[Ratio("speedup", r3_build1, "× faster than our 1 thread", (">=", 1.6, "≥ 1.6 ×"))]),
        Row("Regular3 peak memory, 1 thread", memory("memory_delaunay3", "1000000", "1", "weighted"),
            metric=bytes_per_point(0), fmt=fmt_bpp, target=("<=", 260.0, "≤ 260 B/point")),
        Row("Regular3 + power cells (volumes, neighbours), 1 thread", power_total1, fmt=fmt_s, anchor=voropp_poly,
            ratios=[Ratio("over", voropp_poly, "× voro++", ("<=", 0.5, "≤ 0.5 × voro++"))]),
        Row("the same, 2 threads", gbench("bench_voronoi3", "power_total/1000000/2/real_time"), fmt=fmt_s,
            anchor=voropp_poly, ratios=[Ratio("over", voropp_poly, "× voro++", ("<=", 0.5, "≤ 0.5 × voro++")),
                                        Ratio("speedup", power_total1, "× faster than 1 thread")]),
        Row("the power cells alone, 1 thread", gbench("bench_voronoi3", "power_cells/1000000/1/real_time"), fmt=fmt_s,
            anchor=voropp_poly, ratios=[Ratio("over", voropp_poly, "× voro++")]),
        Row("10^4 of the points, cell by cell against voro++: largest relative volume difference", power_agreement,
            metric=counter("max_relative_volume_difference"), fmt=lambda v: f"{v:.1e}",
            target=("<=", 1e-9, "≤ 1e-9")),
    ], facts=facts_weighted),
    Table("cdt2", "^bench_cdt2:", "case", "CGAL", [
        Row("mesh: unit square with a circular hole of 1,000 segments, minimum angle 20.7° (CGAL's bound 0.125), "
            "longest edge 1.6e-3 (CGAL) / the area of that equilateral triangle (tessera)",
            gbench("bench_cdt2", "mesh/tessera/iterations:1"), fmt=fmt_s, anchor=mesh_cgal,
            ratios=[Ratio("over", mesh_cgal, "× CGAL", ("<=", 0.3, "≤ 0.3 × CGAL")),
                    Ratio("over", mesh_cgal, "× CGAL's triangles", ("<=", 1.1, "≤ 10% more triangles"),
                          metric=counter("triangles"))]),
        Row("CDT of 10^6 uniform points and 10^4 non-crossing constraints", gbench("bench_cdt2", "cdt/tessera/iterations:1"),
            anchor=gbench("bench_cdt2", "cdt/cgal/iterations:1"),
            ratios=[Ratio("over", "bench_cdt2:cdt/cgal/iterations:1", "× CGAL", ("<=", 0.5, "≤ 0.5 × CGAL"))]),
    ], facts=facts_cdt),
    Table("proximity", "^(bench_proximity|bench_interpolate):", "measure", "—", [
        Row("Delaunay build, 10^6 points, one thread per core (this process)", prox_build),
        Row("Euclidean minimum spanning tree", gbench("bench_proximity", "euclidean_mst/1000000"),
            ratios=[Ratio("over", prox_build, "× the build", ("<=", 2.0, "≤ 2 × our build"))]),
        Row("relative neighbourhood graph", gbench("bench_proximity", "relative_neighborhood_graph/1000000"),
            ratios=[Ratio("over", prox_build, "× the build")]),
        Row("Gabriel graph", gbench("bench_proximity", "gabriel_graph/1000000"),
            ratios=[Ratio("over", prox_build, "× the build")]),
        Row("Delaunay edges", gbench("bench_proximity", "delaunay_edges/1000000"),
            ratios=[Ratio("over", prox_build, "× the build")]),
        Row("nearest neighbour of every point", gbench("bench_proximity", "nearest_neighbors/1000000"),
            ratios=[Ratio("over", prox_build, "× the build")]),
        Row("k nearest neighbours of every point, k = 8", gbench("bench_proximity", "k_nearest_neighbors_8/1000000"),
            ratios=[Ratio("value", None, "µs per point", metric=lambda run: ms(run) * 1e3 / 1e6)]),
        Row("natural-neighbour interpolation, 1000 × 1000 raster", gbench("bench_interpolate", "run/natural_neighbor_raster"),
            ratios=[Ratio("value", None, "M queries/s", (">=", 1.0, "≥ 10^6 queries/s"), queries.metric)]),
        Row("the same, 10^6 random queries", gbench("bench_interpolate", "run/natural_neighbor_random"),
            ratios=[Ratio("value", None, "M queries/s", (">=", 1.0, "≥ 10^6 queries/s"), queries.metric)]),
        Row("linear interpolation, raster", gbench("bench_interpolate", "run/linear_raster"), ratios=[queries]),
        Row("linear interpolation, 10^6 random queries", gbench("bench_interpolate", "run/linear_random"),
            ratios=[queries]),
    ]),
    Table("alpha", "^bench_alpha:", "triangulation + full filtration", "CGAL (Alpha_shape_3, Epick, GENERAL)", [
        alpha_row("bunny_5000 (../shared/data), 1 thread", "false>/0", fmt=fmt_ms),
        alpha_row("10^5 uniform in the unit cube, 1 thread", "false>/100000"),
        alpha_row("10^6 uniform, 1 thread", "false>/1000000"),
        alpha_row("the same, 2 threads (the triangulation's)", "false>/1000000", threads=2, target=None),
        alpha_row("10^5 weighted (weights in [0, 1e-4)), 1 thread", "true>/100000"),
        alpha_row("10^6 weighted, 1 thread", "true>/1000000"),
        Row("persistence of the filtration alone, bunny_5000", gbench(A, "tessera_persistence/0/1")),
        Row("persistence of the filtration alone, 10^5 uniform", gbench(A, "tessera_persistence/100000/1"), fmt=fmt_s),
    ]),
    Table("alpha_memory", "^memory_alpha:", "peak memory, 1 thread", "—", [
        memory_alpha_row("the complex, 10^6 uniform", "1000000"),
        memory_alpha_row("the complex, 10^6 weighted", "1000000", "weighted"),
        Row("its Delaunay3, in the same run", memory("memory_alpha", "1000000"), metric=bytes_per_point(0), fmt=fmt_bpp),
        Row("persistence() on top of the complex", memory("memory_alpha", "1000000"), metric=bytes_per_point(2),
            fmt=fmt_bpp),
    ]),
    Table("alpha_gudhi", "^alpha_vs_gudhi:", "filtration + persistence, from the points", "GUDHI (AlphaComplex + persistence)", [
        gudhi_row("bunny_5000 (../shared/data)", "bunny", fmt=fmt_ms),
        gudhi_row("10^5 uniform in the unit cube", "100000"),
        gudhi_row("10^5 weighted (weights in [0, 1e-4))", "100000", weighted=True),
        gudhi_row("10^6 uniform", "1000000"),
        Row("peak memory of the call, 10^5 uniform", gudhi_case("tessera", "100000"), metric=peak_mib, fmt=fmt_mib,
            anchor=gudhi_case("gudhi", "100000"), ratios=[Ratio("over", gudhi_case("gudhi", "100000"), "× GUDHI")]),
        Row("peak memory of the call, 10^6 uniform", gudhi_case("tessera", "1000000"), metric=peak_mib, fmt=fmt_mib,
            anchor=gudhi_case("gudhi", "1000000"), ratios=[Ratio("over", gudhi_case("gudhi", "1000000"), "× GUDHI")]),
    ]),
    Table("python", "^python_vs_scipy:", None, None,
          [Row("", python_rows(2)), Row("", python_rows(3))], facts=facts_python, columns=render_python),
]
TABLES_BY_KEY = {t.key: t for t in TABLES}


def with_anchors(chosen):
    """The chosen cases and, for every row whose case is chosen, the cases that row uses."""
    chosen = set(chosen)
    while True:
        more = set()
        for table in TABLES:
            for row in table.rows:
                if row.case in chosen:
                    more |= set(row.cases())
            if table.key == "predicates":
                for (p, i, lib), case in PREDICATE_CASES.items():
                    if case in chosen:
                        more.add(PREDICATE_CASES[(p, i, "cgal")])
        if more <= chosen:
            return chosen
        chosen |= more


def all_cases():
    """Every case, in table order."""
    out = []
    for table in TABLES:
        ids = list(PREDICATE_CASES.values()) if table.key == "predicates" else table.cases()
        for c in ids:
            if c not in out:
                out.append(c)
    return out


# ---------------------------------------------------------------------------------------------
# The machine.

def command_output(argv):
    try:
        return subprocess.run(argv, check=True, capture_output=True, text=True, cwd=ROOT).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def cmake_cache(build):
    cache = {}
    try:
        with open(os.path.join(build, "CMakeCache.txt"), encoding="utf-8") as f:
            for line in f:
                m = re.match(r"([A-Za-z_0-9]+):[A-Z]+=(.*)", line.strip())
                if m:
                    cache[m.group(1)] = m.group(2)
    except OSError:
        pass
    return cache


def machine(build):
    cache = cmake_cache(build)
    compiler = cache.get("CMAKE_CXX_COMPILER")
    version = command_output([compiler, "--version"]) if compiler else None
    packages = {}
    for name, package in (("CGAL", "libcgal-dev"), ("voro++", "voro++-dev"), ("Google Benchmark", "libbenchmark-dev")):
        v = command_output(["dpkg-query", "-W", "-f=${Version}", package])
        if v:
            packages[name] = v
    status = command_output(["git", "status", "--porcelain", "--untracked-files=no"])
    return {
        "cpu": engine_table.cpu_model(),
        "cores": os.cpu_count(),
        "compiler": version.splitlines()[0] if version else compiler or "unknown",
        "build_type": cache.get("CMAKE_BUILD_TYPE", "unknown"),
        "native": cache.get("TESSERA_NATIVE", "unknown"),
        "commit": command_output(["git", "rev-parse", "--short=7", "HEAD"]) or "unknown",
        "commit_dirty": bool(status),
        "packages": packages,
    }


# ---------------------------------------------------------------------------------------------
# Running.

def build_targets(build):
    """The targets the build directory knows (cmake --build BUILD --target help)."""
    out = command_output(["cmake", "--build", build, "--target", "help"]) or ""
    return set(re.findall(r"^\.\.\. ([A-Za-z0-9_.+-]+)", out, re.M)) | set(re.findall(r"^([A-Za-z0-9_.+-]+):", out, re.M))


def ensure_built(build, cases, missing):
    """Builds the missing binaries of these cases; records the cases that still cannot run."""
    if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
        sys.exit(f"scripts/bench: {build} is not a configured build; run scripts/demo or scripts/test first (they "
                 f"configure build/release), or cmake -S . -B {os.path.relpath(build, ROOT)} -DCMAKE_BUILD_TYPE=Release")
    need = {}
    for case_id in cases:
        case = CASES[case_id]
        if case["kind"] == "python":
            package = os.path.join(build, "python", "tessera")
            if not (os.path.isdir(package) and any(f.startswith("_tessera") for f in os.listdir(package))):
                need.setdefault("_tessera", []).append(case_id)
        elif not os.path.exists(os.path.join(build, "bench", case["binary"])):
            need.setdefault(case["binary"], []).append(case_id)
    if not need:
        return
    known = build_targets(build)
    targets = [t for t in need if t in known]
    for t in need:
        if t not in known:
            for case_id in need[t]:
                missing[case_id] = f"{t} is not a target of this build (see bench/CMakeLists.txt: an optional library " \
                                   f"not found?)"
    if targets:
        cmd = ["cmake", "--build", build, "-j", str(os.cpu_count() or 1), "--target"] + targets
        print("scripts/bench: building " + " ".join(targets), file=sys.stderr)
        if subprocess.run(cmd, cwd=ROOT).returncode != 0:
            for t in targets:
                for case_id in need[t]:
                    missing[case_id] = f"building {t} failed"


def results_path(date):
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, f"{date}.json")
    k = 2
    while os.path.exists(path):
        path = os.path.join(RESULTS, f"{date}-{k}.json")
        k += 1
    return path


def save(results, path):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(results, f, indent=1, sort_keys=False)
        f.write("\n")
    os.replace(tmp, path)


def run(args):
    build = os.path.abspath(args.build)
    chosen = all_cases()
    if args.only:
        only = re.compile(args.only)
        picked = with_anchors(c for c in chosen if only.search(c))
        chosen = [c for c in chosen if c in picked]
        if not chosen:
            sys.exit(f"scripts/bench: --only {args.only!r} matches no case (scripts/bench --list shows them)")
    missing = {}
    ensure_built(build, chosen, missing)
    now = datetime.datetime.now()
    results = dict(machine(build), format="tessera-bench 1", date=now.strftime("%Y-%m-%d"),
                   started=now.isoformat(timespec="seconds"), finished=None, runs=args.runs, only=args.only,
                   command="scripts/bench" + (f" --only {shlex.quote(args.only)}" if args.only else "")
                   + (f" --runs {args.runs}" if args.runs != 3 else ""),
                   load_average_start=list(os.getloadavg()), contexts={}, cases={}, missing={})
    for case_id in all_cases():
        if case_id not in chosen:
            results["missing"][case_id] = "not chosen (--only)"
        elif case_id in missing:
            results["missing"][case_id] = missing[case_id]
    path = results_path(results["date"])
    todo = [c for c in chosen if c not in missing]
    for r in range(args.runs):
        for case_id in todo:
            entry = results["cases"].setdefault(case_id, {"command": shown_command(case_id, build), "runs": []})
            try:
                result = run_once(case_id, build)
                if "context" in result:  # Google Benchmark's context: once per binary
                    results["contexts"].setdefault(CASES[case_id]["binary"], result.pop("context"))
                    result.pop("context", None)
                entry["runs"].append(result)
                note = describe(entry["runs"][-1])
            except (subprocess.CalledProcessError, OSError, ValueError) as e:
                tail = getattr(e, "stderr", None) or ""
                entry["runs"].append({"error": f"{e}; {tail.strip()[-500:]}"})
                note = "failed"
            print(f"[{r + 1}/{args.runs}] {case_id}: {note}", file=sys.stderr)
            save(results, path)
    for case_id in todo:
        if series(results, case_id, lambda run: 1.0) is None:
            results["missing"][case_id] = "ran, but gave no result (not in this build, or failed: see its runs)"
    results["finished"] = datetime.datetime.now().isoformat(timespec="seconds")
    results["load_average_end"] = list(os.getloadavg())
    save(results, path)
    print(f"scripts/bench: {os.path.relpath(path, ROOT)}", file=sys.stderr)
    return path


def describe(run_result):
    if "benchmarks" in run_result:
        if not run_result["benchmarks"]:
            return "no such benchmark in this build"
        b = run_result["benchmarks"][0]
        return f"{b['real_time']:.4g} {b['time_unit']}"
    if "bytes_per_point" in run_result:
        return ", ".join(f"{v} B/point" for v in run_result["bytes_per_point"])
    return "; ".join(f"{r['id']} {r['tessera_s']:.2f} s / {r['scipy_s']:.2f} s" for r in run_result.get("rows", []))


# ---------------------------------------------------------------------------------------------
# Rendering.

def render_sources(sources, chosen):
    """The machine section of a page made from several results files: each file's machine and
    the tables it gave (`chosen`: table key -> index into sources)."""
    lines = []
    for k, (source, results) in enumerate(sources):
        keys = [key for key, i in chosen.items() if i == k]
        if not keys:
            continue
        lines.append(f"Tables {', '.join(keys)}: " + render_machine(results, source, brief=True))
        lines.append("")
    not_run = [c for t in TABLES for c in table_cases(t) if c not in sources[chosen[t.key]][1]["cases"]]
    if not_run:
        lines.append(f"**Not run in these measurements: {len(not_run)} of {len(all_cases())} cases** (their rows say "
                     f"\"not run\"; `scripts/bench` with no `--only` runs them all).")
    return "\n".join(lines).rstrip()


def table_cases(table):
    return list(PREDICATE_CASES.values()) if table.key == "predicates" else table.cases()


def render_machine(results, source, brief=False):
    m = results
    dirty = " with uncommitted changes" if m.get("commit_dirty") else ""
    packages = ", ".join(f"{k} {v}" for k, v in m.get("packages", {}).items())
    lines = [
        f"Measured {m['date']} on commit `{m['commit']}`{dirty}: {m['cpu']}, {m['cores']} cores; "
        f"{m['compiler']}, {m['build_type']} build, TESSERA_NATIVE={m['native']}"
        + (f"; {packages}" if packages else "") + ".",
        f"Median of {m['runs']} run{'s' if m['runs'] != 1 else ''} per case, each in its own process, "
        f"from `{m['command']}`; load average {fmt_load(m.get('load_average_start'))} at the start, "
        f"{fmt_load(m.get('load_average_end'))} at the end. Raw results: "
        f"[{os.path.relpath(source, ROOT)}](../{os.path.relpath(source, ROOT)}).",
    ]
    if m.get("finished") is None:
        lines.append("**This run did not finish**: the cases it had not reached are rendered as not run.")
    if brief:
        return " ".join(lines)
    not_run = [c for c in all_cases() if c in m.get("missing", {}) or c not in m["cases"]]
    if not_run:
        reasons = {}
        for case_id in not_run:
            reasons.setdefault(m.get("missing", {}).get(case_id, "not in this results file"), []).append(case_id)
        lines.append("")
        lines.append(f"**Not run in this measurement: {len(not_run)} of {len(all_cases())} cases** (their rows say "
                     f"\"not run\"; `scripts/bench` with no `--only` runs them all):")
        for reason, ids in reasons.items():
            if reason.startswith("not chosen") or reason == "not in this results file":
                lines.append(f"- {reason}: {len(ids)} cases")
            else:
                lines.append(f"- {reason}: " + ", ".join(f"`{i}`" for i in ids))
    return "\n".join(lines)


def fmt_load(values):
    return "?" if not values else " ".join(f"{v:.2f}" for v in values)


def render_table(table, results, build):
    out = ["```sh", f"scripts/bench --only '{table.only}'", "```", ""]
    out += (table.columns or render_generic)(table, results)
    if table.facts:
        facts = table.facts(results)
        if facts:
            out += [""] + facts
    cases = list(PREDICATE_CASES.values()) if table.key == "predicates" else table.cases()
    out += ["", "<details><summary>The command behind each case</summary>", "", "```sh"]
    out += [results["cases"][c]["command"] if c in results["cases"] else shown_command(c, build) for c in cases]
    out += ["```", "", "</details>"]
    return "\n".join(out)


# Measured figures do not belong in the template's prose: the tables hold them.
HAND_FIGURE = re.compile(r"\b\d[\d.,]*\s?(ns|µs|us|ms|s|B/point|MB|GB|%)(?![\w/])|\b\d+\.\d+\s?×")


def render(sources, output, build):
    """The page from one results file, or from several (each table from the last that ran it)."""
    chosen = {}
    for t in TABLES:
        chosen[t.key] = 0
        for k, (_, results) in enumerate(sources):
            if any(c in results["cases"] for c in table_cases(t)):
                chosen[t.key] = k
    with open(TEMPLATE, encoding="utf-8") as f:
        template = f.read()
    prose = re.sub(r"\{\{[^}]*\}\}|[≤≥<>]\s?\d[\d.,]*\s?\S*", "", template)  # placeholders, targets
    code = False
    for n, line in enumerate(prose.splitlines(), 1):
        code = code != line.startswith("```")
        if not line.startswith("```") and not code and HAND_FIGURE.search(line):
            print(f"scripts/bench: warning: {TEMPLATE}:{n} looks like a measured figure typed by hand: {line.strip()}",
                  file=sys.stderr)

    def fill(m):
        key = m.group(1).strip()
        if key == "machine":
            return render_machine(sources[0][1], sources[0][0]) if len(sources) == 1 else render_sources(sources, chosen)
        if key.startswith("table "):
            table_key = key[6:].strip()
            return render_table(TABLES_BY_KEY[table_key], sources[chosen[table_key]][1], build)
        raise SystemExit(f"scripts/bench: unknown placeholder {{{{{key}}}}} in {TEMPLATE}")

    text = re.sub(r"\{\{([^}]*)\}\}", fill, template)
    names = ", ".join(os.path.relpath(source, ROOT) for source, _ in sources)
    header = (f"<!-- Written by scripts/bench from {names} and bench/performance.md.in: "
              f"edit the template, not this file. -->\n")
    with open(output, "w", encoding="utf-8") as f:
        f.write(header + text)
    print(f"scripts/bench: {os.path.relpath(output, ROOT)} from {names}", file=sys.stderr)


def main():
    parser = argparse.ArgumentParser(prog="scripts/bench", description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="\n\n".join(__doc__.split("\n\n")[1:]))
    parser.add_argument("--only", metavar="REGEX", help="run the cases whose id matches (and their anchors)")
    parser.add_argument("--runs", type=int, default=3, metavar="N", help="runs per case, the median shown (default 3)")
    parser.add_argument("--render-only", metavar="FILE.json", nargs="+",
                        help="render docs/performance.md from stored results (several: each table from the last "
                             "that ran it)")
    parser.add_argument("--build", default=os.path.join(os.environ.get("TESSERA_BUILD_DIR", os.path.join(ROOT, "build")),
                                                        "release"), help="the Release build (default build/release)")
    parser.add_argument("--output", default=OUTPUT, help="the page to write (default docs/performance.md)")
    parser.add_argument("--list", action="store_true", help="print the case ids and exit")
    args = parser.parse_args()
    if args.list:
        print("\n".join(all_cases()))
        return
    if args.runs < 1:
        sys.exit("scripts/bench: --runs must be at least 1")
    if args.render_only:
        if args.only:
            sys.exit("scripts/bench: --render-only runs nothing; --only does not apply")
        files = [os.path.abspath(f) for f in args.render_only]
    else:
        files = [run(args)]
    sources = []
    for source in files:
        with open(source, encoding="utf-8") as f:
            sources.append((source, json.load(f)))
    render(sources, os.path.abspath(args.output), os.path.abspath(args.build))


if __name__ == "__main__":
    main()
