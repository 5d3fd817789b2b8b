"""blowOff: deposits on a fibre under a flow raised step by step.

Particles immobilised on the upstream side of a fibre at angles phi from the stagnation line
feel the steady drag of the flow at their centre, held at rest; its part along the fibre surface
is what the sticking barrier F_stick holds (fix filtration/state, docs/contact_model.md):
  flow=uniform (DEM only): F = 3 pi mu d U, tangential F sin(phi), blown off at
      U_off(phi) = F_stick / (3 pi mu d sin(phi))                 (references.blow_off_velocity)
  flow=kuwabara: the Kuwabara cell flow at solid fraction `alpha` (filtration-dem -fluid kuwabara),
      u_theta = U sin(phi) f'(1 + R) at the deposit: U_off = F_stick / (3 pi mu d sin(phi) f'(1 + R))
      (references.kuwabara_blow_off_velocity); the creeping flow is raised by scaling (linear in U);
  flow=solved: the square cell of fibreCell solved by filtrationFoam, the deposits coupled to the
      frozen flow (streamFunction interpolation, at rest: sampled at their centres), raised by the
      same scaling (couplingProperties rampGrowth); the reference is the force balance with the
      tangential velocity the coupling sampled for each deposit at U0 (sample.*.dump).
The flow grows by `growth` per stage of `stage_steps` steps; the measured U_off of a particle
is the first stage's U after which fewer deposits are left (exact to the growth factor).
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from .. import references
from ..outputs import listing, number
from ..params import Param, UsageError, positive
from ..paths import PathLike
from . import particle_physics
from .base import Case, Launch, RunFailed, deck_copy, run_dem
from .flow_common import FLUID, SOLVER

PARAMETERS = [
    positive("fibre_diameter", 2.0e-5, "m", "fibre diameter d_f"),
    positive("particle_diameter", 2.0e-6, "m", "deposit particle diameter d_p"),
    positive("rho_p", 2500.0, "kg/m^3", "particle density"),
    *FLUID,
    *particle_physics.parameters(fibre_model="fibre", fibre_friction=0.1, sticking_force=1.0e-9,
                                 particle_diameter=2.0e-6, models=("fibre",)),
    Param("flow", "uniform", "", "uniform (DEM only), kuwabara (the analytic Kuwabara cell) or solved (the square "
          "cell of fibreCell), coupled", choices=("uniform", "kuwabara", "solved")),
    Param("alpha", 0.1, "1", "flow=kuwabara: fibre solid fraction of the cell", lo=0.0, hi=0.6, lo_open=True),
    Param("angles", "20,40,60,80", "deg", "deposit angles from the upstream stagnation line, in (0, 90)"),
    positive("growth", 1.02, "1", "flow growth per stage (> 1)"),
    Param("stage_steps", 20, "1", "DEM steps per stage", lo=1),
    positive("dt", 1.0e-6, "s", "DEM time step"),
    Param("resolution", 16, "1", "flow=solved: cells along each quarter of the fibre and radially", lo=4),
    *SOLVER,
]


def angles(v: Mapping[str, Any]) -> list[float]:
    try:
        phis = sorted(float(a) for a in v["angles"].split(","))
    except ValueError:
        raise UsageError(f"parameter 'angles': cannot read '{v['angles']}' as comma-separated degrees") from None
    if not phis or any(not 0 < p < 90 for p in phis):
        raise UsageError("parameter 'angles': each must lie in (0, 90) degrees")
    return phis


def derive(v: Mapping[str, Any]) -> dict[str, Any]:
    if v["growth"] <= 1.0:
        raise UsageError(f"parameter 'growth' = {v['growth']:g} must exceed 1")
    e = dict(v)
    particle_physics.check(e, collisions=False)
    phis = angles(v)
    if v["flow"] in ("kuwabara", "solved"):
        e["blow_off_velocities"] = [references.kuwabara_blow_off_velocity(
            v["sticking_force"], v["mu"], v["particle_diameter"], v["fibre_diameter"], v["alpha"], math.radians(p),
            v["fibre_friction"]) for p in phis]
        if None in e["blow_off_velocities"]:
            raise UsageError("parameter 'angles': friction holds a deposit at "
                             f"{phis[e['blow_off_velocities'].index(None)]:g} deg whatever the flow; "
                             "choose larger angles")
        e["kuwabara_radius"] = 0.5 * v["fibre_diameter"] / math.sqrt(v["alpha"])
    else:
        e["blow_off_velocities"] = [references.blow_off_velocity(v["sticking_force"], v["mu"], v["particle_diameter"],
                                                                 math.radians(p)) for p in phis]
    e["relaxation_time"] = v["rho_p"] * v["particle_diameter"] ** 2 / (18 * v["mu"])
    e["dt_over_relaxation_time"] = v["dt"] / e["relaxation_time"]
    e.setdefault("U0", 0.5 * min(e["blow_off_velocities"]))
    # the solved square cell's balance is measured from its sampled flow: the ramp spans the Kuwabara
    # cell's with room to spare
    top = (3.0 if v["flow"] == "solved" else 2.0) * max(e["blow_off_velocities"])
    e["stages"] = math.ceil(math.log(top / e["U0"]) / math.log(v["growth"]))
    return e


def execute(e: Mapping[str, Any], out_dir: PathLike, launch: Launch) -> dict[str, Any]:
    out = Path(out_dir)
    a, r_p = 0.5 * e["fibre_diameter"], 0.5 * e["particle_diameter"]
    phis = angles(e)
    d = (a + r_p) * (1 - 1e-9)                   # touching, overlap 1e-9 of the distance
    depth = 8 * r_p
    lines = [f"create_atoms 1 single {-d * math.cos(math.radians(p))!r} {d * math.sin(math.radians(p))!r} "
             f"{0.5 * depth!r} units box\n" for p in phis]
    (out / "particles.lmp").write_text("".join(lines))
    record = out / "deposits.dat"
    record.unlink(missing_ok=True)
    coupled = e["flow"] != "uniform"
    variables = {"a": a, "r_p": r_p, "rho_p": e["rho_p"], "dt": e["dt"],
                 "physics": particle_physics.write_fragment(
                     out / "physics.lmp", e, "coupled" if coupled else f"uniform {e['U0']!r} 0.0 0.0", False),
                 "box": 1.05 * e["kuwabara_radius"] if coupled else 4 * (a + 2 * r_p), "depth": depth,
                 "particles": str(out / "particles.lmp"),
                 "U0": e["U0"], "growth": e["growth"], "stages": e["stages"], "steps": e["stage_steps"],
                 "record": str(record), "coupled": int(coupled)}
    extra = []
    sample = out / "sample.*.dump"
    for old in out.glob("sample.*.dump"):
        old.unlink()
    if e["flow"] == "solved":
        return finish(e, record, run_solved(e, out, launch, variables, sample))
    if coupled:
        # the coupling layer samples the Kuwabara cell at U0 every step and scales the frozen flow
        # by growth per stage
        variables.update(mu=e["mu"], rho_f=e["rho_f"], kuwabara_alpha=e["alpha"], kuwabara_radius=a,
                         kuwabara_U=e["U0"], kuwabara_xc=0.0, kuwabara_yc=0.0, coupling_steps=1,
                         coupling_intervals=e["stages"] * e["stage_steps"], ramp_every=e["stage_steps"],
                         ramp_growth=e["growth"],
                         record_every=e["stage_steps"])
        variables["sample_dump"] = str(sample)
        extra = ["-fluid", "kuwabara"]
    run_dem("blowOff", variables, ["left"], out_dir, launch, extra=extra)
    return finish(e, record, e["blow_off_velocities"])


def run_solved(e: Mapping[str, Any], out: Path, launch: Launch, variables: dict[str, object],
               sample: Path) -> list[float]:
    """Phase 1: the clean square cell (fibreCell's mesh and solver at U0); phase 2: the deposits
    coupled to the frozen flow, raised per stage. Returns the force-balance references from the
    fluid velocity sampled at each deposit (the drag at rest, tangential to the fibre)."""
    from ..foam import latest_time, prepare_case, run_app, run_flow_phase, run_solver, set_parameters
    from ..meshing.fibre_cell import NON_ORTHOGONAL_CORRECTORS, FibreCell, block_mesh_dict
    from .flow_common import solver_parameters
    a, r_p = 0.5 * e["fibre_diameter"], 0.5 * e["particle_diameter"]
    arc = a * 0.5 * math.pi / e["resolution"]
    cell = FibreCell(e["alpha"], e["fibre_diameter"], e["resolution"], e["resolution"],
                     depth=e["fibre_diameter"] / 4, wall_cell=min(arc, 0.5 * r_p))
    interval = e["dt"]                      # one DEM step per fluid step: the coupling's particle CFL
    parameters = {**solver_parameters(e, cell.side, NON_ORTHOGONAL_CORRECTORS), "U": e["U0"],
                  "np": launch.np, "decomposition": (launch.np, 1, 1), "coupling": "none", "deck": '"none"',
                  "demStepsPerFluidStep": 1, **particle_physics.coupling_parameters(e), "rampGrowth": e["growth"],
                  "rampEvery": e["stage_steps"]}
    case = prepare_case(["fibreCell", "blowOff"], out, parameters)
    (case / "system" / "blockMeshDict").write_text(block_mesh_dict(cell))
    run_app(case, "blockMesh")
    run_flow_phase(case, launch)
    variables.update(box=0.5 * cell.side, by="p", depth=e["fibre_diameter"] / 4, record_every=e["stage_steps"],
                     sample_dump=str(sample), mu=e["mu"], rho_f=e["rho_f"])
    deck = deck_copy(case, "blowOff", variables)
    t0 = float(latest_time(case))
    set_parameters(case, {"coupling": "liggghts", "deck": f'"{deck}"', "startFrom": "latestTime",
                          "deltaT": interval, "endTime": t0 + (e["stages"] * e["stage_steps"] + 0.5) * interval,
                          "steadyTolerance": 0, "writeInterval": 10**9})
    run_solver(case, launch, log="filtrationFoam.coupled")
    first = min(out.glob("sample.*.dump"), key=lambda p: int(p.name.split(".")[1]))
    lines = first.read_text().splitlines()
    head_at = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    beta = 3 * math.pi * e["mu"] * e["particle_diameter"]
    refs = []
    for row in lines[head_at + 1:]:
        _, x, y, ux, uy = map(float, row.split())
        r = math.hypot(x, y)
        un = -(ux * x + uy * y) / r                  # towards the fibre: pressing
        ut = abs(ux * y - uy * x) / r
        if e["fibre_friction"] * max(un, 0.0) >= ut:
            raise RunFailed(f"a deposit at ({x:.3g}, {y:.3g}) is held by friction whatever the flow")
        refs.append(e["sticking_force"] * e["U0"] / (beta * ut))
    return refs


def finish(e: Mapping[str, Any], record: Path, references_: Sequence[float]) -> dict[str, Any]:
    phis = angles(e)
    rows = [tuple(float(x) for x in l.split()) for l in record.read_text().splitlines()
            if l.strip() and not l.startswith("#")]
    # deposits leave from the largest angle (smallest U_off) on
    left_before, measured = len(phis), []
    for U, left in rows:
        while left < left_before:
            measured.append(U)
            left_before -= 1
    if len(measured) != len(phis):
        raise RunFailed(f"{len(phis) - len(measured)} deposits never blew off up to U = {rows[-1][0]:.4g} m/s")
    predicted = sorted(references_)
    errors = [m / p - 1 for m, p in zip(measured, predicted)]
    return {"angles_deg": sorted(phis, reverse=True), "blow_off_velocity": measured,
            "reference_blow_off_velocity": predicted, "blow_off_errors": errors,
            "max_blow_off_error": max(abs(x) for x in errors)}


CASE = Case("blowOff", "deposits on a fibre blown off by a flow raised step by step (DEM, force balance)",
            PARAMETERS, derive, execute, outputs=[
                listing("angles_deg", "deg", "deposit angles from the upstream stagnation line, largest first (the "
                        "order they blow off)"),
                listing("blow_off_velocity", "m/s", "measured U_off per deposit, ascending (blow-off order, paired "
                        "with angles_deg): the flow U of the first stage after which fewer deposits are left "
                        "(kuwabara, solved: the cell's face velocity)"),
                listing("reference_blow_off_velocity", "m/s", "force-balance U_off per deposit, ascending: "
                        "flow=uniform F_stick/(3 pi mu d_p sin(phi)) (references.blow_off_velocity); flow=kuwabara "
                        "with the Kuwabara cell's tangential velocity (references.kuwabara_blow_off_velocity); "
                        "flow=solved F_stick U0/(3 pi mu d_p u_t), u_t the tangential velocity the coupling "
                        "sampled at the deposit at U0"),
                listing("blow_off_errors", "1", "(blow_off_velocity - reference_blow_off_velocity)/"
                        "reference_blow_off_velocity, per deposit"),
                number("max_blow_off_error", "1", "largest |blow_off_errors|"),
            ])
