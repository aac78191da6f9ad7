"""Shared by the backend tests: the logic test material and the installed solvers."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "logic"))
