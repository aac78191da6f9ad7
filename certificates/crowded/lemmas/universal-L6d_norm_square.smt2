; rimmp-fm braking-invariant lemma L6d_norm_square (universal): the step n > D_s gives n² > D_s² (the postcondition)
; With D_s >= 0 and n > D_s, n² > D_s²: L4's ‖(dx, dy)‖₂ > D_s is the
; archive's postcondition (x - xo)² + (y - yo)² > Ds².
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun Ds () Real)
(declare-fun n () Real)
(assert (>= Ds 0.0)) ; Ds >= 0
(assert (> n Ds)) ; n > Ds
(push 1)
(assert (and (= Ds (/ 3.0 10.0)) (= n (/ 13.0 10.0))))
(check-sat)
(pop 1)
(assert (not (> (* n n) (* Ds Ds))))
(check-sat)
(exit)
