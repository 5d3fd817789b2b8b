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

from filtration_tools.cases import fibre_array, plugging
from filtration_tools.params import UsageError
from filtration_tools.statistics import mean_interval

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


@pytest.mark.unit
def test_a_tiled_cloud_is_the_shallower_clouds_stacked(check):
    """cloud_tiles 2 in a slab 16 d_p deep: tile k is the cloud of seed + k in 8 d_p (shifted by
    8 k d_p in z) but for the points that overlapped the other tile across a face and were drawn
    again (expected about 1.6: rho^2 A pi d^4 / 4 pairs closer than d across each of the 2 faces,
    rho the tiles' number density, A the face area; Poisson, so 8 is far out); no two particles
    overlap (periodic in y and z); 3 tiles of 400 particles refused."""
    d, h, x0, x1 = 1.0, 10.0, 0.0, 30.0
    e = {"particle_diameter": d, "depth": 16.0, "n_particles": 400, "seed": 5}
    got = plugging.tiled_cloud(e, x0, x1, h, 2)
    tiles = [[(x, y, z + 8.0 * k) for x, y, z in plugging.cloud({**e, "depth": 8.0, "n_particles": 200,
                                                                    "seed": 5 + k}, x0, x1, h)]
             for k in (0, 1)]
    kept = len(set(got) & set(tiles[0] + tiles[1]))
    check("points of the tiled cloud that are the tiles' own (of 400; redrawn: the rest)", 400, kept, 8)
    p = np.array(got)
    dy = np.abs(p[:, None, 1] - p[None, :, 1]) % (2 * h)
    dz = np.abs(p[:, None, 2] - p[None, :, 2]) % 16.0
    dist = np.sqrt((p[:, None, 0] - p[None, :, 0]) ** 2 + np.minimum(dy, 2 * h - dy) ** 2 +
                   np.minimum(dz, 16.0 - dz) ** 2) + np.eye(len(p)) * 1e9
    check("closest centre distance over d_p (>= 1)", 1.0, min(1.0, dist.min() / d), 0.0)
    with pytest.raises(UsageError, match="cloud_tiles 3"):
        plugging.tiled_cloud({**e, "n_particles": 400}, x0, x1, h, 3)


# the depth study (README, fibreArray 3D): capture on touch, the 2D scene's cloud concentration
# (200 particles in 6 d_p of depth: 267 in 8 d_p), the rise read at loading 20 (captured per d_p of
# depth), flow settings at which an 8 d_p cloud takes about 30 s (the series' lag behind the
# deposits -0.2 % to -0.8 % on average); 3D cells one d_p deep (depth_cells = depth_diameters)
DEPTH_STUDY = ("fibre_model=capture", "quasi_steady=1e-3", "flow_iterations=3", "probe_loading=20")
DEPTH_PAIRS = 64
SHALLOW_PARTICLES = 267


def rise_by_seed(tmp_path, depth, seeds, *sets):
    """{seed: rise_at_loading_pa (None: the cloud ended below the probe's loading)} of a sweep over
    `seeds` at one depth (2 runs at a time)."""
    out = tmp_path / f"d{depth}"
    args = ["sweep", "fibreArray", "--vary", "seed=" + ",".join(str(k) for k in seeds), "--np", "2", "--out", out]
    for s in (*DEPTH_STUDY, f"depth_diameters={depth}", *sets):
        args += ["--set", s]
    res = run_launcher(*args, timeout=4 * 3600)
    assert res.returncode == 0, res.stdout + res.stderr
    runs = json.loads((out / "sweep.json").read_text())["runs"]
    return {int(r["vary"]["seed"]): r["rise_at_loading_pa"] for r in runs}


@pytest.mark.e2e
@pytest.mark.long
def test_3d_rise_at_equal_loading_does_not_depend_on_the_depth(tmp_path, check):
    """3D slabs (periodic in z, no smearing over the depth) 8 and 16 d_p deep at the same cloud
    concentration, compared in pairs: the 16 d_p cloud of pair k is the 8 d_p clouds of seeds 2k-1
    and 2k stacked (cloud_tiles 2), so the difference of its rise at loading 20 from their mean
    leaves out what the clouds themselves scatter by as far as their histories stay alike. The
    mean paired difference over the pairs within 5 % of the pairs' 8 d_p mean (issue 13), and its
    95 % interval narrower than that 5 %, so that the comparison resolves it. A pair with a cloud
    ending below loading 20 is left out and printed (at most 2 of 64). The 2D mesh (6 d_p,
    smeared) printed beside it. About 1.5 h. Measured: 1141 +- 48 Pa (16 d_p) against 1177 +- 54
    Pa (8 d_p, 127 clouds); paired -3.1 % +- 4.4 % over 63 pairs (seed 85's cloud ended at 19.9),
    correlation 0.52; 2D 1046 +- 69 Pa. One cloud's history is chaotic in round-off: another build
    draws other histories, and the means move within their intervals."""
    shallow = rise_by_seed(tmp_path, 8, range(1, 2 * DEPTH_PAIRS + 1), f"n_particles={SHALLOW_PARTICLES}",
                           "depth_cells=8")
    deep = rise_by_seed(tmp_path, 16, range(1, 2 * DEPTH_PAIRS, 2), f"n_particles={2 * SHALLOW_PARTICLES}",
                        "cloud_tiles=2", "depth_cells=16")
    flat = rise_by_seed(tmp_path, 6, range(1, DEPTH_PAIRS + 1), "n_particles=200", "depth_cells=0")
    pairs = {k: (deep[k], 0.5 * (shallow[k] + shallow[k + 1])) for k in deep
             if None not in (deep[k], shallow[k], shallow[k + 1])}
    short = sorted(set(deep) - set(pairs))
    print(f"  pairs left out (a cloud ended below loading 20): {short}")
    assert len(short) <= 2, short
    paired = mean_interval([a - b for a, b in pairs.values()])
    m8 = sum(b for _, b in pairs.values()) / len(pairs)
    for label, values in (("3D 8 d_p", shallow.values()), ("3D 16 d_p", deep.values()),
                          ("2D 6 d_p (smeared)", flat.values()), ("16 d_p less its two 8 d_p tiles' mean", None)):
        st = paired if values is None else mean_interval([v for v in values if v is not None])
        print(f"  {label}: rise at loading 20 {st['mean']:.4g} +- {st['ci_half_width']:.2g} Pa (95 %, "
              f"{st['n']} clouds, std {st['std']:.3g})")
    check("3D: mean dp rise at loading 20, 16 d_p deep against 8 (paired) [Pa]", m8, m8 + paired["mean"], 0.05,
          rel=True)
    check("3D: 95 % half-width of the paired difference over the 8 d_p mean (< 5 %)", 0.0,
          paired["ci_half_width"] / m8, 0.05)
