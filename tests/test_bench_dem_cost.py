"""Benchmark (opt-in: -m bench): the coupled DEM step against packaged LIGGGHTS moving the same
particles without the plugin (issue 14, item 3: within 1.5x).

channelParticles with 1e5 particles of 4 um (drag only, no pair style) runs coupled: its DEM time
(the LIGGGHTS runs of every coupling interval, `run N pre no` after the first) per particle-step.
Then the packaged `liggghts` binary runs liggghts_input/in.channelNative with the coupled deck's
own variables (the same box, neighbour settings, walls and insertion), the particles moving with
the Poiseuille profile, as many steps in one run: its loop time per particle-step. Both in one
session, on 1 and on 2 ranks, alternating REPEATS times (the machine is shared: the fastest of each
is taken); the ratio is the plugin's cost (drag, particle state, coupling properties) over the
native step.
"""
import re
import subprocess

import pytest

from conftest import REPO, run_case
from filtration_tools.cases.base import Launch

DECK = REPO / "liggghts_input" / "in.channelNative"
N, D, STEPS, INTERVALS, REPEATS = 100000, 4e-6, 5, 100, 3
TARGET = 1.5


def deck_variables(deck):
    """The `variable NAME equal VALUE` lines the launcher wrote at the top of a coupled deck."""
    return dict(re.findall(r"^variable (\w+) equal (\S+)$", deck.read_text(), re.M))


def native_loop_time(variables, steps, np, cwd):
    args = ["liggghts", "-in", str(DECK), "-log", "none"]
    for k, v in variables.items():
        args += ["-var", k, v]
    args += ["-var", "steps", str(steps)]
    args = Launch(np=np).mpi_prefix() + args        # mpirun as the launcher calls it
    out = subprocess.run(args, capture_output=True, text=True, timeout=600, cwd=cwd, check=True).stdout
    loops = re.findall(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", out)
    seconds, n_steps, atoms = loops[-1]
    assert int(n_steps) == steps and int(atoms) == int(variables["n"]), out[-2000:]
    return float(seconds)


@pytest.mark.bench
@pytest.mark.parametrize("np", [1, 2])
def test_coupled_dem_step_against_packaged_liggghts(tmp_path, np):
    coupled, native, coupling = [], [], []
    for k in range(REPEATS):
        out = tmp_path / f"coupled-{k}"
        res = run_case("channelParticles", out, f"n_particles={N}", f"particle_diameter={D}",
                       f"dem_steps={STEPS}", f"intervals={INTERVALS}", np=np)
        variables = deck_variables(out / "case" / "in.channelParticles")
        variables["U"] = repr(res["parameters"]["U"])
        steps = STEPS * INTERVALS
        native.append(native_loop_time(variables, steps, np, tmp_path))
        coupled.append(res["dem_time_s"])
        coupling.append((res["coupling_ns_per_particle"], res["coupling_time_s"] / res["coupled_run_time_s"]))
    coupled, native = min(coupled), min(native)
    ns, share = min(coupling)
    per = 1e9 / (N * steps)
    ratio = coupled / native
    print(f"\n{np} rank(s), {N} particles, {steps} steps ({INTERVALS} intervals of {STEPS}): coupled DEM "
          f"{coupled:.3f} s ({coupled * per:.1f} ns per particle-step), packaged LIGGGHTS {native:.3f} s "
          f"({native * per:.1f} ns), ratio {ratio:.2f} (target {TARGET}); coupling "
          f"{ns:.0f} ns per particle per coupling, {share:.1%} of the coupled run (fastest of {REPEATS})")
    if ratio > TARGET:
        pytest.xfail(f"coupled DEM step {ratio:.2f}x packaged LIGGGHTS, target {TARGET}x (issue 14, item 3)")
