"""Start-up of the ``wearlife`` command: CPU time of a new process, before and after lazy loading.

Run: ``python benchmarks/startup.py [--repeat N]``. For each command line, the best of N new
processes' CPU time (user + system of the child, from ``resource.getrusage``: the time spent
waiting for a core on a shared machine is left out). "before" is the same command line after
importing every command module, which is what every command did before
:mod:`wearlife.cli.commands` (each command imports only the module that defines it).
"""

import argparse
import resource
import subprocess
import sys

from wearlife.cli.commands import COMMANDS

ALL_MODULES = sorted({m for modules, _ in COMMANDS.values() for m in modules})
EAGER = "".join(f"import wearlife.cli.{m}; " for m in ALL_MODULES)
LINES = (
    ["--version"],
    ["--help"],
    ["life", "--help"],
    ["run", "--help"],
    ["hydro", "--help"],
    ["sweep", "--help"],
    ["runn"],
)


def cpu_seconds(code: str, repeat: int) -> float:
    """Best CPU time [s] of ``repeat`` new interpreters running ``code``."""
    best = float("inf")
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run([sys.executable, "-c", code], capture_output=True, check=False)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        used = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        best = min(best, used)
    return best


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=5)
    repeat = parser.parse_args().repeat
    bare = cpu_seconds("pass", repeat)
    print(f"bare interpreter: {bare:.3f} s CPU")
    print(f"{'command line':<22} {'before':>10} {'after':>10}")
    for line in LINES:
        call = f"from wearlife.cli import main; main({line!r})"
        eager = cpu_seconds(EAGER + call, repeat)
        lazy = cpu_seconds(call, repeat)
        print(f"{'wearlife ' + ' '.join(line):<22} {eager:>8.3f} s {lazy:>8.3f} s")


if __name__ == "__main__":
    main()
