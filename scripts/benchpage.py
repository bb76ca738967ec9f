"""The generated benchmarks page: each benchmark writes its own section of ``docs/benchmarks.md``.

Usage::

    python scripts/benchpage.py run [--page FILE] [--key KEY] [--title TEXT] -- COMMAND ...
        runs COMMAND (e.g. ``python scripts/bench_sensing.py``), echoes its output and writes that output as
        the section KEY (default: the stem of the script COMMAND runs)
    python scripts/benchpage.py bench FILE.json [--page FILE] [--command TEXT]
        the JSON object of ``bipedsim bench ... --json`` as a table (section ``bipedsim-bench``)

Every section states the command, the machine (platform, CPU model, CPU count, Python), the date (UTC) and
the 1-minute load average when the measurement started and ended, so a reader can judge how noisy it is.
Other scripts call :func:`write_section` directly (``bench_footsteps.py --page``). Sections are kept in key
order; rewriting one leaves the others as they are. The page is written atomically.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import shlex
import subprocess
import sys
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from bipedsim.atomic import write_text_atomic

#: The page, relative to the repository root.
DEFAULT_PAGE = Path(__file__).resolve().parent.parent / "docs" / "benchmarks.md"

HEADER = """# Benchmarks

This page is generated: every section is written by the benchmark that measured it (`scripts/benchpage.py`),
with the command, the machine, the date and the load when it ran. Rerun a benchmark to refresh its section;
do not edit the page by hand. Times depend on the machine and on whatever else it was running: compare
figures within one section (measured side by side), not across sections.

| benchmark | how to refresh its section |
|---|---|
| `bipedsim bench` (whole runs) | `bipedsim bench office --json > b.json; python scripts/benchpage.py bench b.json` |
| footstep planner | `python scripts/bench_footsteps.py --page` |
| any other script of `scripts/bench_*.py` | `python scripts/benchpage.py run -- python scripts/bench_costtogo.py` |
"""

_SECTION = re.compile(r"<!-- section: (?P<key>[\w.-]+) -->\n(?P<body>.*?)<!-- end: (?P=key) -->\n", re.S)


def load_average() -> float | None:
    """The 1-minute load average (``None`` where the platform has none)."""
    try:
        return round(os.getloadavg()[0], 2)
    except (AttributeError, OSError):
        return None


def cpu_model() -> str:
    """The CPU's model name from ``/proc/cpuinfo`` (Linux), else :func:`platform.processor`."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def machine_line(load_before: float | None, load_after: float | None) -> str:
    """One line: machine, Python, date and load average before and after."""
    date = datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC")
    load = f"load average {load_before} at the start, {load_after} at the end"
    return (f"Machine: {platform.platform()}, {cpu_model()}, {os.cpu_count()} CPUs; "
            f"Python {platform.python_version()}; {date}; {load}.")


def read_sections(page: Path) -> dict[str, str]:
    """The page's sections by key (the text between the markers)."""
    if not page.exists():
        return {}
    return {m["key"]: m["body"] for m in _SECTION.finditer(page.read_text())}


def write_section(key: str, title: str, command: str, body_md: str, load_before: float | None,
                  page: Path = DEFAULT_PAGE, load_after: float | None = None) -> Path:
    """Write (or replace) the section ``key`` of the page; returns the page's path.

    Args:
        key: the section's identifier (letters, digits, ``.``, ``-``, ``_``); sections are sorted by it.
        title: the section heading.
        command: the command that measured it, shown verbatim.
        body_md: the section's Markdown (a table, or the command's output in a code block).
        load_before: the 1-minute load average when the measurement started (:func:`load_average`).
        page: the page to update.
        load_after: the load average when it ended (default: now).
    """
    if not re.fullmatch(r"[\w.-]+", key):
        raise ValueError(f"bad section key {key!r}")
    sections = read_sections(page)
    machine = machine_line(load_before, load_after if load_after is not None else load_average())
    sections[key] = f"## {title}\n\n`{command}`\n\n{machine}\n\n{body_md.rstrip()}\n\n"
    text = HEADER + "".join(f"\n<!-- section: {k} -->\n{sections[k]}<!-- end: {k} -->\n" for k in sorted(sections))
    write_text_atomic(page, text)
    return page


def _fmt(value: Any) -> str:
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.1f}"
    return str(value)


def bench_table(data: dict[str, Any]) -> str:
    """The Markdown table of one ``bipedsim bench --json`` object."""
    cols = [("world", "world"), ("reached_goal", "reached"), ("steps", "steps"), ("route_length_m", "route [m]"),
            ("path_length_m", "path [m]"), ("sense_ms", "sense [ms]"), ("costtogo_ms", "cost-to-go [ms]"),
            ("footstep_ms", "footstep [ms]"), ("footstep_p95_ms", "footstep p95 [ms]"), ("cycle_ms", "cycle [ms]"),
            ("wall_s", "wall [s]"), ("real_time_factor", "x real time"), ("cpu_real_time_factor", "x CPU time")]
    lines = ["| " + " | ".join(h for _, h in cols) + " |", "|" + "---|" * len(cols)]
    for row in data["runs"]:
        lines.append("| " + " | ".join(_fmt(row.get(k)) for k, _ in cols) + " |")
    return ("Medians per cycle. x real time: simulated time / wall-clock time; x CPU time: simulated time / the "
            "process's CPU time (what a machine shared with other work still gives). A world named `..._x2` is "
            "the first world repeated twice along x: twice the route, the same cost per cycle.\n\n"
            + "\n".join(lines))


def _run(args: argparse.Namespace) -> int:
    cmd = [c for c in args.command if c != "--"]
    if not cmd:
        print("benchpage run: no command given", file=sys.stderr)
        return 2
    load0 = load_average()
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, check=False)
    sys.stdout.write(proc.stdout)
    if proc.returncode != 0:
        print(f"benchpage run: {shlex.join(cmd)} exited {proc.returncode}; the page is unchanged", file=sys.stderr)
        return proc.returncode
    script = next((c for c in cmd if c.endswith(".py")), cmd[0])
    key = args.key or Path(script).stem
    title = args.title or f"`{Path(script).name}`"
    doc = _script_summary(Path(script))
    body = (f"{doc}\n\n" if doc else "") + "```\n" + proc.stdout.rstrip() + "\n```"
    page = write_section(key, title, shlex.join(cmd), body, load0, Path(args.page))
    print(f"wrote section {key} of {page}", file=sys.stderr)
    return 0


def _script_summary(path: Path) -> str:
    """The first line of a script's docstring (what it measures), or ``""``."""
    try:
        text = path.read_text()
    except OSError:
        return ""
    m = re.match(r'\s*(?:#[^\n]*\n\s*)*"""(.*?)(?:\n|""")', text)
    return m.group(1).strip() if m else ""


def _bench(args: argparse.Namespace) -> int:
    try:
        data = json.loads(Path(args.json_file).read_text())
        table = bench_table(data)
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"benchpage bench: {args.json_file}: not the output of `bipedsim bench --json` ({e})", file=sys.stderr)
        return 2
    command = args.command or "bipedsim bench --json"
    load = data.get("load_average") or [None, None]
    page = write_section("bipedsim-bench", "Whole runs (`bipedsim bench`)", command, table, load[0], Path(args.page),
                         load_after=load[1])
    print(f"wrote section bipedsim-bench of {page}", file=sys.stderr)
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="what", required=True)
    r = sub.add_parser("run", help="run a benchmark command and write its output as a section")
    r.add_argument("--page", default=str(DEFAULT_PAGE))
    r.add_argument("--key", default=None)
    r.add_argument("--title", default=None)
    r.add_argument("command", nargs=argparse.REMAINDER)
    b = sub.add_parser("bench", help="write the JSON of `bipedsim bench --json` as a section")
    b.add_argument("json_file")
    b.add_argument("--page", default=str(DEFAULT_PAGE))
    b.add_argument("--command", default=None, help="the bench command line, shown on the page")
    args = ap.parse_args(argv)
    return _run(args) if args.what == "run" else _bench(args)


if __name__ == "__main__":
    sys.exit(main())
