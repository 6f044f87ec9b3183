# SPDX-License-Identifier: GPL-3.0-or-later
"""The API's routes, one module per resource, each with its ``router`` (``create_app``
includes them in the order they are matched and listed in OpenAPI)."""
