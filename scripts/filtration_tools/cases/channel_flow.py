"""The channel flow phase: plane Poiseuille flow, periodic along x, driven at a fixed flow rate;
the scene `channel` and the clean phase of `channelParticles`.

References: dp = 12 mu U L / H^2 and centreline velocity 1.5 U (references.poiseuille_slot).
"""
from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from .. import references
from ..foam import (
    prepare_case,
    read_internal_field,
    read_pressure_drop,
    run_app,
    run_flow_phase,
    run_solver,
    write_internal_field,
)
from ..outputs import number
from ..params import Param, UsageError, positive
from ..paths import PathLike
from .base import Launch
from .flow_common import FLOW_OUTPUTS, FLUID, SOLVER, flow_outputs, solver_parameters

PARAMETERS = [
    positive("height", 1.0e-3, "m", "channel height H (wall distance)"),
    positive("length", 1.0e-3, "m", "periodic length L"),
    positive("U", 0.01, "m/s", "mean velocity (fixed flow rate)"),
    *FLUID,
    Param("cells", 40, "1", "cells across the height (even)", lo=4),
    Param("cells_along", 4, "1", "cells along the periodic length (the flow is uniform along it: more only "
          "to make a large case, e.g. for the MPI benchmark)", lo=1),
    Param("wall_grading", 4.0, "1", "centre-to-wall cell size ratio", lo=1.0),
    Param("initial_flow", "poiseuille", "", "start of the steady solve: the analytic profile (a warm start: "
          "the solve then only corrects the discretisation error) or rest", choices=("poiseuille", "rest")),
    *SOLVER,
]

OUTPUTS = [
    *FLOW_OUTPUTS,
    number("centreline_velocity", "m/s", "solved u_x at y = H/2: the parabola through the three nearest cell "
           "centres of the first column"),
    number("reference_centreline_velocity", "m/s", "plane Poiseuille centreline velocity 1.5 U"),
    number("centreline_velocity_error", "1", "(centreline_velocity - reference_centreline_velocity) / "
           "reference_centreline_velocity"),
]


def derive(v: Mapping[str, Any]) -> dict[str, Any]:
    if v["cells"] % 2:
        raise UsageError("cells must be even (two graded halves)")
    e = dict(v)
    e.update(solver_parameters(v, v["height"]))
    return e


def solved_profile(case: PathLike, height: float, y: float, time: str | None = None) -> tuple[float, float]:
    """u_x and d2u_x/dy2 of the solved flow at height y: the parabola through the three cell
    centres nearest to y in the first column of cells (exact for the parabolic profile)."""
    centres = read_internal_field(case, "C", time)
    u = read_internal_field(case, "U", time)
    x0 = min(c[0] for c in centres)
    column = sorted((c[1], v[0]) for c, v in zip(centres, u) if abs(c[0] - x0) < 1e-12 * max(height, 1))
    return references.quadratic_through(sorted(column, key=lambda p: abs(p[0] - y))[:3], y)


def centreline_velocity(case: PathLike, height: float) -> float:
    return solved_profile(case, height, 0.5 * height)[0]


def execute(e: Mapping[str, Any], out_dir: PathLike, launch: Launch, before_coupling: bool = False) -> dict[str, Any]:
    """The steady channel; before_coupling: the clean phase of channelParticles (run_flow_phase)."""
    case = prepare_case("channel", out_dir, {
        **solver_parameters(e, e["height"]), "L": e["length"], "H": e["height"],
        "depth": e["length"] / 4, "nx": e["cells_along"], "ny": e["cells"], "wallGrading": e["wall_grading"],
        "wallGradingInv": 1.0 / e["wall_grading"], "U": e["U"], "np": launch.np,
        "decomposition": (1, launch.np, 1)})
    run_app(case, "blockMesh")
    if e["initial_flow"] == "poiseuille":
        # u(y) = 6 U y (H - y)/H^2 at the cell centres (the solver's fixed flow rate keeps U)
        run_app(case, "postProcess", args=["-func", "writeCellCentres", "-time", "0"], log="writeCellCentres.0")
        H = e["height"]
        write_internal_field(case, "U", [(6 * e["U"] * c[1] * (H - c[1]) / H**2, 0.0, 0.0)
                                         for c in read_internal_field(case, "C", "0")])
    (run_flow_phase if before_coupling else run_solver)(case, launch)
    run_app(case, "postProcess", args=["-func", "writeCellCentres", "-latestTime"], log="writeCellCentres")
    dp_ref, uc_ref = references.poiseuille_slot(e["mu"], e["U"], e["length"], e["height"])
    out = flow_outputs(read_pressure_drop(case), dp_ref)
    uc = centreline_velocity(case, e["height"])
    out.update(centreline_velocity=uc, reference_centreline_velocity=uc_ref,
               centreline_velocity_error=(uc - uc_ref) / uc_ref)
    return out
