"""filterMedium: clean flow through a fibre medium between clear inlet and outlet regions, periodic
across the flow, at a fixed face velocity U (docs/filter_medium.md).

arrangement `square` (the validation medium, meshing/medium.py square_array_medium): n_layers
layers of the square array at solid fraction alpha, n_across fibres across y, endless along z.
Reference: the exact creeping flow through the square array (references.SquareArrayFlow), whose
pressure drop per layer is F/s with F = 4 pi mu U C_1; the entrance and exit disturbances decay
within a fraction of a cell, so n layers carry n times one cell's drop. For every medium Davies'
correlation and the exact square array at each layer's solid fraction, over its thickness, are
reported beside the result (layered_references).

arrangement `random` (meshing/medium.py FibreMedium): fibres by random sequential addition at
solid fraction alpha (optionally a gradient over gradient_layers layers) with the given diameter
distribution and orientation, reproducible by mat_seed. Davies' correlation over the same
thickness is reported beside every result.

mesh `fitted` (square only): each fibre meshed as the O-grid cell of fibreCell
(meshing/fibre_cell.py), one cell deep. mesh `voxel` (any medium): a block of cubes of side
d_f / cells_per_diameter with the fibres immersed (meshing/voxel_medium.py, filtrationFoam's
immersedSolid); a medium that does not vary along z (square) is one cube deep. `auto`: fitted for
square, voxel for random.
"""
from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .. import references
from ..foam import prepare_case, read_pressure_drop, run_app, run_flow_phase, run_solver, write_internal_field
from ..meshing.fibre_cell import NON_ORTHOGONAL_CORRECTORS, FibreCell, array_block_mesh_dict, flow_cell
from ..meshing.fibre_distributions import DIAMETER_KINDS, ORIENTATION_KINDS, DiameterDistribution, Orientation
from ..meshing.medium import FibreMedium, Medium, square_array_medium
from ..meshing.voxel_medium import VoxelGrid, immersed_fields
from ..outputs import Output, integer, listing, number
from ..params import Param, UsageError, positive
from ..paths import PathLike
from . import filter_medium_particles as particles
from .base import Case, Launch
from .flow_common import FLUID, SOLVER, solver_parameters

PARAMETERS = [
    Param("arrangement", "square", "", "fibre arrangement: square (layers of the square array, against the exact "
          "reference) or random (random sequential addition, against Davies)", choices=("square", "random")),
    Param("mesh", "auto", "", "fitted (O-grid cells around each fibre; square only), voxel (cubes with the "
          "fibres immersed) or auto (fitted for square, voxel for random)", choices=("auto", "fitted", "voxel")),
    Param("alpha", 0.05, "1", "fibre solid fraction (random: the mean over the layers)", lo=0.0, hi=0.6,
          lo_open=True),
    positive("fibre_diameter", 2.0e-5, "m", "fibre diameter d_f (random: the mean)"),
    positive("U", 1.0e-3, "m/s", "face (superficial) velocity"),
    *FLUID,
    positive("clear_length", 1.0, "1", "clear inlet and outlet regions, each, in square-array spacings "
             "s = d_f sqrt(pi / (4 alpha))"),
    # square
    Param("n_layers", 4, "1", "square: fibre layers along the flow", lo=1),
    Param("n_across", 1, "1", "square: fibres across the periodic width (y)", lo=1),
    Param("fibre_axis", "z", "", "square, mesh voxel: the fibres' direction (z: the mesh is one cube deep; y: the "
          "same array turned about the flow axis, meshed in 3D)", choices=("z", "y")),
    Param("resolution", 16, "1", "mesh fitted: cells along each quarter of a fibre, and radially at least "
          "(more where their growth would exceed 1.1 per cell), as in fibreCell", lo=4),
    # random
    positive("thickness", 1.0e-4, "m", "random: medium thickness along the flow"),
    positive("width", 1.0e-4, "m", "random: periodic width W across the flow (y and z), at least 4 d_f"),
    Param("fibre_diameter_distribution", "constant", "", "random: fibre diameters by number",
          choices=DIAMETER_KINDS),
    Param("fibre_diameter_std", 0.0, "m", "random: standard deviation of the fibre diameter", lo=0.0),
    Param("orientation", "inPlane", "", "random: fibre directions (inPlane: all across the flow; anisotropic: "
          "Schladitz et al. 2006 with anisotropy_beta)", choices=ORIENTATION_KINDS),
    positive("anisotropy_beta", 1.0, "1", "random, orientation anisotropic: beta (1 isotropic, large: in-plane)"),
    Param("fibre_length", 0.0, "m", "random: fibre axis length before the cut to its layer (0: twice the width)",
          lo=0.0),
    Param("gradient_layers", 1, "1", "random: layers of the solid-fraction gradient along the flow", lo=1),
    Param("alpha_gradient", 0.0, "1", "random: solid fraction of layer i is alpha (1 + g (i/(n-1) - 1/2)), "
          "front to back", lo=-1.9, hi=1.9),
    Param("mat_seed", 1, "1", "random: seed of the medium (the same seed gives the same medium)", lo=0),
    # voxel
    Param("cells_per_diameter", 8.0, "1", "mesh voxel: cubes across a (mean) fibre diameter", lo=2.0),
    *SOLVER,
    *particles.PARAMETERS,
]


def mesh_kind(v: Mapping[str, Any]) -> str:
    kind = v["mesh"] if v["mesh"] != "auto" else ("fitted" if v["arrangement"] == "square" else "voxel")
    if kind == "fitted" and v["arrangement"] != "square":
        raise UsageError("parameter 'mesh' = fitted: only arrangement square has a fitted mesh (use voxel)")
    if kind == "fitted" and v["fibre_axis"] != "z":
        raise UsageError("parameter 'fibre_axis' = y needs mesh voxel (the fitted mesh is one cell deep along z)")
    return kind


def cell(e: Mapping[str, Any]) -> FibreCell:
    return flow_cell(e["alpha"], e["fibre_diameter"], e["resolution"])


def layer_alphas(v: Mapping[str, Any]) -> tuple[float, ...]:
    n, g = v["gradient_layers"], v["alpha_gradient"]
    return tuple(v["alpha"] * (1.0 + g * (i / (n - 1) - 0.5)) if n > 1 else v["alpha"] for i in range(n))


def random_medium(v: Mapping[str, Any]) -> FibreMedium:
    try:
        return FibreMedium(v["width"], v["thickness"], layer_alphas(v),
                           DiameterDistribution(v["fibre_diameter_distribution"], v["fibre_diameter"],
                                                v["fibre_diameter_std"]),
                           Orientation(v["orientation"], v["anisotropy_beta"]), v["fibre_length"],
                           seed=v["mat_seed"])
    except ValueError as err:
        raise UsageError(str(err)) from None


def derive(v: Mapping[str, Any]) -> dict[str, Any]:
    e = dict(v)
    mesh = mesh_kind(v)
    s = references.square_array_cell_side(v["alpha"], v["fibre_diameter"])
    if v["arrangement"] == "square":
        thickness, width = v["n_layers"] * s, v["n_across"] * s
    else:
        random_medium(v)                   # bad medium input: UsageError now
        thickness, width = v["thickness"], v["width"]
        if width < 4.0 * v["fibre_diameter"]:
            raise UsageError(f"parameter 'width' = {width:g} m is less than 4 fibre diameters "
                             f"({4 * v['fibre_diameter']:g} m): periodic images would touch")
    e.update(mesh=mesh, spacing=s, thickness=thickness, width=width)
    clear = v["clear_length"] * s
    if mesh == "fitted":
        c = cell(v)
        clear_cells = 2 * round(v["clear_length"] * v["resolution"])
        e.update(cells=v["n_across"] * (4 * v["resolution"] * c.cells_radial * v["n_layers"]
                                        + clear_cells * v["resolution"]),
                 **solver_parameters(v, s, NON_ORTHOGONAL_CORRECTORS))
    else:
        ny = max(1, round(width * v["cells_per_diameter"] / v["fibre_diameter"]))
        h = width / ny
        nx = max(1, round((thickness + 2 * clear) / h))
        nz = 1 if v["arrangement"] == "square" and v["fibre_axis"] == "z" else ny
        e.update(voxel_size=h, voxel_cells=[nx, ny, nz], cells=nx * ny * nz, **solver_parameters(v, s))
    particles.derive(e, clear)
    return e


def execute(e: dict[str, Any], out_dir: PathLike, launch: Launch) -> dict[str, Any]:
    s = e["spacing"]
    base = {**solver_parameters(e, s, NON_ORTHOGONAL_CORRECTORS if e["mesh"] == "fitted" else 0), "U": e["U"],
            "np": launch.np, "decomposition": (launch.np, 1, 1), "width": e["width"],
            **particles.case_parameters(e)}
    extra: dict[str, float]
    if e["mesh"] == "fitted":
        medium, case = fitted_case(e, out_dir, base)
        grid, extra = None, {}
    else:
        medium, grid, case, extra = voxel_case(e, out_dir, base)
    medium.write_vtk(case / "fibres.vtk")
    # the clean flow: the scene itself without particles, the start of the coupled phase with them
    (run_flow_phase if e["n_particles"] else run_solver)(case, launch)
    rows = read_pressure_drop(case)
    _, dp, us = rows[-1]
    davies, square = layered_references(medium, e)
    exact = (references.square_array_exact_pressure_drop(e["alpha"], e["mu"], e["U"], e["fibre_diameter"],
                                                         e["n_layers"]) if e["arrangement"] == "square" else None)
    out = {
        "clean_pressure_drop_pa": dp,
        "reference_pressure_drop_pa": exact,            # exact square array, n layers (square only)
        "pressure_drop_error": dp / exact - 1.0 if exact else None,
        "davies_pressure_drop_pa": davies,
        "davies_ratio": dp / davies,
        "square_array_pressure_drop_pa": square,
        "square_array_ratio": dp / square,
        "superficial_velocity": us,
        "pressure_drop_series": [[r[0], r[1]] for r in rows],
        "steps": len(rows),
        "medium": medium.summary(),
        **extra,
    }
    if e["n_particles"]:                                       # the cloud through the medium (coupled)
        coupled = particles.run(case, e, medium, grid, launch)
        out.update(coupled, clean_pressure_drop_pa=dp, steps=len(rows))
    return out


def layered_references(medium: Medium, e: Mapping[str, Any]) -> tuple[float, float]:
    """Davies' correlation and the exact square array (per length F/s^2, fibreCell's cell, which
    it reproduces within 0.25 %) at each layer's solid fraction over its thickness, summed:
    the clean drops of a homogeneous medium (or the same gradient) of the mean fibre diameter."""
    d = float(2.0 * medium.radii.mean())
    davies = square = 0.0
    for alpha, lo, hi in zip(medium.layer_solid_fractions(), medium.layer_bounds[:-1], medium.layer_bounds[1:]):
        davies += references.davies_pressure_drop(alpha, e["mu"], e["U"], hi - lo, d)
        side = references.square_array_cell_side(alpha, d)
        square += references.square_array_exact_pressure_drop(alpha, e["mu"], e["U"], d) * (hi - lo) / side
    return davies, square


def fitted_case(e: Mapping[str, Any], out_dir: PathLike, base: Mapping[str, object]) -> tuple[Medium, Path]:
    """The square array meshed as O-grid fibre cells: layers from x = -s/2, y in [0, W)."""
    c = cell(e)
    s, h = c.side, 0.5 * c.side
    medium = square_array_medium(e["alpha"], e["fibre_diameter"], e["n_layers"], e["n_across"], x0=-h)
    case = prepare_case("filterMedium", out_dir, {**base, "immersedSolid": "none", "voxelZPatch": "empty"})
    clear = e["clear_length"] * s
    (case / "system" / "blockMeshDict").write_text(
        array_block_mesh_dict(c, e["n_layers"], clear, clear, n_rows=e["n_across"], y0=h))
    run_app(case, "blockMesh")
    return medium, case


def voxel_case(e: Mapping[str, Any], out_dir: PathLike,
               base: Mapping[str, object]) -> tuple[Medium, VoxelGrid, Path, dict[str, float]]:
    """Any medium in a block of cubes, the fibres immersed: the medium from x = 0."""
    if e["arrangement"] == "square":
        medium = square_array_medium(e["alpha"], e["fibre_diameter"], e["n_layers"], e["n_across"],
                                     axis=e["fibre_axis"])
    else:
        try:
            medium = random_medium(e).generate()
        except ValueError as err:                  # random sequential addition jams
            raise UsageError(f"parameter 'alpha' = {e['alpha']:g}: {err}") from None
    clear = e["clear_length"] * e["spacing"]
    grid = VoxelGrid.around(medium, -clear, medium.thickness + clear, e["voxel_size"])
    assert [grid.nx, grid.ny, grid.nz] == e["voxel_cells"], (grid, e["voxel_cells"])
    case = prepare_case("filterMedium", out_dir, {
        **base, "immersedSolid": "penalised", "voxelZPatch": "empty" if grid.planar else "cyclic",
        "voxelXLo": grid.x_lo, "voxelXHi": grid.x_hi, "voxelDepth": grid.depth,
        "voxelNx": grid.nx, "voxelNy": grid.ny, "voxelNz": grid.nz})
    run_app(case, "blockMesh", args=("-dict", "system/voxelBlockMeshDict"))
    fields = immersed_fields(medium, grid)
    write_internal_field(case, "solid", fields.solid)
    write_internal_field(case, "wallShear", fields.wall_shear)
    phi = medium.solid_fraction()
    voxel_phi = fields.voxel_solid_fraction(grid, 0.0, medium.thickness)
    return medium, grid, case, {"voxel_solid_fraction": voxel_phi, "solid_fraction": phi,
                                "voxel_wall_faces": fields.n_wall_faces}


# what execute writes for the clean flow (every run; a particle run keeps them, replacing
# pressure_drop_series by the coupled one)
CLEAN_OUTPUTS = [
    number("clean_pressure_drop_pa", "Pa", "pressure drop of the clean flow at the last step of its solve"),
    number("reference_pressure_drop_pa", "Pa", "exact square array of n_layers layers (references.square_array_"
           "exact_pressure_drop); null for arrangement random"),
    number("pressure_drop_error", "1", "(clean_pressure_drop_pa - reference_pressure_drop_pa) / "
           "reference_pressure_drop_pa; null for arrangement random"),
    number("davies_pressure_drop_pa", "Pa", "Davies' correlation at each layer's solid fraction over its thickness, "
           "summed, at the mean fibre diameter (layered_references)"),
    number("davies_ratio", "1", "clean_pressure_drop_pa / davies_pressure_drop_pa"),
    number("square_array_pressure_drop_pa", "Pa", "the exact square array at each layer's solid fraction over its "
           "thickness, summed, at the mean fibre diameter (layered_references)"),
    number("square_array_ratio", "1", "clean_pressure_drop_pa / square_array_pressure_drop_pa"),
    number("superficial_velocity", "m/s", "superficial velocity of the clean flow at its last step "
           "(postProcessing/pressureDrop)"),
    listing("pressure_drop_series", "-", "[time s, pressure drop Pa] rows: n_particles 0, every pseudo-time step of "
            "the clean solve; n_particles > 0, the coupled phase's, time from its start"),
    integer("steps", "pseudo-time steps of the clean solve (rows of its pressure-drop log)"),
    Output("medium", "-", "the medium (FibreMedium.summary): n_fibres, solid_fraction, layer_solid_fractions, "
           "fibre_diameter_mean_m, fibre_diameter_std_m, fibre_length_total_m, orientation_tensor (3x3, "
           "length-weighted), width_m, thickness_m, x0_m", "object"),
]
VOXEL = "mesh voxel"
# what voxel_case adds
VOXEL_OUTPUTS = [
    number("voxel_solid_fraction", "1", "solid cubes' volume over the medium's slab (the voxelised solid fraction)",
           VOXEL),
    number("solid_fraction", "1", "the medium's exact solid fraction", VOXEL),
    integer("voxel_wall_faces", "faces between solid and fluid cubes (the immersed wall)", VOXEL),
]
CLEAN_NAMES = {o.name for o in CLEAN_OUTPUTS}


CASE = Case("filterMedium", "clean flow through a fibre medium (square vs the exact array, random vs Davies; "
            "fitted or voxel mesh)", PARAMETERS, derive, execute,
            outputs=[*CLEAN_OUTPUTS, *VOXEL_OUTPUTS, *particles.written_when(
                "n_particles > 0", [o for o in particles.OUTPUTS if o.name not in CLEAN_NAMES])])
