"""The trusted checking core: what an audit of a certificate bundle rests on.

``plan`` re-checks a task-and-motion plan with exact rationals, ``strategy``
re-checks a strategy or counter-strategy (moves by enumeration in ``moves``,
Spot emptiness through its own printer ``spot_text``), ``reader`` reads
bundle files strictly (no floats, no duplicate keys, capped numbers and
sizes, no symlinks) and ``decode`` turns plan records into exact values,
``lemmatext`` compares the bundle's lemma texts with the statements derived
from its spec, ``braking`` / ``brakingterm`` / ``brakingform`` state the
braking lemmas and derive their polynomial goals from the spec's robot
constants, ``poly`` / ``polycert`` check their exact polynomial certificates
(stdlib ``fractions`` only), ``brakingmargin`` decides a custom margin by
Sturm sequences, ``brakingaudit`` gives the lemma verdicts per scope and
``brakingkyx`` the KeYmaera X archive the audit regenerates, and
``limits`` bounds the work a bundle may ask of the audit (counted first).

It imports only the error types, the statuses, the version, the spec loader
and model (:mod:`rimmp_fm.lang`), the formula AST and types, the reference
semantics and exact geometry — never an encoder, ITMP, arena, game or solver
module (``tests/check/test_import_closure.py`` proves it, statically and in
a fresh interpreter).  Submodules are imported explicitly by their users.
"""
