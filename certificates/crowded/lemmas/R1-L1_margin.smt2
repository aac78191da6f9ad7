; rimmp-fm braking-invariant lemma L1_margin (robot R1): S(v) >= s(v) >= D_s
; The supervisor's margin S(v) dominates the stopping distance s(v),
; which dominates the robot radius D_s (all times 2B > 0).
; parameters: A = 1/2, B = 1, eps = 1/10, V = 0, Ds = 1/4
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun v () Real)
(assert (>= (/ 1.0 2.0) 0.0)) ; A >= 0
(assert (> 1.0 0.0)) ; B > 0
(assert (> (/ 1.0 10.0) 0.0)) ; eps > 0
(assert (>= 0.0 0.0)) ; V >= 0
(assert (>= (/ 1.0 4.0) 0.0)) ; Ds >= 0
(assert (>= v 0.0)) ; v >= 0
(push 1)
(assert (and (= v 0.0)))
(check-sat)
(pop 1)
(assert (not (and (>= (+ (+ (+ (* v v) (* (* 2.0 0.0) v)) (* (* 2.0 1.0) (/ 1.0 4.0))) (* (+ (/ 1.0 2.0) 1.0) (+ (* (* (/ 1.0 2.0) (/ 1.0 10.0)) (/ 1.0 10.0)) (* (* 2.0 (/ 1.0 10.0)) (+ v 0.0))))) (+ (+ (* v v) (* (* 2.0 0.0) v)) (* (* 2.0 1.0) (/ 1.0 4.0)))) (>= (+ (+ (* v v) (* (* 2.0 0.0) v)) (* (* 2.0 1.0) (/ 1.0 4.0))) (* (* 2.0 1.0) (/ 1.0 4.0))))))
(check-sat)
(exit)
