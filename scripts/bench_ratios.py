#!/usr/bin/env python3
"""The cost ratios of issue 14 in one run, one session (the machine is shared: each timing is the
fastest of its repeats, and each ratio is taken within this run):

    scripts/bench_ratios.py [--out DIR] [--repeats 3]

  DEM        channelParticles 1e5 particles, 5 DEM steps per coupling: the coupled DEM step over
             packaged LIGGGHTS moving the same particles (liggghts_input/in.channelNative), 1 and 2
             ranks                                                          target <= 1.5
  coupling   ns per particle per coupling and share of the coupled run there target <= 100 ns, 10 %
             (both also at 1e6 particles, 1 rank); the same run with the sources summed by the
             coupler's own pass (fold_sources off) over the default, untargeted
  MPI        the same coupled run, 1 rank over 2, and the issue's case: 1e5 particles on a
             1e5-cell channel (250 x 400, warm-started clean solve), 1 rank over 2  target >= 1.7
             singleFibre and fibreArray (capture, d_p/d_c 4), 2 ranks over 1 target <= 1.1
  steady     fibreCell's clean solve, wall time at resolution 32 and 64      target 64: < 20 s
  quasi      the Brinkman cloud of channelParticles at quasi_steady 1e-4 over every interval's:
             the flow solve's wall time (flow_time_s), the fluid time (fluid_time_s: the time
             loop less coupling, DEM and the DEM state's writes, each step's bookkeeping and the
             field writes included), and its pressure
             drop's relative change (q 1e-6, 1e-5 and 1e-3 beside it, untargeted); the pressure
             iterations' ratio beside the times (the work, free of the machine's noise)
                                                                   target <= 0.25, 0.25, 1 %
Prints a table and writes DIR/ratios.json.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from filtration_tools.bench import brinkman_cloud, dem_against_native, run_scene  # noqa: E402
from filtration_tools.paths import RUNS  # noqa: E402
from filtration_tools.setup_env import setup  # noqa: E402

N, D, STEPS, INTERVALS = 100000, 4e-6, 5, 100
# the fixed cloud of the Brinkman tests (tests/test_coupled.py): kH 2.5 in the channel
BRINKMAN = [f"{k}={v}" for k, v in brinkman_cloud(20000, 2.5)[0].items()]


def fastest(repeats: int, run: Callable[[int], tuple[Any, ...]]) -> tuple[Any, ...]:
    """The run whose first entry (a time) is the least of its repeats."""
    return min((run(k) for k in range(repeats)), key=lambda r: r[0])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(RUNS / f"bench-{time.strftime('%Y%m%d-%H%M%S')}"))
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    setup(quiet=True)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []

    def row(item: str, measured: str, target: str, met: bool | None, command: str) -> None:
        rows.append({"item": item, "measured": measured, "target": target, "met": met, "command": command})
        verdict = "" if met is None else "met" if met else "NOT met"
        print(f"{item:58s} {measured:>12s}  target {target:>10s}  {verdict}", flush=True)

    bench = "scripts/filtration test -m bench -s -k dem_step"
    runs = {}
    for np in (1, 2):
        coupled, native, ns, share, run = dem_against_native(out, N, D, STEPS, INTERVALS, np, args.repeats)
        runs[np] = run
        row(f"DEM step / packaged LIGGGHTS, {np} rank(s)", f"{coupled / native:.2f}x", "<= 1.5x",
            coupled / native <= 1.5, bench)
        if np == 1:
            row("coupling, ns per particle per coupling (1e5, 5 steps)", f"{ns:.0f} ns", "<= 100 ns", ns <= 100,
                "scripts/filtration test -m bench -s -k coupling_cost")
            row("coupling share of the coupled run (1e5, 5 steps)", f"{share:.1%}", "<= 10 %", share <= 0.10,
                "scripts/filtration test -m bench -s -k coupling_cost")
    # the sources folded into the DEM's last half kick (docs/coupling.md) against the coupler's own
    # pass, alternating: the run time is the honest gain (the summing is DEM time when folded)
    channel = [f"n_particles={N}", f"particle_diameter={D}", f"dem_steps={STEPS}", f"intervals={INTERVALS}"]
    folds = [{f: run_scene("channelParticles", out / f"fold-{f}-{k}", channel + [f"fold_sources={f}"])
              for f in ("off", "on")} for k in range(args.repeats)]
    best = {f: min(p[f]["coupled_run_time_s"] for p in folds) for f in ("off", "on")}
    shares = {f: min(p[f]["coupling_time_s"] / p[f]["coupled_run_time_s"] for p in folds) for f in ("off", "on")}
    row("sources folded: coupled run, fold_sources off / on (1e5, 1 rank)", f"{best['off'] / best['on']:.2f}x",
        "", None, "scripts/filtration run channelParticles --set fold_sources=off|on " + " ".join(
            f"--set {s}" for s in channel))
    row("  its coupling share, off -> on", f"{shares['off']:.1%} -> {shares['on']:.1%}", "", None, "the same")
    # the issue's second size: 1e6 particles (2 um: the same 2 % solid in the release band), 1 rank
    coupled, native, ns, share, _ = dem_against_native(out / "million", 10 * N, D / 2, STEPS, INTERVALS, 1,
                                                       args.repeats)
    row("DEM step / packaged LIGGGHTS, 1e6 particles, 1 rank", f"{coupled / native:.2f}x", "<= 1.5x",
        coupled / native <= 1.5, bench)
    row("coupling, ns per particle per coupling (1e6, 5 steps)", f"{ns:.0f} ns", "<= 100 ns", ns <= 100, bench)
    row("coupling share of the coupled run (1e6, 5 steps)", f"{share:.1%}", "<= 10 %", share <= 0.10, bench)
    row("channelParticles 1e5, 160 cells: coupled run 1 rank / 2 ranks", f"{runs[1] / runs[2]:.2f}x", ">= 1.7x",
        runs[1] / runs[2] >= 1.7, bench)
    # 4 x 1.2-4.6 um cells: an interval of 1e-4 s moves the fastest particle 0.37 cells (limit 0.5);
    # 1 um particles stay below the cells of the release band (no auxiliary points: 48 points each
    # for 4 um particles would be most of the run), momentum feedback on though dilute
    big = [f"n_particles={N}", "particle_diameter=1e-6", f"dem_steps={STEPS}", "dem_dt=2e-5", "intervals=20",
           "cells_along=250", "cells=400", "steady_tolerance=1e-8", "momentum_feedback=on"]
    coupled = {np: fastest(args.repeats, lambda k, np=np: (
        run_scene("channelParticles", out / f"channel-1e5-cells-np{np}-{k}", big, np)["coupled_run_time_s"],))[0]
        for np in (1, 2)}
    row("channelParticles 1e5 particles, 1e5 cells: coupled run 1 rank / 2 ranks", f"{coupled[1] / coupled[2]:.2f}x",
        ">= 1.7x", coupled[1] / coupled[2] >= 1.7,
        "scripts/filtration run channelParticles --np 2 " + " ".join(f"--set {s}" for s in big))

    for case, sets in (("singleFibre", []), ("fibreArray", ["fibre_model=capture", "size_ratio=4"])):
        wall = {np: fastest(args.repeats, lambda k, np=np: (
            run_scene(case, out / f"{case}-np{np}-{k}", sets, np)["wall_time_s"],))[0] for np in (1, 2)}
        row(f"{case}: wall 2 ranks / 1 rank", f"{wall[2] / wall[1]:.2f}x", "<= 1.1x", wall[2] / wall[1] <= 1.1,
            f"scripts/filtration run {case} --np 2 " + " ".join(f"--set {s}" for s in sets))

    for resolution in (32, 64):
        res = run_scene("fibreCell", out / f"fibreCell-{resolution}", [f"resolution={resolution}"])
        target = "< 20 s" if resolution == 64 else "-"
        row(f"fibreCell resolution {resolution}: clean solve ({res['steps']} steps)", f"{res['wall_time_s']:.1f} s",
            target, res["wall_time_s"] < 20 if resolution == 64 else None,
            f"scripts/filtration run fibreCell --set resolution={resolution}")

    # the flow solve's own time, and the fluid's time in the time loop (the solve and each step's
    # bookkeeping; the solver's set-up before the loop, which quasi-steady flow does not change, apart).
    # Every interval's solve and the quasi-steady ones run in turn in each repeat, so that a slow
    # spell of the machine falls on all of them; the range of the repeats' own ratios beside.
    quasis = (1e-6, 1e-5, 1e-4, 1e-3)
    brinkman: dict[float, list[dict[str, Any]]] = {q: [] for q in (0.0, *quasis)}
    for k in range(args.repeats):
        for q, runs_q in brinkman.items():
            name = "every" if q == 0.0 else f"quasi-{q:g}"
            runs_q.append(run_scene("channelParticles", out / f"brinkman-{name}-{k}",
                                    BRINKMAN + [f"quasi_steady={q}"]))
    every = min(brinkman[0.0], key=lambda r: r["flow_time_s"])
    for q in quasis:
        quasi = min(brinkman[q], key=lambda r: r["flow_time_s"])
        ratio = quasi["flow_time_s"] / every["flow_time_s"]
        each = [a["flow_time_s"] / b["flow_time_s"] for a, b in zip(brinkman[q], brinkman[0.0])]
        change = abs(quasi["coupled_pressure_drop_pa"] / every["coupled_pressure_drop_pa"] - 1)
        target = q == 1e-4
        row(f"quasi_steady {q:g}: flow solve time ({quasi['flow_solves']} of {quasi['flow_intervals']} solved)",
            f"{ratio:.2f}x ({min(each):.2f}-{max(each):.2f}x in turn)", "<= 0.25x" if target else "-",
            ratio <= 0.25 if target else None,
            f"scripts/filtration run channelParticles --set quasi_steady={q:g} (Brinkman cloud)")
        work = quasi["pressure_iterations"] / every["pressure_iterations"]
        row(f"quasi_steady {q:g}: pressure iterations ({quasi['pressure_iterations']} against "
            f"{every['pressure_iterations']})", f"{work:.2f}x", "-", None,
            f"scripts/filtration run channelParticles --set quasi_steady={q:g} (Brinkman cloud)")
        fluid = quasi["fluid_time_s"] / every["fluid_time_s"]
        row(f"quasi_steady {q:g}: fluid time (time loop less coupling, DEM, DEM writes)", f"{fluid:.2f}x",
            "<= 0.25x" if target else "-", fluid <= 0.25 if target else None,
            f"scripts/filtration run channelParticles --set quasi_steady={q:g} (Brinkman cloud)")
        row(f"quasi_steady {q:g}: pressure drop against every interval", f"{change:.1e}",
            "<= 1 %" if target else "-", change <= 0.01 if target else None, "scripts/filtration test -k quasi_steady")
    (out / "ratios.json").write_text(json.dumps(rows, indent=2) + "\n")
    print(f"[bench] {out / 'ratios.json'}")


if __name__ == "__main__":
    main()
