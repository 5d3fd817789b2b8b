"""singleFibre: capture of particles by one fibre, the README's main job.

One fibre (axis z) in the flow, particles released upstream in proportion to the local flux,
starting with the local fluid velocity, captured on touch (immobilised) or passing. Two flows
through the same coupling layer (coupling/coupler), chosen by `flow`:

  solved    the periodic square-array cell of fibreCell solved by filtrationFoam (phase 1), then
            the particles tracked through the frozen steady flow (phase 2, one-way coupling);
            released on the upstream cell face, weighted by the solved face fluxes.
  kuwabara  the analytic Kuwabara cell flow (coupling/core/kuwabara_field.h, driven by
            filtration-dem): released on the cell boundary r = b upstream, where the flux is
            uniform in y; leaving r > b is escaping.

Single-fibre efficiency: captured over the number that would cross the fibre's
projected width d_f without the fibre, for a concentration uniform far upstream:
    E = (captured / released) * (flux through the release band) / (U d_f).
Releases are stratified by default (the k-th particle at flux quantile (k + 1/2)/n of the band),
so the captured count is exact to one particle at each edge of the captured band; `random`
draws flux-weighted positions instead. The band is |y - y_f| < release_halfwidth (a + r_p):
no particle outside a + r_p of the axis can reach the fibre in this creeping flow unless it
drifts across streamlines by inertia; the run fails if one of the outermost released particles
is captured (band too narrow).
"""
from __future__ import annotations

import dataclasses
import json
import math
import random
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .. import references
from ..foam import (
    latest_time,
    prepare_case,
    read_faces,
    read_internal_field,
    read_patch_faces,
    read_patch_field,
    read_pressure_drop,
    run_app,
    run_flow_phase,
    run_solver,
    set_parameters,
)
from ..meshing.fibre_cell import NON_ORTHOGONAL_CORRECTORS, FibreCell, block_mesh_dict
from ..outputs import number
from ..params import Param, UsageError, positive
from ..paths import PathLike
from ..seeds import scene_seed
from . import particle_physics
from .base import Case, Launch, RunFailed, deck_copy, run_dem
from .flow_common import FLUID, SOLVER, solver_parameters

if TYPE_CHECKING:
    import numpy as np

PARAMETERS = [
    Param("flow", "solved", "", "fluid: the porous solver's square cell or the analytic Kuwabara cell",
          choices=("solved", "kuwabara")),
    Param("alpha", 0.05, "1", "fibre solid fraction", lo=0.0, hi=0.6, lo_open=True),
    positive("fibre_diameter", 2.0e-5, "m", "fibre diameter d_f"),
    Param("R", 0.1, "1", "interception parameter d_p/d_f (unless particle_diameter is set); 0: 0.01",
          lo=0.0),
    Param("particle_diameter", 0.0, "m", "particle diameter d_p; 0: R d_f", lo=0.0),
    Param("Stk", -1.0, "1", "Stokes number rho_p d_p^2 U/(18 mu d_f); -1: from rho_p", lo=-1.0),
    positive("rho_p", 2500.0, "kg/m^3", "particle density (unless Stk is set)"),
    positive("U", 1.0e-3, "m/s", "face velocity"),
    *FLUID,
    Param("n_particles", 2000, "1", "particles released", lo=1),
    Param("release", "stratified", "", "release positions", choices=("stratified", "random")),
    Param("release_halfwidth", 0.0, "1", "release band half-width in (a + r_p), at most the cell; 0: auto "
          "(1.25 with inertia, Stk >= 0.05; else 3 E_R/(1 + R), at least 0.02)", lo=0.0),
    Param("seed", 1, "1", "random release (and z positions)", lo=0),
    Param("resolution", 16, "1", "flow=solved: cells along each quarter of the fibre and radially", lo=4),
    positive("wall_cell", 0.5, "1", "flow=solved: radial size of the cells on the fibre in particle radii "
             "(at most the arc spacing and wall_cell_max): the capture distance r_p is resolved"),
    positive("wall_cell_max", 0.02, "1", "flow=solved: the cells on the fibre at most this many fibre radii"),
    Param("radial_expansion", 1.15, "1", "flow=solved: growth of the radial cells per cell at most (more "
          "radial cells than resolution where needed)", lo=1.0, lo_open=True),
    positive("steps_per_radius", 50.0, "1", "DEM steps per fibre-radius transit time a/U (touch stepped: more "
             "when a step would move a particle over half its radius)"),
    Param("touch", "auto", "", "how a touch of the fibre is found: swept (along each step, fix filtration/sweep: "
          "the step is set by the flow alone), stepped (at the steps: a step moves a particle at most half its "
          "radius at 2U); auto: swept with capture on touch, else stepped", choices=("auto", "swept", "stepped")),
    Param("coupling_interval", 0, "1", "DEM steps per coupling (fluid sample) interval; 0: auto (the DEM "
          "steps within 1/steps_per_radius of a/U)", lo=0),
    Param("interpolation", "streamFunction", "", "flow=solved: fluid velocity at the particles",
          choices=("streamFunction", "cellGradient", "cellPoint")),
    positive("max_transits", 60.0, "1", "longest run, in cell transit times s/U (stagnant particles)"),
    # capture on touch by default: the interception references assume it
    *particle_physics.parameters(fibre_model="capture", particle_diameter=2.0e-6),
    *SOLVER,
]

REPORT = ["injected", "captured", "escaped_outlet", "through_inlet", "moving", "edge_captured"]
TINY_STK = 1e-9          # Stk = 0 asked: tau that small follows the flow exactly (exact drag)
# R = 0 asked: the smallest particle whose touch the solved mesh resolves (its wall cells are sized
# by r_p) and, with touch stepped, the DEM in a reasonable number of steps (a step moves it at most
# half its radius); its own interception E_R(0.01) is below 2e-4
POINT_R = 0.01
STEP_IN_RADII = 0.5      # DEM step: at most this many particle radii at twice the face velocity


def derive(v: Mapping[str, Any]) -> dict[str, Any]:
    e = dict(v)
    d_f = v["fibre_diameter"]
    d_p = v["particle_diameter"] or max(v["R"], POINT_R) * d_f
    e["particle_diameter"], e["R"] = d_p, d_p / d_f
    if v["Stk"] >= 0:
        e["rho_p"] = max(v["Stk"], TINY_STK) * 18 * v["mu"] * d_f / (d_p * d_p * v["U"])
    e["Stk"] = references.stokes_number(e["rho_p"], d_p, v["U"], v["mu"], d_f)
    a, r_p = 0.5 * d_f, 0.5 * d_p
    e["cell_side"] = references.square_array_cell_side(v["alpha"], d_f)
    e["kuwabara_radius"] = a / math.sqrt(v["alpha"])
    e["relaxation_time"] = e["rho_p"] * d_p * d_p / (18 * v["mu"])
    # a touch found at the steps needs steps short against the particle, so that none is stepped
    # over; found along each step (fix filtration/sweep), it needs them short against the flow
    touch = v["touch"] if v["touch"] != "auto" else "swept" if v["fibre_model"] == "capture" else "stepped"
    if touch == "swept" and v["fibre_model"] != "capture":
        raise UsageError(f"touch swept: for fibre_model capture (a glide or rebound after the touch needs short "
                         f"steps), not {v['fibre_model']}")
    e["touch"] = touch
    sample_dt = a / v["U"] / v["steps_per_radius"]
    e["dem_dt"] = sample_dt if touch == "swept" else min(sample_dt, STEP_IN_RADII * r_p / (2 * v["U"]))
    # the fluid is sampled every a/(steps_per_radius U): small particles, whose touch needs
    # shorter DEM steps, take several per sample
    e["coupling_interval"] = v["coupling_interval"] or max(1, math.floor(sample_dt / e["dem_dt"] * (1 + 1e-9)))
    e["reynolds_number"] = v["rho_f"] * v["U"] * d_f / v["mu"]
    span = 0.5 * e["cell_side"] if v["flow"] == "solved" else e["kuwabara_radius"]
    if a + 2 * r_p >= span:
        raise UsageError(f"particle_diameter {d_p:g} m does not fit between the fibre and the cell boundary")
    halfwidth = v["release_halfwidth"]
    if not halfwidth:
        # inertia-free capture stays near the limiting streamline of interception: a band of 3x
        # its offset (the run fails if the band's edge particles are caught)
        E_R = references.interception_efficiency(v["alpha"], e["R"])
        halfwidth = 1.25 if e["Stk"] >= 0.05 else min(1.25, max(0.02, 3 * 1.3 * E_R / (1 + e["R"])))
    e["release_halfwidth"] = halfwidth
    e["release_band"] = min(span, halfwidth * (a + r_p))
    if e["reynolds_number"] > 0.1:
        raise UsageError(f"U, mu, rho_f: fibre Reynolds number {e['reynolds_number']:.3g} > 0.1; the scene "
                         "(Stokes drag, creeping flow references) is for creeping flow")
    particle_physics.check(e, collisions=False)
    e["dt_over_relaxation_time"] = e["dem_dt"] / e["relaxation_time"]
    return e


def release_offsets(e: Mapping[str, Any], flux_cdf: Callable[[np.ndarray], np.ndarray]) -> list[float]:
    """Offsets y - y_f of the released particles, sorted, by flux (flux_cdf: fractions -> y, an
    array at once)."""
    import numpy as np
    n = e["n_particles"]
    if e["release"] == "stratified":
        return [float(y) for y in flux_cdf((np.arange(n) + 0.5) / n)]
    rng = random.Random(e["seed"])
    return sorted(float(y) for y in flux_cdf(np.array([rng.random() for _ in range(n)])))


def kuwabara_release(e: Mapping[str, Any]) -> tuple[list[tuple[float, float]], float]:
    """On r = b upstream the normal flux is U cos(theta) b dtheta = U dy: uniform in y."""
    w, b = e["release_band"], e["kuwabara_radius"]
    ys = release_offsets(e, lambda q: -w + 2 * w * q)
    points = [(-math.sqrt(max(b * b - y * y, 0.0)) * (1 - 1e-9), y) for y in ys]
    return points, 2 * w * e["U"]


def natural_cubic_spline(x: np.ndarray, f: np.ndarray) -> Callable[[np.ndarray], np.ndarray]:
    """The C2 cubic through (x_k, f_k) with f'' = 0 at both ends (numpy arrays, x increasing),
    evaluated at a number or an array of them."""
    import numpy as np
    n, h = len(x), np.diff(x)
    A, b = np.zeros((n, n)), np.zeros(n)
    A[0, 0] = A[-1, -1] = 1.0
    for i in range(1, n - 1):
        A[i, i - 1:i + 2] = h[i - 1], 2 * (h[i - 1] + h[i]), h[i]
        b[i] = 6 * ((f[i + 1] - f[i]) / h[i] - (f[i] - f[i - 1]) / h[i - 1])
    M = np.linalg.solve(A, b)

    def value(t: np.ndarray) -> np.ndarray:
        k = np.clip(np.searchsorted(x, t) - 1, 0, n - 2)
        hk, u = h[k], (t - x[k]) / h[k]
        return (1 - u) * f[k] + u * f[k + 1] + hk * hk / 6 * (((1 - u) ** 3 - (1 - u)) * M[k] + (u**3 - u) * M[k + 1])
    return value


def solved_release(case: PathLike, e: Mapping[str, Any]) -> tuple[list[tuple[float, float]], float]:
    """On the upstream (left) cell face, weighted by the solved face fluxes within the band: the
    flux below y is psi(y), the cubic spline through the sums of the face fluxes at the face's
    points with psi'' = du/dy = 0 at the symmetry planes y = +-s/2. Not piecewise linear (uniform
    in each face): the tracking's stream function is cubic along the face too (streamFunction2D),
    and the two differ by up to 2e-3 U a at resolution 16 (3 % of E at alpha 0.1, R 0.2); the
    spline is within 4e-5 U a of it."""
    import numpy as np
    s, w = e["cell_side"], e["release_band"]
    fluxes = read_patch_field(case, "phi", "left")
    spans = sorted((min(p[1] for p in f), max(p[1] for p in f), abs(phi))
                   for f, phi in zip(read_patch_faces(case, "left"), fluxes))
    depth = e["fibre_diameter"] / 4
    y = np.array([spans[0][0]] + [hi for _, hi, _ in spans])
    psi = np.concatenate([[0.0], np.cumsum([flux / depth for _, _, flux in spans])])
    spline = natural_cubic_spline(y, psi)
    lo, hi = float(spline(-w)), float(spline(w))

    def cdf_inverse(q: np.ndarray) -> np.ndarray:   # psi increases with y (the face flux is one-signed)
        target, a, b = lo + q * (hi - lo), np.full(len(q), -w), np.full(len(q), w)
        for _ in range(60):                             # bisection, all particles at once
            mid = 0.5 * (a + b)
            below = spline(mid) < target
            a, b = np.where(below, mid, a), np.where(below, b, mid)
        return 0.5 * (a + b)

    x0 = -0.5 * s * (1 - 1e-6)
    return [(x0, y) for y in release_offsets(e, cdf_inverse)], hi - lo


def square_cell_interception(case: PathLike, e: Mapping[str, Any]) -> float | None:
    """Interception of the solved square cell itself: E = [psi(a + r_p) - psi(a)]/(U a) on the
    radial mesh line x = 0 above the fibre, psi the sum of the face fluxes across it, between its
    points by a cubic in the wall distance d: through psi = 0 and dpsi/dd = 0 at the wall (no slip)
    and the first two points while a + r_p lies within them, else through the four points around
    it (third order, as the tracking's cell interpolant; an independent 1D reconstruction of the
    same field, so tracking against it measures the tracking and its 2D interpolation, and it
    against the exact array measures the flow solution). Creeping flow is fore-aft symmetric, so
    the limiting streamline comes closest at x = 0. None when no mesh line runs along x = 0 (odd
    resolution)."""
    s, depth = e["cell_side"], e["fibre_diameter"] / 4
    a, y_touch = 0.5 * e["fibre_diameter"], 0.5 * (e["fibre_diameter"] + e["particle_diameter"])
    fluxes = read_internal_field(case, "phi")
    edges = []
    for face, phi in zip(read_faces(case), fluxes):
        if all(abs(p[0]) < 1e-9 * s for p in face) and min(p[1] for p in face) > 0:
            # flux along +x through the edge: the face normal's x component (Newell) gives the sign
            nx = sum((p[1] - q[1]) * (p[2] + q[2]) for p, q in zip(face, face[1:] + face[:1]))
            edges.append((min(p[1] for p in face), max(p[1] for p in face), phi / depth * (1 if nx > 0 else -1)))
    edges.sort()
    if not edges or abs(edges[0][0] - a) > 1e-6 * a:
        return None
    d, psi = [0.0], [0.0]                                 # wall distance and psi at the line's points
    for lo, hi, flux in edges:
        d.append(hi - a)
        psi.append(psi[-1] + flux)
    x = y_touch - a
    if x > d[-1]:
        return None
    k = next(i for i in range(1, len(d)) if d[i] >= x)
    if k <= 2:                                            # psi = c2 d^2 + c3 d^3 through d[1], d[2]
        (d1, p1), (d2, p2) = (d[1], psi[1]), (d[2], psi[2])
        c3 = (p2 / d2**2 - p1 / d1**2) / (d2 - d1)
        value = (p1 / d1**2 - c3 * d1) * x * x + c3 * x**3
    else:                                                 # Lagrange through the four points around x
        idx = range(max(1, min(k - 2, len(d) - 4)), max(1, min(k - 2, len(d) - 4)) + 4)
        value = sum(psi[i] * math.prod((x - d[j]) / (d[i] - d[j]) for j in idx if j != i) for i in idx)
    return value / (e["U"] * a)


def deck_variables(folder: Path, e: Mapping[str, Any], points: Sequence[tuple[float, float]],
                   box: tuple[float, float, float, float], boundary: str) -> dict[str, object]:
    """The variables of in.singleFibre; writes its particles (create_atoms, in release order) into folder."""
    depth = e["fibre_diameter"] / 4
    rng = random.Random(scene_seed(e["seed"]))
    atoms = folder / "particles.lmp"
    atoms.write_text("".join(f"create_atoms 1 single {x!r} {y!r} {rng.uniform(0.05, 0.95) * depth!r} units box\n"
                             for x, y in points))
    n_edge = max(1, len(points) // 100)                  # the outermost 1 % on each side
    edge = list(range(1, n_edge + 1)) + list(range(len(points) - n_edge + 1, len(points) + 1))
    variables = {"xlo": box[0], "xhi": box[1], "ylo": box[2], "yhi": box[3], "depth": depth,
                 "bx": boundary[0], "by": boundary[1], "a": 0.5 * e["fibre_diameter"], "xf": 0.0, "yf": 0.0,
                 "r_p": 0.5 * e["particle_diameter"], "rho_p": e["rho_p"], "mu": e["mu"], "rho_f": e["rho_f"],
                 "dt": e["dem_dt"],
                 "physics": particle_physics.write_fragment(folder / "physics.lmp", e, "coupled", False),
                 "fibre_contact": particle_physics.fibre_wall_model(e), "sweep": int(e["touch"] == "swept"),
                 "particles": str(atoms), "edge": " ".join(map(str, edge))}
    return variables


def run_kuwabara(e: Mapping[str, Any], out_dir: Path,
                 launch: Launch) -> tuple[dict[str, float], float, dict[str, float | None]]:
    b = e["kuwabara_radius"]
    points, band_flux = kuwabara_release(e)
    variables = deck_variables(out_dir, e, points, (-1.05 * b, 1.05 * b, -1.05 * b, 1.05 * b), "ff")
    intervals = math.ceil(e["max_transits"] * 2 * b / e["U"] / (e["dem_dt"] * e["coupling_interval"]))
    coupling = {"kuwabara_alpha": e["alpha"], "kuwabara_radius": 0.5 * e["fibre_diameter"],
                "kuwabara_U": e["U"], "kuwabara_xc": 0.0, "kuwabara_yc": 0.0,
                "coupling_intervals": intervals, "coupling_steps": e["coupling_interval"]}
    counts = run_dem("singleFibre", {**variables, **coupling}, REPORT, str(out_dir), launch,
                     extra=["-fluid", "kuwabara"])
    counts["escaped_outlet"] += counts.pop("removed_outside")   # leaving the cell r > b is passing the fibre
    return counts, band_flux, {}


def mesh(e: Mapping[str, Any]) -> FibreCell:
    """The O-grid: `resolution` cells per quarter arc, the wall cell wall_cell r_p (at most the
    arc spacing and wall_cell_max a), radially as many cells as keep the growth per cell at most
    radial_expansion (at least `resolution`)."""
    a = 0.5 * e["fibre_diameter"]
    wall = min(a * 0.5 * math.pi / e["resolution"], e["wall_cell"] * 0.5 * e["particle_diameter"],
               e["wall_cell_max"] * a)
    cell = FibreCell(e["alpha"], e["fibre_diameter"], e["resolution"], e["resolution"], depth=e["fibre_diameter"] / 4,
                     wall_cell=wall)
    return dataclasses.replace(cell, cells_radial=cell.radial_cells_for(e["radial_expansion"]))


def run_solved(e: Mapping[str, Any], out_dir: Path,
               launch: Launch) -> tuple[dict[str, float], float, dict[str, float | None]]:
    cell = mesh(e)
    parameters = {**solver_parameters(e, cell.side, NON_ORTHOGONAL_CORRECTORS), "U": e["U"],
                  "np": launch.np, "decomposition": (1, launch.np, 1), "coupling": "none",
                  "deck": '"none"', "demStepsPerFluidStep": e["coupling_interval"],
                  "interpolation": e["interpolation"], **particle_physics.coupling_parameters(e)}
    case = prepare_case(["fibreCell", "singleFibre"], out_dir, parameters)
    (case / "system" / "blockMeshDict").write_text(block_mesh_dict(cell))
    run_app(case, "blockMesh")
    run_flow_phase(case, launch)                                     # phase 1: the clean flow
    flow = read_pressure_drop(case)
    points, band_flux = solved_release(case, e)
    h = 0.5 * cell.side
    deck = deck_copy(case, "singleFibre", deck_variables(case, e, points, (-h, h, -h, h), "fp"))
    interval = e["dem_dt"] * e["coupling_interval"]
    t0 = float(latest_time(case))
    set_parameters(case, {"coupling": "liggghts", "deck": f'"{deck}"', "startFrom": "latestTime",
                          "deltaT": interval, "endTime": t0 + e["max_transits"] * cell.side / e["U"],
                          "steadyTolerance": 0, "writeInterval": 10**9})
    run_solver(case, launch, log="filtrationFoam.coupled")          # phase 2: the particles
    results = case / "dem.json"
    if not results.exists():
        raise RunFailed(f"no {results}: the coupled run wrote no particle counts")
    counts = json.loads(results.read_text())
    counts["escaped_outlet"] += counts.pop("removed_outside")
    dp_ref = references.kuwabara_pressure_drop(e["alpha"], e["mu"], e["U"], cell.side, e["fibre_diameter"])
    return counts, band_flux, {"pressure_drop_pa": flow[-1][1], "reference_pressure_drop_pa": dp_ref,
                               "square_cell_interception": square_cell_interception(case, e)}


def execute(e: Mapping[str, Any], out_dir: PathLike, launch: Launch) -> dict[str, Any]:
    from pathlib import Path
    out_dir = Path(out_dir)
    counts, band_flux, extra = (run_kuwabara if e["flow"] == "kuwabara" else run_solved)(e, out_dir, launch)
    injected, captured = int(counts["injected"]), int(counts["captured"])
    if counts["moving"] > 0:
        raise RunFailed(f"{int(counts['moving'])} particles still moving after max_transits {e['max_transits']}:"
                        " raise max_transits")
    if counts["edge_captured"] > 0 and e["release_band"] < 0.999 * (e["kuwabara_radius"] if e["flow"] ==
                                                                     "kuwabara" else 0.5 * e["cell_side"]):
        raise RunFailed("particles at the edge of the release band were captured: raise release_halfwidth")
    weight = band_flux / (e["U"] * e["fibre_diameter"])          # efficiency per released particle
    fraction = captured / injected
    return {**extra, "injected": injected, "captured": captured, "escaped_outlet": int(counts["escaped_outlet"]),
            "through_inlet": int(counts["through_inlet"]),
            "efficiency": fraction * weight,
            "efficiency_stderr": references.binomial_stderr(fraction, injected) * weight,
            "interception_reference": references.interception_efficiency(e["alpha"], e["R"])}


SOLVED = "flow=solved"

CASE = Case("singleFibre", "capture by one fibre: solved square cell or analytic Kuwabara cell (coupled)",
            PARAMETERS, derive, execute, outputs=[
                # no in_domain_moving: the run fails if a particle is still moving
                *particle_physics.particle_counts(moving=False, outlet=(
                    "the cell downstream, past the fibre (flow=solved: its outlet face; flow=kuwabara: its "
                    "boundary r = b, the coupling layer's removed_outside)")),
                number("efficiency", "1", "single-fibre efficiency E = (captured/injected) (flux through the "
                       "release band)/(U d_f)"),
                number("efficiency_stderr", "1", "binomial standard error of efficiency (an upper bound for "
                       "stratified releases)"),
                number("interception_reference", "1", "exact interception efficiency E_R = f(1 + R) of the "
                       "Kuwabara cell flow, no inertia (references.interception_efficiency)"),
                number("pressure_drop_pa", "Pa", "pressure drop of the solved clean square cell (depth one cell "
                       "side s)", SOLVED),
                number("reference_pressure_drop_pa", "Pa", "Kuwabara cell model pressure drop over the same depth "
                       "s, 16 alpha mu U s/(Ku d_f^2) (references.kuwabara_pressure_drop)", SOLVED),
                number("square_cell_interception", "1", "interception of the solved field itself, "
                       "psi(a + r_p)/(U a) on the mesh line x = 0 (a 1D cubic through the summed face fluxes); "
                       "null where no mesh line runs along x = 0 (odd resolution)", SOLVED),
            ])
