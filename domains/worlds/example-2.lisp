;;; domains/worlds/example-2.lisp -- the real world of Example II (thesis section 9.2).
;;;
;;; The facts the person at the terminal answered "yes" to, in the run of
;;; tests/golden/thesis/example-2.transcript (cleaned; line numbers are its lines,
;;; times the PDP-10 clock).  The world lies on top of the floor plan of
;;; domains/thesis-floor-plan.lisp.  A door whose STATE is not listed is CLOSED
;;; (every "no" answer, and every door never asked about); a NEXTTO not listed is
;;; false.  Plain data, one fact a form; interpreter/world/simulator.py reads it.

;;; ==================================================================
;;; Doors found open
;;; ==================================================================

(STATE D4-11 OPEN)     ; line 25, 7:1:30, asked in R4
(STATE D11-12 OPEN)    ; line 36, 7:4:16, asked in R11
(STATE D12-15 OPEN)    ; line 62, 7:4:54, asked in R12
(STATE D1-2 OPEN)      ; line 83, 7:5:37, asked in R2
(STATE D2-5 OPEN)      ; line 91, 7:5:50, asked in R2
(STATE D5-6 OPEN)      ; line 109, 7:6:33, asked in R5
(STATE D1-5 OPEN)      ; line 117, 7:6:43, asked in R5

;;; ==================================================================
;;; Boxes found next to doors
;;; ==================================================================

(NEXTTO BOX6 D11-15)   ; line 47, 7:4:30, asked in R11
(NEXTTO BOX2 D2-5)     ; line 113, 7:6:39, asked in R5
(NEXTTO BOX3 D5-6)     ; line 149, 7:8:15, asked in R6
