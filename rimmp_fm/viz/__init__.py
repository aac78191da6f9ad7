"""Plots (matplotlib, Agg backend; PNG output).  Floats only (DESIGN.md "Numbers")."""
from .simplot import plot_map, plot_simulation, plot_speed

__all__ = ["plot_simulation", "plot_map", "plot_speed"]
