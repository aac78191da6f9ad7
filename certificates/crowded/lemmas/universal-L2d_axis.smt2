; rimmp-fm braking-invariant lemma L2d_axis (universal): per-axis distance after a step (triangle inequality)
; If the robot moves at most m and the obstacle at most k along an axis,
; the distance on that axis shrinks by at most m + k.
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun k () Real)
(declare-fun m () Real)
(declare-fun x () Real)
(declare-fun x1 () Real)
(declare-fun xo () Real)
(declare-fun xo1 () Real)
(assert (<= (ite (>= (- x1 x) 0.0) (- x1 x) (- (- x1 x))) m)) ; |x1 - x| <= m
(assert (<= (ite (>= (- xo1 xo) 0.0) (- xo1 xo) (- (- xo1 xo))) k)) ; |xo1 - xo| <= k
(push 1)
(assert (and (= k 0.0) (= m 0.0) (= x 0.0) (= x1 0.0) (= xo 0.0) (= xo1 0.0)))
(check-sat)
(pop 1)
(assert (not (>= (ite (>= (- x1 xo1) 0.0) (- x1 xo1) (- (- x1 xo1))) (- (- (ite (>= (- x xo) 0.0) (- x xo) (- (- x xo))) m) k))))
(check-sat)
(exit)
