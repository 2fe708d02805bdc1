"""CPU time of the test suite per file, from a run with ``WEARLIFE_TEST_CPU`` set.

Run the suite with the record on, then read it::

    WEARLIFE_TEST_CPU=/tmp/times .venv/bin/python -m pytest -q -n 2 --dist loadfile
    .venv/bin/python scripts/test_times.py /tmp/times

For each test file: the CPU time of its tests (setup and teardown included), the part numba
spent compiling (disk-cache misses), and the part in tests marked slow. Then the totals, the
CPU time outside tests (start-up, imports, collection) and an estimate of the wall time of
the fast loop and of the whole suite on ``--workers`` workers with ``--dist loadfile``: the
files dealt longest first to the least loaded worker, plus each worker's time outside tests.
CPU time, unlike wall time, hardly depends on what else the machine runs.
"""

from __future__ import annotations

import argparse
import heapq
import json
import subprocess
import sys
from collections import defaultdict
from pathlib import Path


def _slow_ids(root: Path) -> set[str]:
    """Node ids of the tests marked slow, from a collection without running anything."""
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "--collect-only",
            "-q",
            "-m",
            "slow",
            "-p",
            "no:cacheprovider",
        ],
        cwd=root,
        capture_output=True,
        text=True,
        check=False,
    ).stdout
    return {line.strip() for line in out.splitlines() if "::" in line}


def makespan(costs: list[float], workers: int) -> float:
    """Longest worker's load when files go longest first to the least loaded worker."""
    loads = [0.0] * workers
    for cost in sorted(costs, reverse=True):
        heapq.heapreplace(loads, loads[0] + cost)
    return max(loads)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("prefix", help="the WEARLIFE_TEST_CPU path of the run")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--top", type=int, default=30, help="files listed (most CPU first)")
    parser.add_argument("--json", type=Path, help="also write the per-file table here")
    args = parser.parse_args()
    prefix = Path(args.prefix)
    records = [json.loads(p.read_text()) for p in prefix.parent.glob(f"{prefix.name}.gw*.json")]
    records = records or [
        json.loads(p.read_text()) for p in prefix.parent.glob(f"{prefix.name}.main.json")
    ]
    slow = _slow_ids(Path(__file__).resolve().parents[1])
    files: dict[str, dict[str, float]] = defaultdict(
        lambda: {"cpu": 0.0, "compile": 0.0, "slow": 0.0}
    )
    outside = []
    for record in records:
        tests = {
            node: t if isinstance(t, dict) else {"cpu": t, "compile": 0.0}
            for node, t in record["tests"].items()
        }
        outside.append(record["total"] - sum(t["cpu"] for t in tests.values()))
        for node, t in tests.items():
            row = files[node.split("::")[0]]
            row["cpu"] += t["cpu"]
            row["compile"] += t["compile"]
            row["slow"] += t["cpu"] if node in slow else 0.0
    print(f"{'file':<46} {'CPU s':>7} {'compile':>8} {'slow':>7}")
    for name, row in sorted(files.items(), key=lambda kv: -kv[1]["cpu"])[: args.top]:
        print(f"{name:<46} {row['cpu']:7.1f} {row['compile']:8.1f} {row['slow']:7.1f}")
    total = sum(r["cpu"] for r in files.values())
    compiled = sum(r["compile"] for r in files.values())
    slow_cpu = sum(r["slow"] for r in files.values())
    overhead = max(outside) if outside else 0.0
    print(
        f"\ntests: {total:.0f} s CPU ({compiled:.0f} s compiling), {slow_cpu:.0f} s in slow tests"
    )
    print(f"outside tests per worker: {', '.join(f'{o:.0f} s' for o in outside)}")
    full = makespan([r["cpu"] for r in files.values()], args.workers) + overhead
    fast = makespan([r["cpu"] - r["slow"] for r in files.values()], args.workers) + overhead
    print(
        f"estimated wall on {args.workers} workers: "
        f"fast loop {fast / 60:.1f} min, all {full / 60:.1f} min"
    )
    if args.json:
        args.json.write_text(json.dumps(dict(files), indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
