"""Mission graph construction gives the same graph serially, in processes and on dask."""
import pytest

import rimmp_fm
from rimmp_fm.mission import mission_arena, synthesize
from rimmp_fm.mission.planners import DiscretePlanner

from mission_cases import LAMPS, SHUTTLE, SPECS


@pytest.fixture(scope="module")
def warehouse():
    return rimmp_fm.load_spec(SPECS / "warehouse.rimmp")


@pytest.fixture(scope="module")
def serial_graph(warehouse):
    return mission_arena(warehouse, planner=DiscretePlanner(12))


@pytest.fixture(scope="module")
def cluster():
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                  dashboard_address=None) as c:
        yield c


def test_the_relaxation_prunes_most_warehouse_pairs(serial_graph):
    stats = serial_graph.summary()
    assert stats["pairs"] == stats["pruned"] + stats["sent"]
    assert stats["pruned"] > 10 * stats["sent"] > 0
    assert stats["states"] < 72


def test_two_local_jobs_give_the_serial_graph(warehouse, serial_graph):
    assert mission_arena(warehouse, planner=DiscretePlanner(12), jobs=2) == serial_graph


def test_a_dask_cluster_gives_the_serial_graph(warehouse, serial_graph, cluster):
    assert mission_arena(warehouse, planner=DiscretePlanner(12),
                         scheduler=cluster.scheduler_address) == serial_graph


def test_itmp_moves_are_the_same_in_processes_and_on_dask(cluster):
    spec = rimmp_fm.load_spec(SHUTTLE)
    serial = mission_arena(spec)
    assert serial.summary()["sat"] == 2          # light and dark, each by a real plan
    assert mission_arena(spec, jobs=2) == serial
    assert mission_arena(spec, scheduler=cluster.scheduler_address) == serial
    res = synthesize(spec)
    assert res.realizable
    plans = res.to_json()["plans"]
    assert any("light" in p["actions"] for p in plans.values())
    assert all(plans.get(f"{a}->{b}") for a, b, n in res.strategy.edges if n == "plan")


def test_answers_carried_on_dask_give_the_serial_graph(cluster):
    spec = rimmp_fm.load_spec(LAMPS)      # symmetric lamps: most answers are carried
    serial = mission_arena(spec)
    remote = mission_arena(spec, scheduler=cluster.scheduler_address)
    assert remote == serial and sorted(remote.refuted) == sorted(serial.refuted)
    assert remote.work == serial.work and remote.work["reused"] > 0
