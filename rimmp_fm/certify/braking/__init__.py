"""The braking lemmas' evidence outside the trusted core: certificates, solver runs, files.

The lemma statements and the checking of their certificates are the core's
(:mod:`rimmp_fm.check.braking`, :mod:`rimmp_fm.check.brakingaudit`); here the
certificates are found (:mod:`.certfind`) and stored (:mod:`.certs`, data in
``data/``), the ``.smt2`` files are run on two solvers (:mod:`.discharge`, each
solver in its own :mod:`._solve` process; :mod:`.confirm` for the release
record) and the files a bundle holds are written (:mod:`.obligations`).
"""
