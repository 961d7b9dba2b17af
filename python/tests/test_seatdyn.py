"""The Python package against the `seatdyn` CLI's --json output (same numbers), and its
state space against python-control.

The CLI is run from the repository (cargo run --release), or as $SEATDYN_BIN when set.
"""

import json
import os
import subprocess
from pathlib import Path

import control
import numpy as np
import pytest

import seatdyn

ROOT = Path(__file__).resolve().parents[2]


def cli(*args):
    exe = os.environ.get("SEATDYN_BIN")
    cmd = [exe] if exe else ["cargo", "run", "--quiet", "--release", "-p", "seatdyn-cli", "--"]
    out = subprocess.run(cmd + list(args), cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def test_models_and_dof_names_match_the_cli():
    listed = [m["name"] for m in cli("models", "--json")]
    assert seatdyn.models() == listed
    m = seatdyn.load("case3-21")
    assert m.dof_names == cli("matrices", "case3-21", "--json")["dof"]
    assert m.inputs == ["x0", "z0", "x0_dot", "z0_dot"]


@pytest.mark.parametrize("model", ["case1-21", "case3-21", "boileau-rakheja4-suspension"])
def test_matrices_are_the_cli_matrices(model):
    ours = seatdyn.load(model).matrices()
    theirs = cli("matrices", model, "--json")
    for k in ("M", "C", "K", "f_c"):
        assert ours[k].shape == np.array(theirs[k]).shape
        np.testing.assert_array_equal(ours[k], np.array(theirs[k]))


def test_parameter_overrides_are_the_cli_overrides():
    ours = seatdyn.load("case3-21").matrices(K_sv1=4000.0)
    theirs = cli("matrices", "case3-21", "--param", "K_sv1=4000", "--json")
    np.testing.assert_array_equal(ours["K"], np.array(theirs["K"]))
    with pytest.raises(ValueError, match="no parameter"):
        seatdyn.load("case3-21").matrices(K_nope=1.0)


def test_a_spec_path_loads_like_its_built_in_model():
    m = seatdyn.load(str(ROOT / "model-spec/models/case2-21.yaml"))
    b = seatdyn.load("case2-21")
    np.testing.assert_allclose(m.matrices()["K"], b.matrices()["K"], rtol=1e-12, atol=1e-9)
    with pytest.raises(ValueError, match="neither a built-in model"):
        seatdyn.load("no-such-model")


@pytest.mark.parametrize("inp", ["x0", "z0"])
def test_frf_is_the_cli_frf(inp):
    m = seatdyn.load("case3-21")
    h = m.frf(np.array([0.5, 1.0, 4.0, 8.0, 20.0]), inp)
    theirs = cli("frf", "case3-21", "--input", inp, "--freq", "0.5:20:0.5", "--json")
    f = np.array(theirs["freq_hz"])
    assert h.shape == (5, len(m.dof_names))
    for j, hz in enumerate([0.5, 1.0, 4.0, 8.0, 20.0]):
        k = int(np.argmin(abs(f - hz)))
        for i, d in enumerate(m.dof_names):
            re, im = theirs["response"][d][k]
            assert h[j, i] == complex(re, im)


def test_state_space_driven_by_z0_alone_reproduces_the_frf_through_python_control():
    # The inputs are the floor displacements only: driving z0 alone (the natural thing in
    # python-control) must give the frequency response, with no rate input to remember.
    for name in ["case2-21", "case3-21"]:
        m = seatdyn.load(name)
        A, B, C, D = m.state_space()
        n = len(m.dof_names)
        assert A.shape == (2 * n, 2 * n) and B.shape == (2 * n, 2)
        assert C.shape == (n, 2 * n) and D.shape == (n, 2)
        sys = control.ss(A, B, C, D)
        f = np.array([0.7, 3.0, 11.0])
        h = m.frf(f, "z0")
        for j, hz in enumerate(f):
            y = sys(2j * np.pi * hz)[:, 1]
            np.testing.assert_allclose(y, h[j], rtol=1e-8, atol=1e-12)
        # A time simulation with z0 alone: the steady-state amplitude of the seat DOF.
        hz, amp = 3.0, 1e-3
        t = np.linspace(0.0, 20.0, 20001)
        u = np.zeros((2, len(t)))
        u[1] = amp * np.sin(2 * np.pi * hz * t)
        r = control.forced_response(sys, T=t, U=u)
        k = m.dof_names.index("z1")
        tail = t > 12.0
        X = np.column_stack([np.sin(2 * np.pi * hz * t[tail]), np.cos(2 * np.pi * hz * t[tail])])
        c = np.linalg.lstsq(X, r.outputs[k][tail], rcond=None)[0]
        np.testing.assert_allclose(np.hypot(*c) / amp, abs(h[1, k]), rtol=2e-3)


def test_modes_are_the_cli_modes():
    ours = seatdyn.load("case2-0").modes()
    theirs = cli("modes", "case2-0", "--json")
    np.testing.assert_array_equal(ours["undamped_hz"], np.array(theirs["undamped_hz"]))
    np.testing.assert_array_equal(ours["damped"]["zeta"], [p["zeta"] for p in theirs["damped"]])
    np.testing.assert_array_equal(ours["damped"]["re"], [p["re"] for p in theirs["damped"]])


def test_power_is_the_cli_power():
    ours = seatdyn.load("case3-21").power(excitation="acceleration:1", weighted=True)
    theirs = cli("power", "case3-21", "--excitation", "acceleration:1", "--weighted", "--json")
    assert ours["total_w"] == theirs["total_w"]
    np.testing.assert_array_equal(ours["per_freq_w"], theirs["per_freq_w"])
    assert ours["per_damper_w"] == theirs["per_damper_w"]
    assert ours["per_body_w"] == theirs["per_body_w"]
    g = seatdyn.load("case3-21").power("displacement:0.005", freq_hz="1:20:0.5")
    t = cli("power", "case3-21", "--freq", "1:20:0.5", "--json")
    assert g["total_w"] == t["total_w"]


def _without_clock(d):
    """A result without its wall-clock figures (the only keys two runs may differ in)."""
    if isinstance(d, dict):
        return {k: _without_clock(v) for k, v in d.items() if k not in ("wall_s", "designs_per_s")}
    if isinstance(d, list):
        return [_without_clock(v) for v in d]
    return d


def test_optimize_is_the_cli_optimize():
    ours = seatdyn.load("case3-21").optimize(excitation="acceleration:1", seed=3, generations=40)
    theirs = cli("optimize", "case3-21", "--excitation", "acceleration:1", "--seed", "3",
                 "--generations", "40", "--json", "--quiet")
    # The same function (seatdyn_app::optimize): every key and number of the JSON.
    assert list(ours) == list(theirs)
    assert _without_clock(ours) == _without_clock(theirs)
    assert ours["baseline_w"] > ours["objective_w"] > 0
    free = seatdyn.load("case2-21").optimize("displacement:0.005", unconstrained=True,
                                              seed=7, generations=20)
    t = cli("optimize", "case2-21", "--unconstrained", "--seed", "7", "--generations", "20",
            "--json", "--quiet")
    assert _without_clock(free) == _without_clock(t)
    assert free["constrained"] is False


@pytest.mark.parametrize("extra", [
    {"design": "sobol", "samples": 512},
    {"samples": 300, "seed": 4, "unconstrained": True},
    {"vary": ["K_cv1=5000:50000:4", "C_cv1=100:1000:3"], "weighted": True},
])
def test_design_sweep_is_the_cli_sweep(extra):
    ours = seatdyn.load("case2-21").design_sweep(excitation="acceleration:1", **extra)
    args = ["sweep", "case2-21", "--excitation", "acceleration:1", "--json", "--quiet"]
    for k, v in extra.items():
        if v is True:
            args.append("--" + k)
        elif isinstance(v, list):
            for x in v:
                args += ["--" + k, x]
        else:
            args += ["--" + k, str(v)]
    theirs = cli(*args)
    assert list(ours) == list(theirs)
    assert _without_clock(ours) == _without_clock(theirs)
    # The best design re-evaluates to its objective through `power` at its parameters.
    best = ours["best"]
    p = seatdyn.load("case2-21").power("acceleration:1", weighted=ours["weighted"],
                                       **best["params"])
    assert p["total_w"] == best["objective_w"]
    with pytest.raises(ValueError, match="design"):
        seatdyn.load("case2-21").design_sweep(design="halton")


def test_the_excitation_keyword_is_the_cli_grammar_and_the_old_keywords_warn():
    """One excitation grammar (issue 26 item 1): `excitation=` parsed by the CLI's parser;
    the old `input=` amplitude and ride's `road=`/`speed_kmh=` (or a bare class first)
    give the same numbers with a DeprecationWarning naming the new spelling."""
    m = seatdyn.load("case3-21")
    new = m.power(excitation="acceleration:0,1", weighted=True)
    with pytest.warns(DeprecationWarning, match='write excitation="acceleration:0,1"'):
        old = m.power(input="acceleration:0,1", weighted=True)
    assert new["total_w"] == old["total_w"] and new["per_damper_w"] == old["per_damper_w"]
    with pytest.warns(DeprecationWarning, match="excitation="):
        old_batch = m.power_batch(np.array([[4000.0]]), ["K_sv1"], input="acceleration:1")
    new_batch = m.power_batch(np.array([[4000.0]]), ["K_sv1"], excitation="acceleration:1")
    assert old_batch[0] == new_batch[0]
    with pytest.warns(DeprecationWarning, match='write excitation="road:D:50"'):
        old = m.ride("D", 50.0, duration_s=1.0)
    with pytest.warns(DeprecationWarning, match='write excitation="road:E:30"'):
        kw = m.ride(road="E", speed_kmh=30.0, duration_s=1.0)
    assert old["a_w_m_s2"] == m.ride("road:D:50", duration_s=1.0)["a_w_m_s2"]
    assert kw["a_w_m_s2"] == m.ride(excitation="road:E:30", duration_s=1.0)["a_w_m_s2"]
    # A random excitation: the CLI's mean power, the same numbers.
    for exc in ("white:0.1", "road:C:60"):
        ours = m.power(excitation=exc, weighted=True)
        theirs = cli("power", "case3-21", "--excitation", exc, "--weighted", "--json")
        assert list(ours) == list(theirs), exc
        for k in theirs:
            assert ours[k] == theirs[k], (exc, k)
    half = "model-spec/examples/half-car-seat.yaml"
    ours = seatdyn.load(os.path.join(ROOT, half)).power(
        excitation=["z_front=white:0.1", "z_rear=white:0.2"])
    theirs = cli("power", half, "--excitation", "z_front=white:0.1",
                 "--excitation", "z_rear=white:0.2", "--json")
    assert ours["per_source_w"] == theirs["per_source_w"]
    # The CLI's refusals, word for word: a kind the call cannot use, a mistyped kind.
    with pytest.raises(ValueError, match="`power` cannot use a sine excitation"):
        m.power(excitation="sine:2:1")
    with pytest.raises(ValueError, match="reads none"):
        m.power(excitation="psd:floor.csv")
    with pytest.raises(ValueError, match="did you mean `acceleration`"):
        m.power(excitation="acceleraton:1")
    with pytest.raises(ValueError, match="`ride` cannot use a sine excitation"):
        m.ride(excitation="sine:2:1")
    with pytest.raises(ValueError, match="1 to 500 km/h"):
        m.ride(excitation="road:C:900")


def test_tf_is_the_cli_tf():
    ours = seatdyn.load("case3-21").tf("z0", "z4")
    theirs = cli("tf", "case3-21", "--input", "z0", "--output", "z4", "--json")
    assert ours["gain"] == theirs["gain"]
    np.testing.assert_array_equal(ours["zeros"], [complex(a, b) for a, b in theirs["zeros"]])
    np.testing.assert_array_equal(ours["poles"], [complex(a, b) for a, b in theirs["poles"]])


def test_bad_input_is_a_value_error():
    m = seatdyn.load("case3-21")
    with pytest.raises(ValueError, match="x0 or z0"):
        m.frf([1.0], "y0")
    # The CLI's --freq bounds (docs/reliability.md), from the one check both call.
    with pytest.raises(ValueError, match=r"must lie in \[0.01, 10000\] Hz"):
        m.frf([-1.0], "z0")
    with pytest.raises(ValueError, match="increasing order"):
        m.frf([2.0, 1.0], "z0")
    # The CLI's grid grammar, log-spaced too.
    assert len(m.frf("log:0.5:80:7", "z0")) == 7


@pytest.mark.parametrize("vehicle", [True, False])
def test_ride_is_the_cli_ride_frequency_domain(vehicle):
    m = seatdyn.load("case3-21")
    ours = m.ride("road:D:50", vehicle=vehicle, duration_s=2.0, seed=3)
    args = ["ride", "case3-21", "--excitation", "road:D:50", "--duration-s", "2",
            "--seed", "3", "--json"]
    theirs = cli(*(args + ([] if vehicle else ["--no-vehicle"])))
    # The time-domain metrics too (issue 21: Python's ride lacked VDV and MTVV): the same
    # seeded road through the same simulation, so the same numbers exactly.
    for k in ("vdv_m_s1_75", "mtvv_per_channel_m_s2", "crest_factor_per_channel",
              "a_w_time_domain_m_s2"):
        assert ours[k] == theirs[k], k
    for k in ("mtvv_m_s2", "crest_factor", "duration_s", "absorbed_power_time_domain_w",
              "comfort"):
        assert ours[k] == theirs[k], k
    assert ours["a_w_m_s2"] == theirs["a_w_m_s2"]
    assert ours["absorbed_power_w"] == theirs["absorbed_power_w"]
    assert ours["dof_rms"] == theirs["dof_rms"]
    assert ours["vtv_m_s2"] == theirs["vtv_m_s2"]
    assert ours["health_a_w_m_s2"] == theirs["health_a_w_m_s2"]
    for ax, v in theirs["seat_value_percent"].items():
        if isinstance(v, float):
            assert ours["seat_value_percent"][ax] == v


def test_named_inputs_by_name_and_the_rigid_floor_by_superposition():
    # The half car's axles by name give the CLI's numbers, and `z0` (every ground moving
    # together) is their sum: the model is linear, so the responses superpose.
    spec = str(ROOT / "model-spec" / "examples" / "half-car-seat.yaml")
    m = seatdyn.load(spec)
    f = np.array([1.0, 3.0, 7.0])
    front, rear, both = (m.frf(f, u) for u in ("z_front", "z_rear", "z0"))
    assert np.allclose(front + rear, both, rtol=1e-9, atol=1e-12)
    theirs = cli("frf", spec, "--input", "z_rear", "--freq", "1,3,7", "--json")
    for i, d in enumerate(m.dof_names):
        for j in range(len(f)):
            re, im = theirs["response"][d][j]
            assert rear[j, i] == complex(re, im)
    with pytest.raises(ValueError):
        m.frf(f, "z_middle")


@pytest.mark.parametrize("large_motion", [False, True])
def test_simulate_is_the_cli_simulate(large_motion):
    # The example seat with end-stops, friction and a foam curve: the same app function
    # behind both, so the same numbers exactly (wall time aside), in both kinematics; an
    # override reaches the nonlinear model as --param does.
    ex = "model-spec/examples/suspension-endstops.yaml"
    m = seatdyn.load(str(ROOT / ex))
    ours = m.simulate("sine:1.5:4", duration_s=2.0, large_motion=large_motion, C_sv1=900.0)
    args = ["simulate", str(ROOT / ex), "--excitation", "sine:1.5:4", "--duration-s", "2",
            "--param", "C_sv1=900", "--json", "--quiet"]
    theirs = cli(*(args + (["--large-motion"] if large_motion else [])))
    assert set(ours) == set(theirs)
    for k in theirs:
        if k != "wall_s":
            assert ours[k] == theirs[k], k
    assert ours["kinematics"] == ("large_motion" if large_motion else "linear")
    assert any(e["kind"] == "slip" for e in ours["events"])
    with pytest.raises(ValueError, match="duration_s 0: must be in"):
        m.simulate("sine:1:1", duration_s=0.0)
    with pytest.raises(ValueError, match="frequency \\(Hz\\) must be finite and positive"):
        m.simulate("sine:0:1")


def test_design_sweep_limits_are_metres_and_the_old_millimetres_warn():
    m = seatdyn.load("case2-21")
    new = m.design_sweep(samples=64, excitation="acceleration:1",
                         limits=["cushion.cv1:static_m=0.06"])
    with pytest.warns(DeprecationWarning, match="static_m=0.06"):
        old = m.design_sweep(samples=64, excitation="acceleration:1",
                             limits=["cushion.cv1:static=60"])
    assert _without_clock(old) == _without_clock(new)
    with pytest.raises(ValueError, match=r"\[0, 1\) m"):
        m.design_sweep(samples=64, limits=["cushion.cv1:static_m=60"])
