"""A study: a table of cases through one seatdyn analysis, on a `dask.distributed` cluster.

    from dask.distributed import Client
    import pandas as pd, seatdyn.study

    client = Client("tcp://scheduler:8786")          # or a LocalCluster, or dask-jobqueue
    cases = pd.DataFrame({"K_sv1": ..., "C_sv1": ..., "m1": ...})      # parameter columns, SI
    out = seatdyn.study.run(client, cases, model="case3-21", fn="power",
                            excitation="acceleration:1", weighted=True)
    out["total_w"]                                    # one row per case, in order

Columns named after an option of `fn` (`INPUTS`: `excitation` for ride and power, e.g.
`road:C:60`; `input` for power; the deprecated `road` and `speed_kmh` for ride) vary it per case — design × occupant × input in one table. The table is cut
into chunks (per input); each chunk is one task, `Model.sweep` on a worker (the model
travels pickled: its source and parameter overrides, so the workers need no spec files).
The results are gathered in the cases' order, so the table is bit-identical to the same
study in one process (`client=None` runs it here). A task lost with its worker is rerun by
Dask; one that raised is retried `retries` times.
"""

import math
import re
import uuid

import numpy as np

from . import Model, load

__all__ = ["run", "INPUTS"]

# The options of each `fn` a case table may vary per case, as columns (the input axis of a
# study: amplitude, road class, speed, …); any other column is a parameter.
INPUTS = {"power": ("excitation", "input", "weighted", "dampers"),
          "ride": ("excitation", "road", "speed_kmh", "vehicle")}


def _chunk(model, names, x, fn, options, rows):
    """One task: the chunk's designs (rows `rows` of the table) through `fn`. An error
    names the row of the table."""
    contiguous = len(rows) == 0 or rows[-1] - rows[0] == len(rows) - 1
    if contiguous:
        return model.sweep(x, names, fn=fn, row_offset=int(rows[0]) if len(rows) else 0,
                           **options)
    try:
        return model.sweep(x, names, fn=fn, **options)
    except ValueError as e:
        bad = re.match(r"X row (\d+): (.*)", str(e), re.S)
        if bad is None:
            raise
        raise ValueError(f"X row {rows[int(bad[1])]}: {bad[2]}") from None


def _model(model):
    if isinstance(model, Model):
        return model
    if isinstance(model, str):
        return load(model)
    raise TypeError(f"model: expected a built-in name, a spec path or a seatdyn.Model, "
                    f"not {type(model).__name__}")


def _frame(cases):
    import pandas as pd

    if not isinstance(cases, pd.DataFrame):
        raise TypeError(f"cases: expected a pandas DataFrame (one column per parameter), "
                        f"not {type(cases).__name__}")
    return cases


def _designs(cases):
    names = [str(c) for c in cases.columns]
    if len(set(names)) != len(names):
        raise ValueError("cases: a column name appears twice")
    try:
        x = np.ascontiguousarray(cases.to_numpy(dtype=np.float64))
    except (TypeError, ValueError) as e:
        raise ValueError(f"cases: every column must hold numbers ({e})") from None
    return names, x.reshape(len(cases), len(names))


def _chunk_size(n, chunk_size, workers):
    if chunk_size is None:
        # A few chunks per worker balance the load; 5000 cases bound a task's memory.
        return max(1, min(5000, math.ceil(n / (4 * max(workers, 1)))))
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, (int, np.integer)) \
            or chunk_size < 1:
        raise ValueError(f"chunk_size: expected a positive integer, not {chunk_size!r}")
    return int(chunk_size)


def _gather(client, parts, quiet):
    """Submitted futures' results, in submission order, with a progress bar unless quiet."""
    if not quiet:
        from distributed import as_completed
        from tqdm.auto import tqdm

        with tqdm(total=len(parts), desc="seatdyn study", unit="chunk") as bar:
            for _ in as_completed(parts):
                bar.update(1)
    return client.gather(parts)


def _groups(cases, fn, options):
    """The cases' input columns (those naming an option of `fn`) and, per distinct value
    of them in order of first appearance, the options and the positions of its rows."""
    varying = [c for c in cases.columns if c in INPUTS.get(fn, ())]
    for c in varying:
        if c in options:
            raise ValueError(f"cases: column {c!r} and the keyword {c}= both set it")
    if not varying:
        return varying, [(dict(options), np.arange(len(cases)))]
    groups = []
    # dropna=False: a missing value is an input like any other (and an error of its own).
    for key, rows in cases.groupby(varying, sort=False, dropna=False).indices.items():
        key = key if isinstance(key, tuple) else (key,)
        value = {c: (v.item() if isinstance(v, np.generic) else v) for c, v in zip(varying, key)}
        groups.append(({**options, **value}, np.asarray(rows)))
    return varying, groups


def _tasks(groups, size):
    """(options, row positions) of every chunk: each group cut into chunks of `size`."""
    return [(opts, rows[i:i + size]) for opts, rows in groups for i in range(0, len(rows), size)]


def run(client, cases, model, fn="power", *, chunk_size=None, retries=3, quiet=False,
        **options):
    """Run every row of `cases` through `fn` ("power" or "ride", with that call's keyword
    options) on `client` (a `dask.distributed.Client`; `None` runs here). The columns of
    `cases` (a DataFrame) are parameter names (SI), or options of `fn` that vary per case
    (`INPUTS`: e.g. `excitation` for ride). Returns a DataFrame: the cases'
    columns and index, then one column per scalar of the result (`total_w` for power), each
    equal to the single call `Model.<fn>(..., **row)`'s value.
    """
    m = _model(model)
    if isinstance(retries, bool) or not isinstance(retries, (int, np.integer)) or retries < 0:
        raise ValueError(f"retries: expected a non-negative integer, not {retries!r}")
    varying, groups = _groups(_frame(cases), fn, options)
    names, x = _designs(cases.drop(columns=varying))
    # The first case of each input here: a bad option or parameter is reported at once.
    columns = None
    for opts, rows in groups:
        probe = list(_chunk(m, names, x[rows[:1]], fn, opts, rows[:1]))
        if columns is not None and probe != columns:
            raise ValueError(f"cases: the inputs give different result columns of {fn!r}")
        columns = probe
    columns = columns or []
    clash = [c for c in columns if c in cases.columns]
    if clash:
        raise ValueError(f"cases: column {clash[0]!r} is also a result column of {fn!r}")
    workers = len(client.scheduler_info().get("workers", {})) if client is not None else 1
    tasks = _tasks(groups, _chunk_size(len(x), chunk_size, workers))
    if client is None:
        parts = [_chunk(m, names, x[rows], fn, opts, rows) for opts, rows in tasks]
    else:
        token = uuid.uuid4().hex
        futures = [
            client.submit(_chunk, m, names, x[rows], fn, opts, rows, retries=retries,
                          pure=False, key=f"seatdyn-study-{token}-{k}")
            for k, (opts, rows) in enumerate(tasks)
        ]
        parts = _gather(client, futures, quiet)
    out = cases.copy()
    for col in columns:
        values = np.empty(len(x))
        for (_, rows), part in zip(tasks, parts):
            values[rows] = part[col]
        out[col] = values
    return out
