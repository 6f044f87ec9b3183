# SPDX-License-Identifier: GPL-3.0-or-later
"""The local Redis's small parts: its unix:// URL, the socket-path limit, the /proc checks."""

from __future__ import annotations

import os
import subprocess

import pytest

from matfarm.api.localredis import SUN_PATH_MAX, alive, is_our_redis, local_redis, url_for
from matfarm.errors import ConfigError


def test_the_url_names_the_socket_even_with_odd_characters(tmp_path):
    from redis.connection import parse_url

    folder = tmp_path / "a b%c#d" / "redis"
    parsed = parse_url(url_for(folder))
    assert parsed["path"] == str(folder / "redis.sock") and parsed["db"] == 0


def test_a_socket_path_too_long_for_linux_is_a_clear_error(tmp_path):
    folder = tmp_path / ("x" * (SUN_PATH_MAX + 1)) / "redis"
    with pytest.raises(ConfigError, match="longer than 107 bytes.*MATFARM_DATA_DIR"):
        with local_redis(folder, own=True):
            pass


def test_proc_checks_tell_a_live_process_from_a_dead_one_and_from_our_redis(tmp_path):
    done = subprocess.Popen(["true"])
    done.wait()
    assert alive(os.getpid()) and not alive(done.pid)
    assert not is_our_redis(os.getpid(), tmp_path)  # alive, but not a redis-server
    assert not is_our_redis(done.pid, tmp_path)


GIVE_UP = """
import socket, sys, threading, time
from matfarm.jobs.store import connect_redis, give_up_retries
s = socket.socket(); s.bind(("127.0.0.1", 0)); port = s.getsockname()[1]; s.close()
client = connect_redis(f"redis://127.0.0.1:{port}/0")  # nothing listens: refused, retried
if sys.argv[1] == "stop":
    threading.Timer(1.0, give_up_retries).start()
t0 = time.monotonic()
try:
    client.ping()
except Exception as err:
    print(type(err).__name__, round(time.monotonic() - t0, 1))
"""


@pytest.mark.parametrize("mode", ["stop", "keep"])
def test_a_stopping_process_gives_up_on_a_redis_that_is_gone_a_running_one_retries(mode):
    # (in a child: the flag is for the whole process)
    import sys

    try:
        out = subprocess.run([sys.executable, "-c", GIVE_UP, mode], capture_output=True,
                             text=True, timeout=6 if mode == "stop" else 4)
    except subprocess.TimeoutExpired:
        assert mode == "keep"  # still retrying after 4 s, as through a Redis restart
        return
    assert mode == "stop", out
    name, seconds = out.stdout.split()
    assert name == "ConnectionError" and float(seconds) < 4, out


def test_only_an_unanswering_store_leaves_a_stopping_runners_job_pending():
    """A stopping runner leaves a job pending only when the store stopped answering; any
    other error (a bug, a full disk) still fails the job or the runner."""
    import redis

    from matfarm.jobs.store import store_unreachable

    def raised_from(outer: Exception, inner: Exception) -> Exception:
        try:
            try:
                raise inner
            except Exception as err:
                raise outer from err
        except Exception as err:  # noqa: BLE001 - the chained error is what is checked
            return err

    assert store_unreachable(redis.ConnectionError("Connection refused"))
    assert store_unreachable(redis.TimeoutError("Timeout reading from socket"))
    assert store_unreachable(ConnectionResetError(104, "reset"))
    assert store_unreachable(raised_from(RuntimeError("progress"), redis.ConnectionError()))
    assert not store_unreachable(ValueError("a bug"))
    assert not store_unreachable(OSError(28, "No space left on device"))
    assert not store_unreachable(raised_from(RuntimeError("x"), KeyError("y")))
