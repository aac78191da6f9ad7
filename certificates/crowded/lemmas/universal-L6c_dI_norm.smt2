; rimmp-fm braking-invariant lemma L6c_dI_norm (universal): dI: the heading stays a unit vector
; Along dx' = -w dy, dy' = w dx: (dx² + dy²)' = 2dx(-w dy) + 2dy(w dx) = 0
; (a polynomial identity), so dx² + dy² = 1 is invariant.
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun dx () Real)
(declare-fun dy () Real)
(declare-fun w () Real)
(push 1)
(assert (and (= dx 1.0) (= dy 0.0) (= w 0.0)))
(check-sat)
(pop 1)
(assert (not (= (+ (* (* 2.0 dx) (- (* w dy))) (* (* 2.0 dy) (* w dx))) 0.0)))
(check-sat)
(exit)
