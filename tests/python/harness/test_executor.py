"""The executor of independent runs: a small eval gives the same figures on a Dask cluster (a LocalCluster
of worker processes) as on the local process pool, and an unreachable scheduler is a one-line error."""
import argparse

import pytest

pytest.importorskip("mujoco")
distributed = pytest.importorskip("distributed")

from amb_harness.evals import wave  # noqa: E402
from amb_harness.support import executor  # noqa: E402

SCENES = 3


def wave_figures(monkeypatch, cluster):
    monkeypatch.setenv("AMB_WAVE_SCENES", str(SCENES))
    if cluster:
        monkeypatch.setenv("AMB_CLUSTER", cluster)
    else:
        monkeypatch.delenv("AMB_CLUSTER", raising=False)
    return wave.measure(argparse.Namespace(robot=None, seed=0, realism="ideal"))["metrics"]


def test_the_wave_eval_gives_the_same_figures_on_a_dask_cluster(monkeypatch):
    local = wave_figures(monkeypatch, None)
    assert local["scenes"] == SCENES and local["mean_iou"] is not None, local
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        on_cluster = wave_figures(monkeypatch, cluster.scheduler_address)
    assert on_cluster == local


def test_results_come_back_in_the_order_of_the_arguments_whatever_finishes_first(monkeypatch):
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        monkeypatch.setenv("AMB_CLUSTER", cluster.scheduler_address)
        assert executor.run_all(abs, [-3, 2, -1, 0, -7], "test") == [3, 2, 1, 0, 7]


def test_an_unreachable_scheduler_is_a_one_line_error(monkeypatch):
    monkeypatch.setenv("AMB_CLUSTER", "tcp://127.0.0.1:9")
    monkeypatch.setattr(executor, "CONNECT_TIMEOUT_S", 2)
    with pytest.raises(SystemExit, match="cannot reach the Dask scheduler at tcp://127.0.0.1:9"):
        executor.run_all(abs, [1], "test")


def test_a_scheduler_address_that_is_not_one_is_a_one_line_error(monkeypatch):
    monkeypatch.setenv("AMB_CLUSTER", "localhost:8786")
    with pytest.raises(SystemExit, match="'localhost:8786' is not tcp://HOST:PORT"):
        executor.run_all(abs, [1], "test")
