"""Benchmarks that print tables (and CSV): backends and variants side by side."""
from .runner import BenchRow, bench_plan, render_table, write_csv

__all__ = ["BenchRow", "bench_plan", "render_table", "write_csv"]
