"""Running OpenFOAM scenes: case preparation from openfoam_case/, the applications, their outputs.

A scene's case is openfoam_case/common overlaid with openfoam_case/<scene>; its dictionaries read
their numbers from the case's `parameters` file (`#include "$FOAM_CASE/parameters"`), which the
launcher writes from the effective parameters, so a user can edit either.
"""
import os
import re
import shutil
import subprocess
from pathlib import Path

from ..paths import CASES, FOAM_USER
from .base import RunFailed

# run-time environment of the packaged OpenFOAM (DESIGN 3.7)
FOAM_RUN_ENV = {"WM_PROJECT_DIR": "/usr/share/openfoam", "FOAM_ETC": "/usr/share/openfoam/etc"}
SOLVER = FOAM_USER / "bin" / "filtrationFoam"


def foam_value(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "(" + " ".join(foam_value(v) for v in value) + ")"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def prepare_case(scene, out_dir, parameters):
    """Copy the scene's case into out_dir/case and write its parameters file."""
    case = Path(out_dir) / "case"
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(CASES / "common", case)
    shutil.copytree(CASES / scene, case, dirs_exist_ok=True)
    lines = [f"{k:24s} {foam_value(v)};" for k, v in parameters.items()]
    (case / "parameters").write_text(
        "// written by scripts/filtration from the run's effective parameters (SI units)\n"
        + "\n".join(lines) + "\n")
    return case


def run_app(case, app, launch=None, args=(), log=None):
    """Run an OpenFOAM application in the case; parallel when launch.np > 1 (after decomposePar)."""
    parallel = launch is not None and launch.np > 1
    exe = str(SOLVER) if app == "filtrationFoam" else app
    cmd = [exe, "-case", str(case), *args]
    if parallel:
        prefix = launch.mpi_prefix()
        for key in FOAM_RUN_ENV:
            prefix += ["-x", key]
        cmd = prefix + cmd + ["-parallel"]
    log_path = Path(case) / f"log.{log or app}"
    with open(log_path, "w") as f:
        res = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, env=dict(os.environ, **FOAM_RUN_ENV))
    if res.returncode != 0:
        text = log_path.read_text(errors="replace")
        fatal = text[text.find("FOAM FATAL"):] if "FOAM FATAL" in text else text[-1500:]
        message = " ".join(l.strip() for l in fatal.splitlines()[:12] if l.strip())
        raise RunFailed(f"{app} failed (exit {res.returncode}, log {log_path}): {message}")
    return log_path


def run_solver(case, launch, log=None):
    """decomposePar (np > 1), filtrationFoam, reconstructPar (np > 1)."""
    if launch.np > 1:
        run_app(case, "decomposePar", args=["-force", "-latestTime"])
    run_app(case, "filtrationFoam", launch, log=log)
    if launch.np > 1:
        run_app(case, "reconstructPar", args=["-latestTime"])


def read_pressure_drop(case):
    """postProcessing/pressureDrop: rows of (time, dp [Pa], superficial velocity [m/s])."""
    files = sorted(Path(case).glob("postProcessing/pressureDrop/*/pressureDrop.dat"))
    if not files:
        raise RunFailed(f"no pressure drop written in {case}/postProcessing/pressureDrop")
    rows = []
    for line in files[-1].read_text().splitlines():
        if line and not line.startswith("#"):
            rows.append(tuple(float(x) for x in line.split()))
    return rows


def latest_time(case):
    times = [p.name for p in Path(case).iterdir() if p.is_dir() and re.fullmatch(r"[0-9.eE+-]+", p.name)]
    return max(times, key=float)


VECTOR = re.compile(r"\(\s*([^\s()]+)\s+([^\s()]+)\s+([^\s()]+)\s*\)")


def read_internal_field(case, name, time=None):
    """Internal field of an ASCII volField: a list of floats, or of (x, y, z) tuples."""
    time = time or latest_time(case)
    path = Path(case) / time / name
    text = path.read_text()
    m = re.search(r"internalField\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(", text)
    if not m:
        raise RunFailed(f"{path}: no nonuniform ASCII internalField")
    n, start = int(m.group(2)), m.end()
    if m.group(1) == "scalar":
        values = [float(v) for v in text[start:].split(None, n)[:n]]
    else:
        values = []
        for v in VECTOR.finditer(text, start):
            values.append(tuple(float(c) for c in v.groups()))
            if len(values) == n:
                break
    if len(values) != n:
        raise RunFailed(f"{path}: read {len(values)} of {n} values")
    return values
