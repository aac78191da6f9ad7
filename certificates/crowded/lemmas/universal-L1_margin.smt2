; rimmp-fm braking-invariant lemma L1_margin (universal): S(v) >= s(v) >= D_s
; The supervisor's margin S(v) dominates the stopping distance s(v),
; which dominates the robot radius D_s (all times 2B > 0).
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun A () Real)
(declare-fun B () Real)
(declare-fun eps () Real)
(declare-fun V () Real)
(declare-fun Ds () Real)
(declare-fun v () Real)
(assert (>= A 0.0)) ; A >= 0
(assert (> B 0.0)) ; B > 0
(assert (> eps 0.0)) ; eps > 0
(assert (>= V 0.0)) ; V >= 0
(assert (>= Ds 0.0)) ; Ds >= 0
(assert (>= v 0.0)) ; v >= 0
(push 1)
(assert (and (= A (/ 1.0 2.0)) (= B 1.0) (= eps (/ 1.0 10.0)) (= V (/ 4.0 5.0)) (= Ds (/ 3.0 10.0)) (= v 0.0)))
(check-sat)
(pop 1)
(assert (not (and (>= (+ (+ (+ (* v v) (* (* 2.0 V) v)) (* (* 2.0 B) Ds)) (* (+ A B) (+ (* (* A eps) eps) (* (* 2.0 eps) (+ v V))))) (+ (+ (* v v) (* (* 2.0 V) v)) (* (* 2.0 B) Ds))) (>= (+ (+ (* v v) (* (* 2.0 V) v)) (* (* 2.0 B) Ds)) (* (* 2.0 B) Ds)))))
(check-sat)
(exit)
