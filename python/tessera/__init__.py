"""Exact Delaunay triangulations and Voronoi diagrams, with scipy.spatial's names and shapes.

    >>> import numpy as np, tessera
    >>> tri = tessera.Delaunay(np.random.default_rng(1).random((1000, 2)))
    >>> tri.simplices.shape[1], tri.validate()
    (3, [])

Every decision is an exact predicate with symbolic perturbation, so any input of finite
doubles gives the unique (perturbed) Delaunay triangulation: grids, cocircular, collinear and
duplicated points included, without Qhull's joggling or "initial simplex is flat" errors.
Every distinct input point is a vertex; duplicates are merged onto their first occurrence
(``coplanar``, ``vertex_of_input``). Ids are input indices.

The work is done in C++ (``tessera._tessera``) without the GIL; arrays are numpy views of
the library's memory where the layout allows, and read-only where they are cached.

Bad input (NaN, infinity, wrong shapes, values outside the exact kernel's range, unknown
ids) raises ValueError naming the offending entry.

2D and 3D points: ``Delaunay``, ``Voronoi`` and ``ConvexHull`` take (n, 2) or (n, 3) arrays.
3D Voronoi gives the cells clipped to a box (volumes, vertices, faces, neighbours), not
scipy's unbounded diagram. ``threads=`` (Delaunay, Voronoi) sets the threads of the build (2D:
the incremental algorithm) and of the 3D cells (None or 0: one per core; the result is
identical for every count).
"""

import gc
import operator

import typing

import numpy as np

from . import _tessera

__all__ = ["Delaunay", "Voronoi", "ConvexHull", "AlphaComplex", "proximity_graph", "largest_empty_circle",
           "reconstruct", "Curves", "Surface"]
__version__ = _tessera.__version__

# The C++ triangulation class per dimension of the points; every class below dispatches
# through this table.
_TRIANGULATIONS = {2: _tessera.Triangulation2, 3: _tessera.Triangulation3}
# Of weighted points: the regular triangulations.
_WEIGHTED = {2: _tessera.Weighted2, 3: _tessera.Weighted3}


def _as_array(values, name, ndim=None):
    try:
        a = np.ascontiguousarray(values, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{name} must be convertible to an array of float64: {e}") from None
    if ndim is not None and a.ndim != ndim:
        raise ValueError(f"{name} must be a {ndim}-dimensional array, got shape {a.shape}")
    return a


def _threads(threads):
    """None or a count >= 0 (0: one per core) as the library's unsigned count."""
    if threads is None:
        return 0
    t = _index(threads)
    if t < 0:
        raise ValueError(f"threads must be None or >= 0, got {t}")
    return t


def _weights(weights, n, name="weights"):
    """One float64 weight per point, or None."""
    if weights is None:
        return None
    w = _as_array(weights, name, 1)
    if w.shape[0] != n:
        raise ValueError(f"{name} must have shape ({n},), one per point, got {w.shape}")
    return w


def _triangulation(points, who, seed=0, algorithm="incremental", threads=None, weights=None):
    """The C++ triangulation of an (n, d) array, for the dimension d (weighted: regular)."""
    threads = _threads(threads)
    d = points.shape[1]
    if weights is not None:
        if d not in _WEIGHTED:
            raise ValueError(f"tessera.{who}: points must have shape (n, 2) or (n, 3), got {points.shape}")
        if algorithm != "incremental":
            raise ValueError(f"tessera.{who}: weighted points are triangulated by the incremental algorithm only")
        return _WEIGHTED[d](points, _weights(weights, points.shape[0]), seed=seed, threads=threads)
    if d == 2:
        return _TRIANGULATIONS[2](points, seed=seed, algorithm=algorithm, threads=threads)
    if d == 3:
        if algorithm != "incremental":
            if algorithm not in _ALGORITHMS:
                raise ValueError(f"unknown algorithm '{algorithm}' ({', '.join(_ALGORITHMS)})")
            raise ValueError(f"tessera.{who}: algorithm={algorithm!r} is 2D only; 3D points are "
                             "triangulated by the incremental algorithm")
        return _TRIANGULATIONS[3](points, seed=seed, threads=threads)
    raise ValueError(f"tessera.{who}: points must have shape (n, 2) or (n, 3), got {points.shape}")


_ALGORITHMS = ("incremental", "lawson_flip", "divide_and_conquer", "lifting_map")


def _check_furthest_site(furthest_site, who):
    if furthest_site:
        raise NotImplementedError(f"tessera.{who}: furthest_site=True is not supported")


class Delaunay:
    """Delaunay triangulation of points in the plane or in space, scipy.spatial.Delaunay's
    interface.

    Parameters
    ----------
    points : (npoints, 2) or (npoints, 3) array_like of float
    furthest_site, incremental, qhull_options
        As in scipy. ``incremental`` and ``qhull_options`` are accepted and ignored: points
        can always be added, and there is no Qhull to configure. furthest_site=True raises
        NotImplementedError.
    seed : int
        Seed of the randomised insertion order (the result does not depend on it).
    algorithm : str
        2D: ``"incremental"`` (the fast one), ``"lawson_flip"``, ``"divide_and_conquer"`` or
        ``"lifting_map"``: all give the identical triangulation. 3D: ``"incremental"`` only.
    threads : None or int
        Threads of the build (None or 0: one per core; 2D: of the incremental algorithm,
        the others are sequential); the triangulation is the same for every count (its
        simplices may be listed in another order).
    weights : None or (npoints,) array_like of float
        Weighted points (w = r^2, negative allowed): the regular (weighted Delaunay)
        triangulation, the dual of the power diagram. Points whose power cell is empty are
        in no simplex: ``hidden`` lists them. ``nearest_vertex`` is then the vertex of least
        power distance; ``nearest_vertices`` raises NotImplementedError.

    Attributes
    ----------
    points : (npoints, ndim) float64, the input points (and those added).
    simplices : (nsimplex, ndim + 1) int32, as input indices: 2D, triangles,
        counter-clockwise; 3D, tetrahedra, positively oriented in the library's orient3d
        convention (the last vertex below the plane of the first three seen
        counter-clockwise from above; numpy: ``det([a - d, b - d, c - d]) > 0``). scipy's
        simplices have no orientation guarantee: compare sorted rows.
    neighbors : (nsimplex, ndim + 1) int32, ``neighbors[i, j]`` is the simplex opposite
        vertex ``simplices[i, j]``, -1 on the hull.
    convex_hull : (nfacet, ndim) int32, the hull facets: 2D edges, counter-clockwise; 3D
        triangles, counter-clockwise seen from outside (outward normals).
    vertex_to_simplex : (npoints,) int32, a simplex of each vertex, -1 for points that
        are not vertices (merged duplicates, removed points) and when there are no
        simplices (collinear or coincident points).
    vertex_neighbor_vertices : (indptr, indices), the neighbours of vertex k are
        ``indices[indptr[k]:indptr[k+1]]``.
    coplanar : (ncoplanar, 3) int32, one row per merged duplicate input point:
        [its index, a simplex of the vertex it merged onto, that vertex].
    vertex_of_input : (npoints,) int32, the vertex representing each input point (itself,
        the first occurrence of a duplicate, -1 once removed).
    dimension : int, ndim, or less for degenerate input: 2 coplanar (3D only), 1 collinear,
        0 all coincident, -1 no points.
    transform : (nsimplex, ndim + 1, ndim) float64, scipy's barycentric transforms.

    Degenerate 3D input (where scipy raises QH6154 "initial simplex is flat") gives the
    valid lower-dimensional result. Coplanar points (``dimension == 2``): ``simplices`` is
    the exact Delaunay triangulation of their plane, an (ntriangle, 3) array (one column
    fewer), counter-clockwise in the projection onto the coordinate plane normal to
    ``plane_axis`` (axes in cyclic order: (y, z), (z, x), (x, y)); ``neighbors`` is (ntriangle,
    3) as in 2D, ``convex_hull`` the planar hull edges (k, 2), and ``find_simplex`` answers
    triangle indices (-1 off the plane). Collinear or coincident points
    (``dimension <= 1``): no simplices (shape (0, 4)); ``vertex_neighbor_vertices`` links
    consecutive points along the line.
    """

    def __init__(self, points, furthest_site=False, incremental=False, qhull_options=None,
                 *, seed=0, algorithm="incremental", threads=None, weights=None):
        _check_furthest_site(furthest_site, "Delaunay")
        points = _as_array(points, "points", 2)
        self._core = _triangulation(points, "Delaunay", seed=seed, algorithm=algorithm, threads=threads,
                                    weights=weights)
        self.ndim = points.shape[1]
        self.furthest_site = False
        self._cache = {}

    @property
    def weighted(self):
        return isinstance(self._core, tuple(_WEIGHTED.values()))

    @property
    def weights(self):
        """(npoints,) float64: the weights of a weighted triangulation; None otherwise."""
        return self._core.weights() if self.weighted else None

    @property
    def hidden(self):
        """(nhidden,) int32, ascending: the input points in no simplex because their power
        cell is empty (weighted points; always empty without weights)."""
        if not self.weighted:
            return np.zeros(0, dtype=np.int32)
        return self._cached("hidden", self._core.hidden)

    # ---- scipy's attributes
    @property
    def points(self):
        return self._core.points()

    @property
    def npoints(self):
        return self._core.npoints()

    @property
    def simplices(self):
        return self._core.simplices()

    @property
    def nsimplex(self):
        return self.simplices.shape[0]

    @property
    def neighbors(self):
        return self._core.neighbors()

    @property
    def convex_hull(self):
        return self._cached("convex_hull", self._core.convex_hull)

    @property
    def vertex_to_simplex(self):
        return self._core.vertex_to_simplex()

    @property
    def vertex_neighbor_vertices(self):
        return self._cached("vertex_neighbor_vertices", self._core.vertex_neighbor_vertices)

    @property
    def coplanar(self):
        return self._cached("coplanar", self._core.coplanar)

    @property
    def vertex_of_input(self):
        return self._cached("vertex_of_input", self._core.vertex_of_input)

    @property
    def dimension(self):
        return self._core.dimension()

    @property
    def plane_axis(self):
        """3D input with ``dimension == 2``: the axis (0, 1, 2) normal to the coordinate plane
        in whose projection the planar triangles are counter-clockwise; -1 otherwise."""
        return self._core.plane_axis() if self.ndim == 3 else -1

    @property
    def transform(self):
        """scipy's affine maps to barycentric coordinates, (nsimplex, ndim + 1, ndim): for
        simplex i, c = transform[i, :ndim] @ (x - transform[i, ndim]) gives the weights of
        its first ndim vertices, 1 - c.sum() that of the last (computed in double). Not
        defined for coplanar 3D input (planar triangles): ValueError."""
        if "transform" not in self._cache:
            p, s, d = self.points, self.simplices, self.ndim
            if s.shape[1] != d + 1:
                raise ValueError(f"transform: the simplices of this {d}D triangulation have "
                                 f"dimension {s.shape[1] - 1} (degenerate input)")
            last = p[s[:, d]]
            m = np.stack([p[s[:, j]] - last for j in range(d)], axis=2)
            t = np.empty((len(s), d + 1, d))
            if len(s):
                t[:, :d] = np.linalg.inv(m)
            t[:, d] = last
            self._cache["transform"] = t
        return self._cache["transform"]

    def find_simplex(self, xi, bruteforce=False, tol=None):
        """The simplex containing each point of xi (shape (..., ndim)), -1 outside the hull.

        Exact: a point on a facet, an edge or a vertex gets one of the simplices having it.
        ``bruteforce`` and ``tol`` are accepted for scipy's signature and not needed."""
        xi = _as_array(xi, "xi")
        if xi.ndim == 0 or xi.shape[-1] != self.ndim:
            raise ValueError(f"xi must have shape (..., {self.ndim}), got {xi.shape}")
        return self._core.find_simplex(xi.reshape(-1, self.ndim)).reshape(xi.shape[:-1])

    def add_points(self, points, restart=False, *, weights=None):
        """Inserts points (shape (m, ndim)), with their weights if the triangulation is
        weighted; their ids continue the input indices."""
        points = _as_array(points, "points", 2)
        if points.shape[1] != self.ndim:
            raise ValueError(f"points must have shape (m, {self.ndim}), got {points.shape}")
        if self.weighted != (weights is not None):
            raise ValueError("weights are needed exactly when the triangulation is weighted")
        if weights is None:
            self._change(self._core.insert, points)
        else:
            self._change(self._core.insert, points, _weights(weights, points.shape[0]))

    def set_weight(self, i, w):
        """Gives input point i (of a weighted triangulation) the weight w, keeping its place."""
        if not self.weighted:
            raise ValueError("set_weight: the triangulation is not weighted")
        self._change(self._core.set_weight, _index(i), float(w))

    def close(self):
        """For scipy's incremental interface: nothing to release."""

    # ---- beyond scipy
    def remove(self, i):
        """Removes input point i (and the duplicates merged onto it); ids stay the same."""
        self._change(self._core.remove, _index(i))

    def move(self, i, x, y, z=None):
        """Moves input point i to (x, y) in 2D or (x, y, z) in 3D, keeping its id."""
        if (z is None) != (self.ndim == 2):
            raise ValueError(f"tessera.Delaunay.move: {self.ndim}D points take {self.ndim} coordinates")
        coords = (float(x), float(y)) if z is None else (float(x), float(y), float(z))
        self._change(self._core.move, _index(i), *coords)

    def nearest_vertex(self, xi):
        """The vertex nearest to each point of xi (shape (ndim,) gives an int, (..., ndim) an
        array); among equidistant vertices the smallest id. Weighted: the vertex of least
        power distance |x - p|^2 - w (whose power cell holds the point)."""
        xi = _as_array(xi, "xi")
        if xi.ndim == 0 or xi.shape[-1] != self.ndim:
            raise ValueError(f"xi must have shape (..., {self.ndim}), got {xi.shape}")
        out = self._core.nearest_vertex(xi.reshape(-1, self.ndim)).reshape(xi.shape[:-1])
        return int(out) if out.ndim == 0 else out

    def nearest_vertices(self, xi, k):
        """The k vertices nearest to xi, nearest first (ties: smaller id first). For one
        point (shape (ndim,)) an array of at most k ids; for (m, ndim) an (m, k) array padded
        with -1 when there are fewer than k vertices."""
        if self.weighted:
            raise NotImplementedError("tessera.Delaunay.nearest_vertices: not for weighted points "
                                      "(nearest_vertex gives the least power distance)")
        xi = _as_array(xi, "xi")
        if xi.ndim == 0 or xi.shape[-1] != self.ndim:
            raise ValueError(f"xi must have shape (..., {self.ndim}), got {xi.shape}")
        out = self._core.nearest_vertices(xi.reshape(-1, self.ndim), _index(k))
        if xi.ndim == 1:
            row = out[0]
            return row[row >= 0]
        return out.reshape(xi.shape[:-1] + (out.shape[1],))

    def validate(self):
        """The library's exact check (orientation, empty circles or spheres, convex hull,
        Euler counts, every input point accounted for; weighted: the power test and every
        hidden point hidden): the list of problems, empty when valid."""
        return self._core.validate()

    def __repr__(self):
        kind = "tetrahedra" if self.simplices.shape[1] == 4 else "triangles"
        return (f"<tessera.Delaunay: {self.npoints} points, {self._core.vertex_count()} vertices, "
                f"{self.nsimplex} {kind}>")

    def _cached(self, name, compute):
        if name not in self._cache:
            self._cache[name] = compute()
        return self._cache[name]

    def _change(self, operation, *args):
        try:
            operation(*args)
        finally:
            self._cache.clear()


def _index(i):
    return operator.index(i)  # ints and numpy integers; TypeError for anything else


class Voronoi:
    """Voronoi diagram of points, scipy.spatial.Voronoi's interface, and clipped cells.

    Parameters
    ----------
    points : (npoints, 2) or (npoints, 3) array_like of float
    clip : 2D: None, (xmin, ymin, xmax, ymax), or a convex polygon (k, 2), counter-clockwise.
        With it, ``cells``, ``areas``, ``centroids`` and ``neighbors_of(i)`` give every
        input point's cell intersected with that region, in input order.
        3D: None or (xmin, ymin, zmin, xmax, ymax, zmax); None is the points' bounding box
        grown on every side by a tenth of its largest side (as ``tessera voronoi`` does).
    threads : None or int
        Threads of the Delaunay build and, in 3D, of the cells (None or 0: one per core;
        the result is identical for every count).
    geometry : bool
        3D: False computes only ``volumes``, ``centroids``, ``neighbors_of`` and the faces'
        neighbours (``faces_of(i)[1]``), which is faster; the cells' vertices and faces then
        raise ValueError. 2D: must stay True.
    weights : None or (npoints,) array_like of float
        Weighted points (w = r^2): the power (radical) cells, clipped as the Voronoi cells
        are (2D: to ``clip``, by default the points' grown bounding box). A hidden point
        (``hidden``) has an empty cell; a site may lie outside its own cell. scipy's
        vertices, ridges and regions are not given for weighted points
        (NotImplementedError); the cells are.

    3D (the cells clipped to the box, always computed; their vertices and faces unless
    geometry=False): ``cells`` (per input point its
    vertices, (m, 3)), ``cell_vertices``/``cell_offsets``, ``volumes``, ``centroids``,
    ``neighbors_of(i)``, ``faces_of(i)``, and scipy-like ``vertices``, ``regions``,
    ``point_region`` made from the clipped cells: ``vertices`` are the cells' vertices, each
    cell its own (cells computed one by one do not share bitwise-equal vertices), so
    ``regions[point_region[i]]`` lists the rows of cell i and has no -1. The cells of the
    distinct points partition the box (volumes sum to its volume up to rounding); a merged
    duplicate repeats its representative's cell. scipy's ridges are 2D only here:
    ``ridge_points`` and the other ridge attributes raise NotImplementedError for 3D points;
    ``neighbors_of`` gives the same pairs for cells away from the box.

    Attributes (as scipy's, computed on first use)
    ----------
    vertices : (nvertices, 2) float64, the circumcenter of each Delaunay triangle
        (``vertices[t]`` is that of ``delaunay.simplices[t]``; cocircular points give
        coincident vertices, where scipy gives one).
    ridge_points : (nridges, 2) int32, the two points whose cells share each ridge.
    ridge_vertices : (nridges, 2) int32, its Voronoi vertices, -1 for the end at infinity
        (an array, where scipy gives a list of lists).
    regions : list of lists, the Voronoi vertices of each region counter-clockwise, -1
        standing for the part at infinity.
    point_region : (npoints,) int32, the region of each input point (a duplicate shares
        the region of the point it merged onto).
    """

    def __init__(self, points, furthest_site=False, incremental=False, qhull_options=None,
                 *, clip=None, threads=None, geometry=True, weights=None):
        _check_furthest_site(furthest_site, "Voronoi")
        points = _as_array(points, "points", 2)
        self.delaunay = _DelaunayView(_triangulation(points, "Voronoi", threads=threads, weights=weights),
                                      points.shape[1])
        self._core = self.delaunay._core
        self.ndim = points.shape[1]
        self.furthest_site = False
        self.clip = None
        self._cells = None
        self._cache = {}
        if self.ndim == 3:
            self.clip = _tessera.default_clip_box(points) if clip is None else _as_array(clip, "clip")
            self._cells = self._core.voronoi_cells(self.clip, _threads(threads), bool(geometry))
        elif not geometry:
            raise ValueError("tessera.Voronoi: geometry=False is for 3D points")
        elif clip is not None or weights is not None:
            self.clip = _tessera.default_clip_box(points) if clip is None else _as_array(clip, "clip")
            self._cells = self._core.clip(self.clip)

    @property
    def weights(self):
        return self.delaunay.weights

    @property
    def hidden(self):
        """The input points with an empty power cell (weighted points), ascending."""
        return self.delaunay.hidden

    @property
    def points(self):
        return self._core.points()

    @property
    def npoints(self):
        return self._core.npoints()

    def _diagram(self):
        if self.delaunay.weighted:
            raise NotImplementedError("tessera.Voronoi: weighted points give the power cells clipped to a region "
                                      "(cells, areas or volumes, neighbors_of), not scipy's ridges")
        if self.ndim == 3:
            raise NotImplementedError("tessera.Voronoi: 3D points give the cells clipped to a box (cells, "
                                      "volumes, neighbors_of, faces_of), not scipy's ridges")
        if "diagram" not in self._cache:
            self._cache["diagram"] = self._core.voronoi()
        return self._cache["diagram"]

    @property
    def vertices(self):
        if self.ndim == 3:
            return self._clipped("vertices")
        return self._diagram()["vertices"]

    @property
    def ridge_points(self):
        return self._diagram()["ridge_points"]

    @property
    def ridge_vertices(self):
        return self._diagram()["ridge_vertices"]

    @property
    def ridge_directions(self):
        """(nridges, 2): the unit direction of each ray (away from its vertex) and line;
        (0, 0) for a segment."""
        return self._diagram()["ridge_directions"]

    @property
    def ridge_dict(self):
        if "ridge_dict" not in self._cache:
            self._cache["ridge_dict"] = {
                (int(a), int(b)): [int(u), int(w)]
                for (a, b), (u, w) in zip(self.ridge_points.tolist(), self.ridge_vertices.tolist())}
        return self._cache["ridge_dict"]

    @property
    def regions(self):
        if self.ndim == 3 and "regions" not in self._cache:
            o = self.cell_offsets.tolist()
            self._cache["regions"] = [list(range(o[i], o[i + 1])) for i in range(len(o) - 1)]
        if "regions" not in self._cache:
            if self.delaunay.weighted:
                self._diagram()  # NotImplementedError, as for the ridges
            # A million small lists: the cyclic collector would rescan them as they are made.
            enabled = gc.isenabled()
            gc.disable()
            try:
                self._cache["regions"] = self._core.regions()
            finally:
                if enabled:
                    gc.enable()
        return self._cache["regions"]

    @property
    def point_region(self):
        if "point_region" not in self._cache:
            # 3D: region i is cell i; a duplicate's is its representative's (the same cell).
            self._cache["point_region"] = (self._clipped("representative") if self.ndim == 3
                                           else self._core.vertex_of_input())
        return self._cache["point_region"]

    # ---- clipped cells
    def _clipped(self, name):
        if self._cells is None:
            raise ValueError("cells are computed by Voronoi(points, clip=box_or_polygon)")
        if name not in self._cells:
            raise ValueError(f"the cells' {name.replace('_', ' ')} were not computed (Voronoi(..., geometry=False))")
        return self._cells[name]

    @property
    def cells(self):
        """Per input point, its clipped cell as a (m, 2) array, counter-clockwise (m = 0:
        an empty cell, the point outside the region); 3D: its vertices, (m, 3)."""
        if "cells" not in self._cache:
            xy, o = self.cell_vertices, self.cell_offsets.tolist()
            self._cache["cells"] = [xy[o[i]:o[i + 1]] for i in range(len(o) - 1)]
        return self._cache["cells"]

    @property
    def cell_vertices(self):
        """All cells' vertices, (total, ndim): cell i is rows cell_offsets[i]:cell_offsets[i+1]."""
        return self._clipped("vertices" if self.ndim == 3 else "xy")

    @property
    def cell_offsets(self):
        return self._clipped("vertex_offsets" if self.ndim == 3 else "offsets")

    @property
    def areas(self):
        """(npoints,) float64: the area of each clipped cell (2D). The cells of distinct points
        partition the region; a merged duplicate repeats its representative's."""
        if self.ndim == 3:
            raise ValueError("areas are 2D; 3D cells have volumes")
        return self._clipped("areas")

    @property
    def volumes(self):
        """(npoints,) float64: the volume of each clipped cell (3D). The cells of distinct
        points partition the box; a merged duplicate repeats its representative's; a point
        outside the box may get an empty cell (volume 0)."""
        if self.ndim != 3:
            raise ValueError("volumes are 3D; 2D cells have areas")
        return self._clipped("volumes")

    def faces_of(self, i):
        """3D: the faces of cell i as (loops, neighbors): loops[k] indexes the rows of
        cells[i], counter-clockwise seen from outside; neighbors[k] the point across face k,
        or a negative wall id (-1 x = xmin, -2 x = xmax, -3 y = ymin, -4 y = ymax, -5 z = zmin,
        -6 z = zmax). With geometry=False: (None, neighbors)."""
        if self.ndim != 3:
            raise ValueError("faces_of is 3D; 2D cells are the polygons of cells")
        i = self._point(i)
        fo = self._clipped("face_offsets")
        b, e = int(fo[i]), int(fo[i + 1])
        neighbors = self._clipped("face_neighbors")[b:e]
        if "loops" not in self._cells:
            return (None, neighbors)  # geometry=False: the neighbours alone
        lo = self._clipped("loop_offsets")
        loops = self._clipped("loops")
        return ([loops[lo[f]:lo[f + 1]] for f in range(b, e)], neighbors)

    @property
    def centroids(self):
        return self._clipped("centroids")

    def neighbors_of(self, i):
        """The points whose clipped cells share an edge of positive length with cell i,
        counter-clockwise around it; 3D: those sharing a face, ascending (the box's walls
        left out). Neighbours are representatives (not merged duplicates)."""
        i = self._point(i)
        o = self._clipped("neighbor_offsets")
        return self._clipped("neighbors")[o[i]:o[i + 1]]

    def _point(self, i):
        i = _index(i)
        n = self.npoints
        if not 0 <= i < n:
            raise ValueError(f"no point {i} (there are {n} points)")
        return i

    def __repr__(self):
        return f"<tessera.Voronoi: {self.npoints} points{', clipped' if self.clip is not None else ''}>"


class _DelaunayView(Delaunay):
    """The Delaunay triangulation a Voronoi diagram was computed from (read-only use)."""

    def __init__(self, core, ndim):  # pylint: disable=super-init-not-called
        self._core = core
        self.ndim = ndim
        self.furthest_site = False
        self._cache = {}

    def _change(self, operation, *args):
        raise ValueError("the triangulation of a Voronoi diagram cannot be changed; "
                         "use tessera.Delaunay for a dynamic one")


class ConvexHull:
    """Convex hull of points, scipy.spatial.ConvexHull's interface (2D and 3D).

    Attributes
    ----------
    points : (npoints, ndim) float64
    vertices : int32, the hull's extreme points (points inside a hull edge or facet are
        not vertices, as in scipy): 2D counter-clockwise, 3D in input order.
    simplices : (nfacet, ndim) int32, the hull facets: 2D the edges
        [vertices[k], vertices[k+1]]; 3D the hull triangles of the Delaunay triangulation,
        counter-clockwise seen from outside (outward normals). Unlike scipy's, 3D facets may
        have points that are not extreme as corners (a grid's faces are triangulated through
        all their points); ``volume`` and ``area`` are the same.
    neighbors : (nfacet, ndim) int32, ``neighbors[k, j]`` is the facet opposite ``simplices[k, j]``.
    equations : (nfacet, ndim + 1) float64, outward unit normal and offset:
        n . x + offset <= 0 inside.
    volume : float, the area enclosed in 2D, the volume in 3D (scipy's name).
    area : float, the perimeter in 2D, the surface area in 3D (scipy's name).

    Degenerate input gives a flat hull where scipy raises. 2D: collinear points give a hull
    of two vertices (two opposite edges, volume 0); coincident ones a hull of one vertex.
    3D: coplanar points give the planar polygon, its Delaunay triangles as ``simplices``
    (one side, counter-clockwise in the projection of ``Delaunay.plane_axis``; ``neighbors``
    -1 across the polygon's boundary), volume 0 and area twice the polygon's (both sides of
    the flat body); collinear ones the two ends as ``vertices``, no facets, volume and area 0.
    """

    def __init__(self, points, incremental=False, qhull_options=None):
        points = _as_array(points, "points", 2)
        self._core = _triangulation(points, "ConvexHull")
        self.ndim = points.shape[1]
        self.points = self._core.points()
        self.npoints = self.points.shape[0]
        self.vertices = self._core.hull(True)
        self.coplanar = np.empty((0, 3), dtype=np.int32)
        if self.ndim == 2:
            self._two_dimensional()
        else:
            self._three_dimensional()
        self.nsimplex = self.simplices.shape[0]
        self.min_bound = self.points.min(axis=0) if self.npoints else np.full(self.ndim, np.nan)
        self.max_bound = self.points.max(axis=0) if self.npoints else np.full(self.ndim, np.nan)

    def _two_dimensional(self):
        v = self.vertices
        m = len(v)
        if m >= 2:
            self.simplices = np.ascontiguousarray(np.stack([v, np.roll(v, -1)], axis=1))
        else:
            self.simplices = np.empty((0, 2), dtype=np.int32)
        k = self.simplices.shape[0]
        facets = np.arange(k, dtype=np.int32)
        self.neighbors = np.stack([np.roll(facets, -1), np.roll(facets, 1)], axis=1)
        if m >= 3:  # the shoelace formula, relative to a vertex
            p = self.points[v] - self.points[v[0]]
            q = np.roll(p, -1, axis=0)
            self.volume = float(0.5 * np.sum(p[:, 0] * q[:, 1] - q[:, 0] * p[:, 1]))
        else:
            self.volume = 0.0
        start = self.points[self.simplices[:, 0]]
        d = self.points[self.simplices[:, 1]] - start
        lengths = np.hypot(d[:, 0], d[:, 1])
        self.area = float(np.sum(lengths))
        normals = np.stack([d[:, 1], -d[:, 0]], axis=1) / lengths[:, None]
        self.equations = np.concatenate([normals, -np.sum(normals * start, axis=1)[:, None]], axis=1)

    def _three_dimensional(self):
        dimension = self._core.dimension()
        p = self.points
        if dimension == 3:
            s = self._core.convex_hull()
            self.neighbors = _facet_neighbors(s, self.npoints)
        elif dimension == 2:
            s = self._core.simplices()
            self.neighbors = self._core.neighbors()
        else:
            s = np.empty((0, 3), dtype=np.int32)
            self.neighbors = np.empty((0, 3), dtype=np.int32)
        self.simplices = s
        a, b, c = p[s[:, 0]], p[s[:, 1]], p[s[:, 2]]
        cross = np.cross(b - a, c - a)
        doubled = np.sqrt(np.einsum("ij,ij->i", cross, cross))
        if dimension == 3:
            # Signed volumes of the cones from an interior point (the centroid of the hull's
            # vertices) over the outward triangles.
            o = p[self.vertices].mean(axis=0)
            self.volume = float(np.einsum("ij,ij->", a - o, np.cross(b - o, c - o)) / 6.0)
            self.area = float(doubled.sum() / 2.0)
        else:
            self.volume = 0.0
            self.area = float(doubled.sum())  # both sides of the flat polygon
            # (equations: the planar triangles' normals, towards +plane_axis)
        with np.errstate(invalid="ignore", divide="ignore"):
            normals = cross / doubled[:, None]
        self.equations = np.concatenate([normals, -np.einsum("ij,ij->i", normals, a)[:, None]], axis=1)

    def close(self):
        """For scipy's incremental interface: nothing to release."""

    def __repr__(self):
        return f"<tessera.ConvexHull: {self.npoints} points, {len(self.vertices)} vertices>"


def _facet_neighbors(s, npoints):
    """neighbors[k, j]: the triangle across the edge of triangle k opposite s[k, j], on a
    closed consistently oriented surface (each directed edge's reverse is in one other
    triangle)."""
    k = len(s)
    if k == 0:
        return np.empty((0, 3), dtype=np.int32)
    s = s.astype(np.int64)
    # Edge j of triangle k runs from s[k, j+1] to s[k, j+2]; its neighbour has the reverse.
    u, w = np.roll(s, -1, axis=1), np.roll(s, -2, axis=1)
    forward = (u * npoints + w).ravel()
    backward = (w * npoints + u).ravel()
    order = np.argsort(forward, kind="stable")
    at = np.searchsorted(forward[order], backward)
    return (order[at] // 3).astype(np.int32).reshape(k, 3)


def proximity_graph(points, kind="emst", k=6):
    """A proximity graph of (n, 2) or (n, 3) points, as an (m, 2) int32 array of point indices.

    kind: "emst" (Euclidean minimum spanning tree, by increasing length), "rng" (relative
    neighbourhood graph), "gabriel", "nng" (nearest neighbour), "knn" (the k nearest of each
    point), or "delaunay" (every Delaunay edge). Every decision is exact; equal lengths are
    ordered by the smaller index, so NNG <= EMST <= RNG <= Gabriel <= Delaunay always holds.
    Merged duplicates take no part (they share the index of their first occurrence).
    """
    return _tessera.proximity_graph(np.ascontiguousarray(points, dtype=np.float64), kind, int(k))


class Curves(typing.NamedTuple):
    """Curves through (n, 2) points: ``edges`` (m, 2) of point indices (sorted), ``curves``
    a list of index arrays in order along each curve, ``closed`` whether each one closes
    (closed ones first, counter-clockwise from their smallest index)."""
    edges: np.ndarray
    curves: list
    closed: list


class Surface(typing.NamedTuple):
    """A closed oriented surface through (n, 3) points: ``vertices`` (k, 3) float64,
    ``triangles`` (m, 3) int32 over them (counter-clockwise seen from outside), and
    ``indices`` (k,) int32, the input point at each vertex (a pinched point appears once per
    sheet through it)."""
    vertices: np.ndarray
    triangles: np.ndarray
    indices: np.ndarray


def reconstruct(points, method=None):
    """The curves through a sample of (n, 2) points, by Voronoi filtering, exact.

    method: "crust" (Amenta, Bern and Eppstein: the Delaunay edges with a circle through
    their ends that holds no sample and no Voronoi vertex) or "nn-crust" (Dey and Kumar:
    each point's edge to its nearest neighbour and to its nearest one on the other side).
    On a dense enough sample of closed smooth curves (epsilon < 0.25, < 1/3 for nn-crust)
    the curves are exactly the polygons through the samples in their order. Returns
    :class:`Curves`. Merged duplicates share the index of their first occurrence.

    For (n, 3) points, method "cocone" (the default there; Amenta, Choi, Dey and Leekha):
    the Delaunay triangles dual to Voronoi edges that meet the cocones of their vertices,
    pruned at sharp edges, and the outer boundary of what they enclose: a closed oriented
    2-manifold, returned as :class:`Surface`. Open scans and holes in the samples are not
    handled yet (the outside floods in there).
    """
    points = _as_array(points, "points", 2)
    if points.shape[1] == 3:
        if method not in (None, "cocone"):
            raise ValueError(f"method {method!r} reconstructs curves: give (n, 2) points (in space: 'cocone')")
        indices, triangles = _tessera.reconstruct_surface(points)
        indices = indices.astype(np.int32)
        return Surface(points[indices], triangles.astype(np.int32), indices)
    edges, curves, closed = _tessera.reconstruct_curve(points, method or "crust")
    return Curves(edges, [c.astype(np.int32) for c in curves], list(closed))


def largest_empty_circle(points):
    """The largest circle with no point inside whose center lies in the convex hull of (n, 2)
    points: (center, radius, sites), sites being the indices of the points on the circle that
    define it (three, or two when the center is on the hull boundary). For (n, 3) points, the
    largest empty sphere centerd in the hull (four sites inside, two or three on the boundary)."""
    center, radius, sites = _tessera.largest_empty_circle(np.ascontiguousarray(points, dtype=np.float64))
    return np.array(center), radius, list(sites)


class AlphaComplex:
    """The alpha complex of points or weighted points in 2D or 3D (GUDHI's AlphaComplex,
    CGAL's Alpha_shape_2/3), exact.

    Every simplex of the Delaunay (weighted: regular) triangulation has a critical value,
    a squared radius: its smallest orthogonal sphere's if that sphere is empty, else the
    smallest value of its cofacets. ``alpha`` always means such a squared radius (GUDHI's
    ``max_alpha_square``, CGAL's alpha); with weights (w = r^2) values can be negative.
    Every comparison of values is exact; reported values are doubles never below the
    exact ones, so ``shape(values[i])`` contains simplex i.

        >>> import numpy as np, tessera
        >>> ac = tessera.AlphaComplex(np.random.default_rng(1).random((500, 3)))
        >>> dims, simplices, values = ac.filtration
        >>> pairs = ac.persistence()           # [(dimension, (birth, death)), ...] like GUDHI
        >>> shape = ac.shape(ac.optimal_alpha())

    Parameters
    ----------
    points : (n, 2) or (n, 3) array_like of float
    weights : None or (n,) array_like of float, squared radii
    threads : None or int, threads of the triangulation's build

    Attributes
    ----------
    dimension : int, of the complex (2 for coplanar points in space, 1 collinear, 0 one point)
    filtration : (dims, simplices, values): in filtration order, the dimension of each
        simplex (int8), its vertices as input indices ((n, 4) int32, -1 past the
        dimension) and its value (float64)
    """

    def __init__(self, points, weights=None, *, threads=None):
        points = _as_array(points, "points", 2)
        self._core = _triangulation(points, "AlphaComplex", threads=threads, weights=weights).alpha_complex()
        self.ndim = points.shape[1]

    @property
    def dimension(self):
        return self._core.dimension()

    def simplices(self, k):
        """(count, k + 1) int32: the k-simplices as input indices."""
        return self._core.simplices(k)

    def values(self, k):
        """(count,) float64: the critical values of the k-simplices."""
        return self._core.values(k)

    def attached(self, k):
        """(count,) bool: whether each k-simplex (k < dimension) is attached, its value a
        cofacet's."""
        return self._core.attached(k).astype(bool)

    @property
    def filtration(self):
        order = self._core.filtration().astype(np.int64)
        offsets = np.asarray(self._core.offsets(), dtype=np.int64)
        dims = (np.searchsorted(offsets, order, side="right") - 1).astype(np.int8)
        simplices = np.full((order.size, 4), -1, dtype=np.int32)
        values = np.empty(order.size)
        for k in range(self.dimension + 1):
            at = dims == k
            local = order[at] - offsets[k]
            simplices[at, : k + 1] = self.simplices(k)[local]
            values[at] = self.values(k)[local]
        return dims, simplices, values

    def spectrum(self, mode="general"):
        """The distinct values at which the shape changes (GENERAL: the top simplices' and
        every Gabriel simplex's own; REGULARIZED: the top simplices')."""
        return np.asarray(self._core.spectrum(mode))

    def solid_components(self, alpha):
        return self._core.solid_components(float(alpha))

    def alpha_solid(self):
        """The smallest alpha at which every vertex is in an interior top simplex."""
        return self._core.alpha_solid()

    def optimal_alpha(self, components=1, mode="general", bisection=False):
        """The smallest spectrum value >= alpha_solid() with at most ``components`` solid
        components (bisection=True: CGAL's find_optimal_alpha, which assumes the count never
        grows and can answer a larger value)."""
        if components < 1:
            raise ValueError(f"components must be at least 1, got {components}")
        return self._core.optimal_alpha(int(components), mode, bool(bisection))

    def classes(self, alpha, mode="general"):
        """Per dimension, each simplex's class at alpha: 0 exterior, 1 singular, 2 regular,
        3 interior (uint8 arrays)."""
        return self._core.classes(float(alpha), mode)

    def shape(self, alpha, mode="general", *, manifold=False):
        """The alpha shape at alpha: a dict with ``facets`` (the boundary: 3D triangles,
        counter-clockwise seen from outside, 2D edges with the interior on their left; the
        first ``regular_facets`` are regular, the rest singular), ``singular_edges``,
        ``singular_vertices``, ``non_manifold``, ``vertices_on_boundary``,
        ``vertices_inside``, ``solid_components``.

        manifold=True gives the boundary of the solid (regularized) part as a closed
        2-manifold (2D: disjoint polygons): ``facets`` then index ``copies`` (an input id
        each; a pinched vertex has one copy per fan), and ``split_edges`` and
        ``split_vertices`` count what was split."""
        out = self._core.boundary(float(alpha), "regularized" if manifold else mode, bool(manifold))
        out["solid_components"] = self.solid_components(alpha)
        return out

    def persistence(self, min_persistence=0.0, *, arrays=False):
        """Persistence pairs of the filtration over Z/2 (any field gives the same here):
        GUDHI's format, [(dimension, (birth, death)), ...] sorted by dimension then birth,
        pairs with death - birth <= min_persistence left out (-1 keeps all, as in GUDHI).
        arrays=True gives (dimensions, births, deaths, simplices) instead, the simplices as
        (birth, death) global ids in filtration order's numbering (-1: none)."""
        keep = min_persistence < 0
        dims, births, deaths, simplices = self._core.persistence(max(0.0, float(min_persistence)), keep)
        if arrays:
            return dims, births, deaths, simplices
        return [(int(d), (float(b), float(e))) for d, b, e in zip(dims, births, deaths)]

    def betti(self, alpha):
        """Betti numbers (b0, b1, b2) of the complex at alpha."""
        return tuple(self._core.betti(float(alpha)))

    def union_of_balls(self, alpha=0.0):
        """The union of the balls of squared radius weight + alpha (weighted points at
        alpha 0: the balls themselves, a molecule's van der Waals body; unweighted: balls of
        radius sqrt(alpha)), from the complex at alpha by inclusion-exclusion: a dict with
        ``volume`` and ``area`` (points in the plane: area and perimeter), and per input
        point ``ball_volume`` (its ball inside its power cell; they sum to the volume) and
        ``ball_area`` (its exposed sphere), 0 for covered balls."""
        return self._core.union_of_balls(float(alpha))
