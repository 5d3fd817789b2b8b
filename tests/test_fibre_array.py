"""fibreArray: a particle cloud plugging a row of fibres at a fixed volume flow rate (issue 7,
the paper's Fig. 10-12). Hard cases asserted on every run: no NaN or blow-up (finite pressure
drop, never far below the clean array's), converging pressure solves (no GAMG solve at its iteration
limit, final residuals small), and particle conservation:
    injected = moving in the domain + captured + escaped (outlet, inlet) + removed outside the mesh.

- d_p/d_c = 4 (particles 4 cells at the fibre across, auxiliary points on) and a fully plugged
  cross-section: 300 particles in a 3-fibre row with gaps of 2.5 d_p. Most of what reaches the
  array is caught (0.95 measured; asserted >= 0.75), and once the gap is closed the pressure drop grows
  linearly with the captured particles (cake): the last half of the rise is within 15 % of a
  straight line through the captured count. Two extra particles placed inside the fibres
  (outside the fluid mesh) must be counted as removed_outside.
- Processor boundaries: the same scene on 2 ranks (the mesh split along the flow) conserves
  particles and plugs as well.
"""
import json
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from conftest import assert_same_results, rerun_with_allrun, run_case, run_launcher

# capture on touch: the plugging machinery (deposit field, resistance, restarts) at full plugging;
# the paper's fibre model in oil catches far less (README, fibreArray)
PLUGGING = ("size_ratio=4", "n_particles=300", "outside_particles=2", "fibre_model=capture")


def check_hard_case(res, check, label):
    dp = np.array([p for _, p in res["pressure_drop_series"]])
    check(f"{label}: pressure drop finite (non-finite count)", 0, int((~np.isfinite(dp)).sum()), 0)
    # the cloud's momentum feedback may lower it a little (particles running ahead push the fluid:
    # -0.4 % measured) before the deposits raise it; a collapse would be a failed solve
    check(f"{label}: smallest pressure drop over the clean array's (>= 0.95)", 1.0,
          min(1.0, dp.min() / res["clean_pressure_drop_pa"]), 0.05)
    accounted = res["in_domain_moving"] + res["captured"] + res["escaped_outlet"] + res["through_inlet"] + \
        res["removed_outside"]
    check(f"{label}: particles conserved (injected vs accounted)", res["injected"], accounted, 0)
    log = (Path(res["vtk"]["fields"]).parent / "log.filtrationFoam.coupled").read_text()
    iterations = [int(n) for n in re.findall(r"Solving for p, .* No Iterations (\d+)", log)]
    check(f"{label}: largest GAMG iteration count for p (limit 1000)", 0, max(iterations), 999)
    # every solve reaches its target: relTol 0.01 of the initial residual, or the tolerance 1e-12
    solves = re.findall(r"Solving for p, Initial residual = (\S+), Final residual = (\S+),", log)
    worst = max(float(f) / max(float(i), 1e-300) for i, f in solves if float(f) > 1e-12)
    check(f"{label}: largest final/initial p residual (target 0.01)", 0.0, worst, 0.01)


@pytest.mark.e2e
@pytest.mark.validate
def test_large_particles_plug_the_array(tmp_path, check):
    res = run_case("fibreArray", tmp_path / "run", *PLUGGING)
    check_hard_case(res, check, "d_p/d_c 4")
    print(f"d_p / d_c = {res['parameters']['size_ratio']:g} (the scene's setting, not a result)")
    check("particles placed inside the fibres, removed and counted", 2, res["removed_outside"], 0)
    check("efficiency of the plugged array (>= 0.75)", 1.0, res["efficiency"], 0.25)
    # the series is quasi-steady: at the end it matches the flow solved to steady through the
    # final deposits (flow_iterations 10: -7e-6 measured; 3: -5e-3, 1: -0.14)
    check("dp at the end against the steady flow through the final deposits", res["settled_pressure_drop_pa"],
          res["pressure_drop_pa"], 1e-3, rel=True)
    rise = res["pressure_drop_rise"]
    assert rise > 5, f"a plugged cross-section must raise the pressure drop (x{rise:.3g})"
    # cake regime: dp(t) against captured(t) over the second half of the rise is a straight line
    t_dp, dp = np.array(res["pressure_drop_series"]).T
    t_c, n_c = np.array([r[:2] for r in res["captured_series"]]).T
    half = dp >= 0.5 * (dp[-1] + res["clean_pressure_drop_pa"])
    captured = np.interp(t_dp[half], t_c, n_c)
    slope, offset = np.polyfit(captured, dp[half], 1)
    residual = np.abs(np.polyval([slope, offset], captured) - dp[half]).max()
    check("plugged: largest distance of dp from a line in the captured count [Pa]", 0.0, residual,
          0.15 * (dp[-1] - dp[half][0]))
    frames = res["vtk"]["particles"]
    assert len(frames) >= 3 and all(Path(f).exists() for f in frames), "VTK particle frames missing"
    # ParaView's collection of the frames: one per frame at rising fluid times; each frame holds the
    # particles of its dump (LIGGGHTS' atom count)
    times = [float(d.get("timestep")) for d in ET.parse(res["vtk"]["particles_series"]).getroot().iter("DataSet")]
    assert len(times) == len(frames) and all(b > a for a, b in zip(times, times[1:])), times
    dumps = sorted((Path(res["vtk"]["fields"]).parent / "particles").glob("particles.*.dump"),
                   key=lambda p: int(p.name.split(".")[1]))
    atoms = int(dumps[-1].read_text().split("ITEM: NUMBER OF ATOMS")[1].split()[0])
    piece = ET.parse(frames[-1]).getroot().find("PolyData/Piece")
    check("last particle frame: points against its dump's atoms", atoms, int(piece.get("NumberOfPoints")), 0)
    assert any(Path(res["vtk"]["fields"]).glob("*.vtk")) or any(Path(res["vtk"]["fields"]).rglob("*.vtu")), \
        "foamToVTK wrote no field files"
    assert (tmp_path / "run" / "plugging.png").exists()


@pytest.mark.e2e
@pytest.mark.mpi
def test_plugging_across_two_ranks(tmp_path, check):
    res = run_case("fibreArray", tmp_path / "run", *PLUGGING, np=2)
    check_hard_case(res, check, "2 ranks")
    check("2 ranks: particles placed inside the fibres, removed", 2, res["removed_outside"], 0)
    check("2 ranks: efficiency of the plugged array (>= 0.75)", 1.0, res["efficiency"], 0.25)


@pytest.mark.e2e
@pytest.mark.parametrize("ranks", [1, pytest.param(2, marks=pytest.mark.mpi)])
def test_restart_continues_the_run_exactly(tmp_path, check, ranks):
    """A coupled run stopped at 0.1 s and resumed from its written state (the fluid time folder in
    binary, LIGGGHTS write_restart, the coupler's counters and plan) against the uninterrupted run,
    on 1 and on 2 ranks (the decomposed fluid, the DEM's restart across both): the same
    pressure-drop series and counts. Binary fields and restart files keep every bit, so the series
    must agree to round-off (measured: identical on both)."""
    whole = run_case("fibreArray", tmp_path / "whole", *PLUGGING, np=ranks)
    out = tmp_path / "stopped"
    first = run_case("fibreArray", out, *PLUGGING, "stop_time=0.1", np=ranks)
    assert first["stopped"] and first["captured"] < whole["captured"], "the stop must come before the end"
    args = ["run", "fibreArray", "--out", out, "--overwrite", "--np", ranks]
    for s in (*PLUGGING, "resume=true"):
        args += ["--set", s]
    res = run_launcher(*args)
    assert res.returncode == 0, res.stdout + res.stderr
    resumed = json.loads((out / "results.json").read_text())
    for key in ("injected", "captured", "agglomerated", "on_fibre", "escaped_outlet", "removed_outside",
                "in_domain_moving"):
        check(f"restart: {key}", whole[key], resumed[key], 0)
    a = np.array([p for _, p in whole["pressure_drop_series"]])
    b = np.array([p for _, p in resumed["pressure_drop_series"]])
    check("restart: pressure-drop series length", len(a), len(b), 0)
    check("restart: largest relative dp difference over the series", 0.0, np.abs(a - b).max() / a.max(), 1e-9)
    ca, cb = np.array(whole["captured_series"]), np.array(resumed["captured_series"])
    check("restart: captured-series rows", len(ca), len(cb), 0)
    check("restart: largest captured-count difference over the series", 0, np.abs(ca[:, 1] - cb[:, 1]).max(), 0)
    if ranks > 1:
        return
    # the resumed folder's Allrun replays both launcher runs (stopped, then resumed) from a copy
    journal = json.loads((out / "allrun" / "journal.json").read_text())
    check("restart: launcher runs in the folder's journal", 2, len(journal["runs"]), 0)
    assert_same_results(resumed, rerun_with_allrun(out, tmp_path / "rerun"), out, tmp_path / "rerun")


@pytest.mark.e2e
@pytest.mark.mpi
def test_fibre_model_in_oil_same_on_two_ranks(tmp_path, check):
    """The default scene (the paper's fibre model in oil, README) on 2 ranks against 1. The DEM's
    contact sets across the ranks' boundary are gathered and solved identically, but the flow is
    not the same to the last digit: the linear solvers iterate per rank, and the pressure drops
    differ by 1e-7 (relative) once the deposits feed back. The first captures come at the same
    times (within 1e-9 relative; measured 2e-10), the clean pressure drop agrees to 1e-9
    (measured 2.5e-11); later a particle that touches a deposit within a step of its neighbours
    can stick on one run and pass on the other, so the counts are held to one such event.
    Measured: 7 captured (4 on the fibres, 3 on deposits) of 200 on 1 rank, 6 (4, 2) on 2; the
    fourth capture one series row earlier on 2 ranks, the histories apart from there."""
    one = run_case("fibreArray", tmp_path / "np1")
    two = run_case("fibreArray", tmp_path / "np2", np=2)
    check("fibre model: clean pressure drop, 2 ranks vs 1", one["clean_pressure_drop_pa"],
          two["clean_pressure_drop_pa"], 1e-9, rel=True)

    def capture_times(res):
        rows = res["captured_series"]
        return [now[0] for before, now in zip(rows, rows[1:]) if now[1] > before[1]]
    for k, (t1, t2) in enumerate(zip(capture_times(one)[:3], capture_times(two)[:3])):
        check(f"fibre model: time of capture {k + 1}, 2 ranks vs 1", t1, t2, 1e-9, rel=True)
    for key in ("captured", "on_fibre", "agglomerated", "escaped_outlet"):
        check(f"fibre model: {key}, 2 ranks vs 1 (one borderline event)", one[key], two[key], 1)
    check_hard_case(two, check, "fibre model, 2 ranks")


def loading_curve(res):
    """(captured particles per unit depth [1/m], dp rise over the clean array [Pa]) against time,
    on the pressure-drop series' times."""
    depth = res["parameters"]["depth"]
    t_dp, dp = np.array(res["pressure_drop_series"]).T
    t_c, n_c = np.array([r[:2] for r in res["captured_series"]]).T
    return np.interp(t_dp, t_c, n_c) / depth, dp - res["clean_pressure_drop_pa"]


@pytest.mark.e2e
@pytest.mark.long
def test_3d_loading_curve_does_not_depend_on_the_depth(tmp_path, check):
    """3D slabs (depth_cells -1: cells as deep as those at the fibre, periodic in z, no smearing)
    8 and 16 d_p deep, capture on touch, the same cloud concentration (n_particles in proportion to
    the depth): the pressure-drop rise at the same captured particles per unit depth (80 % of the
    smaller final loading) within 5 % (issue 13). The 2D mesh (6 d_p, smeared) printed beside it.
    About 40 min. Fails today: at 80 % of the smaller loading the rise is 1123 Pa (4 d_p deep), 523 Pa
    (8) and 910 Pa (16), +74 % between 8 and 16: not monotonic in the depth, so one cloud's plugging
    history (where agglomerates bridge the gaps) dominates; the 5 % needs an average over seeds."""
    runs = {}
    for depth, n in ((8, 267), (16, 533)):
        runs[depth] = run_case("fibreArray", tmp_path / f"d{depth}", "fibre_model=capture", "depth_cells=-1",
                               f"depth_diameters={depth}", f"n_particles={n}", timeout=4 * 3600)
    flat = run_case("fibreArray", tmp_path / "2d", "fibre_model=capture")
    curves = {k: loading_curve(r) for k, r in runs.items()}
    target = 0.8 * min(c[0][-1] for c in curves.values())
    rise = {k: float(np.interp(target, *c)) for k, c in curves.items()}
    check("3D: dp rise at equal loading, 16 d_p deep against 8 [Pa]", rise[8], rise[16], 0.05, rel=True)
    rise_2d = float(np.interp(target, *loading_curve(flat)))
    d_p = flat["parameters"]["particle_diameter"]
    print(f"  loading {target * d_p:.3g} captured per d_p of depth: dp rise 3D {rise[8]:.4g} / {rise[16]:.4g} Pa, "
          f"2D (smeared over 6 d_p) {rise_2d:.4g} Pa")
