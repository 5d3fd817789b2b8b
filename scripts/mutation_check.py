#!/usr/bin/env python3
"""Mutation check (docs/testing.md): break one mechanism at a time on purpose, rebuild, run the tests
and report which ones catch it. A mutation no test catches is a hole in the suite.

    .venv/bin/python scripts/mutation_check.py [--only NAME ...] [--full] [--out DIR]

Each mutation is one exact text edit of one source file (it must match exactly once, or the check
stops: the code moved and the table below needs updating). The file is restored after its run, also
on an error or Ctrl-C, and the build is brought back up to date at the end.

Without --full each mutation runs the C++ unit tests (ctest, each GoogleTest case by name) and the
pytest files listed for it: the tests aimed at the mechanism and the scene tests that use it. With
--full it runs the whole default suite for each (about 20 min each on 2 cores). Writes
DIR/mutations.json and DIR/mutations.md (default build/mutation).
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
VENV_PY = REPO / ".venv" / "bin" / "python"
CTEST_DIR = REPO / "build" / "cmake"


@dataclass
class Mutation:
    name: str
    path: str  # relative to the repository
    old: str
    new: str
    tests: list[str] = field(default_factory=list)  # pytest node ids or files


MUTATIONS = [
    Mutation("impulse law without (1 + E)", "src/liggghts/contact_set_iterate.cpp",
             "Au - (1.0 + c.elasticity) * std::max(u0, 0.0) * e", "Au - std::max(u0, 0.0) * e",
             ["tests/test_contact_model.py", "tests/test_plugin.py", "tests/test_channel_fibre.py",
              "tests/test_agglomeration.py"]),
    Mutation("face coefficient interp(rAU) back", "src/openfoam/filtrationFoam/pEqn.H",
             'surfaceScalarField rAUf("rAUf", 1.0/Af);', 'surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));',
             ["tests/test_porous_solver.py", "tests/test_deposit_layer.py", "tests/test_sphere_bed.py",
              "tests/test_fibre_array.py"]),
    Mutation("friction sign", "src/liggghts/contact_set_iterate.cpp",
             "trial[d] = c.T[d] - omega * meff * (rel[d] - rn * c.n[d]);",
             "trial[d] = c.T[d] + omega * meff * (rel[d] - rn * c.n[d]);",
             ["tests/test_contact_model.py", "tests/test_fibre_adhesion.py", "tests/test_blow_off.py",
              "tests/test_single_fibre.py", "tests/test_agglomeration.py"]),
    Mutation("Stokes law x1.1", "src/liggghts/fix_filtration_drag.h",
             "Filtration::DragLaw::none ? 0.0 : 3.0 * M_PI * mu * d; }",
             "Filtration::DragLaw::none ? 0.0 : 1.1 * 3.0 * M_PI * mu * d; }",
             ["tests/test_drag.py", "tests/test_drag_regimes.py", "tests/test_coupled.py",
              "tests/test_single_fibre.py", "tests/test_channel_fibre.py"]),
    Mutation("ghost states communicated after the forces", "src/liggghts/fix_filtration_state.cpp",
             "if (ghostsRead && (neighbor->ago == 0 || !ghostsCurrent)) state->do_forward_comm();\n"
             "  ghostsCurrent = true;\n}",
             "ghostsCurrent = true;\n}",
             ["tests/test_fibre_array.py", "tests/test_contact_model.py", "tests/test_agglomeration.py",
              "tests/test_filter_medium.py"]),
    Mutation("auxiliary-point area 4/3 pi r^2 / M", "coupling/core/auxiliary_points.h",
             "const double area = 4.0 * M_PI * r * r / normals.size();",
             "const double area = 4.0 / 3.0 * M_PI * r * r / normals.size();",
             ["tests/test_pressure_force.py", "tests/test_coupled.py", "tests/test_fibre_array.py"]),
    Mutation("first run's coupling samples lost", "coupling/dem_host.cpp",
             "  if (!lmp_->update->first_update) setUpFirstRun();\n", "",
             ["tests/test_single_fibre.py"]),
    Mutation("hold's momentum booked as fluid impulse", "src/liggghts/fix_filtration_state.cpp",
             "  if (drag) drag->beforeHold(i);\n", "",
             ["tests/test_cpp_units.py", "tests/test_coupled.py"]),
    Mutation("Kozeny-Carman 150 for 180", "src/openfoam/filtrationFoam/darcyResistance.C",
             'tR.ref() = 180*nu*sqr(phi)/', 'tR.ref() = 150*nu*sqr(phi)/',
             ["tests/test_porous_solver.py", "tests/test_deposit_layer.py", "tests/test_sphere_bed.py",
              "tests/test_filter_medium.py"]),
]


def build() -> None:
    subprocess.run([str(REPO / "scripts" / "filtration"), "setup"], cwd=REPO, check=True)


def ctest_failures() -> list[str]:
    """Names of the failing ctest tests (one per GoogleTest case)."""
    junit = CTEST_DIR / "mutation-ctest.xml"
    subprocess.run(["ctest", "--output-junit", str(junit)], cwd=CTEST_DIR, capture_output=True)
    failed = [c.get("name", "") for c in ET.parse(junit).getroot().iter("testcase")
              if c.get("status") == "fail" or c.find("failure") is not None]
    junit.unlink()
    return [f"ctest {name}" for name in failed]


def pytest_failures(tests: list[str], out: Path) -> list[str]:
    junit = out / "pytest.xml"
    cmd = [str(VENV_PY), "-m", "pytest", *tests, "-q", f"--junitxml={junit}"]
    subprocess.run(cmd, cwd=REPO)
    failed = []
    for case in ET.parse(junit).getroot().iter("testcase"):
        if case.find("failure") is not None or case.find("error") is not None:
            failed.append(f"{case.get('classname')}::{case.get('name')}")
    junit.unlink()
    return failed


def problem(m: Mutation) -> str | None:
    """Why the mutation no longer applies to the tree (None: it does); tests/test_mutation_check.py."""
    text = (REPO / m.path).read_text()
    if text.count(m.old) != 1:
        return f"mutation '{m.name}': the text to change occurs {text.count(m.old)} times in {m.path} (expected once)"
    missing = [t for t in m.tests if not (REPO / t.split("::")[0]).exists()]
    return f"mutation '{m.name}': no test file {', '.join(missing)}" if missing else None


def run_one(m: Mutation, full: bool, out: Path) -> dict[str, object]:
    path = REPO / m.path
    if why := problem(m):
        raise SystemExit(f"{why}; update scripts/mutation_check.py")
    original = path.read_text()
    start = time.time()
    try:
        path.write_text(original.replace(m.old, m.new))
        build()
        caught = ctest_failures()
        caught += pytest_failures(["tests"] if full else m.tests, out)
    finally:
        path.write_text(original)
    return {"mutation": m.name, "file": m.path, "tests": "default suite" if full else m.tests,
            "caught_by": caught, "seconds": round(time.time() - start, 1)}


def markdown(rows: list[dict[str, object]]) -> str:
    lines = ["| mutation | file | caught by | time |", "|---|---|---|---|"]
    for r in rows:
        caught = "<br>".join(r["caught_by"]) or "**not caught**"
        lines.append(f"| {r['mutation']} | `{r['file']}` | {caught} | {r['seconds']:.0f} s |")
    return "\n".join(lines) + "\n"


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--only", nargs="*", default=[], help="mutation names (substrings) to run")
    p.add_argument("--full", action="store_true", help="the whole default suite for each mutation")
    p.add_argument("--out", default=str(REPO / "build" / "mutation"))
    args = p.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    chosen = [m for m in MUTATIONS if not args.only or any(s in m.name for s in args.only)]
    rows = []
    try:
        for m in chosen:
            print(f"[mutation] {m.name}: {m.path}", flush=True)
            rows.append(run_one(m, args.full, out))
            print(f"[mutation] {m.name}: caught by {len(rows[-1]['caught_by'])} tests", flush=True)
            (out / "mutations.json").write_text(json.dumps(rows, indent=1))
    finally:
        build()  # the unmutated tree, built again
    (out / "mutations.md").write_text(markdown(rows))
    print(markdown(rows))
    return 0 if all(r["caught_by"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
