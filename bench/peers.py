#!/usr/bin/env python3
"""The hot paths of seatdyn beside numpy and python-control, measured in one run on one
machine (docs/performance.md). Usage, from the repository root:

    python3 bench/peers.py [--quick] [--ttfr] > /tmp/peers.md

Runs `cargo bench -p seatdyn --features bench --bench hot_paths` (criterion; the middle estimate of each
bench), the numpy and python-control equivalents on the same matrices (from
`seatdyn matrices --json`), the 600-DOF chain (spec generated here, as in
tests/large_chain.rs; also with one bushing's damping doubled, for `modes`' general path)
and a 10^6-design sweep of case3-21 through the CLI, and prints a Markdown table with the
load average at the start and the end (the machine is shared), then issue 15's targets
against the figures of this run. `--ttfr` also times a clean clone building and running the
README's main command (about 75 s)."""

import json, os, re, subprocess, sys, tempfile, time
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
QUICK = "--quick" in sys.argv


def load():
    return open("/proc/loadavg").read().split()[0]


def best_of(fn, repeat):
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return min(ts)


def cli(*args):
    exe = os.path.join(ROOT, "target/release/seatdyn")
    return subprocess.run([exe, *args], cwd=ROOT, check=True, capture_output=True, text=True).stdout


def matrices(model):
    d = json.loads(cli("matrices", model, "--json"))
    return tuple(np.array(d[k], dtype=float) for k in ("M", "C", "K", "f_c"))


UNITS = {"ns": 1e-9, "µs": 1e-6, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def criterion(filters):
    """Middle estimate (s) of every bench whose name matches one of `filters`."""
    out = {}
    for f in filters:
        r = subprocess.run(
            ["cargo", "bench", "-q", "-p", "seatdyn", "--features", "bench", "--bench", "hot_paths", "--", f, "--noplot"]
            + (["--warm-up-time", "1", "--measurement-time", "2"] if QUICK else []),
            cwd=ROOT, capture_output=True, text=True)
        name = None
        for line in r.stdout.splitlines():
            m = re.match(r"^(?:(\S.*?)\s+)?\s*time:\s+\[\S+ \S+ (\S+) (\S+) \S+ \S+\]", line)
            if m:
                label = (m.group(1) or name or "?").strip()
                out[label] = float(m.group(2)) * UNITS[m.group(3)]
                name = None
            elif line and not line.startswith(" ") and "time:" not in line:
                name = line.strip()
        if r.returncode != 0:
            sys.stderr.write(r.stderr)
    return out


def case3_peers():
    M, C, K, F = matrices("case3-21")
    n = len(M)
    f = np.arange(1, 1001) * 0.02
    w = 2 * np.pi * f

    def batched():
        Z = K[None] - (w**2)[:, None, None] * M[None] + 1j * w[:, None, None] * C[None]
        B = F[None, :, :2] + 1j * w[:, None, None] * F[None, :, 2:4]
        return np.linalg.solve(Z, B)

    import control
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    B = np.vstack([np.zeros((n, 2)), Minv @ F[:, :2]])
    sys_ = control.ss(A, B, np.hstack([np.eye(n), np.zeros((n, n))]), np.zeros((n, 2)))

    def pc():
        return control.frequency_response(sys_, w)

    w20 = 2 * np.pi * np.arange(1, 21)

    def power():
        Z = K[None] - (w20**2)[:, None, None] * M[None] + 1j * w20[:, None, None] * C[None]
        B = (F[None, :, :2] + 1j * w20[:, None, None] * F[None, :, 2:4]) / (w20**2)[:, None, None]
        q = np.linalg.solve(Z, B)
        return 0.5 * np.einsum("f,fia,ij,fja->", w20**2, q.conj(), C, q).real

    r = 20 if QUICK else 100
    return {"numpy batched solve, 1000 x 2": best_of(batched, r),
            "python-control frequency_response, 1000 x 2": best_of(pc, max(3, r // 10)),
            "numpy weighted-power equivalent (20 solves, 2 inputs, quadratic form)": best_of(power, r)}


def chain_spec(d, odd=None):
    """The chain (C = 0.002 K, classically damped); `odd` = a bushing whose translational
    damping is doubled (`c_odd`), which makes C non-classical."""
    part = ("part: chain\nrole: occupant\nlength_unit: mm\nparameters:\n  m: {value: 2, unit: kg}\n"
            "  I: {value: 0.01, unit: kg*m^2}\n  k: {value: 50000, unit: N/m}\n"
            "  c: {value: 100, unit: N*s/m}\n  kr: {value: 500, unit: N*m/rad}\n"
            "  cr: {value: 1, unit: N*m*s/rad}\n"
            + ("  c_odd: {value: 200, unit: N*s/m}\n" if odd is not None else "") + "bodies:\n")
    for i in range(200):
        part += f"  - {{name: b{i}, mass: m, inertia: I, cg: [{100*i}, 0], points: {{j: [{100*i-50}, 0]}}}}\n"
    part += "elements:\n  - bushing: {name: e0, at: b0.j, to: ground, k: k, c: c, kr: kr, cr: cr}\n"
    for i in range(1, 200):
        c = "c_odd" if i == odd else "c"
        part += f"  - bushing: {{name: e{i}, at: b{i}.j, to: b{i-1}, k: k, c: {c}, kr: kr, cr: cr}}\n"
    open(os.path.join(d, "chain-part.yaml"), "w").write(part)
    p = os.path.join(d, "chain.yaml")
    open(p, "w").write("model: chain\ndescription: chain\nparts:\n  - file: chain-part.yaml\n")
    return p


def chain_peers(spec):
    M, C, K, F = matrices(spec)
    n = len(M)

    def solves():
        for f in range(1, 21):
            w = 2 * np.pi * f
            np.linalg.solve(K - w * w * M + 1j * w * C, F[:, 1].astype(complex))

    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    out = {"numpy 20 dense complex solves": best_of(solves, 3),
           "numpy eig of the 2n state matrix (values and vectors)": best_of(lambda: np.linalg.eig(A), 1)}
    for what, args in [("seatdyn frf (CLI, 20 freqs, incl. loading the spec)", ["frf", spec, "--freq", "1:20:1", "--json"]),
                       ("seatdyn power (CLI, incl. loading)", ["power", spec, "--json"]),
                       ("seatdyn modes (CLI, incl. loading)", ["modes", spec, "--json"]),
                       ("seatdyn matrices (CLI: loading alone)", ["matrices", spec, "--json"])]:
        out[what] = best_of(lambda: cli(*args), 1)
    return out


def non_classical_chain_peers(spec):
    """The chain with one bushing's damping doubled: `modes` takes the general path."""
    M, C, K, F = matrices(spec)
    n = len(M)
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    return {"numpy eig of the non-classical chain's 2n state matrix (values and vectors)":
            best_of(lambda: np.linalg.eig(A), 1),
            "numpy eig of the non-classical chain's 2n state matrix, one thread":
            eig_one_thread(A),
            "seatdyn modes, non-classical chain (CLI, incl. loading)":
            best_of(lambda: cli("modes", spec, "--json"), 1)}


def eig_one_thread(A):
    """numpy's `eig` of `A` in a child process with one BLAS thread, best of 2 (s): on the
    shared 2-core machine OpenBLAS's threads spin against the other jobs and its default
    figure can be several times its speed; seatdyn's `modes` is single-threaded too."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "a.npy")
        np.save(path, A)
        code = ("import time, numpy as np\nA = np.load(%r)\nts = []\nfor _ in range(2):\n"
                "    t = time.perf_counter(); np.linalg.eig(A); ts.append(time.perf_counter() - t)\n"
                "print(min(ts))" % path)
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
        out = subprocess.run([sys.executable, "-c", code], env=env, check=True,
                             capture_output=True, text=True).stdout
        return float(out.strip())


def main():
    start = load()
    rows = []
    ours = criterion(["frf case3-21", "weighted power", "constrained objective", "chain600"])
    rows += [(k, v) for k, v in ours.items()]
    rows += list(case3_peers().items())
    with tempfile.TemporaryDirectory() as d:
        rows += list(chain_peers(chain_spec(d)).items())
    with tempfile.TemporaryDirectory() as d:
        rows += list(non_classical_chain_peers(chain_spec(d, odd=37)).items())
    n = "100000" if QUICK else "1000000"
    t = time.perf_counter()
    # Unconstrained: the power alone, as issue 15's 10^6-design target was set (the default
    # sweep also checks sag and travel, about twice the work).
    out = json.loads(cli("sweep", "case3-21", "--samples", n, "--seed", "1", "--excitation",
                         "acceleration:1", "--weighted", "--unconstrained", "--json",
                         "--quiet"))
    rows.append((f"seatdyn sweep case3-21, {n} designs (CLI wall)", time.perf_counter() - t))
    rows.append((f"  its own wall_s", out["wall_s"]))
    if "--ttfr" in sys.argv:
        rows.append(("clean clone -> README main command (report), wall", time_to_first_result()))
    print(f"load average: {start} at the start, {load()} at the end; {os.cpu_count()} cores\n")
    print("| what | time |\n|---|---|")
    for k, v in rows:
        print(f"| {k} | {fmt(v)} |")
    print()
    targets(dict(rows))


def fmt(v):
    unit = (v * 1e6, "µs") if v < 1e-3 else (v * 1e3, "ms") if v < 1 else (v, "s")
    return f"{unit[0]:.3g} {unit[1]}"


def pick(rows, *needles):
    """The first row whose name contains every needle (bench names carry their path)."""
    for k, v in rows.items():
        if all(n in k for n in needles):
            return k, v
    return None, None


# Issue 15's targets: (what, our row, the bound's peer row or None, factor or absolute bound).
TARGETS = [
    # --quick sweeps 10^5 designs: the 10^6 target's 10 s bound scales to 1 s with them.
    ("10^5 designs of case3-21 (--quick: the 10^6 target's bound scaled), weighted power, both inputs"
     if QUICK else "10^6 designs of case3-21, weighted power, both inputs",
     ("its own wall_s",), None, 1.0 if QUICK else 10.0),
    ("600-DOF chain frf, 20 freqs, vs 20 dense solves", ("chain600/frf",), ("numpy 20 dense",), 1.5),
    ("600-DOF chain power, 20 freqs, vs 20 dense solves", ("chain600/power",), ("numpy 20 dense",), 1.5),
    ("600-DOF chain modes vs LAPACK eig (values and vectors)", ("chain600/modes", "classical damping"),
     ("numpy eig of the 2n state matrix",), 1.5),
    ("600-DOF chain modes, non-classical damping, vs LAPACK eig", ("chain600/modes", "non-classical"),
     ("numpy eig", "non-classical"), 1.5),
    ("600-DOF chain modes, non-classical damping, vs one-thread LAPACK eig",
     ("chain600/modes", "non-classical"), ("numpy eig", "non-classical", "one thread"), 1.5),
    ("case3-21 frf 1000 x 2 incl. modal setup", ("frf case3-21 1000 freqs x 2 inputs (setup + sweep)",),
     None, 0.3e-3),
    ("weighted power, case3-21, 1..20 Hz", ("weighted power case3-21",), None, 3e-6),
    ("constrained objective vs unconstrained", ("constrained objective", "evaluate_fast"),
     ("weighted power case3-21",), 2.0),
    ("clean clone -> README main command", ("clean clone",), None, 75.0),
]


def targets(rows):
    """Each target of issue 15 with the figures of this run and whether it is met."""
    print("| target | ours | bound | met |\n|---|---|---|---|")
    for what, ours, peer, bound in TARGETS:
        _, v = pick(rows, *ours)
        if v is None:
            print(f"| {what} | not measured | | |")
            continue
        if peer is None:
            limit, text = bound, f"{fmt(bound)}"
        else:
            pk, pv = pick(rows, *peer)
            if pv is None:
                print(f"| {what} | {fmt(v)} | peer not measured | |")
                continue
            limit, text = bound * pv, f"{bound} x {fmt(pv)} ({pk}) = {fmt(bound * pv)}"
        print(f"| {what} | {fmt(v)} | {text} | {'yes' if v <= limit else '**no**'} |")


def time_to_first_result():
    """A fresh clone of HEAD with its own target directory, then the README's main command
    (crates.io sources already fetched, as on any machine that has built once)."""
    with tempfile.TemporaryDirectory() as d:
        subprocess.run(["git", "clone", "-q", ROOT, d], check=True)
        env = dict(os.environ, CARGO_TARGET_DIR=os.path.join(d, "target"))
        t = time.perf_counter()
        subprocess.run(["cargo", "run", "--release", "-q", "-p", "seatdyn-cli", "--", "report",
                        "--out", os.path.join(d, "report"), "--quiet"], cwd=d, env=env, check=True)
        return time.perf_counter() - t


if __name__ == "__main__":
    main()
