"""filterMedium: clean flow through a fibre medium between clear inlet and outlet regions, periodic
across the flow, at a fixed face velocity U (docs/filter_medium.md).

arrangement `square` (the validation medium, meshing/medium.py square_array_medium): n_layers
layers of the square array at solid fraction alpha, n_across fibres across y, meshed as O-grid
fibre cells (meshing/fibre_cell.py), one cell deep (2D: the fibres are endless along z).
Reference: the exact creeping flow through the square array (references.SquareArrayFlow), whose
pressure drop per layer is F/s with F = 4 pi mu U C_1; the entrance and exit disturbances decay
within a fraction of a cell, so n layers carry n times one cell's drop. Davies' correlation over
the same thickness is reported beside it.

Random media (FibreMedium) are generated and checked (tests/test_medium.py) but not meshed yet:
their 3D mesh is the next step of this scene (docs/filter_medium.md).
"""
from .. import references
from ..meshing.fibre_cell import NON_ORTHOGONAL_CORRECTORS, array_block_mesh_dict, flow_cell
from ..meshing.medium import square_array_medium
from ..params import Param, positive
from .base import Case
from .flow_common import FLUID, SOLVER, solver_parameters
from .foam import prepare_case, read_pressure_drop, run_app, run_solver

PARAMETERS = [
    Param("arrangement", "square", "", "fibre arrangement (square: layers of the square array; random media "
          "are not meshed yet)", choices=("square",)),
    Param("n_layers", 4, "1", "fibre layers along the flow", lo=1),
    Param("n_across", 1, "1", "fibres across the periodic width (y)", lo=1),
    Param("alpha", 0.05, "1", "fibre solid fraction", lo=0.0, hi=0.6, lo_open=True),
    positive("fibre_diameter", 2.0e-5, "m", "fibre diameter d_f"),
    positive("U", 1.0e-3, "m/s", "face (superficial) velocity"),
    *FLUID,
    Param("resolution", 16, "1", "cells along each quarter of a fibre, and radially at least (more where their "
          "growth would exceed 1.1 per cell), as in fibreCell", lo=4),
    positive("clear_length", 1.0, "1", "clear inlet and outlet regions, each, in fibre spacings s"),
    *SOLVER,
]


def cell(e):
    return flow_cell(e["alpha"], e["fibre_diameter"], e["resolution"])


def derive(v):
    e = dict(v)
    c = cell(v)
    clear_cells = 2 * round(v["clear_length"] * v["resolution"])
    e.update(spacing=c.side, thickness=v["n_layers"] * c.side, width=v["n_across"] * c.side,
             cells=v["n_across"] * (4 * v["resolution"] * c.cells_radial * v["n_layers"] + clear_cells * v["resolution"]),
             **solver_parameters(v, c.side, NON_ORTHOGONAL_CORRECTORS))
    return e


def execute(e, out_dir, launch):
    c = cell(e)
    s, h = c.side, 0.5 * c.side
    # the medium in the mesh's frame: layers from x = -s/2, the periodic width y in [0, W)
    medium = square_array_medium(e["alpha"], e["fibre_diameter"], e["n_layers"], e["n_across"], x0=-h)
    case = prepare_case("filterMedium", out_dir, {**solver_parameters(e, s, NON_ORTHOGONAL_CORRECTORS), "U": e["U"],
                                                  "np": launch.np, "decomposition": (launch.np, 1, 1)})
    medium.write_vtk(case / "fibres.vtk")
    clear = e["clear_length"] * s
    (case / "system" / "blockMeshDict").write_text(
        array_block_mesh_dict(c, e["n_layers"], clear, clear, n_rows=e["n_across"], y0=h))
    run_app(case, "blockMesh")
    run_solver(case, launch)
    rows = read_pressure_drop(case)
    _, dp, us = rows[-1]
    args = (e["alpha"], e["mu"], e["U"])
    exact = references.square_array_exact_pressure_drop(*args, e["fibre_diameter"], e["n_layers"])
    return {
        "clean_pressure_drop_pa": dp,
        "reference_pressure_drop_pa": exact,            # exact square array, n layers
        "pressure_drop_error": dp / exact - 1.0,
        "davies_pressure_drop_pa": references.davies_pressure_drop(*args, e["thickness"], e["fibre_diameter"]),
        "superficial_velocity": us,
        "pressure_drop_series": [[r[0], r[1]] for r in rows],
        "steps": len(rows),
        "medium": medium.summary(),
    }


CASE = Case("filterMedium", "clean flow through a fibre medium (square: layers of the square array vs exact)",
            PARAMETERS, derive, execute)
