"""Shared test helpers: the launcher as users run it, and a reference-vs-measured check table."""
import contextlib
import fcntl
import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "scripts"))
LAUNCHER = REPO / "scripts" / "filtration"
MPI_LOCK = REPO / "build" / "tests" / "mpi.lock"          # see one_parallel_run_at_a_time

_CHECKS = []


@pytest.hookimpl(tryfirst=True)
def pytest_cmdline_main(config):
    # benchmarks time themselves against each other within one run: one at a time, in one process
    # (the default run hands tests to two xdist workers, tests/pytest.ini)
    expr = config.option.markexpr
    if "bench" in expr and "not bench" not in expr:
        config.option.numprocesses = 0


@contextlib.contextmanager
def one_parallel_run_at_a_time(args):
    """A run on several ranks holds an exclusive lock shared by the xdist workers: two 2-rank jobs
    at once put 4 busy-polling MPI ranks on the 2 cores, which slowed each 5-10x (measured: the
    fibreMat pair 264 s against 26 s alone)."""
    parallel = any(a == "--hostfile" for a in args) or ("--np" in args and args[args.index("--np") + 1] != "1")
    if not parallel:
        yield
        return
    MPI_LOCK.parent.mkdir(parents=True, exist_ok=True)
    with open(MPI_LOCK, "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def run_launcher(*args, timeout=600):
    """scripts/filtration ARGS as a subprocess; returns CompletedProcess (text). The results.json of
    a successful `run` is checked against its scene's declared outputs (the JSON Schema)."""
    with one_parallel_run_at_a_time(list(map(str, args))):
        res = subprocess.run([sys.executable, str(LAUNCHER), *map(str, args)], capture_output=True, errors="replace",
                             text=True, timeout=timeout, cwd=REPO)
    args = list(map(str, args))
    if args[:1] == ["run"] and res.returncode == 0 and "--out" in args:
        assert_results_valid(Path(args[args.index("--out") + 1]) / "results.json")
    return res


def assert_results_valid(path):
    """Fail naming each key of results.json that its scene's declared outputs do not allow."""
    from filtration_tools import cases, outputs
    results = json.loads(Path(path).read_text())
    errors = outputs.validation_errors(cases.get(results["case"]), results)
    assert not errors, f"{path} breaks the output contract of {results['case']}:\n" + "\n".join(errors)


def rerun_with_allrun(folder, copy, timeout=600):
    """Copy a run folder and re-run the copy with its Allrun (no launcher); its results.json."""
    import shutil
    shutil.copytree(folder, copy, symlinks=True)
    res = subprocess.run([str(Path(copy) / "Allrun")], capture_output=True, text=True, errors="replace",
                         timeout=timeout)
    assert res.returncode == 0, f"Allrun failed:\n{res.stdout}\n{res.stderr}"
    return json.loads((Path(copy) / "results.json").read_text())


def assert_same_results(recorded, rerun, recorded_dir, rerun_dir, ignore=()):
    """Every output of the recorded run but the measured costs (outputs.Output.cost), the
    provenance and the keys in ignore (e.g. np for a run on more ranks) is the re-run's, to the
    bit: the same inputs through the same binaries. Paths are compared with the folder's own path
    taken out."""
    from filtration_tools import cases, outputs
    costs = {o.name for o in outputs.declared(cases.get(recorded["case"])) if o.cost} | {"provenance", *ignore}

    def neutral(value, folder):
        return json.loads(json.dumps(value).replace(str(Path(folder).resolve()), "@RUN@"))

    differ = [k for k in set(recorded) | set(rerun) if k not in costs
              and neutral(recorded.get(k), recorded_dir) != neutral(rerun.get(k), rerun_dir)]
    assert not differ, "the re-run differs in " + ", ".join(
        f"{k}: {str(recorded.get(k))[:80]} vs {str(rerun.get(k))[:80]}" for k in sorted(differ))


def run_case(case, out, *sets, np=1, timeout=600):
    """Run a scene; fail with the launcher's output if it fails; return results.json."""
    args = ["run", case, "--out", out, "--np", np]
    for s in sets:
        args += ["--set", s]
    res = run_launcher(*args, timeout=timeout)
    assert res.returncode == 0, f"run failed:\n{res.stdout}\n{res.stderr}"
    return json.loads((Path(out) / "results.json").read_text())


class Check:
    """Assert |measured - reference| <= tol (absolute) and record the row for the summary table."""

    def __init__(self, node):
        self.node = node
        self.t0 = time.perf_counter()

    def __call__(self, name, reference, measured, tol, rel=False):
        err = abs(measured - reference)
        rel_err = err / abs(reference) if reference else float("nan")
        limit = tol * abs(reference) if rel else tol
        row = (self.node.nodeid.split("::")[-1], str(name), float(reference), float(measured), float(rel_err),
               float(limit), time.perf_counter() - self.t0)  # plain floats: xdist serialises the row
        # carried by the test's report, so that the table also gathers the rows of xdist workers
        self.node.user_properties.append(("check", row))
        print(f"{name}: reference {reference:.10g}, measured {measured:.10g}, "
              f"rel. error {rel_err:.3e}, tolerance {limit:.3e}, time {row[-1]:.2f} s")
        assert err <= limit, f"{name}: |{measured} - {reference}| = {err:.3e} > {limit:.3e}"


@pytest.fixture
def check(request):
    return Check(request.node)


def pytest_runtest_logreport(report):
    if report.when == "call":
        _CHECKS.extend(tuple(row) for key, row in report.user_properties if key == "check")


def pytest_terminal_summary(terminalreporter):
    if not _CHECKS:
        return
    tr = terminalreporter
    tr.section("reference vs measured")
    tr.write_line(f"{'test':38s} {'quantity':40s} {'reference':>13s} {'measured':>13s} "
                  f"{'rel.err':>9s} {'tol(abs)':>9s} {'time/s':>7s}")
    for test, name, ref, meas, rel, lim, t in _CHECKS:
        tr.write_line(f"{test[:38]:38s} {name[:40]:40s} {ref:13.6g} {meas:13.6g} {rel:9.2e} {lim:9.2e} {t:7.2f}")


def run_deck(tmp_path, text, report=(), np=1, timeout=300):
    """Run a LIGGGHTS deck text through the DEM driver (plugin loaded).

    Returns (exit code, combined output, {variable: value} for the names in report).
    """
    from filtration_tools.cases.base import Launch
    from filtration_tools.paths import DEM_DRIVER

    tmp_path.mkdir(parents=True, exist_ok=True)
    deck = tmp_path / "in.test"
    deck.write_text(text)
    results = tmp_path / "report.json"
    cmd = Launch(np).mpi_prefix() + [str(DEM_DRIVER), "-in", str(deck), "-log", "none"]
    if report:
        cmd += ["-report", ",".join(report), "-results", str(results)]
    with one_parallel_run_at_a_time(["--np", str(np)]):
        res = subprocess.run(cmd, capture_output=True, text=True, errors="replace", cwd=tmp_path, timeout=timeout)
    values = json.loads(results.read_text()) if report and results.exists() else {}
    return res.returncode, res.stdout + res.stderr, values


def deck_header(ntypes=2, boundary="f f f", half_size=1e-3, neighbor=None):
    """The opening of every test deck: granular atoms in SI units in a cube [-h, h]^3."""
    h = half_size
    lines = ["atom_style granular", "atom_modify map array sort 0 0.0", f"boundary {boundary}", "newton off",
             "communicate single vel yes", "units si", f"region box block {-h} {h} {-h} {h} {-h} {h} units box",
             f"create_box {ntypes} box"]
    if neighbor:
        lines += [f"neighbor {neighbor} bin", "neigh_modify delay 0"]
    return "\n".join(lines) + "\n"


# A one-particle deck: walls and particles of the plugin's impulse model; {wall} and {extra} filled in.
SINGLE_PARTICLE_DECK = deck_header() + """fix m1 all property/global elasticity peratomtypepair 2 {E} {E} {E} {E}
fix state all filtration/state
fix wall all wall/gran model impulse tangential off {cohesion} primitive type 2 {wall}
{extra}
create_atoms 1 single {x} {y} {z} units box
set atom 1 diameter {d} density 2500
velocity all set {vx} {vy} {vz} units box
pair_style none
fix integrate all nve/sphere
timestep {dt}
run {steps}
variable vx equal vx[1]
variable vy equal vy[1]
variable vz equal vz[1]
variable px equal x[1]
variable py equal y[1]
variable pz equal z[1]
"""
