; rimmp-fm braking-invariant lemma L2a_accel_margin (universal): cut: the margin covers one cycle of any a in [-B, A]
; (B + a)(a t² + 2t(v + V)) <= (A + B)(A ε² + 2ε(v + V)) for a in [-B, A],
; 0 <= t <= ε: the distance used up by one cycle, doubled times B.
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
(push 1)
(assert (and (= A (/ 1.0 2.0)) (= B 1.0) (= eps (/ 1.0 10.0)) (= V (/ 4.0 5.0)) (= Ds (/ 3.0 10.0)) (= a 0.0) (= t 0.0) (= v 0.0)))
(check-sat)
(pop 1)
(assert (not (<= (* (+ B a) (+ (* (* a t) t) (* (* 2.0 t) (+ v V)))) (* (+ A B) (+ (* (* A eps) eps) (* (* 2.0 eps) (+ v V)))))))
(check-sat)
(exit)
