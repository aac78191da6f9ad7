"""The spec language: grammar loading, parsing, typed model, semantic checks."""
from .load import load_spec

__all__ = ["load_spec"]
