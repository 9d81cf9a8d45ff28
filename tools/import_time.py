"""How long ``import floorlib`` takes against its own dependencies, in fresh processes.

Each sample is a new interpreter that imports either ``floorlib`` or the baseline
``numpy, scipy.linalg, pint, yaml`` (what floorlib's core needs at import at most), timed inside
the process with ``time.perf_counter`` around the import alone (interpreter start-up excluded).
The two kinds alternate, so load on the machine affects both alike; the median of each is
reported with their ratio (issue 11 asks for at most 1.5).

    .venv/bin/python tools/import_time.py            # 9 samples each
    .venv/bin/python tools/import_time.py --runs 15
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys

CASES = {
    "floorlib": "import floorlib",
    "numpy, scipy.linalg, pint, yaml": "import numpy, scipy.linalg, pint, yaml",
}


def sample(statement: str) -> float:
    """Seconds ``statement`` takes in a fresh interpreter (start-up excluded)."""
    code = f"import time; t = time.perf_counter(); {statement}; print(time.perf_counter() - t)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return float(out.stdout.strip())


def measure(runs: int) -> dict[str, list[float]]:
    """``runs`` samples of every case, alternating between the cases."""
    times = {name: [] for name in CASES}
    for name in CASES:  # one warm-up each: the first start after a change reads cold files
        sample(CASES[name])
    for _ in range(runs):
        for name, statement in CASES.items():
            times[name].append(sample(statement))
    return times


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=9, help="fresh processes per case (>= 7)")
    args = parser.parse_args(argv)
    if args.runs < 7:
        parser.error(f"--runs = {args.runs}: expected at least 7")
    times = measure(args.runs)
    medians = {name: statistics.median(t) for name, t in times.items()}
    for name, t in times.items():
        print(
            f"import {name:34s} median {medians[name] * 1e3:7.1f} ms  (min {min(t) * 1e3:.1f}, max {max(t) * 1e3:.1f}, {len(t)} runs)"
        )
    base, lib = medians["numpy, scipy.linalg, pint, yaml"], medians["floorlib"]
    print(f"ratio floorlib / baseline = {lib / base:.2f} (target <= 1.5)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
