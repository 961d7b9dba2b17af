"""What a cluster needs of the package: a Model pickles as its source (not memory) and is
rebuilt elsewhere, heavy calls release the GIL, and the batch entry points give exactly the
per-call numbers."""

import pickle
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import seatdyn

ROOT = Path(__file__).resolve().parents[2]
SPEC = ROOT / "model-spec"


def designs(n, seed=7):
    """`n` seats of case3-21 within its declared design bounds (model-spec/models/case3-21.yaml)."""
    rng = np.random.default_rng(seed)
    bounds = {"K_sv1": (100, 10000), "C_sv1": (100, 5000), "K_cv1": (1000, 30000),
              "C_cv1": (100, 5000)}
    names = list(bounds)
    x = np.column_stack([rng.uniform(lo, hi, n) for lo, hi in bounds.values()])
    return names, x


def assert_same_matrices(a, b):
    for k in ("M", "C", "K", "f_c"):
        np.testing.assert_array_equal(a[k], b[k])


@pytest.mark.parametrize("name", ["case1-21", "case3-21"])
def test_a_builtin_model_pickles_to_the_same_matrices(name):
    m = seatdyn.load(name)
    data = pickle.dumps(m)
    assert len(data) < 500  # its name, not its matrices
    assert_same_matrices(pickle.loads(data).matrices(), m.matrices())


def test_parameter_values_travel_with_the_pickle():
    m = seatdyn.load("case3-21").with_params(K_sv1=4000.0, C_sv1=900.0)
    r = pickle.loads(pickle.dumps(m))
    assert r.params["K_sv1"] == 4000.0 and r.params["C_sv1"] == 900.0
    assert_same_matrices(r.matrices(), seatdyn.load("case3-21").matrices(K_sv1=4000.0,
                                                                          C_sv1=900.0))
    # Keywords still override the model's own values, and the spec defaults stay visible.
    assert_same_matrices(r.matrices(K_sv1=5000.0),
                         seatdyn.load("case3-21").matrices(K_sv1=5000.0, C_sv1=900.0))
    assert r.params_default["K_sv1"] == seatdyn.load("case3-21").params_default["K_sv1"]
    with pytest.raises(ValueError, match="no parameter"):
        m.with_params(K_nope=1.0)
    with pytest.raises(ValueError, match="finite"):
        m.with_params(K_sv1=float("nan"))


REBUILD = """
import pickle, sys, numpy as np
m = pickle.loads(open(sys.argv[1], "rb").read())
mats = m.matrices()
ride = m.ride("road:C:60", duration_s=1.0)
np.savez(sys.argv[2], M=mats["M"], C=mats["C"], K=mats["K"], f_c=mats["f_c"],
         vtv=ride["vtv_m_s2"], power=m.power("acceleration:1", weighted=True)["total_w"])
"""


def test_a_spec_file_model_is_rebuilt_where_its_files_do_not_exist(tmp_path):
    # A copy of case3-21 whose parts are in other files, loaded from a folder that is
    # removed before a fresh interpreter (elsewhere) unpickles it.
    src = tmp_path / "spec"
    (src / "models").mkdir(parents=True)
    shutil.copytree(SPEC / "parts", src / "parts")
    shutil.copy(SPEC / "models" / "case3-21.yaml", src / "models" / "seat.yaml")
    m = seatdyn.load(str(src / "models" / "seat.yaml")).with_params(K_cv1=12000.0)
    mats, vtv = m.matrices(), m.ride("road:C:60", duration_s=1.0)["vtv_m_s2"]
    power = m.power("acceleration:1", weighted=True)["total_w"]
    pickled = tmp_path / "model.pickle"
    pickled.write_bytes(pickle.dumps(m))
    shutil.rmtree(src)
    with pytest.raises(ValueError):
        seatdyn.load(str(src / "models" / "seat.yaml"))
    out = tmp_path / "rebuilt.npz"
    work = tmp_path / "elsewhere"
    work.mkdir()
    r = subprocess.run([sys.executable, "-c", REBUILD, str(pickled), str(out)], cwd=work,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    got = np.load(out)
    assert_same_matrices(got, mats)
    assert got["vtv"] == vtv and got["power"] == power


def test_a_corrupt_pickle_state_is_a_value_error():
    with pytest.raises(ValueError, match="not a built-in model"):
        seatdyn._restore((1, "builtin", "no-such-model", [], []))
    with pytest.raises(ValueError, match="not among the files recorded"):
        seatdyn._restore((1, "spec", "/nowhere/seat.yaml", [], []))
    with pytest.raises(ValueError, match="version"):
        seatdyn._restore((99, "builtin", "case3-21", [], []))


def test_power_batch_is_the_per_call_power_bit_for_bit():
    m = seatdyn.load("case3-21")
    names, x = designs(200)
    got = m.power_batch(x, names, "acceleration:1", weighted=True)
    want = [m.power("acceleration:1", weighted=True, **dict(zip(names, row)))["total_w"]
            for row in x]
    assert got.dtype == np.float64 and got.shape == (200,)
    assert got.tolist() == want
    f = "2:30:0.5"
    got = m.power_batch(x[:20], names, freq_hz=f, dampers="all")
    want = [m.power(freq_hz=f, dampers="all", **dict(zip(names, row)))["total_w"]
            for row in x[:20]]
    assert got.tolist() == want
    assert m.sweep(x[:20], names, fn="power", freq_hz=f, dampers="all")["total_w"].tolist() \
        == want
    # A DataFrame brings its own names.
    import pandas as pd

    df = pd.DataFrame(x[:20], columns=names)
    assert m.power_batch(df, freq_hz=f, dampers="all").tolist() == want
    with pytest.raises(ValueError, match="names: needed unless X is a DataFrame"):
        m.power_batch(x)


@pytest.mark.parametrize("vehicle", [True, False])
def test_ride_batch_is_the_per_call_ride_bit_for_bit(vehicle):
    m = seatdyn.load("case3-21")
    names, x = designs(6)
    got = m.ride_batch(x, names, excitation="road:D:50", vehicle=vehicle)
    swept = m.sweep(x, names, fn="ride", excitation="road:D:50", vehicle=vehicle)
    assert {k: v.tolist() for k, v in got.items()} == {k: v.tolist() for k, v in swept.items()}
    for i, row in enumerate(x):
        one = m.ride("road:D:50", vehicle=vehicle, duration_s=1.0, **dict(zip(names, row)))
        assert got["vtv_m_s2"][i] == one["vtv_m_s2"]
        assert got["health_a_w_m_s2"][i] == one["health_a_w_m_s2"]
        assert got["absorbed_power_w"][i] == one["absorbed_power_w"]
        for ch, v in one["a_w_m_s2"].items():
            assert got[f"a_w_m_s2.{ch}"][i] == v


def test_bad_batches_are_clear_errors():
    m = seatdyn.load("case3-21")
    names, x = designs(3)
    bad = x.copy()
    bad[2, 1] = np.nan
    with pytest.raises(ValueError, match="X row 2: parameter C_sv1=NaN"):
        m.power_batch(bad, names)
    with pytest.raises(ValueError, match="X row 1: parameter K_sv1=-1"):
        m.power_batch(np.array([[1.0], [-1.0]]), ["K_sv1"])
    with pytest.raises(ValueError, match="columns"):
        m.power_batch(x, names[:3])
    with pytest.raises(ValueError, match="names: model `case3-21` has no parameter `K_x`"):
        m.power_batch(x, ["K_x"] + names[1:])
    with pytest.raises(ValueError, match="2-D"):
        m.power_batch(x[0], names)
    with pytest.raises(ValueError, match="X: not an array of numbers"):
        m.power_batch([["a"] * 4], names)
    with pytest.raises(ValueError, match="twice"):
        m.power_batch(x[:, :2], ["K_sv1", "K_sv1"])
    with pytest.raises(TypeError, match="unexpected keyword argument 'weigthed'"):
        m.sweep(x, names, fn="power", weigthed=True)
    with pytest.raises(ValueError, match="fn `modez`"):
        m.sweep(x, names, fn="modez")
    assert m.power_batch(np.empty((0, 4)), names).shape == (0,)


def overlaps(call):
    """Run `call` on a thread while this thread ticks; True when a tick falls in the middle
    half of the call, which cannot happen if the call holds the GIL (a thread holding it in
    native code never yields it to Python code elsewhere)."""
    span = []

    def work():
        t0 = time.perf_counter()
        call()
        span.append((t0, time.perf_counter()))

    t = threading.Thread(target=work)
    ticks = []
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
    t.join()
    (a, b), = span
    lo, hi = a + 0.25 * (b - a), a + 0.75 * (b - a)
    return any(lo < s < hi for s in ticks)


def test_heavy_calls_release_the_gil():
    m = seatdyn.load("case3-21")
    names, x = designs(400)
    calls = {
        "power_batch": lambda: m.power_batch(x, names, "acceleration:1", weighted=True),
        "ride_batch": lambda: m.ride_batch(x[:100], names),
        "frf": lambda: m.frf("0.01:100:0.001"),
        "optimize": lambda: m.optimize("acceleration:1", generations=40),
        "load": lambda: [seatdyn.load(str(SPEC / "models" / "case3-21.yaml"))
                         for _ in range(60)],
    }
    held = [name for name, call in calls.items() if not overlaps(call)]
    assert held == []
    # The probe sees a native call that keeps the GIL: sorting ints runs no Python code.
    big = np.random.default_rng(1).permutation(1_000_000).tolist()
    assert not overlaps(lambda: sorted(big))


def test_two_threads_run_batches_at_once_and_agree():
    m = seatdyn.load("case3-21")
    names, x = designs(600)
    out, spans = {}, {}

    def work(k):
        t0 = time.perf_counter()
        out[k] = m.power_batch(x, names, "acceleration:1", weighted=True)
        spans[k] = (t0, time.perf_counter())

    threads = [threading.Thread(target=work, args=(k,)) for k in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    (a0, b0), (a1, b1) = spans[0], spans[1]
    assert a0 < b1 and a1 < b0  # the two calls' intervals overlap
    assert out[0].tolist() == out[1].tolist()
