# SPDX-License-Identifier: GPL-3.0-or-later
"""The project's error hierarchy: every matfarm error derives from MatfarmError."""


class MatfarmError(Exception):
    """Base of every error matfarm raises on purpose."""


class ConfigError(MatfarmError):
    """A setting is missing or has a value matfarm cannot use."""


class InputError(MatfarmError):
    """A user-supplied input (program, image, request) is unusable; the message says why."""


class WorkerError(MatfarmError):
    """A render worker process could not be started or talked to."""


class SamplerError(MatfarmError):
    """A sampler backend failed (the model, an endpoint); the message says why."""
