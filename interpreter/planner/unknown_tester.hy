;;; The UNKNOWN-TESTER (6.3): whether a condition that no database holds is
;;; unknown, and where it can be observed.  The domain's UNKNOWN theorems decide
;;; (Figure 6-2's U-II is one): the first whose pattern matches the condition is run,
;;; and what it returns is the verdict --
;;;
;;;   NIL                              the condition is not satisfied, nothing is missing;
;;;   (CONCLUSIVE ...) / (INCONCLUSIVE ...)
;;;                                    a fact is missing; the list is its observation
;;;                                    environments (where looking settles it);
;;;   another list                     a protection violation: nothing is missing, but
;;;                                    an operator achieving it would undo a protected
;;;                                    condition (PROTECTED?'s answer, (condition LEVEL));
;;;   anything else (T, a number)      a Lisp error at the theorem, naming what it gave.
;;;
;;; The search asks it when FACT is on the APPROACH-LIST and the databases failed
;;; (hierarchical_planner.hy); the session asks it of the real-world model (what the
;;; robot knows now, what is worth looking at).

(import interpreter.planner.lisp [S]
        interpreter.planner.domain [method-error]
        interpreter.lisp.data [Cons])

(setv KNOWN "KNOWN" MISSING "MISSING" PROTECTED "PROTECTED")

(setv -UNKNOWN (S "UNKNOWN") -FRAME (S "FRAME") -PRESENT (S "PRESENT") -CONDITION (S "CONDITION"))

(defclass UnknownTest []
  "An unknown theorem's verdict on a condition: KNOWN, MISSING or PROTECTED, and what it returned."
  (setv __slots__ #("verdict" "result"))
  (defn __init__ [self verdict result]
    ;; result: the observation environments when MISSING, the protection when PROTECTED
    (setv self.verdict verdict self.result result))
  (defn [property] missing [self]
    "True when the fact is missing: unknown, and observable where result says."
    (is self.verdict MISSING))
  (defn __repr__ [self] f"UnknownTest({self.verdict}, {self.result !r})"))

(setv -NOTHING-MISSING (UnknownTest KNOWN None))

(defclass UnknownTester []
  "Runs the UNKNOWN theorems filed in a CONNIVER database."
  (defn __init__ [self db]
    (setv self.db db))

  (defn test [self cond frame present [prepare None]]
    "The verdict of the first UNKNOWN theorem matching cond, run with FRAME and PRESENT bound."
    ;; FRAME: the PCS frame being planned (NIL outside planning); PRESENT: the world
    ;; model the condition is asked of; prepare: called before a theorem runs (the
    ;; planner fills the frame it reads only then: most conditions have no theorem).
    (for [#(m mb) (.matching-methods self.db -UNKNOWN cond {})]
      (when prepare (prepare))
      (setv r (.run-method self.db m mb {-FRAME frame -PRESENT present -CONDITION cond}))
      (return
        (cond
          (is r None) -NOTHING-MISSING
          (not (isinstance r Cons))
            (raise (method-error m r (+ "an unknown theorem must give NIL, observation environments "
                                        "(CONCLUSIVE ...) or a protection (condition LEVEL)")))
          (in r.car #("CONCLUSIVE" "INCONCLUSIVE")) (UnknownTest MISSING r)
          True (UnknownTest PROTECTED r))))
    -NOTHING-MISSING))
