"""A basin map of P*: which lateral starting offsets (x0, y0) stay in the beam.

    PYTHONPATH=build/python python3 examples/python/basin_map.py [--quick] [--out FILE]
"""
import argparse

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import beamrider as br  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--quick", action="store_true", help="a 9 x 9 map of 5-s runs")
ap.add_argument("--out", default="basin_map.png", help="the figure (PNG)")
args = ap.parse_args()

p = br.Params.case("p-star")
n = 9 if args.quick else 41
if args.quick:
    p["final_time"] = 5
r = 0.11
step = 2 * r / (n - 1)
d = br.domain(p, {"x0": (-r, r, step), "y0": (-r, r, step)}, fast=True,
              progress=lambda done, total: print(f"\r{done} of {total} runs", end=""))
print(f"\n{d}")

fig, ax = plt.subplots(figsize=(6, 5))
x, y = d.values
im = ax.pcolormesh(x * 100, y * 100, d.t_end, shading="nearest", cmap="viridis")
ax.contour(x * 100, y * 100, d.bounded.astype(float), levels=[0.5], colors="w")
fig.colorbar(im, label="time in the beam (s)")
ax.set_xlabel("x0 (cm)")
ax.set_ylabel("y0 (cm)")
ax.set_aspect("equal")
ax.set_title(f"P*: {int(d.bounded.sum())} of {d.bounded.size} starts bounded "
             f"for {p['final_time']:g} s")
fig.tight_layout()
fig.savefig(args.out, dpi=100)
print(f"wrote {args.out}")
