"""Where ``reproduce`` runs its training runs: a local process pool, or Ray.

A job is one run: its config, the dataset, the preference file and the run folder. Either backend
calls :func:`train_one` on each, one CPU and one torch thread per run. A run whose folder holds a
checkpoint of the same config resumes from it (resume is exact, so the result is the one an
uninterrupted run gives); otherwise it starts over. So a run that Ray retries after its worker
died, or that a second ``reproduce`` picks up after an interrupt, loses only the iterations since
its last checkpoint.

With Ray (``pip install -e '.[ray]'``), each run is a task with ``num_cpus=1`` and
``max_retries``; ``address`` joins an existing cluster (``auto``, ``ray://HOST:10001``), and
without it Ray starts on this machine and stops after. A worker writes its run folder where it
runs, so on a cluster of several machines the output folder must be shared storage mounted at
the same path on every node (NFS, a cluster file system): the results table is built from the
folders, not from the values Ray returns.
"""

from __future__ import annotations

import multiprocessing
import os
import threading
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any, Literal

from tqdm import tqdm

from edh_io import claim_folder, prepare_folder

Backend = Literal["local", "ray"]
RETRIES = 3
"""How often Ray re-runs a run whose worker died."""
ORPHAN_POLL_S = 0.5
"""How often a local pool worker checks that ``reproduce`` is still alive."""


def _watch(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(ORPHAN_POLL_S)
    os._exit(1)  # the parent died (kill -9): its folders resume from their checkpoints


def _exit_with_parent(parent: int) -> None:
    """A pool worker's initializer: the worker ends itself within ``ORPHAN_POLL_S`` of its parent
    dying, even by SIGKILL, which runs no handler (a thread polls ``getppid``, which changes when
    the orphan is re-parented). The resource tracker then sees its last writer go and exits."""
    threading.Thread(target=_watch, args=(parent,), daemon=True, name="parent-watch").start()


def train_one(job: dict[str, Any]) -> dict[str, Any]:
    """One run, in its own process; resumes from the folder's checkpoint when it has one of the
    same config. Returns the run's summary with ``resumed_from`` (the iteration, or None)."""
    from edh_train.inputs.config import TrainConfig
    from edh_train.inputs.dataset import DataError
    from edh_train.runs.checkpoint import read_checkpoint, restore
    from edh_train.runs.run import COMMAND, FILES, prepare, train

    config = TrainConfig.model_validate(job["config"])
    out = Path(job["out"])
    prefs = Path(job["preferences"]) if job["preferences"] else None
    inputs = [Path(job["data"]), *([prefs] if prefs else [])]
    state = None
    if (out / "checkpoint.pt").is_file():
        try:
            state = read_checkpoint(out)
        except DataError:  # torn by the kill: start over
            state = None
        if state is not None and state["config"] != config.model_dump(mode="json", by_alias=True):
            state = None
    if state is None:  # only a run folder is replaced (prepare_folder's rule)
        prepare_folder(out, COMMAND, FILES, inputs, force=True)
    else:  # a resumed folder must carry this command's marker too
        claim_folder(out, COMMAND, inputs, force=True, keep=True)
    trainer = prepare(config, Path(job["data"]), prefs)
    if state is not None:
        restore(trainer, state)
    result = train(trainer, out, resumed=state is not None)
    return {
        "out": job["out"],
        "resumed_from": None if state is None else state["iteration"],
        **result,
    }


def _local(jobs: list[dict[str, Any]], bar: Callable[[], None]) -> list[dict[str, Any]]:
    workers = max(1, min(len(jobs), os.cpu_count() or 1))
    with ProcessPoolExecutor(
        max_workers=workers,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=_exit_with_parent,
        initargs=(os.getpid(),),
    ) as pool:
        futures = [pool.submit(train_one, job) for job in jobs]
        for _ in as_completed(futures):
            bar()
        return [f.result() for f in futures]  # re-raises a worker's failure


def _ray(
    jobs: list[dict[str, Any]], bar: Callable[[], None], address: str | None
) -> list[dict[str, Any]]:
    import ray

    started = not ray.is_initialized()
    if started:
        ray.init(address=address, include_dashboard=False, log_to_driver=False)
    try:
        task = ray.remote(num_cpus=1, max_retries=RETRIES)(train_one)
        refs = [task.remote(job) for job in jobs]
        pending = list(refs)
        while pending:
            _, pending = ray.wait(pending, num_returns=1)
            bar()
        return list(ray.get(refs))  # re-raises a run's failure
    finally:
        if started:
            ray.shutdown()


def run_jobs(
    jobs: list[dict[str, Any]], backend: Backend = "local", address: str | None = None
) -> list[dict[str, Any]]:
    """Run every job on ``backend``; the runs' summaries, in job order."""
    if not jobs:
        return []
    with tqdm(total=len(jobs), desc="runs", unit="run", disable=None) as progress:
        if backend == "ray":
            return _ray(jobs, progress.update, address)
        return _local(jobs, progress.update)
