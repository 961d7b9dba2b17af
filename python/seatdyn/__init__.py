"""seatdyn: seated-occupant vibration models from Python (the Rust runtime through PyO3).

`load`, `models` and `Model` come from the compiled extension `seatdyn._native`;
`seatdyn.study.run` runs a table of cases on a Dask cluster (Dask and pandas are imported
only when it runs: `pip install "seatdyn[study]"`).
"""

from ._native import Model, load, models

__all__ = ["Model", "load", "models", "study"]


def _restore(state):
    """Rebuild a pickled `Model` from its state (the target of `Model.__reduce__`)."""
    return Model._from_state(state)


from . import study  # noqa: E402  (after Model and load, which it uses)
