; rimmp-fm braking-invariant lemma L0_seed_margin (robot R1): S(v) is the seed's Def. 7 margin
; 2B·S(v) = 2B·(v²/(2B) + V(ε + (v + Aε)/B) + (A/B + 1)(A ε²/2 + ε v)
; + D_s) (a polynomial identity: the margin of DESIGN.md is the seed's).
; parameters: A = 1/2, B = 1, eps = 1/10, V = 0, Ds = 1/4
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun v () Real)
(push 1)
(assert (and (= v 0.0)))
(check-sat)
(pop 1)
(assert (not (= (+ (+ (+ (* v v) (* (* 2.0 0.0) v)) (* (* 2.0 1.0) (/ 1.0 4.0))) (* (+ (/ 1.0 2.0) 1.0) (+ (* (* (/ 1.0 2.0) (/ 1.0 10.0)) (/ 1.0 10.0)) (* (* 2.0 (/ 1.0 10.0)) (+ v 0.0))))) (+ (+ (+ (+ (* v v) (* (* (* 2.0 1.0) 0.0) (/ 1.0 10.0))) (* (* 2.0 0.0) (+ v (* (/ 1.0 2.0) (/ 1.0 10.0))))) (* (+ (/ 1.0 2.0) 1.0) (+ (* (* (/ 1.0 2.0) (/ 1.0 10.0)) (/ 1.0 10.0)) (* (* 2.0 (/ 1.0 10.0)) v)))) (* (* 2.0 1.0) (/ 1.0 4.0))))))
(check-sat)
(exit)
