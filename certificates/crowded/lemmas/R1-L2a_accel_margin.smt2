; rimmp-fm braking-invariant lemma L2a_accel_margin (robot R1): cut: the margin covers one cycle of any a in [-B, A]
; (B + a)(a t² + 2t(v + V)) <= (A + B)(A ε² + 2ε(v + V)) for a in [-B, A],
; 0 <= t <= ε: the distance used up by one cycle, doubled times B.
; parameters: A = 1/2, B = 1, eps = 1/10, V = 0, Ds = 1/4
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun a () Real)
(declare-fun t () Real)
(declare-fun v () Real)
(assert (>= (/ 1.0 2.0) 0.0)) ; A >= 0
(assert (> 1.0 0.0)) ; B > 0
(assert (> (/ 1.0 10.0) 0.0)) ; eps > 0
(assert (>= 0.0 0.0)) ; V >= 0
(assert (>= (/ 1.0 4.0) 0.0)) ; Ds >= 0
(assert (>= v 0.0)) ; v >= 0
(assert (and (<= (- 1.0) a) (<= a (/ 1.0 2.0)))) ; -B <= a <= A
(assert (and (<= 0.0 t) (<= t (/ 1.0 10.0)))) ; 0 <= t <= eps
(push 1)
(assert (and (= a 0.0) (= t 0.0) (= v 0.0)))
(check-sat)
(pop 1)
(assert (not (<= (* (+ 1.0 a) (+ (* (* a t) t) (* (* 2.0 t) (+ v 0.0)))) (* (+ (/ 1.0 2.0) 1.0) (+ (* (* (/ 1.0 2.0) (/ 1.0 10.0)) (/ 1.0 10.0)) (* (* 2.0 (/ 1.0 10.0)) (+ v 0.0)))))))
(check-sat)
(exit)
