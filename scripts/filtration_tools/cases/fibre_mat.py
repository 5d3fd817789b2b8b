"""fibreMat: a particle cloud dragged through a random fibre mat at a fixed volume flow rate (coupled).

Realistic geometry end to end: the fibres are a surface (STL), the fluid mesh is cut from a box
by snappyHexMesh, and the same surface is the particles' wall in LIGGGHTS.

Domain [0, length] x [0, width]^2, flow along +x at the inlet velocity U (fixed volume flow rate),
pressure fixed at the outlet, the y and z faces symmetry planes (patch `sides`). The fibres:
  - generated (stl empty): `n_fibres` straight fibres of diameter d_f at random in the mat region,
    a slab of thickness `mat_thickness` centred in the domain (meshing/fibre_mat.py: each fibre
    crosses the box from one side face to another, keeping `fibre_gap` clear of the others);
  - or a user STL `stl`, in the domain's coordinates [m]. It is checked before anything runs:
      closed: every edge shared by exactly two triangles (snappyHexMesh needs an inside and an
        outside; meshing.fibre_mat.check_closed_stl);
      closes the domain: every connected piece (a fibre) reaches at least two of the four side
        faces (its bounding box touches or crosses the planes y = 0, y = W, z = 0, z = W), and
        together the pieces reach all four (the surface's bounding box spans [0, W] in y and z):
        fibres that end inside the fluid or leave a side of the box untouched are refused;
      between inlet and outlet: 0 < x on the surface < length, with room for the cloud upstream.
    Its DEM wall is the surface clipped to the box (meshing/box_clip.py clip_to_box: write_liggghts_stl
    needs the generated fibres).
blockMesh cells h = cell_size, `refinement` snappyHexMesh levels at the fibres (cells h / 2^level);
checkMesh must pass. The particles: a non-overlapping random cloud upstream of the mat (at least a
particle radius from the side walls), starting with the local fluid velocity; captured on touching
a fibre (the mesh wall, `cohesion capture`, type 2) or an immobilised particle (agglomerates);
their sphere-cell overlaps make the deposit field whose Darcy resistance (kozenyCarman or the
paper's depot) the flow pushes through. In LIGGGHTS the box's y and z faces are plane walls
without capture (the mesh's symmetry planes), x = 0 and x = length `filtration/boundary`.

Two phases as fibreArray: the clean flow to steady state (its pressure drop against Davies'
correlation for the mat, references.davies_pressure_drop), then filtrationFoam runs on coupled.
The coupling interval is set after the clean solve: at most a/U/steps_per_radius, and at most
particle_cfl cells of the clean flow per interval (its Courant number; the coupling refuses above
0.5); the DEM step is at most half a particle radius at the clean flow's top speed (coupled_timing).
These run-time values (coupling_interval, dem_dt, coupling_steps, intervals) are written into the
run's parameters and outputs.
Outputs: those of fibreArray (counts, pressure-drop series and rise, captured series, efficiency,
VTK, coupling plan; plugging.png) plus the mesh (cells, checkMesh verdict, fibre patch area, fluid
volume), the mat (thickness, solid fraction), the Davies reference and the phase timings.
"""
from __future__ import annotations

import math
import shutil
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from .. import references
from ..foam import prepare_case, read_pressure_drop, run_flow_phase, run_solver
from ..meshing import fibre_mat as fm
from ..meshing.box_clip import clip_to_box
from ..outputs import Output, cost, integer, number
from ..params import Param, UsageError, positive
from ..paths import PathLike
from . import particle_physics
from .base import Case, Launch, RunFailed
from .coupled_timing import PARTICLE_CFL
from .flow_common import ACCELERATION, FLUID, solver_parameters
from .plugging import (
    DEPOSIT,
    PLUGGING_OUTPUTS,
    cloud,
    coupled_solution,
    darcy_parameters,
    end_of_clean_flow,
    outputs,
    start_coupled_phase,
    write_plugging_deck,
)

PARAMETERS = [
    Param("n_fibres", 8, "1", "fibres of the generated mat", lo=1, hi=100),
    positive("fibre_diameter", 2.0e-5, "m", "fibre diameter d_f (with stl: the STL's, for the Davies reference, "
             "the coupling interval and the cell size check)"),
    positive("length", 4.0e-4, "m", "domain length along the flow"),
    Param("width", 2.0e-4, "m", "domain width W in y and z (LIGGGHTS refuses mesh walls in a box below 1e-4 m)",
          lo=1.0e-4),
    positive("mat_thickness", 2.0e-4, "m", "thickness of the generated mat's region, centred along the flow"),
    positive("fibre_gap", 1.0e-5, "m", "smallest fibre-fibre and fibre-side-edge clearance (generated mat)"),
    Param("max_tilt", 15.0, "deg", "largest fibre tilt out of the y-z plane (generated mat)", lo=0.0, hi=60.0),
    Param("mat_seed", 1, "1", "fibre positions and directions (generated mat)", lo=0),
    Param("stl", "", "", "closed STL of the fibres in the domain's coordinates [m], every piece reaching "
          "two side faces; empty: the generated mat"),
    positive("cell_size", 1.0e-5, "m", "background (blockMesh) cell size h"),
    Param("refinement", 1, "1", "snappyHexMesh refinement levels at the fibres (cells h / 2^level)", lo=0, hi=3),
    positive("particle_diameter", 1.0e-5, "m", "particle diameter d_p"),
    positive("rho_p", 2500.0, "kg/m^3", "particle density"),
    *particle_physics.parameters(fibre_model="fibre", gravity="0,-9.81,0", particle_diameter=1.0e-5),
    positive("U", 1.0e-3, "m/s", "inlet (superficial) velocity"),
    *FLUID,
    Param("n_particles", 200, "1", "particles in the cloud", lo=1),
    *DEPOSIT,
    positive("steps_per_radius", 2.0, "1", "fluid samples (coupling intervals) per fibre-radius transit a/U, "
             "at least (particle_cfl may ask for more)"),
    PARTICLE_CFL,
    Param("flow_iterations", 1, "1", "PIMPLE iterations of the flow per coupling interval", lo=1),
    positive("max_transits", 3.0, "1", "longest coupled run, in domain transit times at U"),
    Param("frames", 5, "1", "VTK frames (particles and fields) per domain transit time", lo=1),
    Param("seed", 1, "1", "cloud positions", lo=0),
    Param("outside_particles", 0, "1", "extra particles placed inside the fibres, outside the fluid mesh "
          "(a check: they are removed and counted as removed_outside; generated mat only)", lo=0),
    Param("max_steps", 2000, "1", "clean-flow solve: pseudo-time steps at most", lo=1),
    Param("steady_tolerance", 1e-6, "1", "clean-flow solve: steady when dp changes less per step", lo=0.0),
    positive("dt_viscous", 10.0, "1", "clean-flow solve: time step in viscous times W^2/nu"),
    *ACCELERATION,
]

# snapped cells are up to ~40 degrees non-orthogonal, but the flow is iterated to steady in pseudo
# time: the explicit correction converges with it (clean dp within 1e-5 of one corrector's)
NON_ORTHOGONAL = 0
DEM_FACET_ASPECT = 32      # DEM wall facets: length over width at most
MAX_BACKGROUND_CELLS = 2_000_000   # blockMesh cells before refinement (a typo in cell_size, not a run)


def generated_mat(e: Mapping[str, Any]) -> fm.FibreMat | None:
    """The FibreMat of the effective parameters (generated mat), or None for a user STL."""
    if e["stl"]:
        return None
    x0 = 0.5 * (e["length"] - e["mat_thickness"])
    return fm.FibreMat(fibre_diameter=e["fibre_diameter"], n_fibres=e["n_fibres"], length=e["length"],
                       width=e["width"], x0=x0, x1=x0 + e["mat_thickness"], gap=e["fibre_gap"],
                       seed=e["mat_seed"], max_tilt_deg=e["max_tilt"])


def dem_wall_triangles(e: Mapping[str, Any], mat: fm.FibreMat | None, surface: np.ndarray | None = None) -> np.ndarray:
    """The fibres as LIGGGHTS wall facets inside the box: the generated fibres' lateral facets cut
    at the side faces (as write_liggghts_stl, in longer pieces: long_facet_fibre_triangles), or
    the user surface clipped to the box."""
    inset = 1e-9 * e["width"]
    if mat is not None:
        return np.concatenate([long_facet_fibre_triangles(mat, f, inset) for f in mat.fibres])
    return clip_to_box(surface, e["width"], inset)


def long_facet_fibre_triangles(mat: fm.FibreMat, fibre: fm.Fibre, inset: float,
                               aspect: float = DEM_FACET_ASPECT) -> np.ndarray:
    """meshing.fibre_mat.truncated_fibre_triangles with facets up to `aspect` times longer than
    wide instead of 4: the same surface (a prism's lateral quads are flat however they are cut
    along the axis) in fewer elements. LIGGGHTS sets its mesh up at every coupling interval
    (`run N pre yes`), at a cost growing with the elements: 8 fibres, 11200 elements at aspect 4,
    24 ms per interval; 1664 at 32, 10 ms (measured; same captures; no aspect-ratio warning)."""
    n, r = mat.segments, mat.radius
    u, v = fibre.basis()
    theta = 2 * math.pi * np.arange(n) / n
    offsets = r * (np.outer(np.cos(theta), u) + np.outer(np.sin(theta), v))

    def on_face(s_centre: float, normal: np.ndarray) -> np.ndarray:
        return s_centre - (offsets @ normal + inset) / (normal @ fibre.axis)

    s0, s1 = on_face(fibre.s_in, fibre.normal_in), on_face(fibre.s_out, fibre.normal_out)
    chord = 2 * r * math.sin(math.pi / n)
    pieces = max(1, math.ceil(fibre.length_inside / (aspect * chord)))
    return fm.lateral_triangles(fibre, r, n, s0, s1, pieces)


def surface_pieces(triangles: np.ndarray, rel_tol: float = 1e-9) -> list[np.ndarray]:
    """Connected pieces of a triangle surface (vertices welded as in meshing.fibre_mat.open_edges):
    a list of triangle-index arrays."""
    points = triangles.reshape(-1, 3)
    size = float(np.max(points.max(axis=0) - points.min(axis=0))) or 1.0
    keys = np.round((points - points.min(axis=0)) / (rel_tol * size)).astype(np.int64)
    _, ids = np.unique(keys, axis=0, return_inverse=True)
    ids = ids.reshape(-1, 3)
    parent = list(range(int(ids.max()) + 1))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for a, b, c in ids:
        ra, rb, rc = find(a), find(b), find(c)
        parent[rb] = ra
        parent[find(rc)] = ra
    roots = np.array([find(a) for a in ids[:, 0]])
    return [np.flatnonzero(roots == r) for r in np.unique(roots)]


def check_user_stl(e: Mapping[str, Any]) -> np.ndarray:
    """Read and check the user STL (see the module docstring); returns its triangles."""
    path = Path(e["stl"])
    if not path.is_file():
        raise UsageError(f"parameter 'stl': {path} does not exist or is not a file")
    try:
        fm.check_closed_stl(path)
        triangles = fm.read_stl_triangles(path)
    except ValueError as err:
        raise UsageError(f"parameter 'stl': {err}") from None
    L, W = e["length"], e["width"]
    lo, hi = triangles.reshape(-1, 3).min(axis=0), triangles.reshape(-1, 3).max(axis=0)
    if lo[0] <= 0.0 or hi[0] >= L:
        raise UsageError(f"parameter 'stl': {path}: the surface reaches x = {lo[0]:g} .. {hi[0]:g} m; the fibres "
                         f"must lie between the inlet (x = 0) and the outlet (x = length = {L:g} m)")
    pieces = surface_pieces(triangles)
    for k, piece in enumerate(pieces):
        p = triangles[piece].reshape(-1, 3)
        plo, phi = p.min(axis=0), p.max(axis=0)
        if plo[1] > W or phi[1] < 0 or plo[2] > W or phi[2] < 0:
            raise UsageError(f"parameter 'stl': {path}: piece {k + 1} of {len(pieces)} lies outside the domain "
                             f"[0, {W:g}]^2 in y and z")
        faces = [n for n, hit in (("y=0", plo[1] <= 0), (f"y={W:g}", phi[1] >= W), ("z=0", plo[2] <= 0),
                                  (f"z={W:g}", phi[2] >= W)) if hit]
        if len(faces) < 2:
            raise UsageError(f"parameter 'stl': {path} does not close the domain: piece {k + 1} of {len(pieces)} "
                             f"(y {plo[1]:g} .. {phi[1]:g}, z {plo[2]:g} .. {phi[2]:g} m) reaches "
                             f"{'only ' + faces[0] if faces else 'no side face'}; every fibre must reach at least "
                             f"two of the four side faces y = 0, W and z = 0, W (W = width = {W:g} m)")
    if lo[1] > 0 or hi[1] < W or lo[2] > 0 or hi[2] < W:
        raise UsageError(f"parameter 'stl': {path} does not close the domain: the surface spans y {lo[1]:g} .. "
                         f"{hi[1]:g}, z {lo[2]:g} .. {hi[2]:g} m; together the fibres must reach all four side "
                         f"faces, [0, {W:g}] in y and in z")
    return triangles


def derive(v: Mapping[str, Any]) -> dict[str, Any]:
    e = dict(v)
    L, W, h = v["length"], v["width"], v["cell_size"]
    d_p = v["particle_diameter"]
    if v["stl"]:
        e["stl"] = str(Path(v["stl"]).expanduser().resolve())
        mat, wall = None, dem_wall_triangles(e, None, check_user_stl(e))
        if v["outside_particles"]:
            raise UsageError("outside_particles: only with the generated mat (stl empty)")
    else:
        if v["mat_thickness"] >= L:
            raise UsageError(f"mat_thickness {v['mat_thickness']:g} m: must be below length {L:g} m")
        if v["fibre_diameter"] >= 0.5 * W:
            raise UsageError(f"fibre_diameter {v['fibre_diameter']:g} m: must be below half the width {W:g} m")
        mat = generated_mat(e)
        try:
            mat.fibres
        except ValueError as err:
            raise UsageError(f"n_fibres {v['n_fibres']}: {err} (raise mat_thickness or lower fibre_gap)") from None
        wall = dem_wall_triangles(e, mat)
    h_fibre = h / 2 ** v["refinement"]
    e["cell_size_at_fibre"] = h_fibre
    if h_fibre > 0.5 * v["fibre_diameter"]:
        raise UsageError(f"cell_size {h:g} m, refinement {v['refinement']}: cells {h_fibre:g} m at the fibres "
                         f"must be at most half the fibre diameter {v['fibre_diameter']:g} m")
    cells = round(L / h) * round(W / h) ** 2
    if cells > MAX_BACKGROUND_CELLS or round(W / h) < 4:
        raise UsageError(f"cell_size {h:g} m: {cells} background cells ({round(W / h)} across the width); "
                         f"use 4 to {MAX_BACKGROUND_CELLS} cells")
    e["background_cells"] = cells
    e["size_ratio"] = d_p / h_fibre
    e["mat_x0"], e["mat_x1"] = float(wall[..., 0].min()), float(wall[..., 0].max())
    # the cloud: from a particle diameter behind the inlet to a fibre diameter (or 2 d_p) before the mat
    clearance = max(2 * d_p, v["fibre_diameter"] if mat else 2 * d_p)
    e["cloud_x0"], e["cloud_x1"] = d_p, e["mat_x0"] - clearance
    if e["cloud_x1"] - e["cloud_x0"] < d_p or e["mat_x0"] < 2 * h:
        raise UsageError(f"{'stl' if v['stl'] else 'mat_thickness'}: the mat starts at x = {e['mat_x0']:g} m, "
                         f"leaving no room for the cloud upstream (raise length)")
    cloud_volume = (e["cloud_x1"] - e["cloud_x0"]) * (W - d_p) ** 2
    e["cloud_solid_fraction"] = v["n_particles"] * math.pi / 6 * d_p ** 3 / cloud_volume
    if e["cloud_solid_fraction"] > 0.3:
        raise UsageError(f"n_particles {v['n_particles']}: cloud solid fraction {e['cloud_solid_fraction']:.2f} "
                         "> 0.3 does not fit at random; raise length or lower particle_diameter")
    e["particle_reynolds_number"] = v["rho_f"] * v["U"] * d_p / v["mu"]
    d_f = v["fibre_diameter"]
    e["fibre_reynolds_number"] = v["rho_f"] * v["U"] * d_f / v["mu"]
    if e["fibre_reynolds_number"] > 0.1:
        raise UsageError(f"U, mu, rho_f: fibre Reynolds number {e['fibre_reynolds_number']:.3g} > 0.1 "
                         "(the Stokes drag of the scene is for creeping flow)")
    particle_physics.check(e, collisions=v["collisions"])
    e["relaxation_time"] = v["rho_p"] * d_p ** 2 / (18 * v["mu"])
    e["sample_interval"] = 0.5 * d_f / v["U"] / v["steps_per_radius"]    # upper bound of the coupling interval
    e["end_time"] = v["max_transits"] * L / v["U"]
    e["transit_time"] = L / v["U"]
    e["wall_facets"] = len(wall)
    return e


def write_deck(case: Path, e: Mapping[str, Any], wall_stl: Path, inside: list[tuple[float, ...]]) -> Path:
    """in.fibreMat with the run's variables, and the cloud's create_atoms lines."""
    d, r = e["particle_diameter"], 0.5 * e["particle_diameter"]
    W = e["width"]
    # plugging.cloud draws in [x0, x1] x [-h, h) x [0, depth), periodic: over the inner square
    # [r, W - r]^2 its periodic overlap test is stricter than the walls need, so no pair overlaps
    inner = W - d
    points = cloud({**e, "depth": inner}, e["cloud_x0"], e["cloud_x1"], 0.5 * inner)
    points = [(x, y + 0.5 * inner + r, z + r) for x, y, z in points] + inside
    atoms = case / "particles.lmp"
    atoms.write_text("".join(f"create_atoms 1 single {x!r} {y!r} {z!r} units box\n" for x, y, z in points))
    variables = {"xlo": 0.0, "xhi": e["length"], "width": W, "r_p": r, "skin": r, "stl": str(wall_stl),
                 "particles": str(atoms)}
    return write_plugging_deck(case, "fibreMat", e, variables)


def mesh(e: Mapping[str, Any], mat: fm.FibreMat | None, mesh_case: Path) -> dict[str, Any]:
    """meshing.fibre_mat.mesh_surface of the generated mat (closed STL) or the user's STL, with a
    fluid point upstream of the mat, off the background cells' faces."""
    h = e["cell_size"]
    location = (0.5 * e["mat_x0"] + 0.0123 * h, 0.5 * e["width"] + 0.3141 * h, 0.5 * e["width"] + 0.2718 * h)
    write = (lambda path: fm.check_closed_stl(fm.write_fibre_stl(mat, path))) if mat is not None else \
        (lambda path: shutil.copyfile(e["stl"], path))
    grid = fm.mesh_surface(mesh_case, write, e["length"], e["width"], h, e["refinement"], location)
    if not grid["mesh_ok"]:
        raise RunFailed(f"checkMesh found errors in the snapped mesh, see {mesh_case / 'log.checkMesh'}")
    return grid


def inside_points(e: Mapping[str, Any], mat: fm.FibreMat) -> list[tuple[float, ...]]:
    """outside_particles centres on the generated fibres' axes (inside the fibres, outside the mesh)."""
    pts = []
    for k in range(e["outside_particles"]):
        f = mat.fibres[k % len(mat.fibres)]
        s = f.s_in + (0.3 + 0.4 * ((k // len(mat.fibres)) * 0.618 % 1.0)) * f.length_inside
        pts.append(tuple(float(c) for c in f.point(s)))
    return pts


def execute(e: dict[str, Any], out_dir: PathLike, launch: Launch) -> dict[str, Any]:
    out_dir = Path(out_dir)
    timings = {}
    t = time.perf_counter()
    mat = generated_mat(e)
    mesh_case = out_dir / "mesh"
    if mesh_case.exists():
        shutil.rmtree(mesh_case)
    grid = mesh(e, mat, mesh_case)
    timings["mesh"] = time.perf_counter() - t
    parameters = {**solver_parameters(e, e["width"], NON_ORTHOGONAL), **darcy_parameters(e), "U": e["U"],
                  "np": launch.np, "decomposition": (launch.np, 1, 1), "coupling": "none", "deck": '"none"',
                  "demStepsPerFluidStep": 1, **particle_physics.coupling_parameters(e)}
    case = prepare_case("fibreMat", out_dir, parameters)
    shutil.copytree(mesh_case / "constant" / "polyMesh", case / "constant" / "polyMesh")
    wall_stl = fm.write_stl(case / "fibres_dem.stl", dem_wall_triangles(
        e, mat, None if mat else fm.read_stl_triangles(e["stl"])), "fibre")

    t = time.perf_counter()
    coupled_solution(case, 1)     # linear solves to 1 % per pseudo-time step (dp as with full solves, 1e-5)
    run_flow_phase(case, launch)                                           # phase 1: the clean mat
    clean = read_pressure_drop(case)
    timings["clean_flow"] = time.perf_counter() - t
    t0 = end_of_clean_flow(case, e)
    deck = write_deck(case, e, wall_stl, inside_points(e, mat) if mat else [])
    start_coupled_phase(case, e, deck, t0)
    t = time.perf_counter()
    run_solver(case, launch, log="filtrationFoam.coupled")                 # phase 2: the cloud
    timings["coupled"] = time.perf_counter() - t
    t = time.perf_counter()
    res = outputs(case, e, t0, stopped=False)
    timings["outputs_vtk"] = time.perf_counter() - t

    # the clean mat against Davies: thickness = the fibres' extent along the flow inside the domain
    thickness = e["mat_x1"] - e["mat_x0"]
    box = e["length"] * e["width"] ** 2
    fibre_volume = mat.fibre_volume() if mat else box - grid["fluid_volume"]
    alpha = fibre_volume / (thickness * e["width"] ** 2)
    d_f = e["fibre_diameter"]
    reference = references.davies_pressure_drop(alpha, e["mu"], e["U"], thickness, d_f)
    return {**res, "cells": grid["cells"], "mesh_ok": grid["mesh_ok"], "fluid_volume": grid["fluid_volume"],
            "fibre_area": grid["fibre_area"], "fibre_volume": fibre_volume,
            "mesh_fluid_volume_error": (grid["fluid_volume"] - (box - fibre_volume)) / (box - fibre_volume)
            if mat else None,
            "n_fibres_in_mat": len(mat.fibres) if mat else None, "mat_thickness_fibres": thickness,
            "mat_solid_fraction": alpha, "clean_steps": len(clean),
            "reference_clean_pressure_drop_pa": reference,
            "clean_pressure_drop_error": (res["clean_pressure_drop_pa"] - reference) / reference,
            "mesh_times_s": grid["times"], "timings_s": timings}


# what execute adds to plugging.outputs: the mesh, the mat, the Davies reference, the timings
MAT_OUTPUTS = [
    integer("cells", "cells of the snapped fluid mesh (checkMesh)"),
    Output("mesh_ok", "-", "checkMesh passed (Mesh OK.; a failing mesh stops the run)", "boolean"),
    number("fluid_volume", "m3", "fluid mesh volume, the sum of its cell volumes (checkMesh)"),
    number("fibre_area", "m2", "area of the mesh's fibre patch"),
    number("fibre_volume", "m3", "fibre volume inside the domain: generated mat, the faceted fibres' exact "
           "volume; stl, length x width^2 - fluid_volume"),
    number("mesh_fluid_volume_error", "1", "(fluid_volume - exact fluid volume) / exact fluid volume, exact: "
           "length x width^2 - fibre_volume; null with stl"),
    number("n_fibres_in_mat", "1", "fibres of the generated mat (an integer); null with stl"),
    number("mat_thickness_fibres", "m", "the fibres' extent along the flow inside the domain (the DEM wall's)"),
    number("mat_solid_fraction", "1", "fibre_volume / (mat_thickness_fibres x width^2)"),
    integer("clean_steps", "pseudo-time steps of the clean-flow solve (rows of its pressure-drop log)"),
    number("reference_clean_pressure_drop_pa", "Pa", "Davies' correlation at mat_solid_fraction over "
           "mat_thickness_fibres (references.davies_pressure_drop)"),
    number("clean_pressure_drop_error", "1", "(clean_pressure_drop_pa - reference_clean_pressure_drop_pa) / "
           "reference_clean_pressure_drop_pa"),
    cost("mesh_times_s", "s", "wall time of each meshing step: {write, blockMesh, snappyHexMesh, checkMesh, "
         "patch_area, total}", kind="object"),
    cost("timings_s", "s", "wall time of each phase: {mesh, clean_flow, coupled, outputs_vtk} (of a replay: its "
         "Python's)", kind="object"),
]


CASE = Case("fibreMat", "a particle cloud through a random fibre mat (STL, snappyHexMesh, LIGGGHTS mesh wall; coupled)",
            PARAMETERS, derive, execute, outputs=[*PLUGGING_OUTPUTS, *MAT_OUTPUTS])
