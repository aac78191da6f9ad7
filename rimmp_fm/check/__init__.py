"""The trusted checking core: everything that decides an audit's verdicts.

Reading order for a reviewer (the README's "Trusted core" table counts the
lines of exactly the modules the audit's verdicts import, a test keeps it
true):

1. ``reader`` — every bundle byte: no floats, no duplicate keys, capped numbers
   and sizes, no symlinks; ``limits`` — the work a bundle may ask for, counted
   before any check runs;
2. ``claims`` — the claim records, each rebuilt from its facts; ``records`` —
   the claim table, every bound (K <= horizon / K_max, moves <= the mission's
   horizon, refuted-pair ranges), the records against their claims, the
   files a claim needs; ``verdict`` — the certified / confirmed / not
   re-checked / failed rules and the exit code;
3. ``decode`` and ``plan`` — a plan re-checked with exact rationals;
   ``moves``, ``spot_text`` and ``strategy`` — a strategy or counter-strategy
   (moves by enumeration, Spot emptiness through its own printer);
4. the braking lemmas: ``braking`` / ``brakingterm`` / ``brakingform`` state
   them and derive their polynomial goals from the spec's robot constants,
   ``lemmatext`` compares the bundle's lemma texts with those statements,
   ``poly`` / ``polycert`` check their exact polynomial certificates (stdlib
   ``fractions`` only), ``brakingmargin`` decides a custom margin by Sturm
   sequences, ``brakingaudit`` gives the lemma verdicts per scope and
   ``brakingkyx`` writes the KeYmaera X archive the audit regenerates.

It imports only the error types, the statuses, the version, the spec loader
and model (:mod:`rimmp_fm.lang`), the formula AST and types, the reference
semantics and exact geometry — never an encoder, ITMP, arena, game or solver
module (``tests/check/test_check_imports.py`` proves it, statically and in a
fresh interpreter).  Submodules are imported explicitly by their users.
"""
