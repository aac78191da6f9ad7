; rimmp-fm braking-invariant lemma L0_seed_margin (universal): S(v) is the seed's Def. 7 margin
; 2B·S(v) = 2B·(v²/(2B) + V(ε + (v + Aε)/B) + (A/B + 1)(A ε²/2 + ε v)
; + D_s) (a polynomial identity: the margin of DESIGN.md is the seed's).
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun A () Real)
(declare-fun B () Real)
(declare-fun eps () Real)
(declare-fun V () Real)
(declare-fun Ds () Real)
(declare-fun v () Real)
(push 1)
(assert (and (= A (/ 1.0 2.0)) (= B 1.0) (= eps (/ 1.0 10.0)) (= V (/ 4.0 5.0)) (= Ds (/ 3.0 10.0)) (= v 0.0)))
(check-sat)
(pop 1)
(assert (not (= (+ (+ (+ (* v v) (* (* 2.0 V) v)) (* (* 2.0 B) Ds)) (* (+ A B) (+ (* (* A eps) eps) (* (* 2.0 eps) (+ v V))))) (+ (+ (+ (+ (* v v) (* (* (* 2.0 B) V) eps)) (* (* 2.0 V) (+ v (* A eps)))) (* (+ A B) (+ (* (* A eps) eps) (* (* 2.0 eps) v)))) (* (* 2.0 B) Ds)))))
(check-sat)
(exit)
