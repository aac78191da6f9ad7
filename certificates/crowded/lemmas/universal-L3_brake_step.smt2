; rimmp-fm braking-invariant lemma L3_brake_step (universal): braking branch: d > s(v) gives d' > s(v - B t)
; With a = -B, 0 <= t <= v/B: if d > s(v) and
; d' >= d - (v t - B t²/2) - V t, then d' > s(v - B t)
; (s shrinks exactly by the distance lost).
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun A () Real)
(declare-fun B () Real)
(declare-fun eps () Real)
(declare-fun V () Real)
(declare-fun Ds () Real)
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
(assert (>= t 0.0)) ; t >= 0
(assert (>= (- v (* B t)) 0.0)) ; v - B t >= 0
(assert (> (* (* 2.0 B) d) (+ (+ (* v v) (* (* 2.0 V) v)) (* (* 2.0 B) Ds)))) ; d > s(v)
(assert (>= (* 2.0 d1) (- (- (* 2.0 d) (- (* (* 2.0 v) t) (* (* B t) t))) (* (* 2.0 V) t)))) ; d' >= d - (v t - B t²/2) - V t
(push 1)
(assert (and (= A (/ 1.0 2.0)) (= B 1.0) (= eps (/ 1.0 10.0)) (= V (/ 4.0 5.0)) (= Ds (/ 3.0 10.0)) (= d (/ 13.0 5.0)) (= d1 (/ 13.0 5.0)) (= t 0.0) (= v 1.0)))
(check-sat)
(pop 1)
(assert (not (> (* (* 2.0 B) d1) (+ (+ (* (- v (* B t)) (- v (* B t))) (* (* 2.0 V) (- v (* B t)))) (* (* 2.0 B) Ds)))))
(check-sat)
(exit)
