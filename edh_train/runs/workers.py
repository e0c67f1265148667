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
import re
import signal
import threading
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any, Literal

from tqdm import tqdm

from edh_io import ToolError, claim_folder, prepare_folder
from edh_train.inputs.config import ConfigError

Backend = Literal["local", "ray"]
RETRIES = 3
"""How often Ray re-runs a run whose worker died."""
ORPHAN_POLL_S = 0.5
"""How often a local pool worker checks that ``reproduce`` is still alive."""
STOP_S = 5.0
"""How long an interrupted ``reproduce`` waits for a terminated worker before it kills it."""


def _watch(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(ORPHAN_POLL_S)
    os._exit(1)  # the parent died (kill -9): its folders resume from their checkpoints


def _exit_with_parent(parent: int) -> None:
    """A pool worker's initializer: the worker ends itself within ``ORPHAN_POLL_S`` of its parent
    dying, even by SIGKILL, which runs no handler (a thread polls ``getppid``, which changes when
    the orphan is re-parented). The resource tracker then sees its last writer go and exits.

    It ignores SIGINT: Ctrl-C reaches the whole process group, and a worker that took it as a
    KeyboardInterrupt would only fail its current run and start the next queued one; the parent
    cancels the queue and ends its workers instead (:func:`_stop`)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # tqdm's default lock is a multiprocessing semaphore, which a worker ended by SIGTERM never
    # unregisters: the resource tracker would warn of it on the parent's stderr
    tqdm.set_lock(threading.RLock())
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


def _stop(pool: ProcessPoolExecutor) -> None:
    """Cancel the queued runs and end the running ones: SIGTERM, then SIGKILL after ``STOP_S``.
    Every file of a run is replaced in one rename (``replace_bytes``), so a run ended anywhere
    keeps its last checkpoint and a finished run stays finished: both resume."""
    processes = list(pool._processes.values())  # the executor has no public handle on them
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.terminate()
    deadline = time.monotonic() + STOP_S
    for process in processes:
        process.join(max(0.0, deadline - time.monotonic()))
        if process.is_alive():
            process.kill()
            process.join()


def _local(jobs: list[dict[str, Any]], bar: Callable[[], None]) -> list[dict[str, Any]]:
    workers = max(1, min(len(jobs), os.cpu_count() or 1))
    pool = ProcessPoolExecutor(
        max_workers=workers,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=_exit_with_parent,
        initargs=(os.getpid(),),
    )
    try:
        futures = [pool.submit(train_one, job) for job in jobs]
        for _ in as_completed(futures):
            bar()
        return [f.result() for f in futures]  # re-raises a worker's failure
    except BaseException:  # Ctrl-C, or a run that failed: the other runs stop now, not at the end
        _stop(pool)
        raise
    finally:
        pool.shutdown(wait=True)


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
        try:
            while pending:
                _, pending = ray.wait(pending, num_returns=1)
                bar()
            return list(ray.get(refs))  # re-raises a run's failure
        except ray.exceptions.RayTaskError as exc:
            # the run's own error (a DataError, say) as the local pool gives it, so the command
            # prints its one line; anything else keeps Ray's report
            if isinstance(exc.cause, ToolError):
                raise exc.cause from None
            raise
        except BaseException:  # Ctrl-C: the queued and the running tasks stop now
            for ref in pending:
                ray.cancel(ref, force=True)
            raise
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


ADDRESS = re.compile(r"^(auto|(ray://)?[A-Za-z0-9_.-]+:[0-9]{1,5})$")
"""What Ray's ``address`` takes: auto, HOST:PORT, or ray://HOST:PORT (Ray Client)."""


def check_backend(backend: str, address: str | None) -> None:
    """Refuse, before any work, a backend that cannot run here."""
    if address is not None and backend != "ray":
        raise ConfigError(
            f"error: --address:1: '{address}' with the {backend} backend; expected --backend ray"
        )
    if address is not None and not ADDRESS.match(address):
        raise ConfigError(
            f"error: --address:1: '{address}' is not a Ray address; expected auto, HOST:PORT "
            "or ray://HOST:PORT"
        )
    if backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise ConfigError(
                "error: --backend:1: ray is not installed; expected pip install -e '.[ray]'"
            ) from None
        if address is not None and address.startswith("ray://"):
            try:
                import grpc  # type: ignore[import-untyped]  # noqa: F401  (Ray Client)
            except ImportError:
                raise ConfigError(
                    f"error: --address:1: '{address}' needs Ray Client, which is not installed; "
                    "expected pip install 'ray[client]', or --address auto on a cluster's node"
                ) from None
