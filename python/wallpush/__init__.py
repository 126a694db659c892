"""wallpush from Python: scenarios, runs and controllers of the C++ simulator (issue 14).

Units are SI throughout (s, m, kg, N, N m) and angles are in radians, as in the C++ core and
the scenario files (README "Scenario reference"). The C++ loop runs with the GIL released, so
runs in several Python threads proceed in parallel; Ctrl-C (SIGINT) stops a run promptly with
KeyboardInterrupt.

    import wallpush
    r = wallpush.run("scenarios/report-step-response.yaml", seed=3)
    r.summary["max_abs_contact_yaw"], r.timeseries["contact_yaw"]
"""

import os as _os

from . import _wallpush
from ._wallpush import (  # noqa: F401  (re-exported)
    Command,
    ContactController,
    Controller,
    InputError,
    Measurement,
    Setpoints,
)

__all__ = [
    "__version__", "InputError", "load_scenario", "run", "Result", "design", "Controller", "ContactController",
    "Command", "Measurement", "Setpoints", "plant_names", "controller_names",
]

#: The project version, the same as `wallpush --version`.
__version__ = _wallpush.__version__


def _sets(sets):
    """`--set` style overrides ("key=value", or a dict {dotted key: value}) as a list of strings."""
    if sets is None:
        return []
    if isinstance(sets, str):
        return [sets]
    if isinstance(sets, dict):
        return [f"{k}={_yaml_value(v)}" for k, v in sets.items()]
    return list(sets)


def _yaml_value(v):
    """A Python value as the YAML text of a `--set` value (floats in their shortest round-trip form)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if v is None:
        return "null"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_yaml_value(x) for x in v) + "]"
    return repr(v) if isinstance(v, float) else str(v)


def _source(scenario):
    """A scenario argument for the extension: a dict as is, else a path (str or os.PathLike)."""
    return scenario if isinstance(scenario, dict) else _os.fspath(scenario)


def load_scenario(path_or_dict, sets=None):
    """The scenario (a YAML path or a dict with the same keys) validated by the same strict parser
    as `wallpush run`, with `sets` applied first (like `--set`: "key=value" strings or a dict),
    as plain data (dicts, lists, numbers, strings). Raises InputError on an unknown key, a wrong
    type or a bad value. Relative vehicle files in a dict are read from the current folder."""
    return _wallpush.load_scenario(_source(path_or_dict), _sets(sets))


class Result:
    """One run: `summary` (the dict summary.json holds) and `timeseries` (timeseries.csv's
    columns, by name, as 1-D float64 NumPy arrays; SI units and rad)."""

    def __init__(self, summary, names, columns):
        self.summary = summary
        self.timeseries = dict(zip(names, columns))

    def to_pandas(self):
        """The time series as a pandas DataFrame (columns in timeseries.csv's order)."""
        import pandas as pd

        return pd.DataFrame(self.timeseries)

    def __repr__(self):
        s = self.summary
        rows = len(next(iter(self.timeseries.values()))) if self.timeseries else 0
        return (f"<wallpush.Result {s['scenario']} on {s['plant']}: "
                f"{'stable' if s['stable'] else 'DIVERGED'}, {s['steps']} steps, {rows} rows>")


def run(scenario, seed=None, controller=None, output_rate=None, sets=None):
    """Runs a scenario (YAML path or dict) on the plant it names, as `wallpush run` does.

    seed: the disturbance's seed (as --seed); output_rate: time-series rows per second, Hz (0:
    none); sets: more `--set` overrides; controller: a wallpush.Controller (a Python subclass or
    a ContactController) run instead of the scenario's, through the same loop, mixer and
    saturation. A Python exception inside its update ends the run (the summary would name it in
    `failure`) and is re-raised here with its traceback. Returns a Result.
    """
    extra = _sets(sets)
    if seed is not None:
        extra.append(f"seed={int(seed)}")
    if output_rate is not None:
        extra.append(f"output.rate={_yaml_value(float(output_rate))}")
    summary, names, columns = _wallpush.run(_source(scenario), extra, controller)
    return Result(summary, names, columns)


def design(vehicle=None, force_range=(2, 15), Q=None, R=None, model="report"):
    """The contact-yaw LQR design (report sections 4.2 and 5.1), as `wallpush design --json`.

    vehicle: None (the report's), a vehicle file, a built-in name or a dict of vehicle keys;
    force_range: (LO, HI) in N whose pitch extremes are averaged (eq. 12); Q, R: the diagonals of
    the weights of x = [Psi rad, Psi' rad/s, phi rad, phi' rad/s] (default 1 0 1 0) and
    u = [tau_phi, tau_psi] N m (default 1 5); model: "report" (eq. 17) or a plant that linearises
    itself ("multibody"). Returns a dict: A, B, Q, R, K, N as 2-D NumPy arrays,
    closed_loop_poles as a complex NumPy array (1/s), theta_bar (rad), thrust (N), and the JSON's
    riccati_residual, model, vehicle and units. Bad inputs raise InputError naming the
    program's option (--force-range, --Q, --R, --model).
    """
    import numpy as np

    def diagonal(w, default, name):
        """A weight as its diagonal: a 1-D sequence, or a diagonal matrix."""
        if w is None:
            return default
        w = np.asarray(w, dtype=np.float64)
        if w.ndim == 2:
            if np.any(w != np.diag(np.diag(w))):
                raise ValueError(f"{name} must be diagonal (the program's --{name} takes its diagonal)")
            w = np.diag(w)
        return [float(x) for x in np.ravel(w)]

    q = diagonal(Q, [1.0, 0.0, 1.0, 0.0], "Q")
    r = diagonal(R, [1.0, 5.0], "R")
    lo, hi = force_range
    d = _wallpush.design(vehicle, (float(lo), float(hi)), q, r, model)
    for key in ("A", "B", "Q", "R", "K", "N"):
        d[key] = np.array(d[key], dtype=np.float64)
    d["closed_loop_poles"] = np.array([complex(re, im) for re, im in d["closed_loop_poles"]], dtype=np.complex128)
    return d


def plant_names():
    """The registered plants (`plant:` values)."""
    return _wallpush.plant_names()


def controller_names():
    """The registered controllers (`controller.type` values)."""
    return _wallpush.controller_names()
