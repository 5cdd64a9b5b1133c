;;; domains/boxes-and-rooms.lisp -- the boxes-and-rooms domain of Weissman (1976).
;;;
;;; HAIRRY-REASONER pushes boxes between rooms joined by doors (section 5).  This
;;; file holds the domain's knowledge that is not floor plan: the type predicates
;;; the operators' patterns restrict with, the ten operators of Appendix II, and
;;; (later sections) the ranks of Figure 6-1, the unknown theorems of section 6.3,
;;; the observation environments and the assumption programs of section 6.4,
;;; and (last) the declaration of the words the general code reads.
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

;; The domain-independent assumption programs (LINKAGE, DOMINANCE) this file files.
(LOAD "../lib/assumptions.lisp")
;; PLACE-ENVIRONMENT, for the unknown theorem of a box's room (U-IBR).
(LOAD "../lib/places.lisp")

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
;;; A rank depends on the predicate and on the type of the object (6.1): each
;;; RANK method's pattern picks the conditions, its body is the rank.  The first
;;; matching method decides, so the robot's INROOM comes before a box's.

(ADD '(IF-NEEDED RANK-TYPE (TYPE ? ?) 5) 'RANK)                 ;; 5 (TYPE bx OBJECT), (TYPE dx DOOR)
(ADD '(IF-NEEDED RANK-CONNECTS (CONNECTS ? ? ?) 5) 'RANK)       ;; 5 (CONNECTS dx rx ry)
(ADD '(IF-NEEDED RANK-PUSHABLE (PUSHABLE ?) 5) 'RANK)           ;; 5 (PUSHABLE bx)
(ADD '(IF-NEEDED RANK-LOCINROOM (LOCINROOM ? ? ?) 5) 'RANK)     ;; 5 (LOCINROOM x y rx)
(ADD '(IF-NEEDED RANK-OPEN-INTO (OPEN-INTO ? ?) 5) 'RANK)       ;; 5 (OPEN-INTO dx rx)
(ADD '(IF-NEEDED RANK-INROOM-ROBOT (INROOM HAIRRY-REASONER ?) 2) 'RANK) ;; 2 (INROOM HAIRRY-REASONER rx)
(ADD '(IF-NEEDED RANK-INROOM-BOX (INROOM ? ?) 4) 'RANK)         ;; 4 (INROOM bx rx)
(ADD '(IF-NEEDED RANK-STATE (STATE ? ?) 4) 'RANK)               ;; 4 (STATE dx state)
(ADD '(IF-NEEDED RANK-AT-ROBOT (AT HAIRRY-REASONER ? ?) 1) 'RANK) ;; 1 (AT HAIRRY-REASONER x y)
(ADD '(IF-NEEDED RANK-NEXTTO-ROBOT (NEXTTO HAIRRY-REASONER ?) 1) 'RANK) ;; 1 (NEXTTO HAIRRY-REASONER bx/dx)
(ADD '(IF-NEEDED RANK-NEXTTO (NEXTTO ? ?) 3) 'RANK)             ;; 3 (NEXTTO bx dx), (NEXTTO bx by)
(ADD '(IF-NEEDED RANK-AT (AT ? ? ?) 3) 'RANK)                   ;; 3 (AT bx x y)

;;; ==================================================================
;;; Unknown theorems (Figure 6-2's U-II for STATE; INROOM and NEXTTO, section 6.3)
;;; ==================================================================
;;; Each returns NIL (nothing is missing), an observation environment
;;; (CONCLUSIVE rooms [INCONCLUSIVE rooms]) when the fact is unknown, or a
;;; protection result.  PRESENT is the local planning world, INITIAL the model
;;; of the real world.

;; U-II, Figure 6-2, as printed.  scan: the quotes before (IF-NEEDED, (STATE =?UDX ?US),
;; 'OPEN, 'CLOSED and 'UNKNOWN are lost in the scan and restored.
(ADD '(IF-NEEDED U-II (STATE ?UDX ?USTATE)
        (PROG (X)
          (COND ((SETQ X (OR (PROTECTED? (LIST 'STATE ?UDX 'OPEN))
                             (PROTECTED? (LIST 'STATE ?UDX 'CLOSED))))
                 (RETURN X))
                ((OR (HERE '(STATE =?UDX ?US) PRESENT)
                     (HERE '(STATE =?UDX ?US) INITIAL))
                 (MEMQ ?US '(OPEN CLOSED))
                 (RETURN NIL)))
          (HERE '(CONNECTS =?UDX ?URX ?URY) INITIAL)
          (RETURN (!= '(CONCLUSIVE (=?URX =?URY))))))
     'UNKNOWN)

;; U-IBR, (6-3): a box is in some room; if no model places it, the room sought is the
;; CONCLUSIVE environment and every other room the INCONCLUSIVE one.  Not in the thesis's
;; words, its reading (lib/places.lisp): a room the robot has been told the box is not in
;; is known, and left out of both; asked where the box is (the room a variable), every
;; room not ruled out is CONCLUSIVE.
(ADD '(IF-NEEDED U-IBR (INROOM (!R ?UBX BOX?) ?URX)
        (COND ((OR (HERE '(INROOM =?UBX ?UR) PRESENT)
                   (HERE '(INROOM =?UBX ?UR) INITIAL))
               NIL)
              (T (PLACE-ENVIRONMENT 'INROOM ?UBX ?URX (ALL-ROOMS)))))
     'UNKNOWN)

;; U-NBD, (6-4): a box can only be next to a door of the room it is in; if it is in
;; such a room, whether it is next to the door is missing, observable in that room.
(ADD '(IF-NEEDED U-NBD (NEXTTO (!R ?UBX BOX?) (!R ?UDX DOOR?))
        (PROG ()
          ;; Not in the thesis: what the robot knows to be false is known too -- a
          ;; "no" to IS (NEXTTO box door) ?, or a box it has itself moved away.
          (AND (KNOWN-FALSE? (LIST 'NEXTTO ?UBX ?UDX)) (RETURN NIL))
          ;; Nor is anything missing about a box the plan itself has moved: pushed through
          ;; a door, it stands next to none (TO-IBR deletes its NEXTTO facts).
          (AND (HERE '(INROOM =?UBX ?UR) PRESENT)
               (NOT (HERE '(INROOM =?UBX =?UR) INITIAL))
               (RETURN NIL))
          (COND ((OR (HERE '(INROOM =?UBX ?UR) PRESENT)
                     (HERE '(INROOM =?UBX ?UR) INITIAL))
                 (COND ((HERE '(CONNECTS =?UDX =?UR ?) INITIAL)
                        (RETURN (LIST 'CONCLUSIVE (LIST ?UR))))
                       (T (RETURN NIL)))))
          (RETURN NIL)))
     'UNKNOWN)

;;; ==================================================================
;;; Observation environments (section 6.3: CONCLUSIVE and INCONCLUSIVE)
;;; ==================================================================
;;; The unknown theorems above return them; the robot can observe a fact of a
;;; door or a box while it is in one of the CONCLUSIVE rooms.

;; ALL-ROOMS: every room of the floor plan, for INCONCLUSIVE environments.
(DEFUN ALL-ROOMS ()
  (MAPCAR (FUNCTION (LAMBDA (E) (CDR (ASSQ '?R (CADDR E)))))
          (CDR (GETALL '(TYPE ?R ROOM) INITIAL))))

;;; ==================================================================
;;; Answers (chapter 5: observing is asking)
;;; ==================================================================
;;; A "yes" to IS fact ? makes the fact true in the real-world model.  A "no" makes
;;; it false, and a DENIED method, filed under DENIED, gives the facts a "no"
;;; implies: a door that is not open is closed, and one not closed is open.

(ADD '(IF-NEEDED DENIED-OPEN (STATE ?D OPEN) (LIST (LIST 'STATE ?D 'CLOSED))) 'DENIED)
(ADD '(IF-NEEDED DENIED-CLOSED (STATE ?D CLOSED) (LIST (LIST 'STATE ?D 'OPEN))) 'DENIED)
;; Not in the thesis: a box seen not to be in every room but one is in that one.
(ADD '(IF-NEEDED DENIED-INROOM (INROOM (!R ?B BOX?) ?R) (PLACE-DENIED 'INROOM ?B ?R (ALL-ROOMS))) 'DENIED)

;; A QUESTION method gives the fact the robot asks about to learn the one its
;; pattern matches: it looks whether a door is open (9.2: IS (STATE D6-7 OPEN) ?
;; settles the goal (STATE D6-7 CLOSED)).
(ADD '(IF-NEEDED QUESTION-CLOSED (STATE ?D CLOSED) (LIST 'STATE ?D 'OPEN)) 'QUESTION)

;;; ==================================================================
;;; Goal classes (chapter 8)
;;; ==================================================================
;;; The CONTROLLER plans, links and executes the main goals one class at a time,
;;; lowest class first; a GOAL-CLASS method's body is the class of the goals its
;;; pattern matches, and a goal no method matches is in class 1.  In Example I the
;;; boxes' goals form the first class and the door's state the second: it is
;;; planned only after the boxes have been moved (9.1, 6:48:58).

(ADD '(IF-NEEDED CLASS-STATE (STATE ? ?) 2) 'GOAL-CLASS)

;;; Among goals of one rank, GOAL-ORDER methods say which go first (6.8.3; the body is
;;; the place, lower first, 1 for a goal no method matches): a box next to a door
;;; before boxes next to each other, so that (6-28) (NEXTTO BOX2 DOOR1) is planned
;;; before (6-27) (NEXTTO BOX1 BOX2), and BOX2 is not moved away from BOX1 later.

(ADD '(IF-NEEDED ORDER-NBD (NEXTTO (!R ?OB BOX?) (!R ?OD DOOR?)) 0) 'GOAL-ORDER)

;;; ==================================================================
;;; Eliminating possibilities (6.8.3)
;;; ==================================================================
;;; When a precondition holds in a database in several ways, a method filed under
;;; POSSIBILITIES may "inspect the planning environment and world models to eliminate
;;; entries from the POSSIBILITIES-LIST" (6.8.3).  It runs with FRAME, PRESENT,
;;; CONDITION and POSSIBILITIES (the facts found) bound, and gives the facts to go on
;;; with.  The thesis gives none of its own.

;; DOORS-BETWEEN: how many doors a thing passes at least from room FROM to room TO
;; (breadth first over the floor plan's CONNECTS), NIL if no way joins them.
(DEFUN DOORS-BETWEEN (FROM TO)
  (PROG (SEEN FRONTIER NEXT N)
    (SETQ SEEN (LIST FROM) FRONTIER (LIST FROM) N 0)
    LOOP
    (COND ((MEMQ TO FRONTIER) (RETURN N))
          ((NULL FRONTIER) (RETURN NIL)))
    (SETQ NEXT NIL N (ADD1 N))
    (MAPC (FUNCTION (LAMBDA (R)
            (MAPC (FUNCTION (LAMBDA (E)
                    ((LAMBDA (Y) (COND ((NOT (MEMQ Y SEEN)) (SETQ SEEN (CONS Y SEEN) NEXT (CONS Y NEXT)))))
                     (CDR (ASSQ '?Y (CADDR E))))))
                  (CDR (GETALL (LIST 'CONNECTS '? R '?Y) INITIAL)))))
          FRONTIER)
    (SETQ FRONTIER NEXT)
    (GO LOOP)))

;; NEAREST-ROOMS: of the facts POSS, each (INROOM thing room), those whose room is
;; fewest doors from FROM; all of them when FROM is NIL or no room is reached.
(DEFUN NEAREST-ROOMS (POSS FROM)
  (PROG (BEST KEPT D)
    (AND (NULL FROM) (RETURN POSS))
    (MAPC (FUNCTION (LAMBDA (F)
            (SETQ D (DOORS-BETWEEN FROM (CADDR F)))
            (COND ((NULL D))
                  ((OR (NULL BEST) (LESSP D BEST)) (SETQ BEST D KEPT (LIST F)))
                  ((EQUAL D BEST) (SETQ KEPT (CONS F KEPT))))))
          POSS)
    (RETURN (COND (KEPT (REVERSE KEPT)) (T POSS)))))

;; NEAREST-OTHER-BOX: where the box to be pushed next to another is to find it, when
;; the other box is in different rooms in the models of an earlier plan's subplans
;; (6.8.1: "two parallel approaches will be developed"): the rooms nearest the pushed
;; box's room in the local world are kept, since the others ask the longer push.
(DEFUN NEAREST-OTHER-BOX (POSS FRAME)
  (NEAREST-ROOMS POSS (CDR (ASSQ '?R (CADDR (CADR (GETALL (LIST 'INROOM (FVAL '?BX FRAME) '?R) PRESENT)))))))

;; P-NBB: where the other box is, for PUSHB (TO-NBB-1, TO-NBB-2).
(ADD '(IF-NEEDED P-NBB (INROOM ? ?)
        (COND ((MEMQ (GET FRAME 'OPERATOR) '(TO-NBB-1 TO-NBB-2)) (NEAREST-OTHER-BOX POSSIBILITIES FRAME))
              (T POSSIBILITIES)))
     'POSSIBILITIES)

;;; ==================================================================
;;; Places the robot is sure to reach (not in the thesis)
;;; ==================================================================
;;; A method filed under REACHABLE is invoked by the fact that places the agent and runs
;;; with PRESENT (a world, as a plan expects to leave it), KEEP (goals that will be kept,
;;; beyond the protections) and HOPE bound; it gives the places the agent is sure to reach
;;; from there, whatever the facts not yet known turn out to be, or with HOPE true, the
;;; places it may reach if they turn out as hoped.  The LINKER lets a plan wait when, after
;;; it, a place another plan starts from is no longer sure to be reached.

;; SURE-DOOR?: the robot in room R can pass door D in world WORLD whatever it learns: no
;; goal kept holds D closed, and D is open, or it opens away from R (so that it can be
;; opened from R if closed) and no goal met holds it closed.
(DEFUN SURE-DOOR? (D R WORLD KEEP)
  (AND (NOT (MEMBER (LIST 'STATE D 'CLOSED) KEEP))
       (OR (HERE (LIST 'STATE D 'OPEN) WORLD)
           (AND (NOT (HERE (LIST 'OPEN-INTO D R) INITIAL))
                (NOT (PROTECTED? (LIST 'STATE D 'CLOSED)))))))

;; HOPED-DOOR?: the robot in room R may pass door D in world WORLD if what it does not
;; know is as hoped: SURE-DOOR? passes it, or it is not known closed and no goal kept
;; holds it closed.
(DEFUN HOPED-DOOR? (D R WORLD KEEP)
  (OR (SURE-DOOR? D R WORLD KEEP)
      (AND (NOT (HERE (LIST 'STATE D 'CLOSED) WORLD))
           (NOT (PROTECTED? (LIST 'STATE D 'CLOSED)))
           (NOT (MEMBER (LIST 'STATE D 'CLOSED) KEEP)))))

;; SURE-ROOMS: the rooms reached from room FROM by doors SURE-DOOR? passes, or with HOPE
;; true HOPED-DOOR? (breadth first).
(DEFUN SURE-ROOMS (FROM WORLD KEEP &OPTIONAL HOPE)
  (PROG (SEEN FRONTIER NEXT)
    (SETQ SEEN (LIST FROM) FRONTIER (LIST FROM))
    LOOP
    (COND ((NULL FRONTIER) (RETURN SEEN)))
    (SETQ NEXT NIL)
    (MAPC (FUNCTION (LAMBDA (R)
            (MAPC (FUNCTION (LAMBDA (E)
                    ((LAMBDA (D Y)
                       (COND ((AND (NOT (MEMQ Y SEEN))
                                   (COND (HOPE (HOPED-DOOR? D R WORLD KEEP)) (T (SURE-DOOR? D R WORLD KEEP))))
                              (SETQ SEEN (CONS Y SEEN) NEXT (CONS Y NEXT)))))
                     (CDR (ASSQ '?D (CADDR E))) (CDR (ASSQ '?Y (CADDR E))))))
                  (CDR (GETALL (LIST 'CONNECTS '?D R '?Y) INITIAL)))))
          FRONTIER)
    (SETQ FRONTIER NEXT)
    (GO LOOP)))

(ADD '(IF-NEEDED SURE-WAY (INROOM HAIRRY-REASONER ?FROM) (SURE-ROOMS ?FROM PRESENT KEEP HOPE)) 'REACHABLE)

;; WAY-BACK-DOORS: the doors that, opened now from their far side, would give the robot
;; in room FROM of world WORLD a sure way to room TO: each joins a room sure to be reached
;; from FROM to one that is not, opens into the former (so that it cannot be opened from
;; there), is not known open, and no goal kept holds it closed; its far room is one of
;; NOW (the rooms the robot is sure to reach now), and TO is sure to be reached from it.
;; When there is none, those whose far room is one of HOPED (the rooms the robot may reach
;; now if what it does not know is as hoped) and from which TO may be reached so: going
;; to open one, the robot sees whether the hope holds.  The doors of the rooms nearest
;; FROM come first.
(DEFUN WAY-BACK-DOORS (FROM TO WORLD KEEP NOW HOPED)
  (PROG (NEAR)
    (SETQ NEAR (SURE-ROOMS FROM WORLD KEEP))
    (RETURN (OR (WAY-BACK-FROM NEAR TO WORLD KEEP NOW NIL)
                (WAY-BACK-FROM NEAR TO WORLD KEEP HOPED T)))))

;; WAY-BACK-FROM: the doors of WAY-BACK-DOORS out of the rooms NEAR whose far room is one
;; of REACH and from which TO is sure to be reached, or with HOPE true may be.
(DEFUN WAY-BACK-FROM (NEAR TO WORLD KEEP REACH HOPE)
  (PROG (OUT)
    (MAPC (FUNCTION (LAMBDA (R)
            (MAPC (FUNCTION (LAMBDA (E)
                    ((LAMBDA (D Y)
                       (COND ((AND (NOT (MEMQ Y NEAR))
                                   (MEMQ Y REACH)
                                   (HERE (LIST 'OPEN-INTO D R) INITIAL)
                                   (NOT (HERE (LIST 'STATE D 'OPEN) WORLD))
                                   (NOT (PROTECTED? (LIST 'STATE D 'CLOSED)))
                                   (NOT (MEMBER (LIST 'STATE D 'CLOSED) KEEP))
                                   (MEMQ TO (SURE-ROOMS Y WORLD KEEP HOPE)))
                              (SETQ OUT (CONS (LIST 'STATE D 'OPEN) OUT)))))
                     (CDR (ASSQ '?D (CADDR E))) (CDR (ASSQ '?Y (CADDR E))))))
                  (CDR (GETALL (LIST 'CONNECTS '?D R '?Y) INITIAL)))))
          (REVERSE NEAR))
    (RETURN (REVERSE OUT))))

;; A method filed under WAY-BACK runs as a REACHABLE one, with TO (a place), NOW (the
;; places the REACHABLE methods give for the present world) and HOPED (those they give
;; with HOPE true) bound too, and gives the conditions any one of which, made true now,
;; would keep the agent a sure way to TO, or failing those, may keep it one if what is
;; not known is as hoped.
(ADD '(IF-NEEDED WAY-BACK-DOOR (INROOM HAIRRY-REASONER ?FROM) (WAY-BACK-DOORS ?FROM TO PRESENT KEEP NOW HOPED))
     'WAY-BACK)

;;; ==================================================================
;;; The planning environment as Appendix III's programs read it
;;; ==================================================================
;;; WHERE-IS (the places the place predicate gives a thing), PASSABLE-CONNECTION? and
;;; PROTECTIONS are the planner's primitives, which read the declaration at the end of
;;; this file; the thesis's names for what is boxes-and-rooms only are defined here.

;; OPEN-DOOR-X?, Appendix III: a door of ROOM other than DOOR that is known to be open, or NIL.
(DEFUN OPEN-DOOR-X? (ROOM DOOR &OPTIONAL FRAME)
  (PASSABLE-CONNECTION? ROOM DOOR FRAME))

;; PROTECTED-NEXTTO?, Appendix III: a protected (NEXTTO ...) condition naming BOX, as
;; (condition LEVEL), or NIL.
(DEFUN PROTECTED-NEXTTO? (BOX)
  (DO ((PS (PROTECTIONS) (CDR PS)))
      ((NULL PS) NIL)
    (AND (EQ (CAAAR PS) 'NEXTTO) (MEMQ BOX (CDAAR PS)) (RETURN (CAR PS)))))

;;; ==================================================================
;;; Assumption programs (section 6.4; Appendix III's ASSUMPTION-S-B etc.)
;;; ==================================================================
;;; Filed under ASSUMPTION; each runs with FRAME bound to the PCS frame whose
;;; precondition it is asked about, and returns (name TYPE frame) or NIL.

;; ASSUMPTION-S-B, Appendix III, as printed: may a door be assumed openable while a
;; box is pushed through it?  scan: the prose comments run into the code are moved
;; out as comments; lost quotes restored ('OPEN-INTO '?D 'OPEN 'A 'LOGIC 'INROOM);
;; MEMO read for MEMQ; (LIST) as the DO's result variable is named DOORS; the
;; unbalanced parentheses of the LINKAID calls are closed.
(DEFUN ASSUMPTION-S-B (DOOR FRAME)
  ;; The arguments are the door which is to be assumed openable and the PCS frame.
  (PROG (ASSUMPTION-NAME P BOX OTHER SOURCE GOAL REASON OTHER-BOX WHERE)
    ;; Find the source and goal rooms from information on the PCS frame.
    (SETQ GOAL (FVAL '?RX FRAME) SOURCE (FVAL '?RY FRAME))
    (COND ((HERE (LIST 'OPEN-INTO DOOR GOAL) INITIAL)
           ;; Does the door open into the goal room?
           (COND ((NULL (MEMQ SOURCE (WHERE-IS (SETQ BOX (CDR (ASSQ '?BX (GET FRAME 'ALIST)))) FRAME)))
                  ;; Is the box going to get into the source room because of an action?
                  ;; If so, an assumption can be made; LINKAID alters the precondition
                  ;; ordering and sets up the LINKAIDS.
                  (SETQ ASSUMPTION-NAME (CGEN 'A))
                  (LINKAID '(INROOM) (LIST 'STATE DOOR 'OPEN) NIL 'LOGIC FRAME ASSUMPTION-NAME)
                  (LINKAID '(INROOM HAIRRY-REASONER) (LIST 'STATE DOOR 'OPEN) NIL 'LOGIC FRAME ASSUMPTION-NAME)
                  (RETURN (LIST ASSUMPTION-NAME 'LOGIC FRAME)))
                 ((SETQ OTHER (OR (DO ((POSS (CDR (GETALL (LIST 'OPEN-INTO '?D SOURCE) INITIAL)) (CDR POSS))
                                       (DOORS))
                                      ((NULL POSS) (DELQ DOOR DOORS))
                                    (SETQ DOORS (CONS (CDR (ASSQ '?D (CADDAR POSS))) DOORS)))
                                  (OPEN-DOOR-X? SOURCE DOOR FRAME)
                                  (HERE (LIST 'INROOM 'HAIRRY-REASONER SOURCE) INITIAL)))
                  ;; If the box is expected to be there initially, an assumption can be made
                  ;; if there are other doors which open into the source, if a door of the
                  ;; source is already open, or if HAIRRY-REASONER is there originally.
                  (SETQ ASSUMPTION-NAME (CGEN 'A))
                  (LINKAID '(INROOM HAIRRY-REASONER) (LIST 'STATE DOOR 'OPEN) NIL 'LOGIC FRAME ASSUMPTION-NAME)
                  (RETURN (LIST ASSUMPTION-NAME 'LOGIC FRAME)))
                 ((RETURN NIL)))))
    ;; An assumption cannot be made.
    ;; The door opens into the source and the box will be there because of an action:
    ;; no assumption can be made.
    (AND (NULL (MEMQ SOURCE (WHERE-IS (CDR (ASSQ '?BX (GET FRAME 'ALIST))) FRAME)))
         (RETURN NIL))
    ;; Check the planning environment to see if the goal somewhere up the line is to
    ;; push two boxes together; if so, what is the other box, and where is it?
    (AND (SETQ REASON (ASSQ 'NEXTTO (GET FRAME 'GOAL-LIST)))
         (BOX? (CADR REASON))
         (BOX? (CADDR REASON))
         (SETQ OTHER-BOX (CAR (DELQ (FVAL '?BX FRAME) (SUBST NIL NIL (CDR REASON)))))
         (SETQ WHERE (WHERE-IS OTHER-BOX FRAME))
         ;; No assumption unless the location of the other box is protected.
         (COND ((OR (NULL (SETQ P (PROTECTED? (LIST 'INROOM OTHER-BOX (CAR WHERE)) FRAME)))
                    (EQ (CADR P) 'PRECONDITION)))
               ((PROTECTED-NEXTTO? OTHER-BOX)))
         (HERE (LIST 'CONNECTS '?D (CAR WHERE) SOURCE) INITIAL)
         (RETURN NIL))
    ;; Otherwise the door can be pushed open with the appropriate LINKAID.
    (SETQ ASSUMPTION-NAME (CGEN 'A))
    (LINKAID '(INROOM HAIRRY-REASONER) (LIST 'STATE DOOR 'OPEN) (LIST DOOR) 'LOGIC FRAME ASSUMPTION-NAME)
    (RETURN (LIST ASSUMPTION-NAME 'LOGIC FRAME))))

;; ASSUMPTION-S-R, the LOGIC assumption for a door the robot itself must pass (6.4.2,
;; not listed in the thesis): it can push the door open from the room it comes
;; from exactly when the door opens into the room it goes to.
(DEFUN ASSUMPTION-S-R (DOOR FRAME)
  (COND ((HERE (LIST 'OPEN-INTO DOOR (FVAL '?RX FRAME)) INITIAL)
         (LIST (CGEN 'A) 'LOGIC FRAME))))

;; A-S-B: (STATE door OPEN) while a box is pushed through it (TO-IBR), Appendix III.
(ADD '(IF-NEEDED A-S-B (STATE ?ADX OPEN)
        (AND (EQ (GET FRAME 'OPERATOR) 'TO-IBR) (ASSUMPTION-S-B ?ADX FRAME)))
     'ASSUMPTION)

;; A-S-R: (STATE door OPEN) while the robot goes through it (TO-IRR).
(ADD '(IF-NEEDED A-S-R (STATE ?ADX OPEN)
        (AND (EQ (GET FRAME 'OPERATOR) 'TO-IRR) (ASSUMPTION-S-R ?ADX FRAME)))
     'ASSUMPTION)

;; ASSUMPTION-S-D, the LOGIC assumption for the state a door must be in before it is
;; closed or opened (6.4.2, "as a precondition to close the door"; not listed in the
;; thesis): when the robot does not know the state, either it finds the door in that
;; state and acts, or the door is already as the goal wants it and the goal holds.
(DEFUN ASSUMPTION-S-D (DOOR FRAME)
  (COND ((OR (HERE (LIST 'STATE DOOR '?S) PRESENT) (HERE (LIST 'STATE DOOR '?S) INITIAL)) NIL)
        (T (LIST (CGEN 'A) 'LOGIC FRAME))))

;; A-S-C: (STATE door OPEN) before the door is closed (TO-SDC).
(ADD '(IF-NEEDED A-S-C (STATE ?ADX OPEN)
        (AND (EQ (GET FRAME 'OPERATOR) 'TO-SDC) (ASSUMPTION-S-D ?ADX FRAME)))
     'ASSUMPTION)

;; A-S-O: (STATE door CLOSED) before the door is opened (TO-SDO).
(ADD '(IF-NEEDED A-S-O (STATE ?ADX CLOSED)
        (AND (EQ (GET FRAME 'OPERATOR) 'TO-SDO) (ASSUMPTION-S-D ?ADX FRAME)))
     'ASSUMPTION)

;; A-LINK: where the robot must be for the first action of a plan is left to the
;; LINKER (LINKAGE, 6.4.4); the domain names the predicate, lib/ does the rest.
(ADD '(IF-NEEDED A-LINK (INROOM HAIRRY-REASONER ?ALR)
        (LINKAGE-ASSUMPTION FRAME))
     'ASSUMPTION)

;; DOMINANCE (6.4.3) for every precondition, tried after the programs above (lib/assumptions.lisp).
(FILE-DOMINANCE-ASSUMPTION)

;;; ==================================================================
;;; The declaration: the words the general code reads (docs/domains.md)
;;; ==================================================================
;;; Not in the thesis, whose programs name these words themselves.  Each is a method
;;; whose pattern shows a kind of fact, the role of each argument marked by a variable
;;; (?PLACE, ?THING, ?VALUE, ?VIA, ?FROM, ?TO, ?AGENT), and whose body is data; the
;;; planner, the simulator, the PDDL export and the pictures read them, and nothing
;;; here changes what the operators and methods above and below do.

;; The agent, and the fact that gives its place: HAIRRY-REASONER, (INROOM HAIRRY-REASONER r).
(ADD '(IF-NEEDED AGENT-PLACE (INROOM HAIRRY-REASONER ?PLACE) T) 'AGENT)

;; Facts of one value at a time: a box or the robot is in one room, a door in one state.
(ADD '(IF-NEEDED ONE-ROOM (INROOM ?THING ?VALUE) T) 'ONE-VALUE)
(ADD '(IF-NEEDED ONE-STATE (STATE ?THING ?VALUE) T) 'ONE-VALUE)

;; The places: every room the floor plan types.
(ADD '(IF-NEEDED PLACE-ROOM (TYPE ?PLACE ROOM) T) 'PLACE)

;; How places are connected: a door joins two rooms, stated in both directions, and
;; opens into one of them.
(ADD '(IF-NEEDED CONNECTION-DOOR (CONNECTS ?VIA ?FROM ?TO) T) 'CONNECTION)
(ADD '(IF-NEEDED OPENS-INTO-DOOR (OPEN-INTO ?VIA ?TO) T) 'OPENS-INTO)

;; When a connection can be passed, and when not: an open door, a closed one.
(ADD '(IF-NEEDED PASSABLE-DOOR (STATE ?VIA OPEN) T) 'PASSABLE)
(ADD '(IF-NEEDED IMPASSABLE-DOOR (STATE ?VIA CLOSED) T) 'IMPASSABLE)

;; What a world file leaves unsaid: a door whose state it does not list is closed.
;; The body picks, among the floor plan's facts, what the default holds for.
(ADD '(IF-NEEDED UNLISTED-DOOR (STATE ?THING CLOSED) (TYPE ?THING DOOR)) 'WORLD-DEFAULT)

;; Things next to each other are in one room (a box next to a door: in a room the door joins).
(ADD '(IF-NEEDED ADJACENT-NEXTTO (NEXTTO ?THING ?OTHER) T) 'ADJACENT)

;; The words of the transcript's line before each question: HAIRRY-REASONER IN ROOM R4.
(ADD '(IF-NEEDED SAY-WHERE (WHERE ?AGENT ?PLACE) (?AGENT IN ROOM ?PLACE)) 'SAY)
;; The words of pictures and summaries for places, connections and things: singular, plural.
(ADD '(IF-NEEDED SAY-PLACE (NAME PLACE) (ROOM ROOMS)) 'SAY)
(ADD '(IF-NEEDED SAY-CONNECTION (NAME CONNECTION) (DOOR DOORS)) 'SAY)
(ADD '(IF-NEEDED SAY-THING (NAME THING) (BOX BOXES)) 'SAY)
