"""Evaluations on Dask: a LocalCluster with one single-threaded worker process per core, or an
existing cluster (``--scheduler ADDRESS``), which is how a sweep goes past one machine.

Each worker builds its evaluator once, from an :class:`EvaluatorSpec` that carries the FMU's bytes
(so remote workers need no shared file system), through a Dask worker plugin. Tasks are retried
on another worker if theirs dies; a result reaches the caller only when complete, so a killed
worker loses nothing from the log.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, Sequence

from .errors import QuadFmuError

PLUGIN_NAME = "quadfmu-evaluator"
#: How long joining an existing scheduler may take before it is reported unreachable.
CONNECT_TIMEOUT = "5s"


class SweepError(QuadFmuError):
    """The Dask cluster cannot be reached or started."""


@dataclass(frozen=True)
class EvaluatorSpec:
    """Everything a worker needs to build the closed-loop evaluator: the loop FMU's bytes and the
    scenario settings."""

    fmu_name: str
    fmu_bytes: bytes
    scenario: int
    stop: float | None
    #: Assignments applied before each evaluation's own (a vehicle preset).
    base: tuple[tuple[str, Any], ...] = ()

    @classmethod
    def from_path(cls, path: Path, scenario: int = 1, stop: float | None = None,
                  base: tuple[tuple[str, Any], ...] = ()) -> "EvaluatorSpec":
        try:
            data = Path(path).read_bytes()
        except OSError as err:
            raise SweepError(f"cannot read {path}: {err.strerror}") from None
        return cls(Path(path).name, data, scenario, stop, tuple(base))

    def build(self, directory: Path) -> Callable[[Mapping[str, Any]], Mapping[str, Any]]:
        """The evaluator, with the FMU written into ``directory``."""
        from .container import LoopEvaluator

        path = Path(directory) / self.fmu_name
        path.write_bytes(self.fmu_bytes)
        evaluator = LoopEvaluator(path)
        scenario, stop, base = self.scenario, self.stop, dict(self.base)

        def evaluate(assignments: Mapping[str, Any]) -> Mapping[str, Any]:
            return evaluator.evaluate({**base, **assignments}, scenario=scenario, stop=stop)

        evaluate.close = evaluator.close  # type: ignore[attr-defined]
        return evaluate


def _plugin_base():
    from distributed import WorkerPlugin

    return WorkerPlugin


class _EvaluatorPlugin(_plugin_base()):
    """Dask worker plugin: builds the evaluator when the worker starts (or joins)."""

    name = PLUGIN_NAME

    def __init__(self, spec: EvaluatorSpec) -> None:
        self.spec = spec
        self.evaluate = None
        self._dir = None

    def setup(self, worker) -> None:
        self._dir = tempfile.TemporaryDirectory(prefix="quadfmu-worker-")
        self.evaluate = self.spec.build(Path(self._dir.name))

    def teardown(self, worker) -> None:
        close = getattr(self.evaluate, "close", None)
        if close is not None:
            close()
        if self._dir is not None:
            self._dir.cleanup()


def _evaluate_on_worker(assignments: Mapping[str, Any]) -> dict[str, Any]:
    """The task run on a worker: one evaluation with that worker's evaluator."""
    from distributed import get_worker

    from .tune import _safe

    plugin = get_worker().plugins[PLUGIN_NAME]
    return _safe(plugin.evaluate, assignments)


class DaskRunner:
    """Maps evaluations onto a Dask cluster; yields ``(index, outcome)`` as they complete."""

    def __init__(self, spec: EvaluatorSpec, workers: int, scheduler: str | None = None,
                 retries: int = 2) -> None:
        import logging

        from distributed import Client, LocalCluster

        logging.getLogger("distributed").setLevel(logging.ERROR)
        self.retries = retries
        self.cluster = None
        if scheduler:
            try:
                self.client = Client(scheduler, timeout=CONNECT_TIMEOUT)
            except (OSError, TimeoutError) as err:
                raise SweepError(f"cannot reach the Dask scheduler at {scheduler} "
                                 f"within {CONNECT_TIMEOUT}: {err}") from None
        else:
            self.cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                        dashboard_address=":0", silence_logs=logging.ERROR)
            self.client = Client(self.cluster)
        self.client.register_plugin(_EvaluatorPlugin(spec), name=PLUGIN_NAME)
        n = len(self.client.scheduler_info(n_workers=-1).get("workers", {}))
        kind = "LocalCluster" if self.cluster is not None else f"scheduler {scheduler}"
        #: What ran the evaluations (for the results file).
        self.description = f"dask {kind}, {n} worker(s) at start"

    def map(self, points: Sequence[Mapping[str, Any]]) -> Iterable[tuple[int, dict[str, Any]]]:
        from distributed import as_completed

        futures = self.client.map(_evaluate_on_worker, list(points), pure=False,
                                  retries=self.retries)
        index = {f.key: i for i, f in enumerate(futures)}
        try:
            for future, outcome in as_completed(futures, with_results=True):
                yield index[future.key], outcome
        finally:
            for f in futures:
                f.cancel()

    def close(self) -> None:
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()


class SerialRunner:
    """The same evaluations in this process, one after the other (``--workers 0``)."""

    def __init__(self, spec: EvaluatorSpec) -> None:
        self._dir = tempfile.TemporaryDirectory(prefix="quadfmu-serial-")
        self.evaluate = spec.build(Path(self._dir.name))
        self.description = "serial, in process"

    def map(self, points: Sequence[Mapping[str, Any]]) -> Iterable[tuple[int, dict[str, Any]]]:
        from .tune import _safe

        for i, p in enumerate(points):
            yield i, _safe(self.evaluate, p)

    def close(self) -> None:
        close = getattr(self.evaluate, "close", None)
        if close is not None:
            close()
        self._dir.cleanup()


def make_runner(spec: EvaluatorSpec, workers: int, scheduler: str | None):
    """Serial for ``workers == 0`` without a scheduler, else Dask."""
    if workers == 0 and not scheduler:
        return SerialRunner(spec)
    return DaskRunner(spec, max(1, workers), scheduler)
