"""Benchmarks that print tables (and CSV): backends and variants side by side."""
from .runner import (BenchRow, MissionRow, bench_mission, bench_plan, render_mission_table,
                     render_table, write_csv, write_rows_csv)

__all__ = ["BenchRow", "MissionRow", "bench_plan", "bench_mission", "render_table",
           "render_mission_table", "write_csv", "write_rows_csv"]
