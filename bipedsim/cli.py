"""The ``bipedsim`` command: one subcommand per module in :mod:`bipedsim.commands`.

Exit status, the same in every command:

- 0: success;
- 1: a run or plan that did not succeed (goal not reached, a sweep with errors);
- 2: bad input (one clear line on stderr, no traceback);
- 3: the run finished but its video failed (the renderer or encoder died; ``report.json`` says why);
- 130: interrupted by Ctrl-C (SIGINT); 143: stopped by SIGTERM. Whatever was finished is kept, as after Ctrl-C.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys
from collections.abc import Sequence
from typing import Literal

from bipedsim import interrupt
from bipedsim.errors import BipedsimError, InputError

#: Subcommand modules, in the order ``--help`` lists them. Each defines ``NAME``, ``HELP``,
#: ``add_arguments(parser)`` and ``main(args) -> int``.
COMMANDS = ["run", "worlds", "bench", "plan", "sense", "graph", "import_map", "sweep", "render", "scenarios",
            "robot"]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(2)


class _HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows an option's default, unless it has none or its help already says it."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        text = action.help or ""
        if action.default is None or "default" in text:
            return action.help
        return super()._get_help_string(action)


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="bipedsim", description="Simulate a three-tiered biped navigation planner in PyBullet.")
    parser.add_argument("-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)")
    parser.add_argument("--version", action="version", version=_version())
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in COMMANDS:
        mod = importlib.import_module(f"bipedsim.commands.{name}")
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=mod.HELP,
                           formatter_class=_HelpFormatter)
        mod.add_arguments(p)
        p.set_defaults(_main=mod.main, _interrupt=getattr(mod, "INTERRUPT", "raise"))
    return parser


def _version() -> str:
    from bipedsim import __version__

    return f"bipedsim {__version__}"


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.WARNING - 10 * min(args.verbose, 2),
                        format="%(levelname)s %(name)s: %(message)s")
    if not getattr(args, "command", None):
        parser.print_help()
        return 2
    mode: Literal["flag", "raise"] = "flag" if getattr(args, "_interrupt", "raise") == "flag" else "raise"
    try:
        with interrupt.handling_signals(mode):
            status = int(args._main(args))
    except InputError as exc:
        print(f"bipedsim: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except BipedsimError as exc:
        print(f"bipedsim: {_one_line(exc)}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"bipedsim: {interrupt.describe()}", file=sys.stderr)
        return interrupt.exit_status()
    except OSError as exc:  # a file or folder named by the user that cannot be read or written
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"bipedsim: error: {where}{exc.strerror or exc.__class__.__name__}", file=sys.stderr)
        return 2
    except MemoryError:
        print("bipedsim: error: out of memory (an input asks for more than this machine has; see docs/manual/"
              "limits.md)", file=sys.stderr)
        return 2
    if interrupt.stop_requested():
        print(f"bipedsim: {interrupt.describe()}", file=sys.stderr)
        return interrupt.exit_status()
    return status


def _one_line(exc: BaseException) -> str:
    """The error's message on one line (a quoted file's content never spills over several lines)."""
    text = " ".join(str(exc).split("\n")).strip()
    return text if len(text) <= 400 else text[:397] + "..."


if __name__ == "__main__":
    sys.exit(main())
