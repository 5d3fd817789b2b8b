"""Running OpenFOAM scenes: case preparation from openfoam_case/, the applications, their outputs.

A scene's case is openfoam_case/common overlaid with openfoam_case/<scene>; its dictionaries read
their numbers from the case's `parameters` file (`#include "$FOAM_CASE/parameters"`), which the
launcher writes from the effective parameters, so a user can edit either.
"""
from __future__ import annotations

import dataclasses
import os
import re
import shutil
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from .errors import RunFailed
from .paths import CASES, FOAM_USER, PathLike
from .progress import foam_time_progress, run_streamed

if TYPE_CHECKING:
    import numpy as np

    from .cases.base import Launch

# run-time environment of the packaged OpenFOAM
FOAM_RUN_ENV = {"WM_PROJECT_DIR": "/usr/share/openfoam", "FOAM_ETC": "/usr/share/openfoam/etc"}
SOLVER = FOAM_USER / "bin" / "filtrationFoam"


def foam_value(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "(" + " ".join(foam_value(v) for v in value) + ")"
    if isinstance(value, float):
        return repr(value)
    return str(value)


# what openfoam_case/common's dictionaries read from the parameters file beside the scene's own:
# the final linear solves to tolerance, one PIMPLE iteration per step, only the last time kept
COMMON_DEFAULTS = {"nOuterCorrectors": 1, "pFinalRelTol": 0, "URelTol": 0, "purgeWrite": 1, "writeFormat": "ascii"}


def prepare_case(scene: str | Sequence[str], out_dir: PathLike, parameters: Mapping[str, object], name: str = "case",
                 common: bool = True) -> Path:
    """Copy the scene's case into out_dir/<name> and write its parameters file. `scene` may be a
    list of scene folders overlaid in order (a scene building on another's mesh and fields);
    common: openfoam_case/common beneath them (the solver's dictionaries)."""
    case = Path(out_dir) / name
    if case.exists():
        shutil.rmtree(case)
    case.mkdir(parents=True)
    for folder in (["common"] if common else []) + ([scene] if isinstance(scene, str) else list(scene)):
        shutil.copytree(CASES / folder, case, dirs_exist_ok=True)
    (case / "case.foam").touch()                     # ParaView's OpenFOAM reader opens this
    values = {**COMMON_DEFAULTS, **parameters} if common else parameters
    lines = [f"{k:24s} {foam_value(v)};" for k, v in values.items()]
    (case / "parameters").write_text(
        "// written by scripts/filtration from the run's effective parameters (SI units)\n"
        + "\n".join(lines) + "\n")
    return case


def read_parameters(case: PathLike) -> dict[str, str]:
    """The case's parameters file as {key: text}."""
    text = (Path(case) / "parameters").read_text()
    return {m.group(1): m.group(2).strip() for m in re.finditer(r"^(\w+)\s+([^;]*);", text, re.M)}


def set_parameters(case: PathLike, updates: Mapping[str, object]) -> None:
    """Change entries of the case's parameters file (between the phases of a scene)."""
    path = Path(case) / "parameters"
    text = path.read_text()
    for key, value in updates.items():
        line = f"{key:24s} {foam_value(value)};"
        text, n = re.subn(rf"^{key}\s+[^;]*;", line, text, flags=re.M)
        if n == 0:
            text += line + "\n"
    path.write_text(text)


def run_app(case: PathLike, app: str, launch: Launch | None = None, args: Sequence[str] = (),
            log: str | None = None) -> Path:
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
    parse = None
    if app == "filtrationFoam":
        times = read_parameters(case)
        start = float(latest_time(case)) if times.get("startFrom") == "latestTime" else 0.0
        parse = foam_time_progress(start, float(times.get("endTime", 0)))
    returncode = run_streamed(cmd, log_path, f"{app} {Path(case).parent.name}", parse,
                              env=dict(os.environ, **FOAM_RUN_ENV))
    if returncode != 0:
        text = log_path.read_text(errors="replace")
        fatal = text[text.find("FOAM FATAL"):] if "FOAM FATAL" in text else text[-1500:]
        message = " ".join(l.strip() for l in fatal.splitlines()[:12] if l.strip())
        raise RunFailed(f"{app} failed (exit {returncode}, log {log_path}): {message}")
    return log_path


# a particle-free flow solve pays on more ranks only from about this many cells per rank: fibreCell
# on 1 and 2 ranks (2026-12-25, `scripts/filtration run fibreCell --np N --set resolution=R`, wall
# with the decomposition and reconstruction): 1088 cells 1.26 against 1.92 s, 4096 cells 2.28
# against 2.29 s, 16384 cells 10.35 against 7.03 s
CLEAN_FLOW_CELLS_PER_RANK = 2000


def mesh_cells(case: PathLike) -> int:
    """The cell count of the case's mesh (the note blockMesh writes in constant/polyMesh/owner)."""
    owner = Path(case) / "constant" / "polyMesh" / "owner"
    with open(owner, errors="replace") as f:
        head = f.read(2000)
    m = re.search(r"nCells:\s*(\d+)", head)
    if not m:
        raise RunFailed(f"{owner}: no nCells in its header note")
    return int(m.group(1))


def run_flow_phase(case: PathLike, launch: Launch, log: str | None = None) -> None:
    """A particle-free flow phase of a coupled scene (the clean flow before the particles, the
    settled flow after them; run_solver), on launch.np ranks only where they pay
    (CLEAN_FLOW_CELLS_PER_RANK), else on 1: the coupled phase decomposes its result either way."""
    cells = mesh_cells(case)
    if launch.np > 1 and cells < CLEAN_FLOW_CELLS_PER_RANK * launch.np:
        print(f"[run] flow phase on 1 rank: {cells} cells, under {CLEAN_FLOW_CELLS_PER_RANK} per rank for "
              f"{launch.np} (the coupled phase runs on {launch.np})", flush=True)
        launch = dataclasses.replace(launch, np=1, hostfile="")
    run_solver(case, launch, log)


def run_solver(case: PathLike, launch: Launch, log: str | None = None) -> None:
    """decomposePar (np > 1), filtrationFoam, reconstructPar (np > 1)."""
    if launch.np > 1:
        run_app(case, "decomposePar", args=["-force", "-latestTime"])
    run_app(case, "filtrationFoam", launch, log=log)
    if launch.np > 1:
        run_app(case, "reconstructPar", args=["-latestTime"])


def read_pressure_drop(case: PathLike) -> list[tuple[float, ...]]:
    """postProcessing/pressureDrop: rows of (time, dp [Pa], superficial velocity [m/s]) of every
    run of the case in time order (one folder per start time; a restart's rows replace those at
    or after its start)."""
    files = sorted(Path(case).glob("postProcessing/pressureDrop/*/pressureDrop.dat"),
                   key=lambda f: float(f.parent.name))
    if not files:
        raise RunFailed(f"no pressure drop written in {case}/postProcessing/pressureDrop")
    rows: list[tuple[float, ...]] = []
    for f in files:
        start = float(f.parent.name)
        rows = [r for r in rows if r[0] <= start]
        for line in f.read_text().splitlines():
            if line and not line.startswith("#"):
                rows.append(tuple(float(x) for x in line.split()))
    return rows


def latest_time(case: PathLike) -> str:
    times = [p.name for p in Path(case).iterdir() if p.is_dir() and re.fullmatch(r"[0-9.eE+-]+", p.name)]
    return max(times, key=float)


VECTOR = re.compile(r"\(\s*([^\s()]+)\s+([^\s()]+)\s+([^\s()]+)\s*\)")


def coupling_times(log: str) -> dict[str, float]:
    """The coupling hook's timing lines of a coupled solver log (text): coupling (exchange and
    feedback, the deposit field's rebuilds included), DEM and the deposit field [s], ns per particle
    per coupling, the solver's last ExecutionTime (the coupled run) [s], the flow solve's wall time
    [s], the time loop's wall time, the DEM state's writes in it (restart and particle dumps) and of
    it the fluid's (less coupling, DEM and those writes) [s], the intervals whose momentum sources
    the DEM summed on every rank (docs/coupling.md), and the
    coupling's bytes and messages to other ranks per interval (the largest rank's); {} without them."""
    m = re.search(r"coupling time: exchange\+feedback (\S+) s, DEM (\S+) s, (\S+) ns per particle per coupling"
                  r"(?:, deposit field (\S+) s)?", log)
    if not m:
        return {}
    elapsed = re.findall(r"^ExecutionTime = (\S+) s", log, re.M)
    flow = re.search(r"^flow solve time: (\S+) s in (\d+) solved steps", log, re.M)
    loop = re.search(r"^time loop: (\S+) s", log, re.M)
    writes = re.search(r"^writes: fields \S+ s, DEM state (\S+) s", log, re.M)
    dem_writes = float(writes.group(1)) if writes else 0.0
    folded = re.search(r"^momentum sources folded into the DEM in (\d+) of \d+ intervals", log, re.M)
    volume = re.search(r"coupling exchange: (\S+) bytes, (\S+) messages per rank per interval \(largest rank\), "
                       r"(\d+) exchanges", log)
    return {"coupling_time_s": float(m.group(1)), "dem_time_s": float(m.group(2)),
            "coupling_ns_per_particle": float(m.group(3)),
            "deposit_time_s": float(m.group(4)) if m.group(4) else 0.0,
            "coupled_run_time_s": float(elapsed[-1]) if elapsed else float("nan"),
            **({"flow_time_s": float(flow.group(1))} if flow else {}),
            **({"time_loop_s": float(loop.group(1)), "dem_write_time_s": dem_writes,
                "fluid_time_s": float(loop.group(1)) - float(m.group(1)) - float(m.group(2)) - dem_writes}
               if loop else {}),
            **({"folded_intervals": int(folded.group(1))} if folded else {}),
            **({"coupling_bytes_per_interval": float(volume.group(1)),
                "coupling_messages_per_interval": float(volume.group(2)),
                "coupling_exchanges_per_interval": int(volume.group(3))} if volume else {})}


def read_internal_field(case: PathLike, name: str, time: str | None = None) -> list:
    """Internal field of an ASCII volField: a list of floats, or of (x, y, z) tuples."""
    time = time or latest_time(case)
    path = Path(case) / time / name
    text = path.read_text()
    m = re.search(r"internalField\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(", text)
    if not m:
        raise RunFailed(f"{path}: no nonuniform ASCII internalField")
    return _read_list(path, text, m)


def write_internal_field(case: PathLike, name: str, values: Sequence | np.ndarray, time: str = "0") -> None:
    """Set the internal field of an ASCII volScalarField or volVectorField (a uniform one, as the
    case templates write it) to one value (a float, or (x, y, z)) per cell: an initial field such
    as a warm start, or a geometry field."""
    path = Path(case) / time / name
    text = path.read_text()
    m = re.search(r"internalField\s+uniform\s+(\([^)]*\)|[^;\s]+)\s*;", text)
    if not m:
        raise RunFailed(f"{path}: no uniform internalField to replace")
    if m.group(1).startswith("("):
        kind, body = "vector", "\n".join(f"({v[0]!r} {v[1]!r} {v[2]!r})" for v in values)
    else:
        kind, body = "scalar", "\n".join(repr(float(v)) for v in values)
    path.write_text(text[:m.start()] + f"internalField nonuniform List<{kind}> {len(values)}\n(\n{body}\n);"
                    + text[m.end():])


def read_patch_field(case: PathLike, name: str, patch: str, time: str | None = None) -> list:
    """Values of an ASCII field on one boundary patch (a list of floats or of (x, y, z) tuples)."""
    time = time or latest_time(case)
    path = Path(case) / time / name
    text = path.read_text()
    block = re.search(rf"\n\s*{patch}\s*\{{", text[text.find("boundaryField"):])
    if not block:
        raise RunFailed(f"{path}: no patch '{patch}' in boundaryField")
    start = text.find("boundaryField") + block.end()
    m = re.compile(r"value\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(").search(text, start)
    if not m or "}" in text[start:m.start()]:
        raise RunFailed(f"{path}: patch '{patch}' has no nonuniform ASCII value")
    return _read_list(path, text, m)


def read_faces(case: PathLike) -> list[list[tuple[float, ...]]]:
    """Every face of the ASCII mesh in constant/polyMesh as the list of its points (x, y, z)."""
    mesh = Path(case) / "constant" / "polyMesh"

    def body(name: str) -> str:                      # the file after its FoamFile header
        text = (mesh / name).read_text()
        return text[text.find("}", text.find("FoamFile")) + 1:]

    points = [tuple(float(c) for c in v.groups()) for v in VECTOR.finditer(body("points"))]
    return [[points[int(i)] for i in f.split()] for f in re.findall(r"\d+\(([\d\s]+)\)", body("faces"))]


def read_patch_faces(case: PathLike, patch: str) -> list[list[tuple[float, ...]]]:
    """The faces of a boundary patch as lists of their points, in patch order (e.g. to weight a
    release by a patch field's face values)."""
    boundary_file = Path(case) / "constant" / "polyMesh" / "boundary"
    m = re.search(rf"\n\s*{patch}\s*\{{([^}}]*)\}}", boundary_file.read_text())
    if not m:
        raise RunFailed(f"{boundary_file}: no patch '{patch}'")
    n = int(re.search(r"nFaces\s+(\d+);", m.group(1)).group(1))
    start = int(re.search(r"startFace\s+(\d+);", m.group(1)).group(1))
    faces = read_faces(case)
    if len(faces) < start + n:
        raise RunFailed(f"{boundary_file.parent / 'faces'}: fewer faces than patch '{patch}' needs "
                        "(ASCII mesh expected)")
    return faces[start:start + n]


def _read_list(path: Path, text: str, m: re.Match[str]) -> list:
    n, start = int(m.group(2)), m.end()
    values: list[float | tuple[float, ...]]
    if m.group(1) == "scalar":
        values = [float(v.rstrip(");")) for v in text[start:].split(None, n)[:n]]   # short lists sit on one line
    else:
        values = []
        for v in VECTOR.finditer(text, start):
            values.append(tuple(float(c) for c in v.groups()))
            if len(values) == n:
                break
    if len(values) != n:
        raise RunFailed(f"{path}: read {len(values)} of {n} values")
    return values
