"""Coupling interval and DEM step of a coupled scene, chosen from its clean flow (fibreArray, fibreMat).

The coupling interval is at most the scene's `sample_interval` and at most `particle_cfl` over the
clean flow's Courant rate, max over cells of 0.5 sum_f |phi_f| / V (sum_i |u_i| / h_i on a hex; the
figure the coupling plan refuses above 0.5, blind to a 2D slab's depth). The DEM step is at most
STEP_IN_RADII particle radii at the clean flow's top speed, a whole number of them per interval.
COUPLED_TIMING_OUTPUTS declares the other end, where a coupled run's time went (foam.coupling_times).
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..foam import read_internal_field, run_app
from ..outputs import cost, integer, number
from ..params import Param
from ..paths import PathLike

STEP_IN_RADII = 0.5

PARTICLE_CFL = Param("particle_cfl", 0.4, "1", "largest Courant number of the clean flow per coupling "
                     "interval, cells a particle crosses (the coupling refuses above 0.5)",
                     lo=0.0, hi=0.5, lo_open=True)


def clean_flow_rates(case: PathLike, time: str) -> tuple[float, float]:
    """(max over cells of 0.5 sum_f |phi_f| / V [1/s], max |u| [m/s]) of an ASCII time folder."""
    run_app(case, "postProcess", args=["-func", "CourantNo", "-time", time])
    folder = Path(case) / time
    text = (folder / "uniform" / "time").read_text()
    delta_t = float(text.split("deltaT", 1)[1].split(";", 1)[0])   # the Courant number's own step
    rate = max(read_internal_field(case, "Co", time)) / delta_t
    (folder / "Co").unlink()                                         # not a field of the solver
    top = max(math.sqrt(u * u + v * v + w * w) for u, v, w in read_internal_field(case, "U", time))
    return rate, top


def coupling_timing(e: Mapping[str, Any], rate: float, top_speed: float) -> dict[str, float]:
    """Coupling interval, DEM step and the interval counts of the run (frames, series rows)."""
    interval = min(e["sample_interval"], e["particle_cfl"] / rate)
    dem_max = STEP_IN_RADII * 0.5 * e["particle_diameter"] / max(top_speed, e["U"])
    steps = max(1, math.ceil(interval / dem_max * (1 - 1e-9)))
    transit = e["transit_time"] / interval
    return {"clean_courant_rate": rate, "clean_max_speed": top_speed, "coupling_interval": interval,
            "coupling_steps": steps, "dem_dt": interval / steps, "intervals": math.ceil(e["end_time"] / interval),
            "frame_intervals": max(1, round(transit / e["frames"])), "series_intervals": max(1, round(transit / 200))}


# the keys of foam.coupling_times, from the coupling hook's timing line at the end of a coupled log
# (channelParticles; plugging sums all but coupling_ns_per_particle over the logs of a resumed run)
TIMING_LINE = "the coupled log has the coupling hook's timing line (a coupled run that finished)"
COUPLED_TIMING_OUTPUTS = [
    cost("coupling_time_s", "s", "wall time of the coupling's exchange and momentum feedback, the deposit "
         "field's rebuilds included (master rank)", TIMING_LINE),
    cost("dem_time_s", "s", "wall time of the DEM steps (master rank)", TIMING_LINE),
    cost("coupling_ns_per_particle", "ns", "coupling_time_s per particle per coupling interval", TIMING_LINE),
    cost("deposit_time_s", "s", "of coupling_time_s, the deposit field's (0 where the log does not give it)",
           TIMING_LINE),
    number("coupling_bytes_per_interval", "B", "bytes the coupling sends to other ranks per coupling interval "
           "(records and the counts' all-to-all; the largest rank's; 0 on one rank): its communication volume",
           TIMING_LINE),
    number("coupling_messages_per_interval", "1", "messages the coupling sends to other ranks per interval (the "
           "largest rank's)", TIMING_LINE),
    integer("coupling_exchanges_per_interval", "exchanges between ranks per interval (each an all-to-all of counts "
            "and the records)", TIMING_LINE),
    integer("folded_intervals", "coupling intervals whose momentum sources the DEM summed per cell in its last "
            "half kick on every rank (docs/coupling.md; the others: the coupler's own pass)", TIMING_LINE),
    cost("flow_time_s", "s", "wall time of the flow solve itself (the PIMPLE loop; master rank): what quasi_steady "
         "saves", TIMING_LINE),
    cost("time_loop_s", "s", "wall time of the coupled solver's time loop, its set-up excluded (master rank)",
         TIMING_LINE),
    cost("dem_write_time_s", "s", "of time_loop_s, the DEM state's writes at the written times (LIGGGHTS "
         "write_restart and the particle dumps; master rank); 0 where the log does not give it", TIMING_LINE),
    cost("fluid_time_s", "s", "time_loop_s less coupling_time_s, dem_time_s and dem_write_time_s: the flow solve "
         "and each step's bookkeeping (pressure drop, field writes), what quasi_steady saves of the run",
         TIMING_LINE),
    cost("coupled_run_time_s", "s", "the coupled solver's last ExecutionTime (CPU time of the master rank); "
         "null without one", TIMING_LINE),
]
