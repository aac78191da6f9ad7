; rimmp-fm braking-invariant lemma L5_passive_safety (universal): J implies the seed's Euclidean φ_pf (Lemma 3)
; v >= 0 ∧ (v > 0 → |dx| > s(v) ∨ |dy| > s(v)) implies
; v = 0 ∨ ‖(dx, dy)‖₂ > s(v), since ‖·‖₂ >= ‖·‖∞.
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun A () Real)
(declare-fun B () Real)
(declare-fun eps () Real)
(declare-fun V () Real)
(declare-fun Ds () Real)
(declare-fun dx () Real)
(declare-fun dy () Real)
(declare-fun n () Real)
(declare-fun v () Real)
(assert (>= A 0.0)) ; A >= 0
(assert (> B 0.0)) ; B > 0
(assert (> eps 0.0)) ; eps > 0
(assert (>= V 0.0)) ; V >= 0
(assert (>= Ds 0.0)) ; Ds >= 0
(assert (>= v 0.0)) ; v >= 0
(assert (=> (> v 0.0) (or (> (* (* 2.0 B) (ite (>= dx 0.0) dx (- dx))) (+ (+ (* v v) (* (* 2.0 V) v)) (* (* 2.0 B) Ds))) (> (* (* 2.0 B) (ite (>= dy 0.0) dy (- dy))) (+ (+ (* v v) (* (* 2.0 V) v)) (* (* 2.0 B) Ds)))))) ; J
(assert (and (>= n 0.0) (= (* n n) (+ (* dx dx) (* dy dy))))) ; n = ‖(dx, dy)‖₂
(push 1)
(assert (and (= A (/ 1.0 2.0)) (= B 1.0) (= eps (/ 1.0 10.0)) (= V (/ 4.0 5.0)) (= Ds (/ 3.0 10.0)) (= dx 3.0) (= dy 4.0) (= n 5.0) (= v (/ 1.0 2.0))))
(check-sat)
(pop 1)
(assert (not (or (= v 0.0) (> (* (* 2.0 B) n) (+ (+ (* v v) (* (* 2.0 V) v)) (* (* 2.0 B) Ds))))))
(check-sat)
(exit)
