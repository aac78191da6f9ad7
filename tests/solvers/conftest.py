"""Shared by the backend tests: the logic test material and the installed solvers."""
import os
import sys

_TESTS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(_TESTS, "logic"))
sys.path.insert(0, os.path.join(_TESTS, "check"))   # unsat_specs: the small unsat worlds
