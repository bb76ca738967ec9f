"""Running a sweep: every run of a :class:`SweepSpec` on an engine, recorded as it finishes, resumable.

Outputs under the sweep folder ``DIR``:

- ``runs/<run_id>.json``: one record per run, written atomically as the run finishes (see
  :mod:`bipedsim.experiments.sweep_results` for its fields).
- ``results.csv``: one row per run, appended as runs finish and rebuilt in sweep order from the records at the
  start and the end of every sweep (so a killed sweep leaves a valid table).
- ``summary.md`` and ``plot_<setting>.png``: grouped means and success rates, one plot per varied setting.

Running the same sweep into the same folder again skips every run recorded ``done``. A run that raises or whose
worker dies is recorded ``error`` with its message and retried once; runs still ``error`` are tried again by
the next sweep.
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

from bipedsim.atomic import write_json_atomic, write_text_atomic
from bipedsim.errors import OptionsError
from bipedsim.experiments import sweep_results
from bipedsim.experiments.sweep_engines import LocalEngine, Outcome
from bipedsim.experiments.sweep_spec import RunSpec, SweepSpec

log = logging.getLogger(__name__)

#: Attempts per run and sweep: the first plus one retry.
MAX_ATTEMPTS = 2


class Engine(Protocol):
    name: str

    def map(self, specs: list[RunSpec]) -> Any: ...


#: Called after every record with the record, runs finished so far (skipped included) and runs in all.
RecordObserver = Callable[[dict[str, Any], int, int], None]


@dataclass(frozen=True)
class SweepResult:
    """What a sweep did.

    Attributes:
        total: runs in the sweep.
        skipped: runs already recorded done before it started.
        done: runs recorded done now (skipped included).
        errors: runs recorded error now.
        attempts: runs attempted by this sweep (retries included).
        wall_time_s: wall-clock time of this sweep [s].
        out_dir: the sweep folder.
        outputs: the table, summary and plot files written.
    """

    total: int
    skipped: int
    done: int
    errors: int
    attempts: int
    wall_time_s: float
    out_dir: Path
    outputs: tuple[Path, ...]


def record_path(out_dir: Path, run_id: str) -> Path:
    return out_dir / "runs" / f"{run_id}.json"


def load_records(out_dir: Path, spec: SweepSpec) -> dict[str, dict[str, Any]]:
    """The readable records of the sweep's runs already in ``out_dir`` (unreadable ones are ignored)."""
    out = {}
    for run in spec.runs:
        p = record_path(out_dir, run.run_id)
        if not p.is_file():
            continue
        try:
            out[run.run_id] = json.loads(p.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            log.warning("ignoring unreadable record %s", p)
    return out


def _record(run: RunSpec, report: dict[str, Any] | None, error: str | None, attempts: int,
            engine: str) -> dict[str, Any]:
    return {"run_id": run.run_id, "world": run.world, "seed": run.seed, "overrides": dict(run.overrides),
            "varied": dict(run.varied), "status": "done" if error is None else "error", "error": error,
            "attempts": attempts, "engine": engine, "report": report}


def write_outputs(out_dir: Path, spec: SweepSpec, records: dict[str, dict[str, Any]]) -> list[Path]:
    """Rebuild the table, summary and plots from the records, in sweep order."""
    ordered = [records[r.run_id] for r in spec.runs if r.run_id in records]
    written = sweep_results.write_table(out_dir / "results.csv", ordered, spec.varied_keys)
    if ordered:
        summary = out_dir / "summary.md"
        write_text_atomic(summary, sweep_results.summary_markdown(spec.name, ordered, spec.varied_keys))
        written.append(summary)
        written += sweep_results.write_plots(out_dir, ordered, spec.varied_keys)
    return written


def run_sweep(spec: SweepSpec, out_dir: str | Path, engine: Engine | None = None,
              observer: RecordObserver | None = None) -> SweepResult:
    """Run every run of ``spec`` not yet recorded done in ``out_dir`` on ``engine`` (default one local worker).

    Raises:
        OptionsError: ``out_dir`` cannot be created, or the engine cannot start (e.g. Ray missing).
    """
    t0 = time.monotonic()
    directory = Path(out_dir)
    try:
        (directory / "runs").mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OptionsError(f"--out {directory}: cannot create folder ({exc.strerror})") from None
    eng: Engine = engine or LocalEngine(1)
    write_json_atomic(directory / "sweep.json", {"name": spec.name, "file": spec.path,
                                                 "varied": list(spec.varied_keys),
                                                 "runs": [r.run_id for r in spec.runs]})
    records = load_records(directory, spec)
    sweep_results.write_table(directory / "results.csv",
                              [records[r.run_id] for r in spec.runs if r.run_id in records], spec.varied_keys)
    todo = [r for r in spec.runs if records.get(r.run_id, {}).get("status") != "done"]
    skipped = len(spec.runs) - len(todo)
    if skipped:
        log.info("%d of %d runs already done in %s; running %d", skipped, len(spec.runs), directory, len(todo))
    finished = skipped
    attempts_made = 0
    attempt = 1
    while todo and attempt <= MAX_ATTEMPTS:
        retry: list[RunSpec] = []
        outcome: Outcome
        for outcome in eng.map(todo):
            run, report, error = outcome
            attempts_made += 1
            rec = _record(run, report, error, attempt, eng.name)
            write_json_atomic(record_path(directory, run.run_id), rec)
            sweep_results.append_row(directory / "results.csv", rec, spec.varied_keys)
            records[run.run_id] = rec
            if error is not None:
                log.warning("run %s (%s, seed %d) failed on attempt %d: %s", run.run_id, run.world, run.seed,
                            attempt, error)
                if attempt < MAX_ATTEMPTS:
                    retry.append(run)
                    continue
            finished += 1
            if observer is not None:
                observer(rec, finished, len(spec.runs))
        todo, attempt = retry, attempt + 1
    outputs = write_outputs(directory, spec, records)
    statuses = [records[r.run_id]["status"] for r in spec.runs if r.run_id in records]
    return SweepResult(len(spec.runs), skipped, statuses.count("done"), statuses.count("error"), attempts_made,
                       time.monotonic() - t0, directory, tuple(outputs))
