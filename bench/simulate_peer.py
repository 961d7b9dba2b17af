#!/usr/bin/env python3
"""seatdyn simulate against SciPy's solve_ivp on the same equations (issue 22's benchmark).

The case: 60 s of model-spec/examples/suspension-endstops.yaml (the Case 3 seat with
case3-21's occupant, end-stops, 40 N friction and a foam curve) on a class C road at
60 km/h through the built-in quarter car, 1 kHz output.

1. `seatdyn simulate ... --equations E.json --history H.csv` writes the equations it
   integrates (mass matrix, gravity load, every element's rows, linear k and c and laws
   with their parameters read, the static equilibrium, the input histories: docs/json.md)
   and its own histories.
2. This script builds the right-hand side of the same first-order system in numpy
   (vectorised over elements), `M q'' = w - R^T F(R q + S u, R q' + S u')`, with the laws
   as docs/spec.md 2.6.1 states them: Fritsch-Carlson monotone cubic tables with linear
   ends, the Hunt-Crossley stop `(p/p0)^n (k p0 + c p')` that never pulls, and Coulomb
   friction. solve_ivp cannot take set-valued friction, so it gets the usual regularisation
   `F tanh(v / eps)` (eps = --friction-eps, 1e-4 m/s by default; seatdyn resolves stick
   exactly). The analytic Jacobian is given (fairer to the peer than finite differences).
3. Both seat-pan vertical accelerations go through `seatdyn iso2631` (the same ISO 2631-1
   weighting and VDV), and must agree within --tolerance (relative).
4. Both are timed: seatdyn as the CPU time of the whole command (best of --repeat runs),
   the peer as the CPU time of solve_ivp alone.

Run: cargo build --release -p seatdyn-cli && python3 bench/simulate_peer.py
     [--method Radau|LSODA|BDF] [--rtol 1e-6] [--atol 1e-9] [--duration-s 60]
"""

import argparse
import csv
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.integrate import solve_ivp

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "seatdyn")
MODEL = os.path.join(ROOT, "model-spec", "examples", "suspension-endstops.yaml")


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_seatdyn(args, extra):
    cmd = [BIN, "simulate", MODEL, "--excitation", args.input, "--duration-s",
           str(args.duration_s), "--json"] + extra
    c0, w0 = child_cpu(), time.perf_counter()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out), child_cpu() - c0, time.perf_counter() - w0


class Table:
    """A monotone cubic table, Fritsch-Carlson slopes, linear beyond the ends."""

    def __init__(self, x, y):
        x, y = np.asarray(x, float), np.asarray(y, float)
        d = np.diff(y) / np.diff(x)
        m = np.empty_like(x)
        m[0], m[-1] = d[0], d[-1]
        h = np.diff(x)
        for i in range(1, len(x) - 1):
            if d[i - 1] > 0 and d[i] > 0:
                w1, w2 = 2 * h[i] + h[i - 1], h[i] + 2 * h[i - 1]
                m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i])
            else:
                m[i] = 0.0
        self.x, self.y, self.m = x, y, m

    def eval(self, t):
        """Value and slope at t (any shape)."""
        x, y, m = self.x, self.y, self.m
        i = np.clip(np.searchsorted(x, t, side="right") - 1, 0, len(x) - 2)
        h = x[i + 1] - x[i]
        s = (t - x[i]) / h
        s2, s3 = s * s, s * s * s
        v = ((2 * s3 - 3 * s2 + 1) * y[i] + (s3 - 2 * s2 + s) * h * m[i]
             + (-2 * s3 + 3 * s2) * y[i + 1] + (s3 - s2) * h * m[i + 1])
        dv = ((6 * s2 - 6 * s) * y[i] + (3 * s2 - 4 * s + 1) * h * m[i]
              + (-6 * s2 + 6 * s) * y[i + 1] + (3 * s2 - 2 * s) * h * m[i + 1]) / h
        lo, hi = t < x[0], t > x[-1]
        v = np.where(lo, y[0] + m[0] * (t - x[0]), np.where(hi, y[-1] + m[-1] * (t - x[-1]), v))
        dv = np.where(lo, m[0], np.where(hi, m[-1], dv))
        return v, dv


class Equations:
    def __init__(self, eq, friction_eps):
        self.n = n = len(eq["dof"])
        els = eq["elements"]
        ne, ni = len(els), len(eq["inputs"])
        self.R = np.zeros((ne, n))
        self.S = np.zeros((ne, ni))
        disp = np.array([r is None for r in eq["force_rows"]])
        for e, el in enumerate(els):
            for i, v in el["dof_row"]:
                self.R[e, i] += v
            self.S[e, :] = np.where(disp, el["input_row"], 0.0)
        self.F_in = np.zeros((n, ni))
        for j, r in enumerate(eq["force_rows"]):
            for i, v in r or []:
                self.F_in[i, j] += v
        self.k = np.array([el["k"] for el in els])
        self.c = np.array([el["c"] for el in els])
        self.M = np.array(eq["mass"])
        self.Minv = np.linalg.inv(self.M)
        self.MinvRt = self.Minv @ self.R.T
        self.w = np.array(eq["gravity_load"])
        self.dt = eq["dt"]
        self.u = np.array(eq["histories"])  # (ni, T)
        self.q0 = np.array(eq["q_static"])
        self.eps = friction_eps
        self.curves = [(e, Table(el["curve"]["x"], el["curve"]["y"]))
                       for e, el in enumerate(els) if el["curve"]]
        self.dampers = [(e, Table(el["damper_curve"]["x"], el["damper_curve"]["y"]))
                        for e, el in enumerate(els) if el["damper_curve"]]
        self.stops = [(e, el["stop"]) for e, el in enumerate(els) if el["stop"]]
        self.frictions = [(e, el["friction"]) for e, el in enumerate(els) if el["friction"]]
        self.sites = {s["tag"]: s for s in eq["sites"]}

    def inputs(self, t):
        """u and u' at t: linear between samples (u' the segment's slope)."""
        T = self.u.shape[1]
        k = np.clip((np.asarray(t) / self.dt).astype(int), 0, T - 2)
        frac = np.asarray(t) / self.dt - k
        a, b = self.u[:, k], self.u[:, k + 1]
        return a + (b - a) * frac, (b - a) / self.dt

    def forces(self, d, dd):
        """Element forces and their slopes in d and dd; d, dd of shape (ne, ...)."""
        f = self.k[:, None] * d + self.c[:, None] * dd if d.ndim == 2 else self.k * d + self.c * dd
        kd = np.broadcast_to(self.k[:, None] if d.ndim == 2 else self.k, d.shape).copy()
        cd = np.broadcast_to(self.c[:, None] if d.ndim == 2 else self.c, d.shape).copy()
        f = f.copy()
        for e, t in self.curves:
            v, s = t.eval(d[e])
            f[e] += v
            kd[e] += s
        for e, t in self.dampers:
            v, s = t.eval(dd[e])
            f[e] += v
            cd[e] += s
        for e, s in self.stops:
            p0, n = s["reference"], s["exponent"]
            p = np.where(d[e] > s["upper"], d[e] - s["upper"],
                         np.where(d[e] < s["lower"], d[e] - s["lower"], 0.0))
            r = np.abs(p) / p0
            fe = s["k"] * p0 * r ** n * np.sign(p)
            ke = np.where(p != 0, s["k"] * n * r ** (n - 1), 0.0)
            fd = s["c"] * r ** n * dd[e]
            fd = np.where(fe > 0, np.maximum(fd, -fe), np.where(fe < 0, np.minimum(fd, -fe), 0.0))
            f[e] += fe + fd
            kd[e] += ke
            cd[e] += np.where(fd == s["c"] * r ** n * dd[e], s["c"] * r ** n, 0.0)
        for e, fr in self.frictions:
            x = dd[e] / self.eps
            mag = fr["force"]
            if fr["static"] != fr["force"]:
                mag = mag + (fr["static"] - fr["force"]) * np.exp(-(dd[e] / fr["stribeck_velocity"]) ** 2)
            th = np.tanh(x)
            f[e] += mag * th
            cd[e] += mag * (1 - th * th) / self.eps
        return f, kd, cd

    def accel(self, t, q, v):
        u, ud = self.inputs(t)
        d = self.R @ q + (self.S @ u if q.ndim == 1 else self.S @ u)
        dd = self.R @ v + self.S @ ud
        f, kd, cd = self.forces(d, dd)
        load = self.w if q.ndim == 1 else self.w[:, None]
        return self.Minv @ (load + self.F_in @ u - self.R.T @ f), kd, cd

    def rhs(self, t, y):
        q, v = y[: self.n], y[self.n:]
        a, _, _ = self.accel(t, q, v)
        return np.concatenate([v, a])

    def jac(self, t, y):
        n = self.n
        q, v = y[:n], y[n:]
        _, kd, cd = self.accel(t, q, v)
        J = np.zeros((2 * n, 2 * n))
        J[:n, n:] = np.eye(n)
        J[n:, :n] = -(self.MinvRt * kd) @ self.R
        J[n:, n:] = -(self.MinvRt * cd) @ self.R
        return J


def iso2631(path):
    out = subprocess.run([BIN, "iso2631", path, "--axis", "z", "--json"], check=True,
                         capture_output=True, text=True).stdout
    d = json.loads(out)
    return d["a_w_m_s2"], d["vdv_m_s1_75"]


def write_record(path, t, az):
    with open(path, "w") as f:
        f.write("time_s,az_m_s2\n")
        for ti, a in zip(t, az):
            f.write(f"{float(ti)!r},{float(a)!r}\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--input", default="road:C:60")
    ap.add_argument("--duration-s", type=float, default=60.0)
    ap.add_argument("--method", default="Radau")
    ap.add_argument("--rtol", type=float, default=1e-6)
    ap.add_argument("--atol", type=float, default=1e-9)
    ap.add_argument("--friction-eps", type=float, default=1e-4)
    ap.add_argument("--tolerance", type=float, default=0.02)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    eq_path, hist = os.path.join(tmp, "eq.json"), os.path.join(tmp, "h.csv")
    ours, _, _ = run_seatdyn(args, ["--equations", eq_path, "--history", hist])
    runs = [run_seatdyn(args, []) for _ in range(args.repeat)]
    cpu = sorted(r[1] for r in runs)
    wall = sorted(r[0]["wall_s"] for r in runs)
    print(f"seatdyn simulate: CPU {cpu[0]:.3f}-{cpu[-1]:.3f} s (whole command), "
          f"wall_s {wall[0]:.3f}-{wall[-1]:.3f} s over {args.repeat} runs")

    eq = Equations(json.load(open(eq_path)), args.friction_eps)
    T = eq.u.shape[1]
    t_eval = np.arange(T) * eq.dt
    y0 = np.concatenate([eq.q0, np.zeros(eq.n)])
    kw = {"jac": eq.jac} if args.method in ("Radau", "BDF", "LSODA") else {}
    p0, w0 = time.process_time(), time.perf_counter()
    sol = solve_ivp(eq.rhs, (0.0, t_eval[-1]), y0, method=args.method, t_eval=t_eval,
                    rtol=args.rtol, atol=args.atol, **kw)
    peer_cpu, peer_wall = time.process_time() - p0, time.perf_counter() - w0
    if not sol.success:
        sys.exit(f"solve_ivp failed: {sol.message}")
    print(f"solve_ivp {args.method} (rtol {args.rtol:g}, atol {args.atol:g}, friction eps "
          f"{args.friction_eps:g} m/s): CPU {peer_cpu:.2f} s, wall {peer_wall:.2f} s, "
          f"{sol.nfev} f-evaluations, {sol.njev} Jacobians, {sol.nlu} LU")

    q, v = sol.y[: eq.n], sol.y[eq.n:]
    a, _, _ = eq.accel(t_eval, q, v)
    seat = eq.sites["seat_pan"]
    az = np.zeros(T)
    for i, c in seat["z_row"]:
        az += c * a[i]
    peer_rec = os.path.join(tmp, "peer.csv")
    write_record(peer_rec, t_eval, az)
    with open(hist) as f:
        rows = list(csv.DictReader(f))
    own_rec = os.path.join(tmp, "own.csv")
    write_record(own_rec, [float(r["time_s"]) for r in rows],
                 [float(r["seat_pan.z_m_s2"]) for r in rows])
    (pa, pv), (oa, ov) = iso2631(peer_rec), iso2631(own_rec)
    print(f"seat_pan z a_w: seatdyn {oa:.5f}, solve_ivp {pa:.5f} m/s^2 "
          f"(rel. {abs(pa - oa) / oa:.2e}); VDV: seatdyn {ov:.5f}, solve_ivp {pv:.5f} m/s^1.75 "
          f"(rel. {abs(pv - ov) / ov:.2e}); simulate's own seat.z a_w {ours['a_w_m_s2']['seat.z']:.5f}")
    ok = abs(pa - oa) <= args.tolerance * oa and abs(pv - ov) <= args.tolerance * ov
    print(f"speed-up (peer CPU / seatdyn CPU, best run): {peer_cpu / cpu[0]:.0f}x "
          f"(slowest seatdyn run: {peer_cpu / cpu[-1]:.0f}x)")
    if not ok:
        sys.exit(f"the two disagree by more than {args.tolerance:g}")


if __name__ == "__main__":
    main()
