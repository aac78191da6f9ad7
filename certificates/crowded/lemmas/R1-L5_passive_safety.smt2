; rimmp-fm braking-invariant lemma L5_passive_safety (robot R1): J implies the seed's Euclidean φ_pf (Lemma 3)
; v >= 0 ∧ (v > 0 → |dx| > s(v) ∨ |dy| > s(v)) implies
; v = 0 ∨ ‖(dx, dy)‖₂ > s(v), since ‖·‖₂ >= ‖·‖∞.
; parameters: A = 1/2, B = 1, eps = 1/10, V = 0, Ds = 1/4
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun dx () Real)
(declare-fun dy () Real)
(declare-fun n () Real)
(declare-fun v () Real)
(assert (>= (/ 1.0 2.0) 0.0)) ; A >= 0
(assert (> 1.0 0.0)) ; B > 0
(assert (> (/ 1.0 10.0) 0.0)) ; eps > 0
(assert (>= 0.0 0.0)) ; V >= 0
(assert (>= (/ 1.0 4.0) 0.0)) ; Ds >= 0
(assert (>= v 0.0)) ; v >= 0
(assert (=> (> v 0.0) (or (> (* (* 2.0 1.0) (ite (>= dx 0.0) dx (- dx))) (+ (+ (* v v) (* (* 2.0 0.0) v)) (* (* 2.0 1.0) (/ 1.0 4.0)))) (> (* (* 2.0 1.0) (ite (>= dy 0.0) dy (- dy))) (+ (+ (* v v) (* (* 2.0 0.0) v)) (* (* 2.0 1.0) (/ 1.0 4.0))))))) ; J
(assert (and (>= n 0.0) (= (* n n) (+ (* dx dx) (* dy dy))))) ; n = ‖(dx, dy)‖₂
(push 1)
(assert (and (= dx 3.0) (= dy 4.0) (= n 5.0) (= v (/ 1.0 2.0))))
(check-sat)
(pop 1)
(assert (not (or (= v 0.0) (> (* (* 2.0 1.0) n) (+ (+ (* v v) (* (* 2.0 0.0) v)) (* (* 2.0 1.0) (/ 1.0 4.0)))))))
(check-sat)
(exit)
