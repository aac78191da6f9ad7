; rimmp-fm braking-invariant lemma L2b_accel_identity (universal): cut: the stopping distance after a cycle
; 2B·(v t + a t²/2 + V t) + 2B·s(v + a t)
; = 2B·s(v) + (B + a)(a t² + 2t(v + V)) (a polynomial identity).
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun B () Real)
(declare-fun V () Real)
(declare-fun Ds () Real)
(declare-fun a () Real)
(declare-fun t () Real)
(declare-fun v () Real)
(push 1)
(assert (and (= B 1.0) (= V (/ 4.0 5.0)) (= Ds (/ 3.0 10.0)) (= a 0.0) (= t 0.0) (= v 0.0)))
(check-sat)
(pop 1)
(assert (not (= (+ (* B (+ (+ (* (* 2.0 v) t) (* (* a t) t)) (* (* 2.0 V) t))) (+ (+ (* (+ v (* a t)) (+ v (* a t))) (* (* 2.0 V) (+ v (* a t)))) (* (* 2.0 B) Ds))) (+ (+ (+ (* v v) (* (* 2.0 V) v)) (* (* 2.0 B) Ds)) (* (+ B a) (+ (* (* a t) t) (* (* 2.0 t) (+ v V))))))))
(check-sat)
(exit)
