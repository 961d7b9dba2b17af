"""A study: a table of cases through one seatdyn analysis, on a `dask.distributed` cluster.

    from dask.distributed import Client
    import pandas as pd, seatdyn.study

    client = Client("tcp://scheduler:8786")          # or a LocalCluster, or dask-jobqueue
    cases = pd.DataFrame({"K_sv1": ..., "C_sv1": ..., "m_hip": ...})   # parameter columns, SI
    out = seatdyn.study.run(client, cases, model="case3-21", fn="power",
                            input="acceleration:1", weighted=True)
    out["total_w"]                                    # one row per case, in order

The table is cut into chunks; each chunk is one task, `Model.sweep` on a worker (the model
travels pickled: its source and parameter overrides, so the workers need no spec files).
The results are gathered in the cases' order, so the table is bit-identical to the same
study in one process (`client=None` runs it here). A task lost with its worker is rerun by
Dask; one that raised is retried `retries` times.
"""

import math
import uuid

import numpy as np

from . import Model, load

__all__ = ["run"]


def _chunk(model, names, x, fn, options, first=0):
    """One task: the chunk's designs (rows `first`… of the table) through `fn`."""
    return model.sweep(x, names, fn=fn, row_offset=first, **options)


def _model(model):
    if isinstance(model, Model):
        return model
    if isinstance(model, str):
        return load(model)
    raise TypeError(f"model: expected a built-in name, a spec path or a seatdyn.Model, "
                    f"not {type(model).__name__}")


def _designs(cases):
    import pandas as pd

    if not isinstance(cases, pd.DataFrame):
        raise TypeError(f"cases: expected a pandas DataFrame (one column per parameter), "
                        f"not {type(cases).__name__}")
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


def run(client, cases, model, fn="power", *, chunk_size=None, retries=3, quiet=False,
        **options):
    """Run every row of `cases` (a DataFrame whose columns are parameter names, SI) through
    `fn` ("power" or "ride", with that call's keyword options) on `client` (a
    `dask.distributed.Client`; `None` runs here). Returns a DataFrame: the cases' columns
    and index, then one column per scalar of the result (`total_w` for power), each equal
    to the single call `Model.<fn>(..., **row)`'s value.
    """
    m = _model(model)
    names, x = _designs(cases)
    if isinstance(retries, bool) or not isinstance(retries, (int, np.integer)) or retries < 0:
        raise ValueError(f"retries: expected a non-negative integer, not {retries!r}")
    # The first case here: a bad option or parameter is reported at once, not per task.
    probe = _chunk(m, names, x[:1], fn, dict(options))
    clash = [c for c in probe if c in names]
    if clash:
        raise ValueError(f"cases: column {clash[0]!r} is also a result column of {fn!r}")
    n = len(x)
    workers = len(client.scheduler_info().get("workers", {})) if client is not None else 1
    size = _chunk_size(n, chunk_size, workers)
    bounds = [(i, min(i + size, n)) for i in range(0, n, size)]
    if client is None:
        parts = [_chunk(m, names, x[a:b], fn, dict(options), a) for a, b in bounds]
    else:
        token = uuid.uuid4().hex
        futures = [
            client.submit(_chunk, m, names, x[a:b], fn, dict(options), a, retries=retries,
                          pure=False, key=f"seatdyn-study-{token}-{k}")
            for k, (a, b) in enumerate(bounds)
        ]
        parts = _gather(client, futures, quiet)
    out = cases.copy()
    for col in probe:
        values = [p[col] for p in parts]
        out[col] = np.concatenate(values) if values else np.empty(0)
    return out
