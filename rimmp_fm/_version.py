"""The version of rimmp-fm, in a leaf module so that any layer may read it
without importing the package root (and with it the whole pipeline)."""

__version__ = "0.1.0"
