"""Benchmark (opt-in: -m bench): cost of the coupling in a coupled run against the particle count.

channelParticles with 1e3, 1e4 and 1e5 particles (5 um for 1e5, to keep the release region
below 3 % solid): coupling time (locate, sample, exchange, momentum source, deposit) as a
fraction of the coupled run and in ns per particle per coupling, one session.
"""
import pytest

from conftest import run_case


@pytest.mark.bench
def test_coupling_cost_against_particle_count(tmp_path):
    rows = []
    for n, d in ((1000, 1e-5), (10000, 1e-5), (100000, 4e-6)):
        res = run_case("channelParticles", tmp_path / f"n{n}", f"n_particles={n}", f"particle_diameter={d}")
        rows.append((n, res["coupling_time_s"], res["dem_time_s"], res["coupled_run_time_s"],
                     res["coupling_ns_per_particle"], res["max_particle_velocity_error"]))
    print("\nparticles  coupling[s]  DEM[s]  coupled run[s]  coupling fraction  ns/particle/coupling  max u error")
    for n, c, dem, total, ns, err in rows:
        print(f"{n:9d} {c:11.3f} {dem:7.3f} {total:14.3f} {c / total:17.1%} {ns:20.0f} {err:12.2e}")
    # the measured cost must at least scale linearly: ns per particle within a factor 3
    assert max(r[4] for r in rows) < 3 * min(r[4] for r in rows)
