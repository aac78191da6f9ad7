; rimmp-fm braking-invariant lemma L3_brake_step (robot R1): braking branch: d > s(v) gives d' > s(v - B t)
; With a = -B, 0 <= t <= v/B: if d > s(v) and
; d' >= d - (v t - B t²/2) - V t, then d' > s(v - B t)
; (s shrinks exactly by the distance lost).
; parameters: A = 1/2, B = 1, eps = 1/10, V = 0, Ds = 1/4
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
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
(assert (>= t 0.0)) ; t >= 0
(assert (>= (- v (* 1.0 t)) 0.0)) ; v - B t >= 0
(assert (> (* (* 2.0 1.0) d) (+ (+ (* v v) (* (* 2.0 0.0) v)) (* (* 2.0 1.0) (/ 1.0 4.0))))) ; d > s(v)
(assert (>= (* 2.0 d1) (- (- (* 2.0 d) (- (* (* 2.0 v) t) (* (* 1.0 t) t))) (* (* 2.0 0.0) t)))) ; d' >= d - (v t - B t²/2) - V t
(push 1)
(assert (and (= d (/ 7.0 4.0)) (= d1 (/ 7.0 4.0)) (= t 0.0) (= v 1.0)))
(check-sat)
(pop 1)
(assert (not (> (* (* 2.0 1.0) d1) (+ (+ (* (- v (* 1.0 t)) (- v (* 1.0 t))) (* (* 2.0 0.0) (- v (* 1.0 t)))) (* (* 2.0 1.0) (/ 1.0 4.0))))))
(check-sat)
(exit)
