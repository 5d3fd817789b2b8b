"""fibreArray: a particle cloud plugging a row of fibres at a fixed volume flow rate (coupled).

The paper's simple multi-fibre case (its Fig. 10-12): `n_fibres` fibres of diameter d_f in a row
along the flow, spaced s apart (s from the solid fraction alpha of the square array, periodic
across y: an infinite filter of n_fibres layers), between a clear upstream block holding the
cloud and a clear downstream block. The inlet velocity U fixes the volume flow rate.
Particles of diameter d_p = size_ratio x d_c (d_c: the cells at the fibre) start with the local
fluid velocity, are captured on touching a fibre or an immobilised particle (agglomerates),
and their sphere-cell overlaps make the deposit field whose Darcy resistance (kozenyCarman or
the paper's depot) the flow must push through: the pressure drop rises as the array plugs.
Auxiliary points sample the flow over particles larger than the cells (coupling plan, auto).
The mesh is 2D by default (one empty cell `depth_diameters` d_p deep: each deposit is smeared
over the depth); `depth_cells` > 1 (or -1: as deep as the cells at the fibre) makes it a 3D slab,
periodic in z like the DEM, so deposits fill only the cells they overlap.

Two phases: filtrationFoam solves the clean flow to steady state, then runs on coupled, each
fluid step one coupling interval with `flow_iterations` PIMPLE iterations (the flow follows
the deposits quasi-steadily). Outputs: pressure-drop series and its rise over the clean array,
captured count and mass against time, efficiency against time (captured over the particles
that reached the array), particle conservation, VTK of particles and fields (ParaView), and
plugging.png (pressure drop and captured particles against time; scripts/filtration report).
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ..foam import (
    latest_time,
    prepare_case,
    read_parameters,
    read_pressure_drop,
    run_app,
    run_flow_phase,
    run_solver,
    set_parameters,
)
from ..meshing.fibre_cell import FibreCell, array_block_mesh_dict
from ..outputs import number
from ..params import Param, UsageError, positive
from ..paths import PathLike
from . import particle_physics
from .base import Case, Launch
from .coupled_timing import PARTICLE_CFL
from .flow_common import ACCELERATION, FLUID, solver_parameters
from .plugging import (
    DEPOSIT,
    PLUGGING_OUTPUTS,
    darcy_parameters,
    end_of_clean_flow,
    outputs,
    start_coupled_phase,
    tiled_cloud,
    write_plugging_deck,
)

PARAMETERS = [
    Param("n_fibres", 3, "1", "fibres in the row along the flow", lo=1),
    Param("alpha", 0.2, "1", "fibre solid fraction of the array (sets the spacing)", lo=0.0, hi=0.6, lo_open=True),
    positive("fibre_diameter", 2.0e-5, "m", "fibre diameter d_f"),
    Param("size_ratio", 3.0, "1", "particle diameter over the cell size at the fibre, d_p/d_c "
          "(unless particle_diameter is set)", lo=0.0, lo_open=True),
    Param("particle_diameter", 0.0, "m", "particle diameter d_p; 0: size_ratio x d_c", lo=0.0),
    positive("rho_p", 2500.0, "kg/m^3", "particle density"),
    *particle_physics.parameters(fibre_model="fibre", gravity="0,-9.81,0", particle_diameter=6.0e-6),
    positive("U", 1.0e-3, "m/s", "inlet (superficial) velocity"),
    *FLUID,
    Param("n_particles", 200, "1", "particles in the cloud", lo=1),
    positive("cloud_length", 6.0, "1", "length of the upstream cloud in fibre spacings s"),
    *DEPOSIT,
    Param("resolution", 8, "1", "cells along each quarter of a fibre and radially", lo=4),
    positive("depth_diameters", 6.0, "1", "the slab's depth in particle diameters (periodic in z for the DEM)"),
    Param("depth_cells", 0, "1", "cells across the depth: 0 or 1, a 2D mesh (one empty cell: deposits smeared over "
          "the depth); > 0, a 3D mesh periodic in z (-1: cells as deep as the cells at the fibre)", lo=-1),
    positive("steps_per_radius", 10.0, "1", "fluid samples (coupling intervals) per fibre-radius transit a/U, "
             "at least (particle_cfl may ask for more)"),
    PARTICLE_CFL,
    Param("flow_iterations", 10, "1", "PIMPLE iterations of the flow per coupling interval (the series' lag "
          "behind the deposits at the end, pressure_drop_lag: 1: -14 %, 3: -0.5 %, 10: -7e-6)", lo=1),
    Param("quasi_steady", 0.0, "1", "solve the flow only while it still changes by more than this (relative "
          "pressure drop per interval) or when the deposits or the particles' force on it changed; 0: every "
          "interval", lo=0.0, hi=1.0, hi_open=True),
    positive("max_transits", 4.0, "1", "longest run, in domain transit times at U"),
    Param("frames", 10, "1", "VTK frames (particles and fields) per domain transit time", lo=1),
    Param("seed", 1, "1", "cloud positions", lo=0),
    Param("cloud_tiles", 1, "1", "the cloud as this many clouds stacked along z, tile k that of seed + k in a "
          "slab depth/cloud_tiles deep (n_particles/cloud_tiles each): a deep slab made of shallower runs' "
          "clouds, for comparing depths in pairs", lo=1),
    positive("probe_loading", 20.0, "1", "loading (captured particles per particle diameter of the slab's depth) "
             "at which rise_at_loading_pa is read"),
    Param("outside_particles", 0, "1", "extra particles placed inside the fibres, outside the fluid mesh "
          "(a check: they are removed and counted as removed_outside)", lo=0),
    Param("stop_time", 0.0, "s", "stop the coupled phase after this time, writing its state (0: run to the "
          "end); `--set resume=true` with the same --out continues it", lo=0.0),
    Param("resume", False, "", "continue the coupled run in --out from its last written state"),
    Param("max_steps", 3000, "1", "clean-flow solve: pseudo-time steps at most", lo=1),
    Param("steady_tolerance", 1e-7, "1", "clean-flow solve: steady when dp changes less per step", lo=0.0),
    positive("dt_viscous", 10.0, "1", "clean-flow solve: time step in viscous times s^2/nu"),
    *ACCELERATION,
]

CLEAR_LENGTH = 1.0        # downstream block and the gap before the cloud, in spacings


def derive(v: Mapping[str, Any]) -> dict[str, Any]:
    e = dict(v)
    a = 0.5 * v["fibre_diameter"]
    s = FibreCell(v["alpha"], v["fibre_diameter"], 1, 1, 1.0).side
    d_c = a * 0.5 * math.pi / v["resolution"]                   # arc spacing: the cells at the fibre
    d_p = v["particle_diameter"] or v["size_ratio"] * d_c
    e.update(spacing=s, cell_size_at_fibre=d_c, particle_diameter=d_p, size_ratio=d_p / d_c)
    if 2 * a + 2 * d_p >= s:
        raise UsageError(f"particle_diameter {d_p:g} m: two particles do not pass between fibres {s:g} m apart")
    e["depth"] = max(v["depth_diameters"] * d_p, 0.25 * v["fibre_diameter"])
    e["depth_cells"] = max(1, round(e["depth"] / d_c)) if v["depth_cells"] == -1 else v["depth_cells"]
    e["upstream_length"] = (v["cloud_length"] + CLEAR_LENGTH) * s
    e["domain_length"] = e["upstream_length"] + v["n_fibres"] * s + CLEAR_LENGTH * s
    cloud_volume = v["cloud_length"] * s * s * e["depth"]
    e["cloud_solid_fraction"] = v["n_particles"] * math.pi / 6 * d_p**3 / cloud_volume
    if e["cloud_solid_fraction"] > 0.3:
        raise UsageError(f"n_particles {v['n_particles']}: cloud solid fraction {e['cloud_solid_fraction']:.2f} "
                         "> 0.3 does not fit at random; raise cloud_length")
    e["particle_reynolds_number"] = v["rho_f"] * v["U"] * d_p / v["mu"]
    e["fibre_reynolds_number"] = v["rho_f"] * v["U"] * v["fibre_diameter"] / v["mu"]
    if e["fibre_reynolds_number"] > 0.1:
        raise UsageError(f"U, mu, rho_f: fibre Reynolds number {e['fibre_reynolds_number']:.3g} > 0.1 "
                         "(the Stokes drag of the scene is for creeping flow)")
    particle_physics.check(e, collisions=v["collisions"])
    e["relaxation_time"] = v["rho_p"] * d_p**2 / (18 * v["mu"])
    e["sample_interval"] = a / v["U"] / v["steps_per_radius"]     # the coupling interval at most
    e["transit_time"] = e["domain_length"] / v["U"]
    e["end_time"] = v["max_transits"] * e["transit_time"]
    return e


def mesh(e: Mapping[str, Any]) -> FibreCell:
    return FibreCell(e["alpha"], e["fibre_diameter"], e["resolution"], e["resolution"], depth=e["depth"])


def write_deck(case: Path, e: dict[str, Any]) -> Path:
    s, h, a = e["spacing"], 0.5 * e["spacing"], 0.5 * e["fibre_diameter"]
    x_in = -h - e["upstream_length"]
    walls = case / "fibres.lmp"
    model = particle_physics.fibre_wall_model(e)
    walls.write_text("".join(f"fix fibre{k} all wall/gran {model} primitive type 2 zcylinder {a!r} {k * s!r} 0.0\n"
                             for k in range(e["n_fibres"])))
    atoms = case / "particles.lmp"
    margin = e["particle_diameter"]
    inside_fibres = [((k % e["n_fibres"]) * s, 0.0, 0.5 * e["depth"]) for k in range(e["outside_particles"])]
    e["positions"] = tiled_cloud(e, x_in + margin, -h - CLEAR_LENGTH * s, h, e["cloud_tiles"]) + inside_fibres
    atoms.write_text("".join(f"create_atoms 1 single {x!r} {y!r} {z!r} units box\n" for x, y, z in e["positions"]))
    variables = {"injected": len(e["positions"]), "xlo": x_in, "xhi": x_in + e["domain_length"], "ylo": -h, "yhi": h,
                 "depth": e["depth"], "r_p": 0.5 * e["particle_diameter"], "skin": 0.5 * e["particle_diameter"],
                 "walls": str(walls), "particles": str(atoms)}
    return write_plugging_deck(case, "fibreArray", e, variables)


def execute(e: dict[str, Any], out_dir: PathLike, launch: Launch) -> dict[str, Any]:
    out_dir = Path(out_dir)
    if e["resume"]:
        return resume(e, out_dir, launch)
    cell = mesh(e)
    s = e["spacing"]
    parameters = {**solver_parameters(e, s), **darcy_parameters(e), "U": e["U"], "np": launch.np,
                  "decomposition": (launch.np, 1, 1), "coupling": "none", "deck": '"none"',
                  "demStepsPerFluidStep": 1, "quasiSteady": e["quasi_steady"],
                  **particle_physics.coupling_parameters(e)}
    case = prepare_case("fibreArray", out_dir, parameters)
    (case / "system" / "blockMeshDict").write_text(
        array_block_mesh_dict(cell, e["n_fibres"], e["upstream_length"], CLEAR_LENGTH * s, max(1, e["depth_cells"])))
    run_app(case, "blockMesh")
    run_flow_phase(case, launch)                                           # phase 1: the clean array
    t0 = end_of_clean_flow(case, e)
    deck = write_deck(case, e)
    full = t0 + e["intervals"] * e["coupling_interval"]
    end = min(full, t0 + e["stop_time"]) if e["stop_time"] else full
    start_coupled_phase(case, e, deck, t0, end, coupledStart=t0, coupledEnd=full)
    run_solver(case, launch, log="filtrationFoam.coupled")                 # phase 2: the cloud
    return with_settled_flow(with_loading(outputs(case, e, t0, stopped=end < full), e), case, e, launch)


def resume(e: Mapping[str, Any], out_dir: Path, launch: Launch) -> dict[str, Any]:
    """Continue the coupled phase from the case's last written state (fluid time folder and
    liggghts/<time>.restart): startFrom latestTime, the end time of the uninterrupted run."""
    case = out_dir / "case"
    parameters = case / "parameters"
    if not parameters.exists():
        raise UsageError(f"resume: no case in {out_dir} to continue (run without resume first)")
    t0 = float(read_parameters(case)["coupledStart"])
    latest = latest_time(case)
    if float(latest) <= t0 or not (case / "liggghts" / f"{latest}.restart").exists():
        raise UsageError(f"resume: {case} has no written coupled state (liggghts/{latest}.restart)")
    set_parameters(case, {"endTime": float(read_parameters(case)["coupledEnd"])})
    run_solver(case, launch, log=f"filtrationFoam.coupled.{latest}")
    return with_settled_flow(with_loading(outputs(case, e, t0, stopped=False), e), case, e, launch)


# the loading L = N d_p / depth (captured particles per particle diameter of depth) makes slabs of
# any depth, 2D (smeared) or 3D, comparable at the same cloud concentration
LOADING_OUTPUTS = [
    number("final_loading", "1", "captured particles per particle diameter of the slab's depth at the end"),
    number("rise_at_loading_pa", "Pa", "pressure-drop rise over the clean array when the loading first reaches "
           "probe_loading (linear between the pressure-drop series' points); null where the run ends below it",
           "the loading reached probe_loading"),
]


def with_loading(out: dict[str, Any], e: Mapping[str, Any]) -> dict[str, Any]:
    """The loading outputs from the captured and pressure-drop series (the captured count taken
    linearly between the DEM series' times)."""
    per_depth = e["particle_diameter"] / e["depth"]
    t_c = [r[0] for r in out["captured_series"]]
    n_c = [r[1] for r in out["captured_series"]]
    t_dp = [t for t, _ in out["pressure_drop_series"]]
    loading = list(np.interp(t_dp, t_c, n_c) * per_depth) if t_c else [0.0] * len(t_dp)
    rise = [p - out["clean_pressure_drop_pa"] for _, p in out["pressure_drop_series"]]
    return {**out, "final_loading": out["captured"] * per_depth,
            "rise_at_loading_pa": first_crossing(loading, rise, e["probe_loading"])}


def first_crossing(x: list[float], y: list[float], level: float) -> float | None:
    """y where x first reaches level, linear between the points; None where it never does."""
    for k, xk in enumerate(x):
        if xk >= level:
            if k == 0 or xk == x[k - 1]:
                return y[k]
            return y[k - 1] + (y[k] - y[k - 1]) * (level - x[k - 1]) / (xk - x[k - 1])
    return None


FINISHED = "the coupled phase ran to its end (not stopped at stop_time)"
# what with_settled_flow adds
SETTLED_OUTPUTS = [
    number("settled_pressure_drop_pa", "Pa", "steady pressure drop with the end's deposits frozen (phase 3)",
           FINISHED),
    number("pressure_drop_lag", "1", "(pressure_drop_pa - settled_pressure_drop_pa) / settled_pressure_drop_pa: "
           "the coupled series' lag behind the deposits at the end", FINISHED),
]


def with_settled_flow(out: dict[str, Any], case: Path, e: Mapping[str, Any], launch: Launch) -> dict[str, Any]:
    """Phase 3 of a finished run: the deposits of the end frozen, the flow solved to steady. Each
    coupling interval iterates the flow only `flow_iterations` times, so the coupled series lags
    behind the deposits; pressure_drop_lag is that lag at the end, the series' own error there."""
    if out["stopped"]:
        return out
    t = float(latest_time(case))
    dt = solver_parameters(e, e["spacing"])["deltaT"]
    set_parameters(case, {"coupling": "none", "startFrom": "latestTime", "deltaT": dt,
                          "endTime": t + dt * e["max_steps"], "steadyTolerance": e["steady_tolerance"],
                          "writeInterval": e["max_steps"]})
    run_flow_phase(case, launch, log="filtrationFoam.settled")
    settled = read_pressure_drop(case)[-1][1]
    return {**out, "settled_pressure_drop_pa": settled,
            "pressure_drop_lag": (out["pressure_drop_pa"] - settled) / settled}


CASE = Case("fibreArray", "a particle cloud plugging a row of fibres at a fixed flow rate (coupled, depot feedback)",
            PARAMETERS, derive, execute, outputs=[*PLUGGING_OUTPUTS, *LOADING_OUTPUTS, *SETTLED_OUTPUTS])
