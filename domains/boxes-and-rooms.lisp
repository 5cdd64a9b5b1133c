;;; domains/boxes-and-rooms.lisp -- the boxes-and-rooms domain of Weissman (1976).
;;;
;;; HAIRRY-REASONER pushes boxes between rooms joined by doors (section 5).  This
;;; file holds the domain's knowledge that is not floor plan: the type predicates
;;; the operators' patterns restrict with, the ten operators of Appendix II, and
;;; (later sections) the ranks of Figure 6-1, the unknown theorems of section 6.3,
;;; the observation environments and the assumption programs of section 6.4.
;;; The floor plan itself is domains/thesis-floor-plan.lisp; LOAD it first, since
;;; the type predicates read the INITIAL context.
;;;
;;; The operators are IF-NEEDED methods filed under the class TO, as printed in
;;; Appendix II (thesis lines 1860-1927).  The scan garbles them: clauses slip out
;;; of place, rank numbers land beside the wrong condition, characters are misread.
;;; Each repair is marked `;; scan: ... fixed to ...` beside it.  The rank numbers
;;; and the order of the clauses are the thesis's, written `4.` as it prints them.
;;;
;;; A method body is ((local-vars) (ACTION act) (PRECONDITIONS (rank. cond) ...)
;;; (DELETION (rank. pat) ...) (ADDITION (rank. fact) ...)).  `?X` binds X, `=?X`
;;; uses its value, a lone `?` matches anything, (!R ?X PRED) binds X if (PRED X).

;;; ==================================================================
;;; Type predicates (the restrictions in Appendix II's patterns)
;;; ==================================================================

;; True if X is a box: Appendix I types every box (TYPE bx OBJECT); HAIRRY-REASONER has no TYPE.
(DEFUN BOX? (X) (HERE (LIST 'TYPE X 'OBJECT) INITIAL))

;; True if X is a door: Appendix I's (TYPE dx DOOR).
(DEFUN DOOR? (X) (HERE (LIST 'TYPE X 'DOOR) INITIAL))

;; True if X is a room: Appendix I's (TYPE rx ROOM).
(DEFUN ROOM? (X) (HERE (LIST 'TYPE X 'ROOM) INITIAL))

;;; ==================================================================
;;; Operators (Appendix II: IF-NEEDED methods filed under TO)
;;; ==================================================================

;; TO-NRB, Appendix II: go next to a box in the robot's room -- (GOTOB BOX3).
(ADD '(IF-NEEDED TO-NRB
        (NEXTTO HAIRRY-REASONER (!R ?BX BOX?))  ;; scan: HAIRRY-REA fixed to HAIRRY-REASONER
        ((?RX)
         (ACTION (GOTOB =?BX))                  ;; scan: clause lost, restored as the transcripts execute it
         (PRECONDITIONS
          (4. (INROOM =?BX ?RX))
          (2. (INROOM HAIRRY-REASONER =?RX)))
         (DELETION
          (1. (AT HAIRRY-REASONER ? ?))
          (1. (NEXTTO HAIRRY-REASONER ?)))
         (ADDITION
          (4. (INROOM =?BX =?RX))
          (1. (NEXTTO HAIRRY-REASONER =?BX)))))
     'TO)

;; TO-NRD, Appendix II: go next to a door of the robot's room -- (GOTOD D4-7).
(ADD '(IF-NEEDED TO-NRD
        (NEXTTO HAIRRY-REASONER (!R ?DX DOOR?))
        ((?RX ?RY)
         (ACTION (GOTOD =?DX))
         (PRECONDITIONS
          (5. (CONNECTS =?DX ?RX ?RY))
          (2. (INROOM HAIRRY-REASONER =?RX)))
         (DELETION
          (1. (AT HAIRRY-REASONER ? ?))
          (1. (NEXTTO HAIRRY-REASONER ?)))
         (ADDITION
          (1. (NEXTTO HAIRRY-REASONER =?DX)))))
     'TO)

;; TO-AR, Appendix II: go to a position (x, y) in the robot's room -- (GOTOL x y).
(ADD '(IF-NEEDED TO-AR
        (AT HAIRRY-REASONER ?X ?Y)
        ((?RX)
         (ACTION (GOTOL =?X =?Y))
         (PRECONDITIONS
          (5. (LOCINROOM =?X =?Y ?RX))
          (2. (INROOM HAIRRY-REASONER =?RX)))
         (DELETION
          (1. (AT HAIRRY-REASONER ? ?))
          (1. (NEXTTO HAIRRY-REASONER ?)))
         (ADDITION
          (1. (AT HAIRRY-REASONER =?X =?Y)))))
     'TO)

;; TO-NBB-1, Appendix II: push box BX next to box BY -- (PUSHB BOX2 BOX4).
(ADD '(IF-NEEDED TO-NBB-1
        (NEXTTO (!R ?BX BOX?) (!R ?BY BOX?))
        ((?RX)
         (ACTION (PUSHB =?BX =?BY))
         (PRECONDITIONS
          (4. (INROOM =?BY ?RX))
          (4. (INROOM =?BX =?RX))
          (2. (INROOM HAIRRY-REASONER =?RX))
          (1. (NEXTTO HAIRRY-REASONER =?BX)))
         (DELETION
          (3. (AT =?BX ? ?))
          (3. (NEXTTO =?BX ?))
          (3. (NEXTTO ? =?BX))
          (1. (AT HAIRRY-REASONER ? ?))         ;; scan: (AT HAIRRY-REASONER ?), its "1." on the next line, fixed to (1. (AT HAIRRY-REASONER ? ?))
          (1. (NEXTTO HAIRRY-REASONER ?)))
         (ADDITION
          (4. (INROOM =?BX =?RX))
          (4. (INROOM =?BY =?RX))
          (3. (NEXTTO =?BY =?BX))
          (3. (NEXTTO =?BX =?BY))
          (1. (NEXTTO HAIRRY-REASONER =?BX)))))
     'TO)

;; TO-NBB-2, Appendix II: the same push for a goal written the other way round, (NEXTTO BY BX).
(ADD '(IF-NEEDED TO-NBB-2                         ;; scan: (ADD (IF-NEEDED fixed to (ADD '(IF-NEEDED
        (NEXTTO (!R ?BY BOX?) (!R ?BX BOX?))      ;; scan: ('R ?BY BOX?) ('R ?BX BOX?) fixed to (!R ...)
        ((?RX)
         (ACTION (PUSHB =?BX =?BY))
         (PRECONDITIONS
          (4. (INROOM =?BY ?RX))
          (4. (INROOM =?BX =?RX))
          (2. (INROOM HAIRRY-REASONER =?RX))
          (1. (NEXTTO HAIRRY-REASONER =?BX)))
         (DELETION
          (3. (AT =?BX ? ?))
          (3. (NEXTTO =?BX ?))
          (3. (NEXTTO ? =?BX))                  ;; scan: NEXTIO fixed to NEXTTO
          (1. (AT HAIRRY-REASONER ? ?))         ;; scan: (AT HAIRRY-REASONER ?) fixed to (AT HAIRRY-REASONER ? ?)
          (1. (NEXTTO HAIRRY-REASONER ?)))
         (ADDITION
          (4. (INROOM =?BX =?RX))
          (4. (INROOM =?BY =?RX))
          (3. (NEXTTO =?BY =?BX))
          (3. (NEXTTO =?BX =?BY))               ;; scan: (NEXTTO = ?BX = ?BY) fixed to =?BX =?BY
          (1. (NEXTTO HAIRRY-REASONER =?BX)))))  ;; scan: "(1." printed after this clause, fixed to its place
     'TO)

;; TO-NBD, Appendix II: push box BX next to door DX of its room -- (PUSHD BOX3 D5-6).
(ADD '(IF-NEEDED TO-NBD
        (NEXTTO (!R ?BX BOX?) (!R ?DX DOOR?))     ;; scan: (!R ?EX BOX?) fixed to (!R ?BX BOX?)
        ((?RX ?RY)
         (ACTION (PUSHD =?BX =?DX))
         (PRECONDITIONS
          (5. (CONNECTS =?DX ?RX ?RY))
          (4. (INROOM =?BX =?RX))               ;; scan: (INROOM = ?BX = ?RX) fixed to =?BX =?RX
          (2. (INROOM HAIRRY-REASONER =?RX))
          (1. (NEXTTO HAIRRY-REASONER =?BX)))
         (DELETION
          (3. (NEXTTO =?BX ?))                  ;; scan: (NEXTTO = ?BX ?) fixed to =?BX
          (3. (NEXTTO ? =?BX))
          (3. (AT =?BX ? ?))
          (1. (NEXTTO HAIRRY-REASONER ?))
          (1. (AT HAIRRY-REASONER ? ?)))
         (ADDITION
          (4. (INROOM =?BX =?RX))
          (3. (NEXTTO =?BX =?DX))
          (1. (NEXTTO HAIRRY-REASONER =?BX)))))
     'TO)

;; TO-AB, Appendix II: push box BX to a position (x, y) in its room -- (PUSHL bx x y).
;; Its NEXTTO deletions are rank 4 as printed, though Figure 6-1 ranks (NEXTTO bx _) 3.
(ADD '(IF-NEEDED TO-AB
        (AT (!R ?BX BOX?) ?X ?Y)
        ((?RX)
         (ACTION (PUSHL =?BX =?X =?Y))
         (PRECONDITIONS
          (5. (LOCINROOM =?X =?Y ?RX))          ;; scan: (LOCINROOM = ?X = ?Y ?RX) fixed to =?X =?Y
          (4. (INROOM =?BX =?RX))
          (2. (INROOM HAIRRY-REASONER =?RX))
          (1. (NEXTTO HAIRRY-REASONER =?BX)))
         (DELETION
          (4. (NEXTTO =?BX ?))
          (4. (NEXTTO ? =?BX))
          (3. (AT =?BX ? ?))
          (1. (AT HAIRRY-REASONER ? ?))
          (1. (NEXTTO HAIRRY-REASONER ?)))      ;; scan: HAIRRY~REASONER fixed to HAIRRY-REASONER
         (ADDITION
          (3. (AT =?BX =?X =?Y))                ;; scan: (AT = ?BX = ?X = ?Y) fixed to =?BX =?X =?Y
          (1. (NEXTTO HAIRRY-REASONER =?BX)))))
     'TO)

;; TO-IRR, Appendix II: the robot goes through open door DX into room RX -- (GOTHRUDR D4-7 R7).
(ADD '(IF-NEEDED TO-IRR                           ;; scan: (ADD (IF-NEEDED TO -IRR fixed to (ADD '(IF-NEEDED TO-IRR
        (INROOM HAIRRY-REASONER (!R ?RX ROOM?))
        ((?DX ?RY)
         (ACTION (GOTHRUDR =?DX =?RX))
         (PRECONDITIONS
          (5. (CONNECTS ?DX ?RY =?RX))
          (5. (TYPE =?DX DOOR))
          (4. (STATE =?DX OPEN))
          (2. (INROOM HAIRRY-REASONER =?RY))
          (1. (NEXTTO HAIRRY-REASONER =?DX)))
         (DELETION
          (2. (INROOM HAIRRY-REASONER =?RY))
          (1. (NEXTTO HAIRRY-REASONER ?))
          (1. (AT HAIRRY-REASONER ? ?)))
         (ADDITION
          (2. (INROOM HAIRRY-REASONER =?RX)))))
     'TO)

;; TO-IBR, Appendix II: push box BX through open door DX into room RX -- (PUSHTHRUDR BOX3 D5-6 R5).
;; scan: every rank number from the fourth precondition on, and in DELETION from the
;; third clause on, is printed one clause late; each is fixed to the clause it heads.
(ADD '(IF-NEEDED TO-IBR
        (INROOM (!R ?BX BOX?) (!R ?RX ROOM?))
        ((?DX ?RY)
         (ACTION (PUSHTHRUDR =?BX =?DX =?RX))
         (PRECONDITIONS
          (5. (CONNECTS ?DX =?RX ?RY))
          (5. (TYPE =?DX DOOR))
          (4. (STATE =?DX OPEN))
          (4. (INROOM =?BX =?RY))               ;; scan: printed without its "4.", as (INROOM = ?BX = ?RY); fixed
          (3. (NEXTTO =?BX =?DX))               ;; scan: printed "(4. (NEXTTO = ?BX = ?DX))"; fixed to 3. and =?BX =?DX
          (2. (INROOM HAIRRY-REASONER =?RY))    ;; scan: printed "(3.(INROOM ...))"; fixed to 2.
          (1. (NEXTTO HAIRRY-REASONER =?BX)))   ;; scan: printed "(2. (1. (NEXTTO ...)))"; fixed to 1.
         (DELETION
          (4. (INROOM =?BX =?RY))               ;; scan: (INROOM = ?BX = ?RY) fixed to =?BX =?RY
          (3. (NEXTTO =?BX ?))
          (3. (NEXTTO ? =?BX))
          (3. (AT =?BX ? ?))
          (2. (INROOM HAIRRY-REASONER =?RY))
          (1. (AT HAIRRY-REASONER ? ?))
          (1. (NEXTTO HAIRRY-REASONER ?)))
         (ADDITION
          (4. (INROOM =?BX =?RX))
          (2. (INROOM HAIRRY-REASONER =?RX))
          (1. (NEXTTO HAIRRY-REASONER =?BX)))))
     'TO)

;; TO-SDO, Appendix II: open a closed door from the room it does not open into -- (OPEN D6-7).
(ADD '(IF-NEEDED TO-SDO
        (STATE (!R ?DX DOOR?) OPEN)
        ((?RX ?RY)
         (ACTION (OPEN =?DX))
         (PRECONDITIONS
          (5. (CONNECTS =?DX ?RX ?RY))
          (5. (OPEN-INTO =?DX =?RY))
          (4. (STATE =?DX CLOSED))
          (2. (INROOM HAIRRY-REASONER =?RX))
          (1. (NEXTTO HAIRRY-REASONER =?DX)))
         (DELETION
          (4. (STATE =?DX CLOSED)))
         (ADDITION
          (4. (STATE =?DX OPEN)))))             ;; scan: (STATE = ?DX OPEN) fixed to =?DX
     'TO)                                       ;; scan: TO) fixed to 'TO)

;; TO-SDC, Appendix II: close an open door from the room it opens into -- (CLOSE D6-7).
;; scan: the rank numbers from the second precondition on are printed one clause late; fixed.
(ADD '(IF-NEEDED TO-SDC
        (STATE (!R ?DX DOOR?) CLOSED)
        ((?RX ?RY)
         (ACTION (CLOSE =?DX))
         (PRECONDITIONS
          (5. (CONNECTS =?DX ?RX ?RY))
          (5. (OPEN-INTO =?DX =?RX))
          (4. (STATE =?DX OPEN))
          (2. (INROOM HAIRRY-REASONER =?RX))
          (1. (NEXTTO HAIRRY-REASONER =?DX)))
         (DELETION
          (4. (STATE =?DX OPEN)))
         (ADDITION
          (4. (STATE =?DX CLOSED)))))
     'TO)                                       ;; scan: the closing 'TO) is lost; restored

;;; ==================================================================
;;; Ranks (Figure 6-1: criticalities of predicates)
;;; ==================================================================

;; To be written by the planner owner.

;;; ==================================================================
;;; Unknown theorems (Figure 6-2's U-II for STATE; INROOM and NEXTTO, section 6.3)
;;; ==================================================================

;; To be written by the planner owner.

;;; ==================================================================
;;; Observation environments (section 6.3: CONCLUSIVE and INCONCLUSIVE)
;;; ==================================================================

;; To be written by the planner owner.

;;; ==================================================================
;;; Assumption programs (section 6.4; Appendix III's ASSUMPTION-S-B etc.)
;;; ==================================================================

;; To be written by the planner owner.
