; rimmp-fm braking-invariant lemma L2c_accel_step (robot R1): accelerate branch: d > S(v) gives d' > s(v + a t)
; If d > S(v) (the safe guard on one axis), a in [-B, A], 0 <= t <= ε,
; v + a t >= 0 and d' >= d - (v t + a t²/2) - V t, then d' > s(v + a t).
; parameters: A = 1/2, B = 1, eps = 1/10, V = 0, Ds = 1/4
; cut: the conclusions of L2a_accel_margin, L2b_accel_identity are hypotheses here
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun a () Real)
(declare-fun d () Real)
(declare-fun d1 () Real)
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
(assert (>= (+ v (* a t)) 0.0)) ; v + a t >= 0
(assert (> (* (* 2.0 1.0) d) (+ (+ (+ (* v v) (* (* 2.0 0.0) v)) (* (* 2.0 1.0) (/ 1.0 4.0))) (* (+ (/ 1.0 2.0) 1.0) (+ (* (* (/ 1.0 2.0) (/ 1.0 10.0)) (/ 1.0 10.0)) (* (* 2.0 (/ 1.0 10.0)) (+ v 0.0))))))) ; d > S(v)
(assert (>= (* 2.0 d1) (- (- (* 2.0 d) (+ (* (* 2.0 v) t) (* (* a t) t))) (* (* 2.0 0.0) t)))) ; d' >= d - (v t + a t²/2) - V t
(assert (<= (* (+ 1.0 a) (+ (* (* a t) t) (* (* 2.0 t) (+ v 0.0)))) (* (+ (/ 1.0 2.0) 1.0) (+ (* (* (/ 1.0 2.0) (/ 1.0 10.0)) (/ 1.0 10.0)) (* (* 2.0 (/ 1.0 10.0)) (+ v 0.0)))))) ; L2a
(assert (= (+ (* 1.0 (+ (+ (* (* 2.0 v) t) (* (* a t) t)) (* (* 2.0 0.0) t))) (+ (+ (* (+ v (* a t)) (+ v (* a t))) (* (* 2.0 0.0) (+ v (* a t)))) (* (* 2.0 1.0) (/ 1.0 4.0)))) (+ (+ (+ (* v v) (* (* 2.0 0.0) v)) (* (* 2.0 1.0) (/ 1.0 4.0))) (* (+ 1.0 a) (+ (* (* a t) t) (* (* 2.0 t) (+ v 0.0))))))) ; L2b
(push 1)
(assert (and (= a 0.0) (= d (/ 1003.0 800.0)) (= d1 (/ 1003.0 800.0)) (= t 0.0) (= v 0.0)))
(check-sat)
(pop 1)
(assert (not (> (* (* 2.0 1.0) d1) (+ (+ (* (+ v (* a t)) (+ v (* a t))) (* (* 2.0 0.0) (+ v (* a t)))) (* (* 2.0 1.0) (/ 1.0 4.0))))))
(check-sat)
(exit)
