;;; domains/worlds/example-1.lisp -- the real world of Example I (thesis section 9.1).
;;;
;;; The facts the person at the terminal answered "yes" to, in the run of
;;; tests/golden/thesis/example-1.transcript (cleaned; line numbers are its lines,
;;; times the PDP-10 clock).  The world lies on top of the floor plan of
;;; domains/thesis-floor-plan.lisp.  A door whose STATE is not listed is CLOSED
;;; (every "no" answer, and every door never asked about); a NEXTTO not listed is
;;; false.  Plain data, one fact a form; interpreter/world/simulator.py reads it.

;;; ==================================================================
;;; Doors found open
;;; ==================================================================

(STATE D4-7 OPEN)      ; line 29, 6:40:40, asked in R4
(STATE D3-4 OPEN)      ; line 33, 6:41:8, asked in R4
(STATE D5-6 OPEN)      ; line 51, 6:41:44, asked in R6
(STATE D3-6 OPEN)      ; line 58, 6:41:54, asked in R6
(STATE D1-5 OPEN)      ; line 78, 6:42:30, asked in R5
(STATE D2-3 OPEN)      ; line 98, 6:43:35, asked in R2
(STATE D1-2 OPEN)      ; line 102, 6:43:42, asked in R2
(STATE D3-12 OPEN)     ; line 113, 6:44:7, asked in R3
(STATE D11-15 OPEN)    ; line 163, 6:47:42, asked in R11

;;; ==================================================================
;;; Boxes found next to doors
;;; ==================================================================

(NEXTTO BOX6 D11-12)   ; line 156, 6:47:29, asked in R11
(NEXTTO BOX5 D12-15)   ; line 174, 6:48:8, asked in R15
