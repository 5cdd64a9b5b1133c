;;; domains/courier.lisp -- the courier domain: packages carried between rooms.
;;;
;;; A second domain for the planner, written from docs/domains.md alone (its last
;;; section walks through this file).  COURIER carries packages from room to room
;;; through doorways.  A doorway may be locked; a key that fits it unlocks it, from
;;; either side, while the courier holds the key.  Whether a doorway is locked is
;;; not known until the courier stands in a room it joins; where a key lies may be
;;; unknown too, and is then searched for.
;;;
;;; The floor plans are domains/courier/*.lisp (LOAD one after this file), the real
;;; worlds domains/courier/worlds/*.lisp.
;;;
;;; Facts:  (TYPE x ROOM|DOORWAY|PACKAGE|KEY)   what each object is (rank 5)
;;;         (JOINS d r1 r2)                    doorway d joins r1 and r2, stated both ways (5)
;;;         (FITS k d)                         key k unlocks doorway d (5)
;;;         (LOCK d LOCKED|UNLOCKED)           the doorway's lock (4)
;;;         (AT x r)                           the courier, a package or a key is in room r
;;;         (HOLDING x)                        the courier carries x (3)
;;         (SECURE d)                         doorway d is usually kept locked (5)

;; LINKAGE-ASSUMPTION and FILE-DOMINANCE-ASSUMPTION (LOAD looks in lib/ last).
(LOAD "assumptions.lisp")
;; PLACE-ENVIRONMENT and PLACE-DENIED, for the key whose room may be unknown.
(LOAD "places.lisp")

;;; ==================================================================
;;; Type predicates (the restrictions in the operators' patterns)
;;; ==================================================================

;; True if X is a room.
(DEFUN ROOM? (X) (HERE (LIST 'TYPE X 'ROOM) INITIAL))

;; True if X is a doorway.
(DEFUN DOORWAY? (X) (HERE (LIST 'TYPE X 'DOORWAY) INITIAL))

;; True if X is a key.
(DEFUN KEY? (X) (HERE (LIST 'TYPE X 'KEY) INITIAL))

;; True if X can be carried: a package or a key.
(DEFUN CARRIABLE? (X) (OR (HERE (LIST 'TYPE X 'PACKAGE) INITIAL) (KEY? X)))

;;; ==================================================================
;;; Operators (IF-NEEDED methods filed under TO)
;;; ==================================================================

;; TO-MOVE: the courier walks through an unlocked doorway into room RX -- (MOVE DAB RB).
(ADD '(IF-NEEDED TO-MOVE
        (AT COURIER (!R ?RX ROOM?))
        ((?DX ?RY)
         (ACTION (MOVE =?DX =?RX))
         (PRECONDITIONS
          (5. (JOINS ?DX ?RY =?RX))
          (4. (LOCK =?DX UNLOCKED))
          (2. (AT COURIER =?RY)))
         (DELETION
          (2. (AT COURIER =?RY)))
         (ADDITION
          (2. (AT COURIER =?RX)))))
     'TO)

;; TO-PICKUP: the courier picks up a package or a key in its room -- (PICKUP PKG1).
(ADD '(IF-NEEDED TO-PICKUP
        (HOLDING (!R ?X CARRIABLE?))
        ((?RX)
         (ACTION (PICKUP =?X))
         (PRECONDITIONS
          (4. (AT =?X ?RX))
          (2. (AT COURIER =?RX)))
         (DELETION
          (4. (AT =?X =?RX)))
         (ADDITION
          (3. (HOLDING =?X)))))
     'TO)

;; TO-PUTDOWN: the courier puts down what it carries in the room it is in -- (PUTDOWN PKG1).
(ADD '(IF-NEEDED TO-PUTDOWN
        (AT (!R ?X CARRIABLE?) (!R ?RX ROOM?))
        (()
         (ACTION (PUTDOWN =?X))
         (PRECONDITIONS
          (3. (HOLDING =?X))
          (2. (AT COURIER =?RX)))
         (DELETION
          (3. (HOLDING =?X)))
         (ADDITION
          (4. (AT =?X =?RX)))))
     'TO)

;; TO-UNLOCK: the courier unlocks a locked doorway of its room with a key it holds -- (UNLOCK DAB KEY1).
(ADD '(IF-NEEDED TO-UNLOCK
        (LOCK (!R ?DX DOORWAY?) UNLOCKED)
        ((?K ?RX ?RY)
         (ACTION (UNLOCK =?DX =?K))
         (PRECONDITIONS
          (5. (JOINS =?DX ?RX ?RY))
          (5. (FITS ?K =?DX))
          (4. (LOCK =?DX LOCKED))
          (3. (HOLDING =?K))
          (2. (AT COURIER =?RX)))
         (DELETION
          (4. (LOCK =?DX LOCKED)))
         (ADDITION
          (4. (LOCK =?DX UNLOCKED)))))
     'TO)

;;; ==================================================================
;;; Ranks
;;; ==================================================================
;;; The first matching method decides: the courier's place before a thing's.

(ADD '(IF-NEEDED RANK-TYPE (TYPE ? ?) 5) 'RANK)
(ADD '(IF-NEEDED RANK-JOINS (JOINS ? ? ?) 5) 'RANK)
(ADD '(IF-NEEDED RANK-FITS (FITS ? ?) 5) 'RANK)
(ADD '(IF-NEEDED RANK-SECURE (SECURE ?) 5) 'RANK)
(ADD '(IF-NEEDED RANK-LOCK (LOCK ? ?) 4) 'RANK)
(ADD '(IF-NEEDED RANK-AT-COURIER (AT COURIER ?) 2) 'RANK)
(ADD '(IF-NEEDED RANK-AT (AT ? ?) 4) 'RANK)
(ADD '(IF-NEEDED RANK-HOLDING (HOLDING ?) 3) 'RANK)

;;; ==================================================================
;;; Unknown theorems
;;; ==================================================================

;; ROOMS-JOINED: the two rooms doorway D joins.
(DEFUN ROOMS-JOINED (D)
  (MAPCAR (FUNCTION (LAMBDA (E) (CDR (ASSQ '?R (CADDR E)))))
          (CDR (GETALL (LIST 'JOINS D '?R '?) INITIAL))))

;; ALL-ROOMS: every room of the floor plan.
(DEFUN ALL-ROOMS ()
  (MAPCAR (FUNCTION (LAMBDA (E) (CDR (ASSQ '?R (CADDR E)))))
          (CDR (GETALL '(TYPE ?R ROOM) INITIAL))))

;; U-LOCK: a doorway's lock, when no model gives it, is seen from either room it joins.
(ADD '(IF-NEEDED U-LOCK (LOCK ?UD ?US)
        (COND ((OR (HERE '(LOCK =?UD ?) PRESENT) (HERE '(LOCK =?UD ?) INITIAL)) NIL)
              (T (LIST 'CONCLUSIVE (ROOMS-JOINED ?UD)))))
     'UNKNOWN)

;; U-KEY: a key that no model places (and the courier does not hold) is in some room:
;; it is seen in the room sought, and seen not to be there from any other room not yet
;; seen without it.  Asked where it is (the room a variable), it may be seen in any room
;; not yet seen without it (PLACE-ENVIRONMENT, lib/places.lisp).
(ADD '(IF-NEEDED U-KEY (AT (!R ?UK KEY?) ?UR)
        (COND ((OR (HERE '(AT =?UK ?) PRESENT) (HERE '(AT =?UK ?) INITIAL)
                   (HERE '(HOLDING =?UK) PRESENT) (HERE '(HOLDING =?UK) INITIAL)) NIL)
              (T (PLACE-ENVIRONMENT 'AT ?UK ?UR (ALL-ROOMS)))))
     'UNKNOWN)

;;; ==================================================================
;;; Answers
;;; ==================================================================
;;; A doorway that is not unlocked is locked, and one not locked is unlocked.

(ADD '(IF-NEEDED DENIED-UNLOCKED (LOCK ?D UNLOCKED) (LIST (LIST 'LOCK ?D 'LOCKED))) 'DENIED)
(ADD '(IF-NEEDED DENIED-LOCKED (LOCK ?D LOCKED) (LIST (LIST 'LOCK ?D 'UNLOCKED))) 'DENIED)
;; A key seen not to be in every room but one is in that one.
(ADD '(IF-NEEDED DENIED-AT (AT (!R ?K KEY?) ?R) (PLACE-DENIED 'AT ?K ?R (ALL-ROOMS))) 'DENIED)

;; The courier asks whether a doorway is unlocked to learn whether it is locked.
(ADD '(IF-NEEDED QUESTION-LOCKED (LOCK ?D LOCKED) (LIST 'LOCK ?D 'UNLOCKED)) 'QUESTION)

;;; ==================================================================
;;; Assumption programs
;;; ==================================================================

;; A-PASS: a doorway of unknown lock the courier must pass is assumed unlocked, unless it
;; is a SECURE one (a way through it is left to a shortcut); if it proves locked, the
;; executor deals with it when the courier sees it.
(ADD '(IF-NEEDED A-PASS (LOCK ?AD UNLOCKED)
        (AND (EQ (GET FRAME 'OPERATOR) 'TO-MOVE)
             (NOT (HERE '(SECURE =?AD) INITIAL))
             (NOT (HERE '(LOCK =?AD ?) PRESENT))
             (NOT (HERE '(LOCK =?AD ?) INITIAL))
             (LIST (CGEN 'A) 'LOGIC FRAME)))
     'ASSUMPTION)

;; A-LOCKED: before unlocking a doorway of unknown lock, assume it locked: either it is,
;; and the courier unlocks it, or it is not, and the goal holds already.
(ADD '(IF-NEEDED A-LOCKED (LOCK ?AD LOCKED)
        (AND (EQ (GET FRAME 'OPERATOR) 'TO-UNLOCK)
             (NOT (HERE '(LOCK =?AD ?) PRESENT))
             (NOT (HERE '(LOCK =?AD ?) INITIAL))
             (LIST (CGEN 'A) 'LOGIC FRAME)))
     'ASSUMPTION)

;; A-LINK: where the courier must be for a plan's first action is left to the LINKER.
(ADD '(IF-NEEDED A-LINK (AT COURIER ?ALR) (LINKAGE-ASSUMPTION FRAME)) 'ASSUMPTION)

;; DOMINANCE for every precondition, tried after the programs above.
(FILE-DOMINANCE-ASSUMPTION)

;; A doorway assumed unlocked and found locked: unlock it, or find another way to where the
;; courier was going, whichever takes fewer actions.
(ADD '(IF-NEEDED ON-LOCKED (LOCK ? UNLOCKED) CHEAPER) 'FALSE-ASSUMPTION)

;;; ==================================================================
;;; The declaration: the words the general code reads (docs/domains.md)
;;; ==================================================================

;; The agent, and the fact that gives its place: COURIER, (AT COURIER r).
(ADD '(IF-NEEDED COURIER-PLACE (AT COURIER ?PLACE) T) 'AGENT)

;; One value at a time: a thing is in one room, a doorway's lock is one way.
(ADD '(IF-NEEDED ONE-PLACE (AT ?THING ?VALUE) T) 'ONE-VALUE)
(ADD '(IF-NEEDED ONE-LOCK (LOCK ?THING ?VALUE) T) 'ONE-VALUE)

;; The places, and the doorways that join them (stated both ways).
(ADD '(IF-NEEDED PLACE-ROOM (TYPE ?PLACE ROOM) T) 'PLACE)
(ADD '(IF-NEEDED CONNECTION-DOORWAY (JOINS ?VIA ?FROM ?TO) T) 'CONNECTION)

;; An unlocked doorway can be passed, a locked one not.
(ADD '(IF-NEEDED PASSABLE-DOORWAY (LOCK ?VIA UNLOCKED) T) 'PASSABLE)
(ADD '(IF-NEEDED IMPASSABLE-DOORWAY (LOCK ?VIA LOCKED) T) 'IMPASSABLE)

;; What a world file leaves unsaid: a doorway it does not list is unlocked.
(ADD '(IF-NEEDED UNLISTED-DOORWAY (LOCK ?THING UNLOCKED) (TYPE ?THING DOORWAY)) 'WORLD-DEFAULT)

;; The transcript's line before each question: COURIER IS IN RB.
(ADD '(IF-NEEDED SAY-WHERE (WHERE ?AGENT ?PLACE) (?AGENT IS IN ?PLACE)) 'SAY)
;; The words of pictures and summaries for places, connections and things: singular, plural.
(ADD '(IF-NEEDED SAY-PLACE (NAME PLACE) (ROOM ROOMS)) 'SAY)
(ADD '(IF-NEEDED SAY-CONNECTION (NAME CONNECTION) (DOORWAY DOORWAYS)) 'SAY)
(ADD '(IF-NEEDED SAY-THING (NAME THING) (THING THINGS)) 'SAY)
