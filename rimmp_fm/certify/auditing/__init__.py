"""Auditing a bundle: orchestration around the trusted core's verdicts.

:mod:`.auditor` reads the bundle through the core's strict reader and asks the
core for every verdict; :mod:`.audit_lemmas` does the same for the braking
lemmas and :mod:`.rerun` re-runs the unsat claims on two solvers.  (Named
``auditing`` so that ``rimmp_fm.certify.audit`` stays the public function.)
"""
