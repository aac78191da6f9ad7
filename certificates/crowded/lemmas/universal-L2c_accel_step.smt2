; rimmp-fm braking-invariant lemma L2c_accel_step (universal): accelerate branch: d > S(v) gives d' > s(v + a t)
; If d > S(v) (the safe guard on one axis), a in [-B, A], 0 <= t <= ε,
; v + a t >= 0 and d' >= d - (v t + a t²/2) - V t, then d' > s(v + a t).
; cut: the conclusions of L2a_accel_margin, L2b_accel_identity are hypotheses here
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun A () Real)
(declare-fun B () Real)
(declare-fun eps () Real)
(declare-fun V () Real)
(declare-fun Ds () Real)
(declare-fun a () Real)
(declare-fun d () Real)
(declare-fun d1 () Real)
(declare-fun t () Real)
(declare-fun v () Real)
(assert (>= A 0.0)) ; A >= 0
(assert (> B 0.0)) ; B > 0
(assert (> eps 0.0)) ; eps > 0
(assert (>= V 0.0)) ; V >= 0
(assert (>= Ds 0.0)) ; Ds >= 0
(assert (>= v 0.0)) ; v >= 0
(assert (and (<= (- B) a) (<= a A))) ; -B <= a <= A
(assert (and (<= 0.0 t) (<= t eps))) ; 0 <= t <= eps
(assert (>= (+ v (* a t)) 0.0)) ; v + a t >= 0
(assert (> (* (* 2.0 B) d) (+ (+ (+ (* v v) (* (* 2.0 V) v)) (* (* 2.0 B) Ds)) (* (+ A B) (+ (* (* A eps) eps) (* (* 2.0 eps) (+ v V))))))) ; d > S(v)
(assert (>= (* 2.0 d1) (- (- (* 2.0 d) (+ (* (* 2.0 v) t) (* (* a t) t))) (* (* 2.0 V) t)))) ; d' >= d - (v t + a t²/2) - V t
(assert (<= (* (+ B a) (+ (* (* a t) t) (* (* 2.0 t) (+ v V)))) (* (+ A B) (+ (* (* A eps) eps) (* (* 2.0 eps) (+ v V)))))) ; L2a
(assert (= (+ (* B (+ (+ (* (* 2.0 v) t) (* (* a t) t)) (* (* 2.0 V) t))) (+ (+ (* (+ v (* a t)) (+ v (* a t))) (* (* 2.0 V) (+ v (* a t)))) (* (* 2.0 B) Ds))) (+ (+ (+ (* v v) (* (* 2.0 V) v)) (* (* 2.0 B) Ds)) (* (+ B a) (+ (* (* a t) t) (* (* 2.0 t) (+ v V))))))) ; L2b
(push 1)
(assert (and (= A (/ 1.0 2.0)) (= B 1.0) (= eps (/ 1.0 10.0)) (= V (/ 4.0 5.0)) (= Ds (/ 3.0 10.0)) (= a 0.0) (= d (/ 1139.0 800.0)) (= d1 (/ 1139.0 800.0)) (= t 0.0) (= v 0.0)))
(check-sat)
(pop 1)
(assert (not (> (* (* 2.0 B) d1) (+ (+ (* (+ v (* a t)) (+ v (* a t))) (* (* 2.0 V) (+ v (* a t)))) (* (* 2.0 B) Ds)))))
(check-sat)
(exit)
