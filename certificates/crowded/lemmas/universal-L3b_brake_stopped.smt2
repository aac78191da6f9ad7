; rimmp-fm braking-invariant lemma L3b_brake_stopped (universal): braking at rest keeps the robot at rest
; With v = 0 the evolution domain v - B t >= 0 allows only t = 0.
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun B () Real)
(declare-fun t () Real)
(declare-fun v () Real)
(assert (> B 0.0)) ; B > 0
(assert (= v 0.0)) ; v = 0
(assert (>= t 0.0)) ; t >= 0
(assert (>= (- v (* B t)) 0.0)) ; v - B t >= 0
(push 1)
(assert (and (= B 1.0) (= t 0.0) (= v 0.0)))
(check-sat)
(pop 1)
(assert (not (and (= t 0.0) (= (- v (* B t)) 0.0))))
(check-sat)
(exit)
