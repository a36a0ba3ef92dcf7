"""The voyage simulation on a dask cluster equals the serial run (dask.distributed LocalCluster).

The library never starts a cluster; the test does, with processes and with threads, and hands
``client.get_executor()`` to :func:`seakeep_core.voyage.simulate` (decision-layer notes §4).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import seakeep_core as sk
from seakeep_core.voyage import simulate

distributed = pytest.importorskip("distributed")

DEPARTURES = np.arange("2001-01-02", "2001-01-06", np.timedelta64(1, "D"), dtype="datetime64[s]")


@pytest.mark.parametrize("processes", [True, False], ids=["processes", "threads"])
def test_local_cluster_equals_serial(route, hindcast, barge_transfers, small_pack, processes):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        serial = simulate(route, hindcast, barge_transfers, small_pack, departures=DEPARTURES)
        with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=processes, dashboard_address=None,
                                      silence_logs=40) as cluster, distributed.Client(cluster) as client:
            parallel = simulate(route, hindcast, barge_transfers, small_pack, departures=DEPARTURES,
                                executor=client.get_executor(), chunk_size=1)
    for name in ("utilisation", "criterion_max_utilisation", "statistic", "success"):
        np.testing.assert_array_equal(parallel[name].values, serial[name].values)
