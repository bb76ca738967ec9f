"""``bipedsim worlds``: the bundled worlds and robots, one line each."""

from __future__ import annotations

import argparse
import json

NAME = "worlds"
HELP = "List the bundled worlds and robots with a one-line description of each."


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print {worlds: {name: description}, robots: {...}} as JSON")


def catalogue() -> dict[str, dict[str, str]]:
    """``{"worlds": {name: description}, "robots": {name: description}}`` of the bundled files, sorted by name.

    Every file is loaded (and so validated); a broken bundled file raises its ``SpecError``.
    """
    from bipedsim.resources import bundled_robots, bundled_worlds
    from bipedsim.robot.spec import load_robot
    from bipedsim.world import load_world

    return {"worlds": {name: load_world(name).description for name in bundled_worlds()},
            "robots": {name: load_robot(name).description for name in bundled_robots()}}


def main(args: argparse.Namespace) -> int:
    import shutil
    import textwrap

    cat = catalogue()
    if args.json:
        print(json.dumps(cat, indent=1))
        return 0
    width = max(60, shutil.get_terminal_size((100, 24)).columns)
    for title, entries in (("Worlds (bipedsim run NAME)", cat["worlds"]),
                           ("Robots (bipedsim run WORLD --set robot=NAME)", cat["robots"])):
        print(title + ":")
        pad = max(len(n) for n in entries) + 2
        for name, text in entries.items():
            lines = textwrap.wrap(text or "(no description)", width=width - pad - 2) or [""]
            print(f"  {name:<{pad}}{lines[0]}")
            for more in lines[1:]:
                print(" " * (pad + 2) + more)
        print()
    return 0
