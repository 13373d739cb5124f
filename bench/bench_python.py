"""What a call from Python costs over the same work from C: the Figure-18 run (100 s, default
numerics, its 1001 rows kept in memory, the model built each time) three ways - bench_record
(a C program), the same library calls made one by one from Python through cffi, and
beamrider.simulate (arguments, the worker thread, the rows as NumPy arrays). Batches of the
three alternate, so that the machine's load falls on each alike; best and median of each.
usage: bench_python.py BUILD_DIR [repeats=20]"""
import os
import statistics
import subprocess
import sys
import time

build = sys.argv[1] if len(sys.argv) > 1 else "build"
reps = int(sys.argv[2]) if len(sys.argv) > 2 else 20
sys.path.insert(0, os.path.join(build, "python"))
import beamrider as br  # noqa: E402
from beamrider import ffi, lib  # noqa: E402

p = br.Params.case("fig18")


def raw():
    """bench_record's calls, from Python"""
    out = ffi.new("struct br_model **")
    err = ffi.new("struct br_error *")
    lib.br_model_create(p._p, out, err)
    s = ffi.new("struct br_state *")
    lib.br_state_from_initial(out[0], ffi.addressof(p._p[0], "initial"), s)
    made = ffi.new("struct br_sim_record **")
    lib.br_sim_record_create(int(p["final_time"] / p["output_dt"]) + 2, made, err)
    rec = made[0]
    obs = ffi.new("struct br_sim_observer *", {"ctx": rec, "sample": lib.br_sim_record_sample})
    report = ffi.new("struct br_sim_report *")
    lib.br_simulate(out[0], s, obs, report, err)
    lib.br_sim_record_free(rec)
    lib.br_model_free(out[0])


def timed(f, n):
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        f()
        out.append(time.perf_counter() - t0)
    return out


br.simulate(p)  # warm: the library loaded, the worker thread started
c_best, c_med, raw_t, py_t = [], [], [], []
for batch in range(5):
    out = subprocess.run([os.path.join(build, "bench", "bench_record"), str(reps)],
                         capture_output=True, text=True, check=True).stdout.split()
    c_best.append(float(out[0]))
    c_med.append(float(out[1]))
    raw_t += timed(raw, reps)
    py_t += timed(lambda: br.simulate(p), reps)
rows = len(br.simulate(p))
assert rows == int(out[2])
cb, cm = min(c_best), statistics.median(c_med)
rb, rm = min(raw_t), statistics.median(raw_t)
pb, pm = min(py_t), statistics.median(py_t)
print(f"figure-18 run with its {rows} rows, {5 * reps} runs each: C best {cb:.4f} s, median "
      f"{cm:.4f} s; the same calls from Python best {rb:.4f} s, median {rm:.4f} s; "
      f"beamrider.simulate best {pb:.4f} s, median {pm:.4f} s")
print(f"beamrider.simulate over C: {100 * (pb / cb - 1):+.1f} % (best), "
      f"{100 * (pm / cm - 1):+.1f} % (median); the calls alone over C "
      f"{100 * (rb / cb - 1):+.1f} % (best), the package over the calls alone "
      f"{100 * (pb / rb - 1):+.1f} % (best); the budget is +2 %")
