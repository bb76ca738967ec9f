"""Where sweep runs execute: local worker processes or Ray tasks.

An engine's ``map(specs)`` yields ``(spec, report_dict, error)`` as each run finishes, in finishing order;
exactly one of ``report_dict`` and ``error`` is None. A run that raises, or whose worker dies, yields its error
and costs no other run anything.

- :class:`LocalEngine`: ``jobs`` long-lived worker processes (``spawn``, one PyBullet client each), fed one run
  at a time over a pipe; a worker that dies is replaced and only its own run is lost.
- :class:`RayEngine`: one Ray task per run returning the report dict; local Ray when no address is given.
  Ray is imported only here, only when used.
"""

from __future__ import annotations

import contextlib
import logging
import multiprocessing as mp
import os
import signal
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from multiprocessing.connection import Connection, wait
from typing import Any

from bipedsim.errors import OptionsError
from bipedsim.execution.report import ReportSummary
from bipedsim.experiments.sweep_spec import RunSpec

log = logging.getLogger(__name__)

Runner = Callable[[RunSpec], dict[str, Any]]
Outcome = tuple[RunSpec, "dict[str, Any] | None", "str | None"]

_WORLDS: dict[str, Any] = {}


def execute_run(spec: RunSpec) -> dict[str, Any]:
    """Run one sweep run headless and return its report as a dict (worlds are cached per process)."""
    from bipedsim.execution.executive import run
    from bipedsim.world import load_world

    world = _WORLDS.get(spec.world_path)
    if world is None:
        world = _WORLDS[spec.world_path] = load_world(spec.world_path)
    return run(world, spec.options()).to_dict()


def _call(runner: Runner, spec: RunSpec) -> tuple[str, Any]:
    try:
        report = runner(spec)
    except Exception as exc:  # noqa: BLE001 - any failure of one run is recorded, never raised
        text = " ".join(f"{type(exc).__name__}: {exc}".split())  # one line in results.csv, however long the error
        return "error", text if len(text) <= 300 else text[:297] + "..."
    if ReportSummary.from_dict(report).failure == "interrupted":
        return "error", "run interrupted"
    return "ok", report


def _worker_main(conn: Connection, runner: Runner) -> None:
    """A local worker: run specs received over ``conn`` until None or the parent goes away."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    while True:
        try:
            spec = conn.recv()
        except (EOFError, OSError):
            return
        if spec is None:
            return
        try:
            conn.send(_call(runner, spec))
        except (BrokenPipeError, OSError):
            return


class _Worker:
    def __init__(self, ctx: Any, runner: Runner) -> None:
        self.conn, child = ctx.Pipe(duplex=True)
        self.process = ctx.Process(target=_worker_main, args=(child, runner), daemon=True)
        self.process.start()
        child.close()
        self.spec: RunSpec | None = None

    def stop(self, timeout_s: float = 5.0) -> None:
        with contextlib.suppress(BrokenPipeError, OSError):
            self.conn.send(None)
        self.process.join(timeout_s if self.spec is None else 0.1)
        if self.process.is_alive():
            self.process.terminate()
            self.process.join(2.0)
        self.conn.close()


class LocalEngine:
    """``jobs`` local worker processes.

    Args:
        jobs: worker processes (at most one per run).
        runner: what a worker calls per run (default :func:`execute_run`); must be picklable.
    """

    name = "local"

    def __init__(self, jobs: int = 1, runner: Runner = execute_run) -> None:
        if jobs < 1:
            raise OptionsError(f"--jobs must be at least 1, got {jobs}")
        self.jobs = jobs
        self.runner = runner

    def map(self, specs: Sequence[RunSpec]) -> Iterator[Outcome]:
        pending = deque(specs)
        if not pending:
            return
        ctx = mp.get_context("spawn")
        workers = [_Worker(ctx, self.runner) for _ in range(min(self.jobs, len(pending)))]
        try:
            while True:
                for w in workers:
                    if w.spec is None and pending:
                        w.spec = pending.popleft()
                        w.conn.send(w.spec)
                busy = [w for w in workers if w.spec is not None]
                if not busy:
                    return
                ready = set(wait([w.conn for w in busy] + [w.process.sentinel for w in busy]))
                for i, w in enumerate(workers):
                    if w.spec is None or (w.conn not in ready and w.process.sentinel not in ready):
                        continue
                    spec, w.spec = w.spec, None
                    message = None
                    try:
                        if w.conn.poll():
                            message = w.conn.recv()
                    except (EOFError, OSError):
                        message = None
                    if message is None:
                        w.process.join(1.0)
                        code = w.process.exitcode
                        log.warning("worker for run %s died (exit code %s); starting another", spec.run_id, code)
                        w.stop()
                        workers[i] = _Worker(ctx, self.runner)
                        yield spec, None, f"worker process died (exit code {code})"
                    elif message[0] == "ok":
                        yield spec, message[1], None
                    else:
                        yield spec, None, message[1]
        finally:
            for w in workers:
                w.stop()


def _ray_task(runner: Runner, spec: RunSpec) -> tuple[str, Any]:
    return _call(runner, spec)


class RayEngine:
    """One Ray task per run.

    Args:
        address: a Ray cluster address (``ray://host:10001`` or ``host:6379``); None starts a local Ray.
        jobs: CPUs for a local Ray (None: all); ignored with an address.
        runner: what a task calls per run (default :func:`execute_run`).
    """

    name = "ray"

    def __init__(self, address: str | None = None, jobs: int | None = None, runner: Runner = execute_run) -> None:
        self.address = address
        self.jobs = jobs
        self.runner = runner

    def map(self, specs: Sequence[RunSpec]) -> Iterator[Outcome]:
        if not specs:
            return
        try:
            import ray
        except ImportError:
            raise OptionsError("--ray needs Ray, the optional extra: pip install 'bipedsim[ray]'") from None
        started = not ray.is_initialized()
        if started:
            kwargs: dict[str, Any] = {"logging_level": logging.WARNING, "log_to_driver": False}
            if self.address:
                kwargs["address"] = self.address
            else:
                kwargs.update(num_cpus=self.jobs or os.cpu_count(), include_dashboard=False)
            try:
                ray.init(**kwargs)
            except ConnectionError as exc:
                raise OptionsError(f"--ray {self.address}: cannot connect ({exc})") from None
        task = ray.remote(num_cpus=1, max_retries=0)(_ray_task)
        refs = {task.remote(self.runner, spec): spec for spec in specs}
        try:
            while refs:
                done, _ = ray.wait(list(refs), num_returns=1)
                for ref in done:
                    spec = refs.pop(ref)
                    try:
                        status, payload = ray.get(ref)
                    except Exception as exc:  # noqa: BLE001 - a dead worker or node loses only this run
                        text = str(exc).strip().splitlines()
                        yield spec, None, f"{type(exc).__name__}: {text[0] if text else ''}"
                        continue
                    yield (spec, payload, None) if status == "ok" else (spec, None, payload)
        finally:
            for ref in refs:
                ray.cancel(ref, force=True)
            if started:
                ray.shutdown()
