"""The package's version, read from its installed metadata (written once, in pyproject.toml)."""

from __future__ import annotations

from importlib import metadata

__all__ = ["VERSION"]

#: The installed distribution's version string.
VERSION = metadata.version("plasma-fcs")
