"""What the plugging scenes share (fibreArray, fibreMat): the deposit model's parameters, the
particle cloud, the coupled deck's common variables, the coupled phase's solver settings, and the
outputs of a coupled run (counts with particle conservation, pressure-drop and capture series,
timings, VTK of fields and particles)."""
from __future__ import annotations

import json
import math
import random
from collections.abc import Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..foam import coupling_times, latest_time, read_parameters, read_pressure_drop, run_app, set_parameters
from ..outputs import Output, integer, listing, number
from ..params import Param, UsageError
from ..paths import PathLike
from . import particle_physics
from .base import RunFailed, deck_copy
from .coupled_timing import COUPLED_TIMING_OUTPUTS, clean_flow_rates, coupling_timing

# the deposit model of the plugging scenes (fibreArray, fibreMat)
DEPOSIT = [
    Param("collisions", True, "", "particle-particle contacts (deposits grow as agglomerates only with them)"),
    Param("darcy", "kozenyCarman", "", "deposit resistance (vanDerHoef: random sphere arrays, docs/coupling.md)",
          choices=("kozenyCarman", "vanDerHoef", "particleDrag", "depot")),
    Param("deposit_kernel", 0.0, "1", "coarse-graining length of the solid fraction in particle diameters "
          "(darcy kozenyCarman or vanDerHoef; 0: none; sphereBed: 2 takes vanDerHoef to 1.4 % at any d/h)", lo=0.0),
    Param("depot_C", 0.0, "kg/(m^3 s)", "darcy=depot: grad p = C depot u; 0: from each cell's size, so a "
          "plugged cell carries plugged_flux of its clear flux", lo=0.0),
    Param("plugged_flux", 0.01, "1", "darcy=depot, depot_C 0: a plugged cell's flux over its clear flux",
          lo=0.0, hi=1.0, lo_open=True, hi_open=True),
    Param("max_solid_fraction", 0.95, "1", "kozenyCarman, vanDerHoef cap: a plugged cell stays finite", lo=0.0, hi=1.0,
          lo_open=True, hi_open=True),
]

def cloud(e: Mapping[str, Any], x0: float, x1: float, h: float,
          diameters: Sequence[float] | None = None) -> list[tuple[float, float, float]]:
    """Non-overlapping random centres in [x0, x1] x [-h, h) x [0, depth) (periodic in y and z),
    by rejection on a hash grid of cell size the largest diameter. diameters: one per particle,
    placed in that order and returned in it (default: n_particles of particle_diameter, returned
    sorted)."""
    sizes = diameters or [e["particle_diameter"]] * e["n_particles"]
    d, depth = max(sizes), e["depth"]
    rng = random.Random(10008 + e["seed"])       # one stream per seed (next_prime merged seeds 1 and 2)
    grid: dict[tuple[int, int, int], list[tuple[tuple[float, float, float], float]]]
    points: list[tuple[float, float, float]]
    grid, points = {}, []
    def key(p: Sequence[float]) -> tuple[int, int, int]:
        return (int(p[0] // d), int((p[1] + h) // d), int(p[2] // d))
    ny, nz = max(1, int(2 * h // d)), max(1, int(depth // d))
    for _ in range(200 * len(sizes)):
        if len(points) == len(sizes):
            break
        p, r = (rng.uniform(x0, x1), rng.uniform(-h, h), rng.uniform(0.0, depth)), 0.5 * sizes[len(points)]
        i, j, k = key(p)
        near = (grid.get((i + di, (j + dj) % ny, (k + dk) % nz), ()) for di in (-1, 0, 1) for dj in (-1, 0, 1)
                for dk in (-1, 0, 1))
        if any(periodic_distance(p, q, 2 * h, depth) < r + rq for cell in near for q, rq in cell):
            continue
        grid.setdefault((i, j % ny, k % nz), []).append((p, r))
        points.append(p)
    if len(points) < len(sizes):
        raise UsageError(f"n_particles {len(sizes)}: only {len(points)} fit into the cloud; raise cloud_length")
    return points if diameters else sorted(points)


def tiled_cloud(e: Mapping[str, Any], x0: float, x1: float, h: float, tiles: int) -> list[tuple[float, float, float]]:
    """`tiles` clouds stacked along z, tile k the cloud() of seed + k in a slab depth/tiles deep
    (n_particles/tiles each), so that a deep slab's cloud is made of the clouds of shallower runs
    (a paired comparison of depths). A point overlapping one of another tile across a tile face
    (they were placed periodic in their own tile) is drawn again in its tile; returned sorted."""
    depth, n = e["depth"], e["n_particles"]
    if n % tiles:
        raise UsageError(f"cloud_tiles {tiles}: n_particles {n} is not a multiple of it")
    thick = depth / tiles
    points: list[tuple[float, float, float]] = []
    for k in range(tiles):
        tile = cloud({**e, "depth": thick, "n_particles": n // tiles, "seed": e["seed"] + k}, x0, x1, h)
        points += [(x, y, z + k * thick) for x, y, z in tile]
    if tiles == 1:
        return points
    d = e["particle_diameter"]
    rng = random.Random(20011 + e["seed"])
    def clash(j: int) -> bool:
        return any(periodic_distance(points[j], q, 2 * h, depth) < d for i, q in enumerate(points) if i != j)
    for j in range(len(points)):
        k = int(points[j][2] // thick)
        for _ in range(200):
            if not clash(j):
                break
            points[j] = (rng.uniform(x0, x1), rng.uniform(-h, h), rng.uniform(k * thick, (k + 1) * thick))
        else:
            raise UsageError(f"cloud_tiles {tiles}: particle {j} finds no place; raise cloud_length")
    return sorted(points)


def periodic_distance(p: Sequence[float], q: Sequence[float], wy: float, wz: float) -> float:
    dy = abs(p[1] - q[1]) % wy
    dz = abs(p[2] - q[2]) % wz
    return math.sqrt((p[0] - q[0]) ** 2 + min(dy, wy - dy) ** 2 + min(dz, wz - dz) ** 2)


def write_plugging_deck(case: Path, name: str, e: Mapping[str, Any], variables: Mapping[str, object]) -> Path:
    """case/in.NAME (liggghts_input/in.NAME) with its variables: the scene's and those every plugging
    deck shares (particles, fluid, contacts, series and dumps)."""
    shared = {"rho_p": e["rho_p"], "dt": e["dem_dt"],
              "physics": particle_physics.write_fragment(case / "physics.lmp", e, "coupled", e["collisions"],
                                                         ntypes=3 if name == "fibreMat" else 2),
              "fibre_contact": particle_physics.fibre_wall_model(e),
              "every": e["series_intervals"] * e["coupling_steps"], "series": str(case / "series.dat"),
              "dump_every": e["frame_intervals"] * e["coupling_steps"],
              "dump": str(case / "particles" / "particles.*.dump")}
    (case / "particles").mkdir(exist_ok=True)
    (case / "VTK").mkdir(exist_ok=True)
    return deck_copy(case, name, {**variables, **shared})


def read_series(path: PathLike) -> list[list[float]]:
    """series.dat rows; a restart appends from its own start time, replacing the rows from there on."""
    rows: list[list[float]] = []
    for line in Path(path).read_text().splitlines():
        if line and not line.startswith("#"):
            row = list(map(float, line.split()))
            while rows and rows[-1][0] >= row[0]:
                rows.pop()
            rows.append(row)
    if not rows:
        raise RunFailed(f"no particle series in {path}")
    return rows


def darcy_parameters(e: Mapping[str, Any], model: str | None = None) -> dict[str, object]:
    """The parameters-file entries of the deposit resistance ($darcyModel, ... in the templates);
    `model` overrides the scene's darcy (none for a clean phase or a frozen flow: no deposit field)."""
    model = e["darcy"] if model is None else model
    return {"darcyModel": model, "depotC": e["depot_C"] or "auto", "pluggedFlux": e["plugged_flux"],
            "particleDiameter": e["particle_diameter"], "maxSolidFraction": e["max_solid_fraction"],
            "depositMode": {"depot": "paper", "none": "none"}.get(model, "continuous"),
            "depositSmoothing": 0.0 if model == "depot" else e["deposit_kernel"] * e["particle_diameter"]}


def end_of_clean_flow(case: Path, e: dict[str, Any], **timing_overrides: float) -> float:
    """Phase 1's end: its time t0 (the coupled phase starts there) and the coupling interval and
    DEM steps from the clean flow's Courant rate and top speed (coupled_timing), into e. Overrides
    go to coupling_timing's view of e (filterMedium: the smallest class's diameter)."""
    t0 = latest_time(case)
    e.update(coupling_timing({**e, **timing_overrides}, *clean_flow_rates(case, t0)))
    return float(t0)


def start_coupled_phase(case: Path, e: Mapping[str, Any], deck: Path, t0: float, end: float | None = None,
                        **extra: object) -> None:
    """Turn the solved clean case into the coupled run from t0: the deck, the coupling interval and
    DEM steps, the end (default t0 + intervals x interval), the flow iterated on per interval, every
    frame kept (coupled_solution, fix_purge); `extra` more parameters-file entries."""
    coupled_solution(case, e["flow_iterations"])
    set_parameters(case, {"coupling": "liggghts", "deck": f'"{deck}"', "startFrom": "latestTime",
                          "deltaT": e["coupling_interval"], "demStepsPerFluidStep": e["coupling_steps"],
                          "endTime": t0 + e["intervals"] * e["coupling_interval"] if end is None else end,
                          "steadyTolerance": 0, "writeInterval": e["frame_intervals"], **extra})
    fix_purge(case)


def coupled_solution(case: Path, iterations: int) -> None:
    """The coupled phase iterates the flow on from the last interval's: `iterations` PIMPLE
    iterations per interval, each linear solve to 1 % (the steady clean flow was solved to 1e-12)."""
    set_parameters(case, {"nOuterCorrectors": iterations, "pFinalRelTol": 0.01, "URelTol": 0.01})


def fix_purge(case: Path) -> None:
    """Keep every written time of the coupled phase (the VTK frames), not only the last, in binary:
    a restart then reads the fields exactly as they were (ascii keeps 12 digits)."""
    set_parameters(case, {"purgeWrite": 0, "writeFormat": "binary"})


# what coupled_timing_outputs writes
INTERVAL_OUTPUTS = [
    number("coupling_interval", "s", "coupling interval (the coupled phase's fluid step), from the run's parameters "
           "file"),
    integer("coupling_steps", "DEM steps per coupling interval, from the run's parameters file"),
    number("dem_dt", "s", "DEM time step, coupling_interval / coupling_steps"),
]

# what coupled_log_outputs writes: the plan's lines, and foam.coupling_times' keys (declared in
# coupled_timing) summed over the logs, all but the per-particle rate
COUPLED_LOG_OUTPUTS = [
    listing("coupling_plan", "-", "the coupling plan's lines of the coupled logs in order (coupling plan, auxiliary "
            "points, momentum feedback, deposit field; a restart adds its own)"),
    *(replace(o, meaning=o.meaning + "; summed over the coupled logs (a resumed run has several)")
      for o in COUPLED_TIMING_OUTPUTS if o.name != "coupling_ns_per_particle"),
]

# what outputs() writes: every coupled run of fibreArray, fibreMat and filterMedium (n_particles > 0)
PLUGGING_OUTPUTS = [
    *particle_physics.particle_counts(capturers=True),
    integer("removed_outside", "particles removed for lying outside the fluid mesh (inside the fibres)"),
    integer("blow_offs", "stuck contacts that gave way under their load (contact solver; a resumed run counts "
            "from its restart)"),
    integer("bonds_broken", "bonds broken (contact solver; a resumed run counts from its restart)"),
    integer("particles_accounted", "in_domain_moving + captured + escaped_outlet + through_inlet + removed_outside "
            "(equal to injected: checked)"),
    Output("stopped", "-", "the coupled phase ended before its planned end (fibreArray: at stop_time, resume "
           "continues it; filterMedium: batches left out, stop_reason says why)", "boolean"),
    number("clean_pressure_drop_pa", "Pa", "pressure drop of the steady clean flow, before the particles"),
    number("pressure_drop_pa", "Pa", "pressure drop at the end of the coupled phase (the clean one if it wrote "
           "none)"),
    number("pressure_drop_rise", "1", "pressure_drop_pa / clean_pressure_drop_pa"),
    listing("pressure_drop_series", "-", "[time s, pressure drop Pa] rows of the coupled phase, time from its "
            "start"),
    number("captured_mass_kg", "kg", "mass of the captured particles"),
    listing("captured_series", "-", "[time s, captured particles, captured mass kg] rows of the DEM series, time "
            "from the coupled phase's start"),
    number("efficiency", "1", "captured / (captured + escaped_outlet) at the end (0 when both are 0)"),
    listing("efficiency_series", "-", "[time s, captured / (captured + escaped_outlet)] rows of the DEM series "
            "(0 while both are 0), time from the coupled phase's start"),
    Output("vtk", "-", "ParaView files: {fields: the foamToVTK folder (U, p, solidFraction, depot at every written "
           "time), particles: [XML PolyData file per particle dump], particles_series: their .pvd collection at "
           "the fluid's times}", "object"),
    *COUPLED_LOG_OUTPUTS,
    *INTERVAL_OUTPUTS,
]


def outputs(case: Path, e: Mapping[str, Any], t0: float, stopped: bool) -> dict[str, Any]:
    dem = json.loads((case / "dem.json").read_text())
    counts = {k: int(dem[k]) for k in ("injected", "captured", "agglomerated", "on_fibre", "escaped_outlet",
                                       "through_inlet", "moving", "removed_outside")}
    counts["in_domain_moving"] = counts.pop("moving")
    accounted = counts["in_domain_moving"] + counts["captured"] + counts["escaped_outlet"] + \
        counts["through_inlet"] + counts["removed_outside"]
    if accounted != counts["injected"]:
        raise RunFailed(f"particles not conserved: injected {counts['injected']}, accounted for {accounted} {counts}")
    rows = read_pressure_drop(case)
    clean_dp = [p for t, p, _ in rows if t <= t0][-1]
    dp = [[t - t0, p] for t, p, _ in rows if t > t0]
    mass = e["rho_p"] * math.pi / 6 * e["particle_diameter"] ** 3
    series = read_series(case / "series.dat")
    # series times are the DEM's (from the start of the coupled phase); a 7th column, where a deck
    # writes one, is the captured mass (filterMedium: several sizes)
    efficiency = [[t, c / (c + out) if c + out > 0 else 0.0] for t, c, _, out, *_ in series]
    captured = [[r[0], r[1], r[6] if len(r) > 6 else r[1] * mass] for r in series]
    timing = coupled_timing_outputs(case)          # the run's own DEM step (a resumed run's too)
    vtk = write_vtk(case, t0, timing["dem_dt"])
    # contact-solver counts of this run segment (a resumed run counts from its restart)
    solver = {k: int(dem[k]) for k in ("blow_offs", "bonds_broken")}
    return {**counts, **solver, "particles_accounted": accounted, "stopped": stopped,
            "clean_pressure_drop_pa": clean_dp, "pressure_drop_pa": dp[-1][1] if dp else clean_dp,
            "pressure_drop_rise": (dp[-1][1] if dp else clean_dp) / clean_dp,
            "pressure_drop_series": dp, "captured_mass_kg": counts["captured"] * mass,
            "captured_series": captured,
            "efficiency": counts["captured"] / max(1, counts["captured"] + counts["escaped_outlet"]),
            "efficiency_series": efficiency, "vtk": vtk, **coupled_log_outputs(case), **timing}


def coupled_timing_outputs(case: Path) -> dict[str, float]:
    """The coupled phase's interval and DEM step, as the run's parameters hold them."""
    p = read_parameters(case)
    interval, steps = float(p["deltaT"]), int(p["demStepsPerFluidStep"])
    return {"coupling_interval": interval, "coupling_steps": steps, "dem_dt": interval / steps}


def coupled_log_outputs(case: Path) -> dict[str, Any]:
    """From the coupled phase's logs (a resumed run has several), read once: the coupling plan's
    lines and where the time went (coupling, DEM, deposit field, flow solve), summed over the logs."""
    logs = [p.read_text() for p in sorted(case.glob("log.filtrationFoam.coupled*"))]
    plan = [l.strip() for l in "".join(logs).splitlines()
            if l.strip().startswith(("coupling plan", "auxiliary", "momentum", "deposit field"))]
    parts = [t for t in map(coupling_times, logs) if t]
    keys = ("coupling_time_s", "dem_time_s", "deposit_time_s", "flow_time_s", "time_loop_s", "dem_write_time_s",
            "fluid_time_s", "coupled_run_time_s")
    summed = {k: sum(t[k] for t in parts) for k in keys if parts and all(k in t for t in parts)}
    return {"coupling_plan": plan, **summed}


def write_vtk(case: Path, t0: float, dt: float) -> dict[str, str | list[str]]:
    """Fields through foamToVTK (every written time); each particle dump as XML PolyData (.vtp) and
    VTK/particles.pvd, their collection at the fluid's time t0 + step dt (the fields' times)."""
    run_app(case, "foamToVTK", args=["-fields", "(U p solidFraction depot)", "-noFunctionObjects"])
    frames = []
    for dump in sorted((case / "particles").glob("particles.*.dump"), key=lambda p: int(p.name.split(".")[1])):
        step, path = dump_to_vtp(dump, case / "VTK" / f"{dump.stem}.vtp")
        frames.append((t0 + step * dt, path))
    pvd = case / "VTK" / "particles.pvd"
    pvd.write_text('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n'
                   + "".join(f'<DataSet timestep="{t!r}" file="{p.name}"/>\n' for t, p in frames)
                   + "</Collection>\n</VTKFile>\n")
    return {"fields": str(case / "VTK"), "particles": [str(p) for _, p in frames], "particles_series": str(pvd)}


def dump_to_vtp(dump: Path, path: Path) -> tuple[int, Path]:
    """One LIGGGHTS dump (id type x y z vx vy vz radius f_filtrationState) as ASCII VTK XML
    PolyData: a vertex per particle with radius, state and velocity. Returns (its step, path)."""
    lines = dump.read_text().splitlines()
    step = int(lines[lines.index("ITEM: TIMESTEP") + 1])
    header = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
    col = {n: k for k, n in enumerate(lines[header].split()[2:])}
    rows = [l.split() for l in lines[header + 1:] if l.strip()]

    def array(name: str, keys: Sequence[str], kind: str = "Float64") -> str:
        values = " ".join(r[col[k]] for r in rows for k in keys)
        return (f'<DataArray type="{kind}" Name="{name}" NumberOfComponents="{len(keys)}" format="ascii">'
                f"{values}</DataArray>\n")
    n = len(rows)
    path.write_text(
        '<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">\n<PolyData>\n'
        f'<Piece NumberOfPoints="{n}" NumberOfVerts="{n}" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="0">\n'
        '<PointData Scalars="radius" Vectors="velocity">\n' + array("radius", ["radius"])
        + array("state", ["f_filtrationState"]) + array("velocity", ["vx", "vy", "vz"]) + array("id", ["id"], "Int64")
        + "</PointData>\n<Points>\n" + array("points", ["x", "y", "z"]) + "</Points>\n<Verts>\n"
        + f'<DataArray type="Int64" Name="connectivity" format="ascii">{" ".join(map(str, range(n)))}</DataArray>\n'
        + f'<DataArray type="Int64" Name="offsets" format="ascii">{" ".join(map(str, range(1, n + 1)))}</DataArray>\n'
        + "</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n")
    return step, path
