"""The memo's Figure-18 run from Python: height, lateral motion and tilt against time.

    PYTHONPATH=build/python python3 examples/python/simulate_fig18.py [--quick] [--out FILE]
"""
import argparse

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import beamrider as br  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--quick", action="store_true", help="10 s instead of the case's 100 s")
ap.add_argument("--out", default="fig18.png", help="the figure (PNG)")
args = ap.parse_args()

p = br.Params.case("fig18")
if args.quick:
    p["final_time"] = 10
sim = br.simulate(p, progress=lambda t, tf: print(f"\r{t:6.1f} of {tf:g} s", end=""))
print(f"\n{sim}")

fig, ax = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
ax[0].plot(sim.t, sim["cm_z_m"] * 100)
ax[0].set_ylabel("vehicle CM z (cm)")
ax[1].plot(sim.t, sim["cm_x_m"] * 100, label="x")
ax[1].plot(sim.t, sim["cm_y_m"] * 100, label="y")
ax[1].set_ylabel("vehicle CM (cm)")
ax[1].legend()
ax[2].plot(sim.t, sim["tilt_deg"])
ax[2].set_ylabel("tilt (deg)")
ax[2].set_xlabel("time (s)")
fig.suptitle(f"fig18: {sim.status}, t_end = {sim.t_end:g} s")
fig.tight_layout()
fig.savefig(args.out, dpi=100)
print(f"wrote {args.out}")
