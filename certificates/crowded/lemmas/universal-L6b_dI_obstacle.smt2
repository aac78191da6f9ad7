; rimmp-fm braking-invariant lemma L6b_dI_obstacle (universal): dI side condition: an obstacle moves at most V per time
; With V >= 0 and dxo² + dyo² <= V², |dxo| <= V and |dyo| <= V:
; the cuts |xo - xo0| <= V t and |yo - yo0| <= V t hold.
; check 1 (expect sat): the hypotheses hold at the witness
; check 2 (expect unsat): hypotheses and the negated conclusion
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(declare-fun V () Real)
(declare-fun dxo () Real)
(declare-fun dyo () Real)
(assert (>= V 0.0)) ; V >= 0
(assert (<= (+ (* dxo dxo) (* dyo dyo)) (* V V))) ; dxo² + dyo² <= V²
(push 1)
(assert (and (= V (/ 4.0 5.0)) (= dxo 0.0) (= dyo 0.0)))
(check-sat)
(pop 1)
(assert (not (and (<= dxo V) (<= (- dxo) V) (<= dyo V) (<= (- dyo) V))))
(check-sat)
(exit)
