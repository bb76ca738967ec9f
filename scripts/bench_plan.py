"""Time ``bipedsim plan`` as a whole process: a generated 15 m x 15 m office floor plan and the Willow ROS map.

Usage: ``python scripts/bench_plan.py [--repeats N] [--data DIR] [--worlds office15,willow] [--keep DIR]``.

``office15`` is written here, deterministically: a 15 m x 15 m ROS map at 0.05 m (the size and resolution of
a detailed floor plan of a building floor) with a corridor, two rows of rooms with doors, and furniture
blocks in every room (a few hundred wall boxes once imported); start in the south-west room, goal in the
north-east one. ``willow`` is ``rosmaps/willow-2010-02-18-0.10.yaml`` (56.6 m x 60.8 m, 5,178 wall boxes) with
``graph: auto``, start (42.85, 37.85), goal (5.85, 22.65). Each run is a fresh ``bipedsim plan`` process under
``/usr/bin/time -v``; the script prints, per world, the medians over the runs of the phases the command
reports (load, map, heuristic, search), the whole process's wall time, CPU time (user + system: less
sensitive to other load on the machine) and peak resident memory, and the
plan's steps and footholds (the same in every run, or the script says so). The ``floor`` row is a process
that only imports the command and loads one compiled kernel (numba's start-up): what no plan can go below.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

#: Map cell of the generated floor plan [m] and its side [m].
OFFICE_CELL_M = 0.05
OFFICE_SIDE_M = 15.0
#: Start and goal of the generated floor plan [m] (south-west and north-east rooms).
OFFICE_START_XY = (1.2, 1.2)
OFFICE_GOAL_XY = (13.8, 13.7)
#: Start and goal on the Willow map [m].
WILLOW_START_XY = (42.85, 37.85)
WILLOW_GOAL_XY = (5.85, 22.65)

_ROOT = Path(__file__).resolve().parent.parent


def office_occupancy(seed: int = 7) -> np.ndarray:
    """(300, 300) bool occupied cells of the generated floor plan, row 0 at the top (image order).

    Outer walls; a corridor along x at y 6.5-8.5 m; 5 rooms 3 m wide south and north of it, each with a 1 m
    door onto the corridor; desks, cabinets and pillars as solid blocks in the rooms (seeded, away from the
    doors and from the start and goal).
    """
    c = OFFICE_CELL_M
    n = int(round(OFFICE_SIDE_M / c))
    occ = np.zeros((n, n), bool)  # [iy, ix], iy up; flipped to image order at the end

    def block(x0: float, y0: float, x1: float, y1: float) -> None:
        occ[int(round(y0 / c)):int(round(y1 / c)), int(round(x0 / c)):int(round(x1 / c))] = True

    t = 0.15  # wall thickness [m]
    block(0, 0, OFFICE_SIDE_M, t)
    block(0, OFFICE_SIDE_M - t, OFFICE_SIDE_M, OFFICE_SIDE_M)
    block(0, 0, t, OFFICE_SIDE_M)
    block(OFFICE_SIDE_M - t, 0, OFFICE_SIDE_M, OFFICE_SIDE_M)
    corridor = (6.5, 8.5)
    room_w = 3.0
    rng = np.random.default_rng(seed)
    for side, (y0, y1) in (("south", (0.0, corridor[0])), ("north", (corridor[1], OFFICE_SIDE_M))):
        wall_y = corridor[0] - t if side == "south" else corridor[1]
        for k in range(5):
            x0 = k * room_w
            door = x0 + 1.0 + (k % 2) * 0.8
            block(x0, wall_y, door, wall_y + t)  # corridor wall, a door 1 m wide
            block(door + 1.0, wall_y, x0 + room_w, wall_y + t)
            if k > 0:
                block(x0 - t / 2, y0, x0 + t / 2, y1)  # the wall between two rooms
            door_xy = (door + 0.5, wall_y)
            lane = [door_xy, (door + 0.5, y0 + 1.5 if side == "south" else y1 - 1.5)]  # keep a way in clear
            lane += [p for p in (OFFICE_START_XY, OFFICE_GOAL_XY) if x0 < p[0] < x0 + room_w and y0 < p[1] < y1]
            keep = [(a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u)
                    for a, b in zip(lane, lane[1:], strict=False) for u in np.linspace(0.0, 1.0, 30)]
            for _ in range(60):  # furniture: desks, cabinets, chairs, bins
                w, h = rng.uniform(0.15, 0.6), rng.uniform(0.15, 0.5)
                fx = rng.uniform(x0 + 0.3, x0 + room_w - 0.3 - w)
                fy = rng.uniform(y0 + 0.3, y1 - 0.3 - h)
                if any(fx - 0.7 < px < fx + w + 0.7 and fy - 0.7 < py < fy + h + 0.7 for px, py in keep):
                    continue
                block(fx, fy, fx + w, fy + h)
    for k in range(1, 5):  # pillars along the corridor, in line with the walls between rooms
        block(k * room_w - 0.15, corridor[0] + 0.05, k * room_w + 0.15, corridor[0] + 0.35)
        block(k * room_w - 0.15, corridor[1] - 0.35, k * room_w + 0.15, corridor[1] - 0.05)
    return occ[::-1]


def write_office_world(folder: Path) -> Path:
    """Write the generated floor plan (PGM + ROS YAML) and its world file into ``folder``; the world's path."""
    occ = office_occupancy()
    ny, nx = occ.shape
    pgm = folder / "office15.pgm"
    pixels = np.where(occ, 0, 254).astype(np.uint8)
    pgm.write_bytes(f"P5\n{nx} {ny}\n255\n".encode() + pixels.tobytes())
    (folder / "office15.yaml").write_text(f"image: {pgm.name}\nresolution: {OFFICE_CELL_M}\norigin: [0.0, 0.0, 0.0]\n"
                                          "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return _world_file(folder, "office15", folder / "office15.yaml", OFFICE_START_XY, OFFICE_GOAL_XY)


def _world_file(folder: Path, name: str, ros_map: Path, start: tuple[float, float],
                goal: tuple[float, float]) -> Path:
    path = folder / f"{name}.world.yaml"
    path.write_text(f"name: {name}\nfloorplan: {{ros_map: {ros_map}}}\ngraph: auto\n"
                    f"start: {{position: [{start[0]}, {start[1]}], yaw: 1.57}}\n"
                    f"goal: {{position: [{goal[0]}, {goal[1]}]}}\n")
    return path


def _data_dir(given: str | None) -> Path:
    if given:
        return Path(given)
    here = _ROOT.parents[1] / "shared" / "data"
    return here if here.is_dir() else Path("/work/shared/data")


_PHASES = re.compile(r"load (?P<load>[\d.]+) s, map (?P<map>[\d.]+) s, heuristic (?P<heuristic>[\d.]+) s, "
                     r"search (?P<search>[\d.]+) s")
_WALL = re.compile(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)")
_RSS = re.compile(r"Maximum resident set size \(kbytes\): (\d+)")
_CPU = re.compile(r"(?:User|System) time \(seconds\): ([\d.]+)")


def run_once(world: Path, out: Path, extra: list[str]) -> dict[str, float | list[list[float]] | int | str]:
    """One ``bipedsim plan`` process under ``/usr/bin/time -v``: its phases, wall time, peak RSS and plan."""
    env = dict(os.environ, PYTHONPATH=str(_ROOT))
    cmd = ["/usr/bin/time", "-v", sys.executable, "-m", "bipedsim", "plan", str(world), "--out", str(out), *extra]
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=_ROOT, check=False)
    phases, wall, rss = _PHASES.search(proc.stdout), _WALL.search(proc.stderr), _RSS.search(proc.stderr)
    if phases is None or wall is None or rss is None:
        raise SystemExit(f"bipedsim plan {world} failed (exit {proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
    h, m, s = wall.groups()
    report = json.loads((out / "report.json").read_text())
    return {**{k: float(v) for k, v in phases.groupdict().items()},
            "wall_s": int(h or 0) * 3600 + int(m) * 60 + float(s), "rss_mb": int(rss.group(1)) / 1024.0,
            "cpu_s": sum(float(v) for v in _CPU.findall(proc.stderr)),
            "status": report["status"], "steps": report["steps"], "footholds": report["footholds"]}


#: A process that only imports the command and loads one compiled kernel: the floor under any ``bipedsim plan``.
_FLOOR = ("import numpy as np, bipedsim.cli, bipedsim.commands.plan; from bipedsim.maps.occupancy import "
          "merge_rectangles; merge_rectangles(np.ones((2, 2), bool))")


def floor_once() -> dict[str, float]:
    """Wall time, CPU time and peak RSS of :data:`_FLOOR` under ``/usr/bin/time -v``."""
    env = dict(os.environ, PYTHONPATH=str(_ROOT))
    proc = subprocess.run(["/usr/bin/time", "-v", sys.executable, "-c", _FLOOR], capture_output=True, text=True,
                          env=env, cwd=_ROOT, check=True)
    wall, rss = _WALL.search(proc.stderr), _RSS.search(proc.stderr)
    assert wall is not None and rss is not None
    h, m, s = wall.groups()
    return {"wall_s": int(h or 0) * 3600 + int(m) * 60 + float(s), "rss_mb": int(rss.group(1)) / 1024.0,
            "cpu_s": sum(float(v) for v in _CPU.findall(proc.stderr))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=3, help="runs per world (medians are printed)")
    ap.add_argument("--data", default=None, help="the shared data folder with rosmaps/ (default: ../shared/data)")
    ap.add_argument("--worlds", default="office15,willow", help="comma-separated: office15, willow")
    ap.add_argument("--keep", default=None, help="write the worlds and the runs' outputs here (default: a temp dir)")
    ap.add_argument("plan_args", nargs="*", help="further options for bipedsim plan (after --)")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(args.keep) if args.keep else Path(tmp)
        folder.mkdir(parents=True, exist_ok=True)
        worlds = {"office15": write_office_world(folder),
                  "willow": _world_file(folder, "willow", _data_dir(args.data) / "rosmaps" /
                                        "willow-2010-02-18-0.10.yaml", WILLOW_START_XY, WILLOW_GOAL_XY)}
        print(f"bipedsim plan, whole process, median of {args.repeats} runs (load average {os.getloadavg()[0]:.2f} "
              "at the start)")
        print(f"{'world':9s} {'status':8s} {'steps':>5s} {'load_s':>6s} {'map_s':>6s} {'heur_s':>6s} {'search_s':>8s} "
              f"{'wall_s':>6s} {'cpu_s':>6s} {'RSS MB':>6s}")
        for name in args.worlds.split(","):
            rows = [run_once(worlds[name], folder / f"out-{name}-{i}", args.plan_args) for i in range(args.repeats)]
            same = all(r["footholds"] == rows[0]["footholds"] for r in rows)

            def med(key: str, rows: list = rows) -> float:  # type: ignore[type-arg]
                return statistics.median(float(r[key]) for r in rows)  # type: ignore[arg-type]

            print(f"{name:9s} {rows[0]['status']!s:8s} {rows[0]['steps']:5d} {med('load'):6.3f} {med('map'):6.3f} "
                  f"{med('heuristic'):6.3f} {med('search'):8.3f} {med('wall_s'):6.2f} {med('cpu_s'):6.2f} "
                  f"{med('rss_mb'):6.0f}"
                  + ("" if same else "  (footholds differ between runs!)"))
        floors = [floor_once() for _ in range(args.repeats)]
        fw, fc, fr = (statistics.median(f[k] for f in floors) for k in ("wall_s", "cpu_s", "rss_mb"))
        print(f"{'floor':9s} {'':8s} {'':5s} {'':6s} {'':6s} {'':6s} {'':8s} {fw:6.2f} {fc:6.2f} {fr:6.0f}  "
              "(import the command, load one compiled kernel)")
        print(f"load average {os.getloadavg()[0]:.2f} at the end; wall_s, cpu_s (user + system) and RSS MB (peak): "
              "/usr/bin/time -v of the whole process (imports and plan.png included)")


if __name__ == "__main__":
    main()
