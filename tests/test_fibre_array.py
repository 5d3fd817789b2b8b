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

from filtration_tools.cases import fibre_array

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


@pytest.mark.unit
def test_rise_at_loading_is_read_where_the_loading_first_reaches_the_probe(check):
    """with_loading on made-up series: 3 d_p deep, captured 0, 30, 60 at t 0, 1, 2 (loading 0, 10,
    20), rises 0, 100, 400 Pa at t 0.5, 1.5, 2.5 (loading 5, 15, 20 there): probe 15 is read at
    t 1.5, probe 12.5 three quarters of the way from t 0.5 to 1.5 (75 Pa); a probe above the end's
    loading gives null."""
    out = {"captured": 60, "clean_pressure_drop_pa": 50.0,
           "captured_series": [[0.0, 0, 0.0], [1.0, 30, 0.0], [2.0, 60, 0.0]],
           "pressure_drop_series": [[0.5, 50.0], [1.5, 150.0], [2.5, 450.0]]}
    e = {"particle_diameter": 1.0, "depth": 3.0, "probe_loading": 15.0}
    got = fibre_array.with_loading(out, e)
    check("final loading (60 captured over 3 d_p)", 20.0, got["final_loading"], 1e-12)
    check("rise at loading 15 [Pa]", 100.0, got["rise_at_loading_pa"], 1e-12)
    check("rise at loading 12.5, between the series' points [Pa]", 75.0,
          fibre_array.with_loading(out, {**e, "probe_loading": 12.5})["rise_at_loading_pa"], 1e-12)
    assert fibre_array.with_loading(out, {**e, "probe_loading": 21.0})["rise_at_loading_pa"] is None


# the depth study (README, fibreArray 3D): capture on touch, the 2D scene's cloud concentration
# (200 particles in 6 d_p of depth), the rise read at loading 20 (captured per d_p of depth; the
# clouds end at 20.6-30.2), flow settings at which a 16 d_p cloud takes about 3 min (the series'
# lag behind the deposits -0.2 % to -0.8 % on average)
DEPTH_STUDY = ("fibre_model=capture", "quasi_steady=1e-3", "flow_iterations=3", "probe_loading=20")
DEPTH_SEEDS = 32


def rise_over_seeds(tmp_path, depth, mesh_3d=True):
    """The sweep of DEPTH_SEEDS clouds at one depth on 2 ranks: mean_interval of rise_at_loading_pa."""
    out = tmp_path / f"d{depth}{'' if mesh_3d else '-2d'}"
    args = ["sweep", "fibreArray", "--vary", "seed=" + ",".join(str(k) for k in range(1, DEPTH_SEEDS + 1)),
            "--np", "2", "--out", out]
    for s in (*DEPTH_STUDY, f"depth_diameters={depth}", f"n_particles={round(200 * depth / 6)}",
              f"depth_cells={-1 if mesh_3d else 0}"):
        args += ["--set", s]
    res = run_launcher(*args, timeout=4 * 3600)
    assert res.returncode == 0, res.stdout + res.stderr
    (group,) = json.loads((out / "sweep.json").read_text())["statistics"]
    st = group["outputs"]["rise_at_loading_pa"]
    assert st["n"] == DEPTH_SEEDS, f"{DEPTH_SEEDS - st['n']} clouds ended below the probe's loading"
    return st


@pytest.mark.e2e
@pytest.mark.long
def test_3d_rise_at_equal_loading_does_not_depend_on_the_depth(tmp_path, check):
    """3D slabs (depth_cells -1: cells as deep as those at the fibre, periodic in z, no smearing)
    8 and 16 d_p deep at the same cloud concentration: the mean over 32 clouds of the pressure-drop
    rise at the same loading (20 captured per d_p of depth) within 5 % (issue 13), with the 95 %
    interval of each mean printed (one cloud's plugging history, where agglomerates bridge the
    gaps, scatters by 14-21 % here). The 2D mesh (6 d_p, smeared) printed beside it. About 75 min.
    Measured: 1061 +- 52 Pa (16 d_p) against 1110 +- 84 Pa (8 d_p), -4.5 %, but with a 95 % interval
    of +-8.6 % on the difference: the means meet 5 %, the statistics do not resolve it (about 95
    clouds a depth would); 2D 1045 +- 105 Pa. With 16 clouds it was -8.5 % +- 15 %. One cloud's history
    is chaotic in round-off: another build draws other histories, and the means move within their
    intervals."""
    rise = {depth: rise_over_seeds(tmp_path, depth) for depth in (8, 16)}
    flat = rise_over_seeds(tmp_path, 6, mesh_3d=False)
    for label, st in (("3D 8 d_p", rise[8]), ("3D 16 d_p", rise[16]), ("2D 6 d_p (smeared)", flat)):
        print(f"  {label}: rise at loading 20 {st['mean']:.4g} +- {st['ci_half_width']:.2g} Pa (95 %, "
              f"{st['n']} clouds, std {st['std']:.3g})")
    check("3D: mean dp rise at loading 20, 16 d_p deep against 8 [Pa]", rise[8]["mean"], rise[16]["mean"], 0.05,
          rel=True)
