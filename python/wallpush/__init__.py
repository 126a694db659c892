"""wallpush from Python: scenarios, runs, controllers, fits and sweeps of the C++ simulator.

Units are SI throughout (s, m, kg, N, N m) and angles are in radians, as in the C++ core and
the scenario files (docs/reference/scenario.md; the package: docs/reference/python.md). The
C++ loop runs with the GIL released, so runs in several Python threads proceed in parallel;
Ctrl-C (SIGINT) stops a run promptly with KeyboardInterrupt.

    import wallpush
    r = wallpush.run("scenarios/report-step-response.yaml", seed=3)
    r.summary["max_abs_contact_yaw"], r.timeseries["contact_yaw"]
    f = wallpush.fit("log.csv")                                    # fit.json's dict
    s = wallpush.sweep("scenarios/slip-limit-force-friction.yaml")  # sweep.json + frames
"""

import json as _json
import os as _os
import tempfile as _tempfile

from . import _wallpush
from ._wallpush import (  # noqa: F401  (re-exported)
    Command,
    ContactController,
    Controller,
    InputError,
    Measurement,
    Setpoints,
    builtin_controller,
)

__all__ = [
    "__version__", "InputError", "load_scenario", "run", "Result", "design", "Controller", "ContactController",
    "Command", "Measurement", "Setpoints", "builtin_controller", "plant_names", "controller_names", "fit", "sweep", "merge",
    "read_sweep", "inspect",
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


def run(scenario, seed=None, controller=None, output_rate=None, sets=None, lab_log=None, out=None, plots=None,
        max_output=None):
    """Runs a scenario (YAML path or dict) on the plant it names, as `wallpush run` does (the same
    library call).

    seed: the disturbance's seed (as --seed); output_rate: time-series rows per second, Hz (0:
    none); sets: more `--set` overrides; controller: a wallpush.Controller (a Python subclass or
    a ContactController) run instead of the scenario's, through the same loop, mixer and
    saturation. A Python exception inside its update ends the run (the summary would name it in
    `failure`) and is re-raised here with its traceback; lab_log: also write a synthetic lab log
    as `--lab-log` does: a path (FILE.csv: the canonical log; FILE.yaml: three streams and their
    mapping) or (path, sensor-model YAML); it needs output rows at the sensor rate (output.rate
    1000 Hz by default); out (`-o`): also write the program's folder (timeseries.csv,
    summary.json, the PNG plots) there; plots (`--no-plots` when False): draw the plots in `out`;
    max_output (`--max-output`): refuse a run whose timeseries.csv would take more bytes. Returns
    a Result.
    """
    extra = _sets(sets)
    if seed is not None:
        extra.append(f"seed={int(seed)}")
    if output_rate is not None:
        extra.append(f"output.rate={_yaml_value(float(output_rate))}")
    if lab_log is not None and isinstance(lab_log, (str, _os.PathLike)):
        lab_log = [lab_log]
    options = {"lab_log": lab_log, "out": out, "plots": plots, "max_output": max_output}
    summary, names, columns = _wallpush.run(_source(scenario), extra, controller, options)
    return Result(summary, names, columns)


def design(vehicle=None, force_range=None, Q=None, R=None, model=None, report_matrices=None):
    """The contact-yaw LQR design (report sections 4.2 and 5.1), as `wallpush design --json`.

    vehicle: None (the report's), a vehicle file, a built-in name or a dict of vehicle keys;
    force_range: (LO, HI) in N whose pitch extremes are averaged (eq. 12; default 2 15); Q, R: the
    diagonals of the weights of x = [Psi rad, Psi' rad/s, phi rad, phi' rad/s] (default 1 0 1 0)
    and u = [tau_phi, tau_psi] N m (default 1 5); model: "report" (eq. 17, the default) or a plant
    that linearises itself ("multibody"); report_matrices: the report's printed, rounded A (eq. 17)
    and B (eq. 21) instead of derived ones (`--report-matrices`). The defaults are the
    library's (`wallpush design`'s). Returns a dict: A, B, Q, R, K, N as 2-D NumPy arrays,
    closed_loop_poles as a complex NumPy array (1/s), theta_bar (rad), thrust (N), and the JSON's
    riccati_residual, model, vehicle and units. Bad inputs raise InputError naming the
    program's option (--force-range, --Q, --R, --model).
    """
    import numpy as np

    def diagonal(w, name):
        """A weight as its diagonal: a 1-D sequence, or a diagonal matrix (None: the default)."""
        if w is None:
            return None
        w = np.asarray(w, dtype=np.float64)
        if w.ndim == 2:
            if np.any(w != np.diag(np.diag(w))):
                raise ValueError(f"{name} must be diagonal (the program's --{name} takes its diagonal)")
            w = np.diag(w)
        return [float(x) for x in np.ravel(w)]

    options = {"force_range": force_range, "Q": diagonal(Q, "Q"), "R": diagonal(R, "R"), "model": model,
               "report_matrices": report_matrices}
    d = _wallpush.design(vehicle, options)
    for key in ("A", "B", "Q", "R", "K", "N"):
        d[key] = np.array(d[key], dtype=np.float64)
    d["closed_loop_poles"] = np.array([complex(re, im) for re, im in d["closed_loop_poles"]], dtype=np.complex128)
    return d


def fit(log, map=None, vehicle=None, **options):
    """Identifies a vehicle from a lab log, as `wallpush fit` does (the same library call), and
    returns fit.json's content as a dict (parameters with value, std, ci95 (value -+ t_{0.975, dof} std),
    dof (the std's effective degrees of freedom), unit (kg m^2, 1, ...),
    residual_rms, samples, segments, converged, rank, specification_test, warnings, ...).

    log: the canonical lab-log CSV (`wallpush fit LOG`), or None with map: a mapping YAML naming
    several instrument streams (`--map`); vehicle: the vehicle YAML whose mass (kg) and contact
    distance (m) are used and whose inertias start the fit (`--vehicle`; default the report's);
    options: the program's fit options by their long names with `-` as `_`: model ("report" or
    "multibody"), params (a parameter YAML), fix ("name=value", a list of them or a dict
    {name: value}, SI), free (a name or a list), smoothing (s), discretisation ("zoh", the default, for a real vehicle or the simulator at
    integrator: rk4; "euler" for the simulator's default Euler logs), slip_threshold (m/s), max_memory
    (bytes), write_vehicle (a path: the vehicle YAML with the identified values), out (a folder:
    the program's fit.json, CSVs and plots) and plots (False: no plots; also no_plots=True). An unknown option, a bad value or a bad
    log raises InputError naming it (the option as `--long-name`; the log's file, row and column).
    The fit runs with the GIL released.
    """
    return _wallpush.fit(dict(options, log=log, map=map, vehicle=vehicle))


def _table(path):
    """A results CSV as a pandas DataFrame with every number read back to the same double
    (float_precision="round_trip"; empty cells NaN), or without pandas as {column: NumPy array}
    (float64 where every cell is a number or empty, else an object array of the texts)."""
    try:
        import pandas as pd
    except ImportError:
        pd = None
    if pd is not None:
        # Only an empty cell is missing: a text such as "none" or "NA" stays a text.
        return pd.read_csv(path, float_precision="round_trip", keep_default_na=False, na_values=[""])
    import csv

    import numpy as np

    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    table = {}
    for i, name in enumerate(rows[0]):
        cells = [r[i] for r in rows[1:]]
        try:
            table[name] = np.array([float(c) if c != "" else np.nan for c in cells], dtype=np.float64)
        except ValueError:
            table[name] = np.array(cells, dtype=object)
    return table


def read_sweep(folder):
    """A sweep's results folder (what `wallpush sweep` writes) as wallpush.sweep returns it:
    sweep.json's dict with `runs` and `points` (there the counts) replaced by runs.csv and
    points.csv as tables (pandas DataFrames, or dicts of NumPy arrays without pandas) and, when
    a boundary was searched, `boundary_lines`: boundary.csv as a table."""
    folder = _os.fspath(folder)
    with open(_os.path.join(folder, "sweep.json")) as f:
        result = _json.load(f)
    result["runs"] = _table(_os.path.join(folder, "runs.csv"))
    result["points"] = _table(_os.path.join(folder, "points.csv"))
    if _os.path.exists(_os.path.join(folder, "boundary.csv")):
        result["boundary_lines"] = _table(_os.path.join(folder, "boundary.csv"))
    return result


def _folder_result(folder, report):
    """What sweep and merge return for a results folder: read_sweep's dict; for a shard (no
    results yet) part.json's dict (name, inputs_hash, shard, shards, runs, complete, ...)."""
    if report["finalised"]:
        return read_sweep(folder)
    with open(_os.path.join(folder, "part.json")) as f:
        return _json.load(f)


def sweep(spec, jobs=None, out=None, shard=None, resume=None, lockstep=None, plots=None, max_memory=None):
    """Runs a parameter sweep / Monte Carlo study, as `wallpush sweep` does (the same library call,
    on the same plants), and returns its results (see read_sweep): the dict of sweep.json (name,
    inputs_hash, version, seeds, seed, timing, boundary, static_bounds, units, warnings) with
    `runs` (runs.csv: one row a run) and `points` (points.csv: one row a design point, with the
    probabilities and their Wilson 95 % intervals) as tables, SI units.

    spec: a sweep YAML path, or a dict with the same keys (relative paths from the current
    folder). The program's options, with its meaning:
    - jobs (`--jobs`): worker threads (None or 0: all cores); the results are the same for any number.
    - out (`-o`): the results folder, which then holds the program's files (runs.csv, points.csv,
      boundary.csv, sweep.json, the PNG maps); None: a temporary folder, removed afterwards.
    - shard (`--shard I/N`): "I/N" or (I, N): run part I of N into `out` (needed), which keeps
      its blocks and part.json for merge(); returns part.json's dict.
    - resume (`--resume`): keep the finished blocks already in `out` and run only the rest.
    - lockstep (`--no-lockstep` when False): False runs every repeat through the scalar loop
      (the same files, byte for byte).
    - plots (`--no-plots` when False): draw the PNG maps (gnuplot); None: when `out` is given.
    - max_memory (`--max-memory`): the memory budget in bytes (None: half of the machine's).
    (`-q` has no counterpart: the package never prints.) A bad spec or option raises InputError
    naming the file, line and key (an option as `--name`). The sweep runs with the GIL released;
    Ctrl-C stops it with KeyboardInterrupt, within 1024 steps of each run in progress (scalar loop
    or lock-step kernel), leaving in `out` only the finished blocks, so `resume=True` continues.
    """
    if plots is None:
        plots = out is not None
    if isinstance(shard, (tuple, list)):  # (I, N) as --shard I/N; anything else refused by its reader
        whole = len(shard) == 2 and all(isinstance(x, int) and not isinstance(x, bool) for x in shard)
        shard = f"{shard[0]}/{shard[1]}" if whole else repr(shard)
    options = {"jobs": jobs, "shard": shard, "resume": resume, "lockstep": lockstep, "plots": plots,
               "max_memory": max_memory}
    if out is not None:
        folder = _os.fspath(out)
        return _folder_result(folder, _wallpush.sweep(_source(spec), dict(options, out=folder), False))
    with _tempfile.TemporaryDirectory(prefix="wallpush-sweep-") as tmp:
        folder = _os.path.join(tmp, "sweep")
        return _folder_result(folder, _wallpush.sweep(_source(spec), dict(options, out=folder), True))


def merge(parts, out=None, plots=None, max_memory=None):
    """Merges the shard folders `parts` (each the `out` of sweep(..., shard=...)) of one sweep, as
    `wallpush merge PARTS... -o OUT` does (the same library call), and returns the results as
    sweep does. out: the results folder (None: a temporary one, removed afterwards); plots: draw
    the PNG maps (None: when `out` is given); max_memory: the budget in bytes (`--max-memory`).
    Parts of different sweeps, a missing or doubled shard or an unfinished part raise InputError."""
    if plots is None:
        plots = out is not None
    options = {"parts": [_os.fspath(p) for p in parts], "plots": plots, "max_memory": max_memory}
    if out is not None:
        folder = _os.fspath(out)
        return _folder_result(folder, _wallpush.merge(dict(options, out=folder)))
    with _tempfile.TemporaryDirectory(prefix="wallpush-merge-") as tmp:
        folder = _os.path.join(tmp, "merged")
        return _folder_result(folder, _wallpush.merge(dict(options, out=folder)))


def inspect(file=None, map=None, format=None):
    """What the log readers make of a lab log, as `wallpush log inspect --json` does (the same
    library call): `file` (one instrument's export, a ULog or a canonical CSV, read as `format`
    or detected) or `map` (a mapping YAML: every stream and the log the fit would make). Returns
    the description as a dict (format and version, rows, time span in s, median step in s and
    rate in Hz per stream, gaps, segments, columns with their canonical names and units,
    conversions, rigid bodies, warnings; SI units). A bad file raises InputError naming the
    file, the line or row and the column."""
    return _wallpush.inspect({"file": file, "map": map, "format": format})


def plant_names():
    """The registered plants (`plant:` values)."""
    return _wallpush.plant_names()


def controller_names():
    """The registered controllers (`controller.type` values)."""
    return _wallpush.controller_names()
