"""darcyBlock: plug flow through a porous block of known permeability: dp = mu U L / k exactly.

Modes: `depot` (paper: mu/k = C depot, depot = 1 in the block) and `kozenyCarman` (k from the
block's solid fraction and a particle diameter).
"""
from .. import references
from ..params import Param, UsageError, fraction, positive
from .base import Case
from .flow_common import FLUID, SOLVER, flow_outputs, solver_parameters
from .foam import prepare_case, read_pressure_drop, run_app, run_solver

PARAMETERS = [
    Param("mode", "depot", "-", "Darcy model: depot (paper) or kozenyCarman", choices=("depot", "kozenyCarman")),
    positive("block_length", 1.0e-3, "m", "porous block length L (between two clear blocks as long)"),
    positive("U", 1.0e-3, "m/s", "inlet velocity"),
    positive("C", 1.0e6, "kg/(m^3 s)", "depot mode: grad(p) = C depot u"),
    fraction("solid_fraction", 0.3, "kozenyCarman mode: solid fraction phi of the block"),
    positive("particle_diameter", 5.0e-6, "m", "kozenyCarman mode: particle diameter"),
    *FLUID,
    Param("cells", 1200, "1", "cells along the domain (multiple of 3)", lo=3),
    *SOLVER,
]



def derive(v):
    if v["cells"] % 3:
        raise UsageError("cells must be a multiple of 3 (block faces on cell faces)")
    if v["mode"] == "kozenyCarman" and not 0.0 < v["solid_fraction"] < 0.95:
        raise UsageError("solid_fraction must lie in (0, 0.95) for kozenyCarman")
    e = dict(v, darcy_model=v["mode"])
    e.update(solver_parameters(v, 3 * v["block_length"]))
    return e


def permeability(e):
    if e["darcy_model"] == "depot":
        return e["mu"] / e["C"]
    return references.kozeny_carman_permeability(e["particle_diameter"], e["solid_fraction"])


def execute(e, out_dir, launch):
    L = e["block_length"]
    depot = e["darcy_model"] == "depot"
    case = prepare_case("darcyBlock", out_dir, {
        **solver_parameters(e, 3 * L), "L": 3 * L, "H": L / 10, "nx": e["cells"], "x1": L, "x2": 2 * L,
        "U": e["U"], "darcyModel": e["darcy_model"], "C": e["C"], "particleDiameter": e["particle_diameter"],
        "darcyField": "depot" if depot else "solidFraction",
        "blockValue": 1.0 if depot else e["solid_fraction"], "np": launch.np,
        "decomposition": (launch.np, 1, 1)})
    run_app(case, "blockMesh")
    run_app(case, "setFields")
    run_solver(case, launch)
    k = permeability(e)
    out = flow_outputs(read_pressure_drop(case), references.darcy_pressure_drop(e["mu"], e["U"], L, k))
    out["permeability"] = k
    return out


CASE = Case("darcyBlock", "plug flow through a porous block: Darcy pressure drop (porous solver)",
            PARAMETERS, derive, execute)
