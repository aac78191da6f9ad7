"""Task language → LTL_K (seed Eq. (2), (3)), ITMP (seed Alg. 2) and the
independent plan checker."""
from ..check.plan import CheckResult, Failure, check_plan
from .itmp import PlanCheckError, plan
from .result import HorizonResult, PlanResult

__all__ = ["plan", "PlanResult", "HorizonResult", "PlanCheckError", "check_plan",
           "CheckResult", "Failure"]
