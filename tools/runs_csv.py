"""Reading ergopark's runs.csv (policy,run,signal,value: each run's window mean of every signal), for the
scripts that check the C++ program's statistics independently (recompute_intervals.py,
validate_sumo_intervals.py, cross_check_paper.py). Plain Python: no plotting libraries."""
import csv
from collections import defaultdict
from pathlib import Path


class InputError(Exception):
    """A missing or malformed input file; the scripts report it in one line and exit with status 2."""


def read_runs(path):
    """runs.csv -> {policy: {signal: [value of run 0, 1, ...]}}; every signal of a policy must have runs
    0..n-1, each once."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: file not found (expected ergopark's runs.csv)")
    values = defaultdict(lambda: defaultdict(dict))
    with path.open(newline="") as f:
        rows = csv.reader(f)
        header = next(rows, None)
        if header != ["policy", "run", "signal", "value"]:
            raise InputError(f"{path}:1: expected the header policy,run,signal,value, found {header}")
        for n, row in enumerate(rows, start=2):
            try:
                policy, run, signal, value = row
                values[policy][signal][int(run)] = float(value)
            except ValueError:
                raise InputError(f"{path}:{n}: expected policy,run,signal,value with a whole run and a number") from None
    out = {}
    for policy, signals in values.items():
        out[policy] = {}
        for signal, by_run in signals.items():
            if sorted(by_run) != list(range(len(by_run))):
                raise InputError(f"{path}: {policy} {signal}: runs are not 0..n-1")
            out[policy][signal] = [by_run[r] for r in range(len(by_run))]
    return out
