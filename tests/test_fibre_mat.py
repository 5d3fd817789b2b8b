"""fibreMat: a particle cloud through a random fibre mat, end to end (issue: a scene with realistic
geometry). The fibres are generated as an STL, the fluid mesh is snappyHexMesh's, the same fibres
are the particles' LIGGGHTS mesh wall; filtrationFoam solves the clean mat, then runs coupled.

Hard cases: particle conservation
    injected = moving in the domain + captured + escaped (outlet, inlet) + removed outside the mesh
(with two particles placed inside fibres, outside the fluid mesh, and a run stopped while some
particles still move), a finite pressure drop, captures on the fibres, and bad geometry refused
before anything runs (exit code 2, the file named, an earlier results.json kept).
"""
import json
import math
import re
import time
from pathlib import Path

import numpy as np
import pytest
from conftest import run_case, run_launcher

from filtration_tools import references
from filtration_tools.cases import CASES
from filtration_tools.cases.fibre_mat import generated_mat
from filtration_tools.meshing.fibre_mat import read_stl_triangles, write_fibre_stl, write_stl
from filtration_tools.params import resolve

CLOUD = ("outside_particles=2", "max_transits=1", "fibre_model=capture")


@pytest.fixture(scope="module")
def cloud(tmp_path_factory):
    """The default mat and cloud on 1 rank (shared by the run's checks and the 2-rank comparison):
    (results, run folder, wall time)."""
    out = tmp_path_factory.mktemp("fibre_mat") / "run"
    t0 = time.perf_counter()
    res = run_case("fibreMat", out, *CLOUD)
    return res, out, time.perf_counter() - t0


@pytest.mark.e2e
@pytest.mark.validate
def test_cloud_through_fibre_mat(cloud, check):
    """Defaults (8 fibres of 20 um in 400 x 200 x 200 um, cells 10 um, 5 um at the fibres; 200
    particles of 10 um at U = 1 mm/s) with capture on touch, plus two particles inside fibres,
    stopped after one transit (0.4 s).

    Clean mat against Davies' correlation, dp = 64 alpha^1.5 (1 + 56 alpha^3) mu U L / d_f^2, with
    L the fibres' extent along the flow (175.5 um) and alpha their solid fraction in it (0.0593):
    measured 14.99 Pa against 20.49 Pa, -26.9 %. Tolerance 35 %: Davies fitted real mats to about
    +-20-30 %; this mat is one random draw of only 8 fibres (mat_seed 1-8: -28.5, +3.8, -22.3,
    -16.9, -20.5, -9.2, -8.9, -25.2 %, mean -16 %; a thin, uneven mat plausibly lets the flow
    bypass fibres), and the 5 um cells at the fibres are 6 % low against 2.5 um ones (seed 1: -24.5 %).
    Capture against the log-penetration law with the Kuwabara interception (below).
    Measured (2026-12-22): in the first transit 30 of 200 captured (26 on fibres, 4 on particles),
    140 through the outlet, 30 still moving;
    36 s on one core (mesh 5.3 s, clean flow 4.4 s, coupled 23.3 s; 44 s beside another job)."""
    res, run, wall = cloud
    phases = ", ".join(f"{k} {v:.1f} s" for k, v in res["timings_s"].items())
    print(f"fibreMat run: {wall:.1f} s wall, phases {phases}; {res['cells']} cells")
    case = run / "case"
    check_mesh = (run / "mesh" / "log.checkMesh").read_text()
    check("checkMesh of the snapped mat: 'Mesh OK.' (1 = yes)", 1,
          int(res["mesh_ok"] and "\nMesh OK." in check_mesh), 0)
    accounted = res["in_domain_moving"] + res["captured"] + res["escaped_outlet"] + res["through_inlet"] + \
        res["removed_outside"]
    check("fibre mat: particles conserved (injected vs accounted)", res["injected"], accounted, 0)
    check("fibre mat: particles inside fibres, removed and counted", 2, res["removed_outside"], 0)
    check("fibre mat: particles injected", 202, res["injected"], 0)
    dp = np.array([p for _, p in res["pressure_drop_series"]])
    check("fibre mat: pressure drop finite (non-finite count)", 0, int((~np.isfinite(dp)).sum()), 0)
    # the cloud's momentum feedback lowers it a little (-1.3 % measured) before deposits raise it
    check("fibre mat: smallest dp over the clean mat's (>= 0.95)", 1.0,
          min(1.0, dp.min() / res["clean_pressure_drop_pa"]), 0.05)
    # capture on touch of 10 um particles on 20 um fibres is interception (Stk 3e-5): the
    # log-penetration law with the Kuwabara cell's E_R(alpha, R 0.5) over the mat's thickness,
    # against the particles that have left (captured or through a face), within 3 binomial
    # errors; a mat of 8 random fibres has no homogeneity correction to cite here. Measured:
    # 30 of 170 (0.176) against 0.158.
    p = res["parameters"]
    E_R = references.interception_efficiency(res["mat_solid_fraction"], p["particle_diameter"] / p["fibre_diameter"])
    law = 1 - references.log_penetration(res["mat_solid_fraction"], E_R, res["mat_thickness_fibres"],
                                         p["fibre_diameter"])
    left = res["captured"] + res["escaped_outlet"] + res["through_inlet"]
    check("fibre mat: efficiency of the particles that left, vs log-penetration (Kuwabara E_R)", law,
          res["captured"] / left, 3 * math.sqrt(law * (1 - law) / left))
    check("fibre mat: clean pressure drop vs Davies [Pa]", res["reference_clean_pressure_drop_pa"],
          res["clean_pressure_drop_pa"], 0.35, rel=True)
    print(f"captured {res['captured']} (on fibres {res['on_fibre']}, agglomerated {res['agglomerated']}), escaped "
          f"{res['escaped_outlet']}, moving {res['in_domain_moving']}; efficiency {res['efficiency']:.3f}; "
          f"dp rise x{res['pressure_drop_rise']:.4f}")
    frames = res["vtk"]["particles"]
    assert frames and all(Path(f).exists() for f in frames), "VTK particle frames missing"
    assert any(Path(res["vtk"]["fields"]).rglob("*.vt*")), "foamToVTK wrote no field files"
    assert (run / "plugging.png").exists()
    assert (case / "fibres_dem.stl").exists()


@pytest.mark.e2e
@pytest.mark.mpi
def test_two_ranks_give_the_same_cloud(cloud, tmp_path, check):
    """The same mat and cloud on 2 ranks (the fluid cut along the flow, the particles' contact with
    the fibres' mesh wall on both). The fluid's linear solvers iterate differently on 2 ranks
    (their preconditioners are per rank), so the steady clean flow agrees to its stopping
    criterion, not to round-off: the clean pressure drop within 1e-5 (measured 1.4e-6). The
    particles then see fields that differ at that level, which can move a particle grazing a
    fibre or crossing the outlet at the stop: captured within 2 of 1 rank's (measured 30 and
    30); placed, removed and conserved exactly (escaped and still moving at the stop: measured
    139 + 31 and 140 + 30)."""
    one, _, wall_one = cloud
    t0 = time.perf_counter()
    two = run_case("fibreMat", tmp_path / "np2", *CLOUD, np=2)
    wall_two = time.perf_counter() - t0
    for key in ("injected", "removed_outside"):
        check(f"2 ranks against 1: {key}", one[key], two[key], 0)
    check("2 ranks against 1: captured", one["captured"], two["captured"], 2)
    for label, res in (("1 rank", one), ("2 ranks", two)):
        accounted = res["in_domain_moving"] + res["captured"] + res["escaped_outlet"] + res["through_inlet"] + \
            res["removed_outside"]
        check(f"{label}: particles conserved (injected vs accounted)", res["injected"], accounted, 0)
    check("2 ranks against 1: clean pressure drop [Pa]", one["clean_pressure_drop_pa"], two["clean_pressure_drop_pa"],
          1e-5, rel=True)
    print(f"  wall time 1 rank {wall_one:.1f} s, 2 ranks {wall_two:.1f} s ({wall_one / wall_two:.2f}x)")


def default_closed_stl(path):
    """The default scene's generated mat as a closed STL (fibres reaching past the side faces)."""
    case = CASES["fibreMat"]
    return write_fibre_stl(generated_mat(case.derive(resolve(case.parameters, []))), path)


def open_stl(tmp_path):
    tris = read_stl_triangles(default_closed_stl(tmp_path / "closed.stl"))
    # triangles 0, 2, 4: pieces 0, 2, 4 of one facet column, no shared vertex: 9 open edges
    return write_stl(tmp_path / "open fibres.stl", np.delete(tris, [0, 2, 4], axis=0), "fibre"), \
        r"surface is not closed: 9 open edges"


def short_stl(tmp_path):
    tris = read_stl_triangles(default_closed_stl(tmp_path / "closed.stl"))
    centre = np.array([0.0, 1e-4, 1e-4])
    shrunk = centre + (tris - centre) * np.array([1.0, 0.5, 0.5])      # closed, but the fibres end inside
    return write_stl(tmp_path / "short fibres.stl", shrunk, "fibre"), r"does not close the domain: piece 1 of 8"


@pytest.mark.unit
@pytest.mark.parametrize("make", [open_stl, short_stl], ids=["open", "not_closing_the_domain"])
def test_bad_stl_is_refused(tmp_path, make):
    """A user STL that is not closed, or whose fibres do not reach the side faces: exit code 2 with
    the file named, before anything runs; an earlier results.json in --out stays as it was (even
    with --overwrite: the check comes first)."""
    stl, message = make(tmp_path)
    out = tmp_path / "run"
    out.mkdir()
    earlier = json.dumps({"case": "fibreMat", "earlier": True})
    (out / "results.json").write_text(earlier)
    res = run_launcher("run", "fibreMat", "--out", out, "--overwrite", "--set", f"stl={stl}")
    assert res.returncode == 2, res.stdout + res.stderr
    assert str(Path(stl).resolve()) in res.stderr and "'stl'" in res.stderr, res.stderr
    assert re.search(message, res.stderr), res.stderr
    assert (out / "results.json").read_text() == earlier
    assert sorted(p.name for p in out.iterdir()) == ["results.json"], "the refused run wrote into --out"
