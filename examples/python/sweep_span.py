"""A sweep of the reflector's span at P*: growth rates of the linearised modes, with the
stable windows shaded.

    PYTHONPATH=build/python python3 examples/python/sweep_span.py [--quick] [--out FILE]
"""
import argparse

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import beamrider as br  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--quick", action="store_true", help="steps of 5 mm instead of 1 mm")
ap.add_argument("--out", default="sweep_span.png", help="the figure (PNG)")
args = ap.parse_args()

step = 0.005 if args.quick else 0.001
sw = br.sweep(br.Params.case("p-star"), {"span": (0.20, 0.36, step)})
span = sw.values[0]

fig, ax = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
ax[0].plot(span, sw.eigenvalues.real, ".", color="k", ms=2)
ax[0].set_ylabel("Re $\\lambda$ (1/s)")
ax[1].plot(span, np.abs(sw.eigenvalues.imag), ".", color="k", ms=2)
ax[1].set_ylabel("|Im $\\lambda$| (rad/s)")
ax[1].set_xlabel("span (m)")
for lo, hi in sw.stable_ranges():
    for a in ax:
        a.axvspan(lo - step / 2, hi + step / 2, color="tab:green", alpha=0.2, lw=0)
    print(f"stable: span {lo:g} to {hi:g} m")
fig.suptitle("P*: linear stability against span (shaded: stable)")
fig.tight_layout()
fig.savefig(args.out, dpi=100)
print(f"wrote {args.out}")
