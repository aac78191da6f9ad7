; rimmp-fm braking-invariant lemma L6a_dI_heading (universal): dI side condition: the robot moves at most v per time
; With the heading a unit vector (dx² + dy² = 1) and v >= 0,
; |v·dx| <= v and |v·dy| <= v: the cut |x - x0| <= v0 t + a t²/2 holds.
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun dx () Real)
(declare-fun dy () Real)
(declare-fun v () Real)
(assert (>= v 0.0)) ; v >= 0
(assert (= (+ (* dx dx) (* dy dy)) 1.0)) ; dx² + dy² = 1
(push 1)
(assert (and (= dx (/ 3.0 5.0)) (= dy (/ 4.0 5.0)) (= v 1.0)))
(check-sat)
(pop 1)
(assert (not (and (<= (* v dx) v) (<= (- (* v dx)) v) (<= (* v dy) v) (<= (- (* v dy)) v))))
(check-sat)
(exit)
