"""channelParticles: particles dragged by the solved Poiseuille flow of the channel scene.

Two phases: filtrationFoam solves the clean channel to steady state (coupling none), then runs
on with `coupling liggghts`: every fluid step is one coupling interval of `dem_steps` DEM steps
of liggghts_input/in.channelParticles. The scene is dilute, so the coupling plan leaves
momentum feedback and auxiliary points off (logged). Particles released at rest relax to the
local fluid velocity; the check is against the analytic profile u(y) = 6 U y (H - y)/H^2.
"""
from __future__ import annotations

import math
import re
import shutil
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .. import references
from ..foam import coupling_times, latest_time, read_pressure_drop, run_solver, set_parameters
from ..outputs import integer, listing, number
from ..params import Param, UsageError, positive
from ..paths import CASES, PathLike
from ..seeds import scene_seed
from . import channel_flow, particle_physics
from .base import Case, Launch, RunFailed, deck_copy
from .coupled_timing import COUPLED_TIMING_OUTPUTS
from .plugging import cloud

PARAMETERS = channel_flow.PARAMETERS + [
    positive("particle_diameter", 1.0e-5, "m", "particle diameter"),
    positive("rho_p", 2500.0, "kg/m^3", "particle density"),
    Param("n_particles", 200, "1", "particles released at rest", lo=1),
    positive("dem_dt", 1.0e-4, "s", "DEM time step (any dt/tau: exact drag)"),
    Param("dem_steps", 5, "1", "DEM steps per coupling interval (one fluid step)", lo=1),
    Param("intervals", 20, "1", "coupling intervals after the flow is steady", lo=1),
    Param("seed", 1, "1", "release positions", lo=0),
    Param("release_band", 0.8, "1", "fraction of the height, centred, the particles are released in",
          lo=0.0, hi=1.0, lo_open=True),
    Param("momentum_feedback", "auto", "", "particle drag back to the fluid", choices=("auto", "on", "off")),
    Param("interpolation", "cellGradient", "", "fluid velocity at the particles",
          choices=("cellPoint", "cellGradient", "cellQuadratic")),
    Param("fold_sources", "on", "", "the drag fix sums the momentum sources per cell in the interval's last "
          "half kick (off: the coupler's own pass over the particles; docs/coupling.md)", choices=("on", "off")),
    Param("quasi_steady", 0.0, "1", "solve the flow only while it still changes by more than this (relative "
          "pressure drop per interval) or when the particles' force on it changed; 0: every interval",
          lo=0.0, hi=1.0, hi_open=True),
    Param("steady_flow", 0.0, "1", "iterate each solved interval to its steady flow until the pressure drop, "
          "flow rate and step change move by under this (Anderson-accelerated pseudo steps; 0: one relaxed "
          "step an interval, which lags the sources on fine meshes, README)", lo=0.0, hi=1.0, hi_open=True),
    Param("release_y", -1.0, "1", "release every particle at this height (fraction of H) on the "
          "mid-line x = L/2, z = depth/2 instead of at random in the band; -1: random", lo=-1.0, hi=1.0),
    # the channel walls: reflection by default (the profile check), the fibre model or capture on request
    *particle_physics.parameters(fibre_model="none", particle_diameter=1.0e-5),
]

SINGLE = "release_y >= 0"
OUTPUTS = [
    *channel_flow.OUTPUTS,                                               # phase 1: the clean channel
    # particle_outputs
    integer("particles_in_domain", "particles in the last dump snapshot"),
    integer("requested", "particles asked for (n_particles)"),
    integer("injected", "particles created (the launcher's cloud holds all n_particles: a cloud that does not fit "
            "the release band is refused)"),
    integer("removed_outside", "particles the coupling removed outside the mesh (coupled log; 0 where it does "
            "not say)"),
    number("max_particle_velocity_error", "1", "largest |v - u(y) e_x| / (1.5 U) over the particles of the last "
           "snapshot, u(y) = 6 U y (H - y)/H^2 the analytic profile"),
    number("mean_particle_velocity_error", "1", "mean of the same over the particles"),
    # faxen_outputs (the one particle of release_y)
    number("particle_y", "m", "the particle's height y at the end", SINGLE),
    listing("particle_velocity", "m/s", "the particle's velocity (v_x, v_y, v_z) at the end", SINGLE),
    number("fluid_velocity_at_centre", "m/s", "u_x of the solved clean flow at particle_y (the parabola through "
           "the three nearest cell centres)", SINGLE),
    number("faxen_velocity", "m/s", "Faxen's force-free sphere velocity u + d^2/24 u'' on the solved profile",
           SINGLE),
    number("faxen_slip", "m/s", "faxen_velocity - fluid_velocity_at_centre", SINGLE),
    number("paper_reference_velocity", "m/s", "faxen_velocity plus the paper's pressure-force slip -d^2 G/(18 mu), "
           "G = -pressure_drop_pa / L", SINGLE),
    number("slip_error", "1", "(v_x - faxen_velocity) / faxen_slip", SINGLE),
    number("cells_across_particle", "1", "particle diameter over the mean cell height H / cells", SINGLE),
    # phase 2: the coupled run
    listing("coupling_plan", "-", "the coupled log's coupling plan lines (coupling plan, auxiliary points, "
            "momentum feedback, deposit field)"),
    *COUPLED_TIMING_OUTPUTS,
    integer("flow_solves", "coupling intervals in which the flow was solved", "quasi_steady > 0"),
    integer("flow_intervals", "coupling intervals of the coupled run", "quasi_steady > 0"),
    integer("flow_pseudo_steps", "pseudo steps of the solved intervals' steady iterations", "steady_flow > 0"),
    integer("flow_unsteady_intervals", "solved intervals not steady within steadyFlowMaxSteps pseudo steps",
            "steady_flow > 0"),
    integer("pressure_iterations", "the pressure solver's iterations in the coupled run (the sum of its "
            "'Solving for p' lines): the flow's work, free of the machine's noise"),
    number("coupled_pressure_drop_pa", "Pa", "pressure drop at the end of the coupled run"),
    listing("coupled_pressure_drop_series", "-", "[time s, pressure drop Pa] rows of every step of the coupled "
            "run"),
]


def derive(v: Mapping[str, Any]) -> dict[str, Any]:
    if v["release_y"] != -1.0 and not 0.0 < v["release_y"] < 1.0:
        raise UsageError(f"release_y {v['release_y']:g} must be -1 (random) or between 0 and 1")
    if v["release_y"] != -1.0 and v["n_particles"] != 1:
        raise UsageError("release_y places one particle: set n_particles=1")
    depth = v["length"] / 4                                       # the channel mesh's periodic depth
    if v["particle_diameter"] >= min(depth, v["release_band"] * v["height"]):
        raise UsageError(f"particle_diameter {v['particle_diameter']:g} m must be below the channel depth "
                         f"(length/4 = {depth:g} m) and the release band (release_band x height)")
    e = channel_flow.derive(v)
    particle_physics.check(e, collisions=False)
    tau = v["rho_p"] * v["particle_diameter"] ** 2 / (18 * v["mu"])
    e.update(relaxation_time=tau, coupling_interval=v["dem_dt"] * v["dem_steps"])
    return e


def execute(e: Mapping[str, Any], out_dir: PathLike, launch: Launch) -> dict[str, Any]:
    channel_out = channel_flow.execute(e, out_dir, launch, before_coupling=True)  # phase 1: steady clean flow
    case = Path(out_dir) / "case"
    clean_time = latest_time(case)
    r_p = 0.5 * e["particle_diameter"]
    deck = deck_copy(case, "channelParticles", {
        "physics": particle_physics.write_fragment(case / "physics.lmp", e, "coupled", False),
        "wall_contact": particle_physics.fibre_wall_model(e),
        "L": e["length"], "H": e["height"], "depth": e["length"] / 4, "r_p": r_p, "rho_p": e["rho_p"],
        "n": e["n_particles"], "dt": e["dem_dt"],
        "band": e["release_band"], "skin": max(2 * r_p, 0.01 * e["height"]), "release_y": e["release_y"],
        "seed": scene_seed(e["seed"]), "cloud": release_rows(e, case / "cloud.dat"),
        "dump_every": e["dem_steps"] * e["intervals"], "dump": case / "particles.dump"})
    shutil.copyfile(CASES / "channelParticles" / "constant" / "couplingProperties",
                    case / "constant" / "couplingProperties")
    t0 = read_pressure_drop(case)[-1][0]
    dt = e["coupling_interval"]
    set_parameters(case, {"startFrom": "latestTime", "deltaT": dt, "endTime": t0 + dt * e["intervals"],
                          "steadyTolerance": 0, "writeInterval": e["intervals"], "deck": f'"{deck}"',
                          "demStepsPerFluidStep": e["dem_steps"], "interpolation": e["interpolation"],
                          "momentumFeedback": e["momentum_feedback"], "quasiSteady": e["quasi_steady"],
                          "steadyFlow": e["steady_flow"], "foldSources": e["fold_sources"],
                          **particle_physics.coupling_parameters(e)})
    run_solver(case, launch, log="filtrationFoam.coupled")          # phase 2: coupled
    log = (case / "log.filtrationFoam.coupled").read_text()
    plan = [l.strip() for l in log.splitlines()
            if l.strip().startswith(("coupling plan", "auxiliary", "momentum", "deposit field"))]
    times = coupling_times(log)
    solves = re.search(r"quasi-steady flow: solved in (\d+) of (\d+) intervals", log)
    if solves:
        times["flow_solves"], times["flow_intervals"] = int(solves.group(1)), int(solves.group(2))
    steady = re.search(r"steady intervals: (\d+) pseudo steps in \d+ solved intervals.*?, (\d+) not steady", log)
    if steady:
        times["flow_pseudo_steps"], times["flow_unsteady_intervals"] = int(steady.group(1)), int(steady.group(2))
    times["pressure_iterations"] = sum(int(n) for n in re.findall(r"Solving for p,.*No Iterations (\d+)", log))
    coupled_dp = read_pressure_drop(case)
    single = faxen_outputs(case, clean_time, e, channel_out["pressure_drop_pa"]) if e["release_y"] >= 0 else {}
    return {**channel_out, **particle_outputs(case / "particles.dump", e), **single, "coupling_plan": plan, **times,
            "coupled_pressure_drop_pa": coupled_dp[-1][1],
            "coupled_pressure_drop_series": [[row[0], row[1]] for row in coupled_dp if row[0] > t0]}


def last_snapshot(dump: Path) -> list[list[float]]:
    """Rows (id, y, vx, vy, vz) of the dump's last snapshot."""
    text = dump.read_text().split("ITEM: TIMESTEP")[-1]
    return [[float(x) for x in l.split()] for l in text.split("ITEM: ATOMS id y vx vy vz")[-1].strip().splitlines()]


def faxen_outputs(case: Path, clean_time: str, e: Mapping[str, Any], pressure_drop: float) -> dict[str, Any]:
    """One free sphere (release_y): its velocity against Faxen's law on the solved profile,
    u(y) + d^2/24 u'' (references.faxen_velocity), and against what the paper's pressure force
    alone adds to it, -V G/beta with the mean gradient G = -dp/L (references.pressure_gradient_slip)."""
    _, y, vx, vy, vz = last_snapshot(case / "particles.dump")[0]
    d = e["particle_diameter"]
    u_y, lap = channel_flow.solved_profile(case, e["height"], y, clean_time)
    faxen = references.faxen_velocity(u_y, lap, d)
    paper = faxen + references.pressure_gradient_slip(d, e["mu"], -pressure_drop / e["length"])
    return {"particle_y": y, "particle_velocity": [vx, vy, vz], "fluid_velocity_at_centre": u_y,
            "faxen_velocity": faxen, "faxen_slip": faxen - u_y, "paper_reference_velocity": paper,
            "slip_error": (vx - faxen) / (faxen - u_y), "cells_across_particle": d * e["cells"] / e["height"]}


def particle_outputs(dump: Path, e: Mapping[str, Any]) -> dict[str, Any]:
    """Compare the last snapshot's particle velocities with the analytic profile."""
    rows = last_snapshot(dump)
    if not rows:
        raise RunFailed(f"no particles in {dump}")
    H, U = e["height"], e["U"]
    errors = []
    for _, y, vx, vy, vz in rows:
        y = float(y)
        u = 6 * U * y * (H - y) / H**2
        errors.append(math.hypot(float(vx) - u, float(vy), float(vz)) / (1.5 * U))
    removed = re.findall(r"(\d+) removed outside the mesh so far",
                         (dump.parent / "log.filtrationFoam.coupled").read_text())
    return {"particles_in_domain": len(rows), "requested": e["n_particles"],
            "injected": e["n_particles"],
            "removed_outside": int(removed[-1]) if removed else 0,
            "max_particle_velocity_error": max(errors),
            "mean_particle_velocity_error": sum(errors) / len(errors)}


def release_rows(e: Mapping[str, Any], path: Path) -> Path:
    """The released cloud as fix filtration/inject's rows (t x y z d rho vx vy vz), written to path:
    n_particles at rest at t 0 (created at the first DEM step), non-overlapping, uniform over the
    release band (centres a radius inside it) and periodic along x and z (plugging.cloud, drawn by
    seed). The launcher draws it, not LIGGGHTS' insert/pack, so that every decomposition starts from
    the same particles (insert/pack draws per sub-domain and keeps a radius off each cut)."""
    d, H, L, band = e["particle_diameter"], e["height"], e["length"], e["release_band"]
    r = 0.5 * d
    lo, hi = (0.5 - 0.5 * band) * H + r, (0.5 + 0.5 * band) * H - r
    try:
        # plugging.cloud's bounded axis is the channel's height, its periodic ones x and z
        points = cloud({**e, "depth": L / 4}, lo, hi, 0.5 * L) if hi > lo else []
    except UsageError:
        points = []
    if len(points) != e["n_particles"]:
        raise UsageError(f"parameter 'n_particles' = {e['n_particles']}: the particles do not fit without overlap "
                         f"into the release band (release_band {band:g} of the height); lower it or widen the band")
    rows = [f"0 {y + 0.5 * L!r} {x!r} {z!r} {d!r} {e['rho_p']!r} 0 0 0" for x, y, z in points]
    path.write_text("# t x y z d rho vx vy vz (fix filtration/inject): channelParticles' cloud\n" + "\n".join(rows)
                    + "\n")
    return path


CASE = Case("channelParticles", "particles dragged by the solved channel flow (coupled LIGGGHTS + filtrationFoam)",
            PARAMETERS, derive, execute, outputs=OUTPUTS)
