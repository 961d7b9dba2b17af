"""`seatdyn.study.run` against a real dask.distributed cluster: a scheduler and two worker
processes (one thread each) talking over loopback. Every study is compared bit for bit with
the single-process loop of per-case calls, including one whose worker is killed mid-study."""

import logging
import os
import signal
import threading
import time

import numpy as np
import pandas as pd
import pytest
from dask.distributed import Client, LocalCluster

import seatdyn  # `seatdyn.study` comes with it


@pytest.fixture(scope="module")
def client():
    with LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1",
                      dashboard_address=None, silence_logs=logging.ERROR) as cluster, \
            Client(cluster) as c:
        yield c


def product(seats, occupants):
    """Every seat design with every occupant: the rows of `seats` × the rows of `occupants`."""
    s = seats.loc[seats.index.repeat(len(occupants))].reset_index(drop=True)
    o = pd.concat([occupants] * len(seats), ignore_index=True)
    return pd.concat([s, o], axis=1)


def cases(model, n_seats, n_occupants, seed=3):
    """Seats within case3-21's declared design bounds (model-spec/models/case3-21.yaml) ×
    occupants whose body masses are the model's scaled by 0.8–1.25."""
    rng = np.random.default_rng(seed)
    bounds = {"K_sv1": (100, 10000), "C_sv1": (100, 5000), "K_cv1": (1000, 30000),
              "C_cv1": (100, 5000)}
    seats = pd.DataFrame({k: rng.uniform(lo, hi, n_seats) for k, (lo, hi) in bounds.items()})
    defaults = seatdyn.load(model).params_default
    masses = [k for k in ("m1", "m2", "m3", "m4", "m5") if k in defaults]
    scale = rng.uniform(0.8, 1.25, n_occupants)
    occupants = pd.DataFrame({k: defaults[k] * scale for k in masses})
    return product(seats, occupants)


def per_call(model, table, fn="power", **options):
    """The single-process loop: one `Model.<fn>` call per row."""
    m = seatdyn.load(model)
    call = getattr(m, fn)
    return [call(**options, **{k: float(v) for k, v in row.items()})
            for row in table.to_dict("records")]


def test_the_contract_call_gives_the_per_call_power(client, capsys):
    table = cases("case3-21", 50, 10)
    # The contract's spelling (issue 25), deprecated by issue 26's one grammar: it warns once
    # and gives the new spelling's numbers (`per_call` below uses excitation=).
    with pytest.warns(DeprecationWarning, match='write excitation="acceleration:1"'):
        out = seatdyn.study.run(client, table, model="case3-21", fn="power",
                                input="acceleration:1", weighted=True)
    assert list(out.columns) == list(table.columns) + ["total_w"]
    assert out.index.equals(table.index)
    pd.testing.assert_frame_equal(out[table.columns], table)
    want = [r["total_w"] for r in per_call("case3-21", table, excitation="acceleration:1",
                                           weighted=True)]
    assert out["total_w"].tolist() == want
    err = capsys.readouterr().err
    assert "seatdyn study" in err and "chunk" in err  # the progress bar


def test_ten_thousand_cases_on_the_cluster_are_the_single_process_loop(client, capsys):
    model = "boileau-rakheja4-suspension"
    table = cases(model, 1000, 10)
    assert len(table) == 10_000
    out = seatdyn.study.run(client, table, model=model, fn="power", excitation="acceleration:1",
                            weighted=True, quiet=True)
    assert capsys.readouterr().err == ""
    want = [r["total_w"] for r in per_call(model, table, excitation="acceleration:1",
                                           weighted=True)]
    assert out["total_w"].tolist() == want
    # In one process (`client=None`), chunked the same way: the same bits.
    here = seatdyn.study.run(None, table[:2000], model=model, excitation="acceleration:1",
                             weighted=True)
    assert here["total_w"].tolist() == want[:2000]


def test_a_ride_study_over_roads_and_speeds_with_a_spec_file_model(client):
    # design × occupant × input: the road (class and speed) is a column too, shuffled so
    # each input's cases are scattered through the table.
    inputs = pd.DataFrame({"excitation": ["road:C:40", "road:D:50", "road:C:70", "road:E:30"]})
    table = cases("case3-21", 4, 3).merge(inputs, how="cross")
    table = table.sample(frac=1.0, random_state=5).reset_index(drop=True)
    spec = os.path.join(os.path.dirname(__file__), "..", "..", "model-spec", "models",
                        "case3-21.yaml")
    m = seatdyn.load(spec).with_params(m_st=20.0)
    out = seatdyn.study.run(client, table, model=m, fn="ride", chunk_size=5, quiet=True)
    assert list(out.columns[:len(table.columns)]) == list(table.columns)
    for i, row in enumerate(table.to_dict("records")):
        excitation = row.pop("excitation")
        one = m.ride(excitation, duration_s=1.0, **row)
        assert out["vtv_m_s2"][i] == one["vtv_m_s2"]
        assert out["health_a_w_m_s2"][i] == one["health_a_w_m_s2"]
        assert out["absorbed_power_w"][i] == one["absorbed_power_w"]
        for ch, v in one["a_w_m_s2"].items():
            assert out[f"a_w_m_s2.{ch}"][i] == v
    # A bad case is named by its row of the table, wherever its input's chunk put it.
    bad = table.copy()
    bad.loc[29, "C_sv1"] = -1.0
    with pytest.raises(ValueError, match="X row 29: parameter C_sv1=-1"):
        seatdyn.study.run(None, bad, model=m, fn="ride", chunk_size=5)
    with pytest.raises(ValueError, match="both set it"):
        seatdyn.study.run(None, table, model=m, fn="ride", excitation="road:C:40")
    # The deprecated road and speed_kmh columns: the road excitation they spell, with a
    # DeprecationWarning, the same numbers.
    old = table.head(8).copy()
    road_speed = old.pop("excitation").str.split(":", expand=True)
    old.insert(0, "road", road_speed[1])
    old.insert(1, "speed_kmh", road_speed[2].astype(float))
    with pytest.warns(DeprecationWarning):
        got = seatdyn.study.run(None, old, model=m, fn="ride", quiet=True)
    assert got["vtv_m_s2"].tolist() == out["vtv_m_s2"][:8].tolist()
    with pytest.raises(ValueError, match=r"road:[C-E]:NaN`: speed \(km/h\) must be finite"):
        seatdyn.study.run(None, old.assign(speed_kmh=np.nan), model=m, fn="ride")


def test_a_worker_killed_mid_study_is_recovered_and_the_result_is_identical(client):
    model = "boileau-rakheja4-suspension"
    table = cases(model, 300, 10)
    pids = client.run(os.getpid)
    victim, pid = sorted(pids.items())[0]
    seen = {}

    def kill_when_busy():
        # Kill the worker while it is running one of the study's tasks.
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            busy = client.processing().get(victim, ())
            if any(str(k).startswith("seatdyn-study-") for k in busy):
                seen["busy"] = list(busy)
                os.kill(pid, signal.SIGKILL)
                seen["at"] = time.monotonic()
                return
            time.sleep(0.02)

    killer = threading.Thread(target=kill_when_busy)
    killer.start()
    out = seatdyn.study.run(client, table, model=model, excitation="acceleration:1",
                            weighted=True, chunk_size=50, retries=2, quiet=True)
    finished = time.monotonic()
    killer.join()
    assert "at" in seen and seen["at"] < finished, "the worker was not killed mid-study"
    want = [r["total_w"] for r in per_call(model, table, excitation="acceleration:1",
                                           weighted=True)]
    assert len(out) == len(table) and out["total_w"].tolist() == want
    client.wait_for_workers(2, timeout=60)
    assert pid not in client.run(os.getpid).values()  # the nanny started a new worker


def test_bad_studies_are_clear_errors():
    table = cases("case3-21", 2, 2)
    run = seatdyn.study.run
    with pytest.raises(TypeError, match="cases: expected a pandas DataFrame"):
        run(None, table.to_numpy(), model="case3-21")
    with pytest.raises(TypeError, match="model: expected"):
        run(None, table, model=3)
    with pytest.raises(ValueError, match="no parameter `K_nope`"):
        run(None, table.rename(columns={"K_sv1": "K_nope"}), model="case3-21")
    with pytest.raises(ValueError, match="cases: every column must hold numbers"):
        run(None, table.assign(K_sv1="soft"), model="case3-21")
    with pytest.raises(ValueError, match="fn `pwoer`"):
        run(None, table, model="case3-21", fn="pwoer")
    with pytest.raises(TypeError, match="unexpected keyword argument 'weigthed'"):
        run(None, table, model="case3-21", weigthed=True)
    with pytest.raises(ValueError, match="chunk_size"):
        run(None, table, model="case3-21", chunk_size=0)
    with pytest.raises(ValueError, match="retries"):
        run(None, table, model="case3-21", retries=-1)
    with pytest.raises(ValueError, match="X row 1: parameter C_sv1=-5"):
        run(None, table.assign(C_sv1=[1.0, -5.0, 1.0, 1.0]), model="case3-21")
    with pytest.raises(ValueError, match="total_w"):
        run(None, table.assign(total_w=1.0), model="case3-21")
