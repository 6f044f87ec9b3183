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
