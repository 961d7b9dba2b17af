#!/usr/bin/env python3
"""Issue 24's performance target, measured beside its peer in the same run.

Fit the 14-DOF occupant's twelve vertical-path stiffnesses and dampings (case1-21, the
hard seat) to the ISO 5982:2001 seat-to-head transmissibility on 200 log-spaced
frequencies, 0.5-20 Hz:

- seatdyn: `seatdyn fit ... --json` (differential evolution, then Levenberg-Marquardt on
  the exact Jacobian), and with `--generations 0` (the polish alone, from the thesis
  values, as the peer starts);
- SciPy: `scipy.optimize.least_squares` (trf, bounds, 2-point finite-difference Jacobian)
  on the same residual — same log-parameters, bounds, normalisation and start — over the
  model seatdyn exports for numpy (`seatdyn export case1-21 --format python`), each
  residual a batched numpy solve of Z(w) q = b over the 200 frequencies.

Reports wall time (best of --repeat runs) and FRF evaluations (a residual on the whole
grid; SciPy's finite-difference Jacobian costs 12 of them, which its nfev omits), and the
residual reached, and says whether the 2 s target is met.

Usage: python3 bench/fit_peer.py [--seatdyn target/release/seatdyn] [--repeat 3]
"""

import argparse
import importlib.util
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

TWELVE = ["K_v1", "K_v2", "K_2", "K_3", "K_4", "K_v5", "C_v1", "C_v2", "C_2", "C_3", "C_4", "C_v5"]
K = 275.0
NUM = [(13.16, 149.65), (4.24, 38.0), (3.62, 9.83)]
DEN = [(28.21, 324.0), (10.69, 121.0), (3.67, 30.25), (3.78, 12.96)]


def iso5982(f):
    s = 1j * f
    num = np.prod([s * s + a * s + b for a, b in NUM], axis=0)
    den = np.prod([s * s + c * s + d for c, d in DEN], axis=0)
    return K * num / den


def seatdyn_fit(exe, generations, repeat):
    args = [exe, "fit", "case1-21", "--target", "iso5982-stht", "--json",
            "--generations", str(generations)]
    for n in TWELVE:
        args += ["--vary", n]
    best = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = subprocess.run(args, capture_output=True, text=True, check=True)
        wall = time.perf_counter() - t0
        v = json.loads(out.stdout)
        if best is None or wall < best[0]:
            best = (wall, v)
    return best


def scipy_fit(exe, repeat):
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "case1_21.py"
        subprocess.run([exe, "export", "case1-21", "--format", "python", "--out", str(path)],
                       check=True, capture_output=True)
        spec = importlib.util.spec_from_file_location("case1_21", path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
    f = 0.5 * 40.0 ** (np.arange(200) / 199.0)
    w = 2 * np.pi * f
    target = iso5982(f)
    sigma = np.sqrt(np.mean(np.abs(target) ** 2)) * np.sqrt(len(f))
    head = mod.OUTPUT_NAMES.index("head_z")
    c_row = mod.output_matrix()[head, : len(mod.DOF_NAMES)]
    p0 = np.array([mod.PARAMS[n] for n in TWELVE])
    lo, hi = np.log(p0 / 10), np.log(p0 * 10)
    count = {"n": 0}

    def residual(theta):
        count["n"] += 1
        m = mod.matrices(**dict(zip(TWELVE, np.exp(theta))))
        M, C, Kk, fc = m["M"], m["C"], m["K"], m["f_c"]
        Z = Kk[None] - (w**2)[:, None, None] * M[None] + 1j * w[:, None, None] * C[None]
        b = fc[:, 1][None] + 1j * w[:, None] * fc[:, 3][None]  # unit z0: columns z0, z0_dot
        q = np.linalg.solve(Z, b[..., None])[..., 0]
        e = (q @ c_row - target) / sigma
        return np.concatenate([e.real, e.imag])

    best = None
    for _ in range(repeat):
        count["n"] = 0
        t0 = time.perf_counter()
        r = least_squares(residual, np.log(p0), bounds=(lo, hi), method="trf")
        wall = time.perf_counter() - t0
        if best is None or wall < best[0]:
            best = (wall, r, count["n"])
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seatdyn", default="target/release/seatdyn")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    rows = []
    for gens, label in [(40, "seatdyn fit (DE 40 generations + LM, exact Jacobian)"),
                        (0, "seatdyn fit --generations 0 (LM alone, exact Jacobian)")]:
        wall, v = seatdyn_fit(a.seatdyn, gens, a.repeat)
        rows.append((label, wall, v["wall_s"], v["evaluations"], v["jacobians"], v["residual"]))
    wall, r, n = scipy_fit(a.seatdyn, a.repeat)
    rows.append(("scipy least_squares (trf, 2-point Jacobian)", wall, wall, n, r.njev, 2 * r.cost))
    print("| run | wall (s, process) | fit (s) | FRF evaluations | Jacobians | residual |")
    print("|---|---|---|---|---|---|")
    for label, wall, fit_s, ev, jac, res in rows:
        print(f"| {label} | {wall:.3f} | {fit_s:.3f} | {ev} | {jac} | {res:.5g} |")
    ok = rows[0][1] <= 2.0
    print(f"\ntarget: seatdyn fit of 12 parameters to one 200-frequency target <= 2 s: "
          f"{'met' if ok else 'NOT met'} ({rows[0][1]:.3f} s)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
