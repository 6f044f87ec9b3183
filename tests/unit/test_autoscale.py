# SPDX-License-Identifier: GPL-3.0-or-later
"""The autoscaling policy (a fake clock), and the runner's tick hook on fakes."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from matfarm.cluster.autoscale import AutoscaleConfig, Autoscaler, Load, p90

CFG = AutoscaleConfig(min_workers=1, max_workers=6, enabled=True, up_cooldown_s=5,
                      down_cooldown_s=30, idle_s=60)


class Clock:
    def __init__(self) -> None:
        self.t = 1000.0

    def __call__(self) -> float:
        return self.t


@pytest.fixture
def clock():
    return Clock()


def test_scales_up_at_once_to_serve_waiting_renders(clock):
    scaler = Autoscaler(clock)
    got = scaler.decide(Load(workers=1, busy=1, queued_renders=3), CFG)
    assert (got.size, got.reason) == (4, "work waits for a worker")


def test_capped_at_max(clock):
    got = Autoscaler(clock).decide(Load(workers=2, busy=2, queued_renders=50), CFG)
    assert got.size == 6


def test_latency_decides_whether_a_queue_is_worth_a_worker(clock):
    fast = Load(workers=2, busy=2, queued_renders=4, latency_s=1.0)  # drains in 2 s
    assert Autoscaler(clock).decide(fast, CFG).size == 2
    slow = Load(workers=2, busy=2, queued_renders=4, latency_s=40.0)  # 80 s, 30 s wanted
    assert Autoscaler(clock).decide(slow, CFG).size == 6  # ceil(4 * 40 / 30) = 6


def test_jobs_waiting_with_every_worker_busy_add_one(clock):
    scaler = Autoscaler(clock)
    assert scaler.decide(Load(workers=2, busy=2, waiting_jobs=3), CFG).size == 3
    clock.t += 1
    assert scaler.decide(Load(workers=3, busy=2, waiting_jobs=3), CFG).size == 3  # one spare


def test_up_cooldown(clock):
    scaler = Autoscaler(clock)
    assert scaler.decide(Load(workers=1, busy=1, queued_renders=1), CFG).size == 2
    clock.t += 2
    assert scaler.decide(Load(workers=2, busy=2, queued_renders=1), CFG).size == 2
    clock.t += 3
    assert scaler.decide(Load(workers=2, busy=2, queued_renders=1), CFG).size == 3


def test_scales_down_slowly_and_only_when_idle_for_a_while(clock):
    scaler = Autoscaler(clock)
    idle = Load(workers=4, busy=0)
    sizes = []
    for _ in range(int(200 / 5)):
        got = scaler.decide(idle, CFG)
        sizes.append(got.size)
        idle = Load(workers=got.size, busy=0)
        clock.t += 5
    # idle for 60 s before the first step, then one step per 30 s cooldown, down to min
    assert sizes[:12] == [4] * 12
    assert sizes[12] == 3
    assert sizes[12:19] == [3] * 6 + [2]
    assert sizes[-1] == 1 and min(sizes) == 1


def test_waiting_work_resets_the_idle_window(clock):
    scaler = Autoscaler(clock)
    scaler.decide(Load(workers=3, busy=1), CFG)
    clock.t += 50
    scaler.decide(Load(workers=3, busy=1, waiting_jobs=1, running_jobs=1), CFG)  # not idle
    clock.t += 20
    assert scaler.decide(Load(workers=3, busy=1), CFG).size == 3  # the window started again
    clock.t += 60
    assert scaler.decide(Load(workers=3, busy=1), CFG).size == 2


def test_never_below_busy_workers_or_min(clock):
    cfg = AutoscaleConfig(min_workers=2, max_workers=6, down_step=4, idle_s=0,
                          down_cooldown_s=0)
    scaler = Autoscaler(clock)
    assert scaler.decide(Load(workers=6, busy=3), cfg).size == 3
    assert scaler.decide(Load(workers=3, busy=0), cfg).size == 2
    assert scaler.decide(Load(workers=2, busy=0), cfg).size == 2


def test_sizes_outside_the_bounds_snap_to_them(clock):
    cfg = AutoscaleConfig(min_workers=3, max_workers=4)
    scaler = Autoscaler(clock)
    assert scaler.decide(Load(workers=1, busy=0), cfg).size == 3
    assert scaler.decide(Load(workers=9, busy=9, queued_renders=5), cfg).size == 4


def test_p90():
    assert p90([]) is None
    assert p90([3.0]) == 3.0
    assert p90([float(i) for i in range(1, 11)]) == 9.0


# -- the runner's tick hook -------------------------------------------------------------------


class FakePool:
    render_threads = 1

    def __init__(self, size: int, pending: int) -> None:
        self.size, self._pending = size, pending
        self.resized: list[int] = []

    def pending(self) -> int:
        return self._pending

    def resize(self, n: int) -> None:
        self.resized.append(n)
        self.size = n


class FakeStore:
    def __init__(self, cfg, waiting: int = 0) -> None:
        self.cfg, self.waiting = cfg, waiting

    def autoscale(self, pool):
        return self.cfg

    def queue_depth(self):
        return {"high": 0, "normal": self.waiting, "low": 0}


def _runner(cfg, pool):
    from matfarm.api.runner import Runner

    return Runner(FakeStore(cfg), SimpleNamespace(pool=pool), None, runner_id="r")


def test_runner_grows_into_the_room_there_is_and_asks_ray_for_the_rest(monkeypatch):
    asked = []
    monkeypatch.setattr("matfarm.jobs.scaling.room_for", lambda threads: 1)
    monkeypatch.setattr("matfarm.jobs.scaling.request_render_slots",
                        lambda n, threads: asked.append(n) or True)
    pool = FakePool(size=1, pending=5)
    runner = _runner(CFG, pool)
    assert runner._autoscale() is True
    assert pool.resized == [2] and asked == [5] and runner.scaler.requested == 5
    assert runner.scaler.scaling["desired"] == 5
    pool._pending = 0  # the work is done: the standing request is withdrawn on a step down
    runner.scaler.autoscaler.idle_since = runner.scaler.autoscaler.last_change = -1e9
    runner._autoscale()
    assert asked == [5, 0] and runner.scaler.requested == 0 and pool.resized == [2, 1]


def test_runner_without_ray_grows_freely_and_follows_the_target_when_off(monkeypatch):
    monkeypatch.setattr("matfarm.jobs.scaling.request_render_slots",
                        lambda n, t: pytest.fail("asked"))
    pool = FakePool(size=1, pending=3)
    assert _runner(CFG, pool)._autoscale() is True  # no Ray in this process: no cap
    assert pool.resized == [3]
    off = _runner(AutoscaleConfig(enabled=False), FakePool(1, 3))
    assert off._autoscale() is False and off.shared.pool.resized == []
    assert _runner(None, FakePool(1, 3))._autoscale() is False
