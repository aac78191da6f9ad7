; rimmp-fm braking-invariant lemma L2b_accel_identity (robot R1): cut: the stopping distance after a cycle
; 2B·(v t + a t²/2 + V t) + 2B·s(v + a t)
; = 2B·s(v) + (B + a)(a t² + 2t(v + V)) (a polynomial identity).
; parameters: A = 1/2, B = 1, eps = 1/10, V = 0, Ds = 1/4
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun a () Real)
(declare-fun t () Real)
(declare-fun v () Real)
(push 1)
(assert (and (= a 0.0) (= t 0.0) (= v 0.0)))
(check-sat)
(pop 1)
(assert (not (= (+ (* 1.0 (+ (+ (* (* 2.0 v) t) (* (* a t) t)) (* (* 2.0 0.0) t))) (+ (+ (* (+ v (* a t)) (+ v (* a t))) (* (* 2.0 0.0) (+ v (* a t)))) (* (* 2.0 1.0) (/ 1.0 4.0)))) (+ (+ (+ (* v v) (* (* 2.0 0.0) v)) (* (* 2.0 1.0) (/ 1.0 4.0))) (* (+ 1.0 a) (+ (* (* a t) t) (* (* 2.0 t) (+ v 0.0))))))))
(check-sat)
(exit)
