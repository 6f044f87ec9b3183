# SPDX-License-Identifier: GPL-3.0-or-later
"""Property-based fuzzing of every operation in the API's own OpenAPI schema (schemathesis),
in process against a real redis-server (no runner: jobs just queue). With a valid user token,
no input may get a 5xx, and status codes, content types, headers and bodies must conform to
what the schema declares (errors: the ``{"error": {"code", "message"}}`` body)."""

from __future__ import annotations

import pytest

schemathesis = pytest.importorskip("schemathesis")

from hypothesis import HealthCheck, settings  # noqa: E402
from schemathesis.checks import not_a_server_error  # noqa: E402
from schemathesis.specs.openapi.checks import (  # noqa: E402
    content_type_conformance,
    response_headers_conformance,
    response_schema_conformance,
    status_code_conformance,
)

from matfarm.api.app import ApiSettings, Context, create_app  # noqa: E402
from tests.inprocess import needs_redis, redis_store  # noqa: E402, F401

pytestmark = needs_redis
CHECKS = [not_a_server_error, status_code_conformance, content_type_conformance,
          response_headers_conformance, response_schema_conformance]
RAN: dict[str, int] = {}


SETTINGS = ApiSettings(auth_failures=0)  # fuzzing is not token guessing
APP = create_app(None, SETTINGS)  # the store comes with the redis_store fixture, below
schema = schemathesis.openapi.from_asgi("/openapi.json", APP)


@pytest.fixture(scope="module")
def token(redis_store):  # noqa: F811 - the fixture imported above
    APP.state.ctx = Context(redis_store, SETTINGS)
    yield {"Authorization": f"Bearer {redis_store.create_token('fuzzer', 'user')}"}
    print(f"\nfuzz examples per operation: {RAN} (total {sum(RAN.values())})")


@schema.parametrize()
@settings(max_examples=20, deadline=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
def test_no_input_gets_a_server_error_or_breaks_the_schema(case, token):
    key = f"{case.method} {case.path}"
    RAN[key] = RAN.get(key, 0) + 1
    case.call_and_validate(headers=token, checks=CHECKS)
