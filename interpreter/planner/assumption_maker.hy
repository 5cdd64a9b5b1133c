;;; The ASSUMPTION-MAKER (6.4, 6.5): whether a precondition the databases do not
;;; hold may be taken as satisfied, its planning deferred.  The domain's assumption
;;; programs decide (filed under ASSUMPTION, pattern-invoked by the precondition:
;;; CRITICALITY, LOGIC, DOMINANCE, LINKAGE, 6.4.1-6.4.4); the first that returns
;;; (name TYPE frame) makes the precondition an ASSUMPTION entry of its PCS frame
;;; (6.6), resting on the observation environments the UNKNOWN-TESTER found.  A
;;; program may add preconditions to the assumption (LINKAID moves them before it,
;;; 6.5) -- through the session's primitives, on the frame the planner is at.
;;;
;;; Two assumptions are made without a program: a shortcut's condition, taken as
;;; observed (OBSERVATION, 6.7.2), and the planner's hypotheses (HYPOTHESIS, not in
;;; the thesis: a plan made only to read which unknown facts it rests on).

(import interpreter.planner.lisp [S car cadr lisp-items]
        interpreter.planner.plan [ASSUMPTION]
        interpreter.planner.domain [method-error]
        interpreter.conniver.matcher [instantiate]
        interpreter.lisp.data [Cons Symbol equal]
        interpreter.lisp.errors [LispRuntimeError PlanningError]
        interpreter.lisp.printer [show to-string])

(setv -ASSUMPTION (S "ASSUMPTION") -FRAME (S "FRAME") -PRESENT (S "PRESENT") -CONDITION (S "CONDITION")
      -GOAL-LIST (S "GOAL-LIST"))

(defn entry-index [pcs e]
  "Where entry e stands now in pcs (LINKAID may have moved entries)."
  (for [#(k x) (enumerate pcs.entries)]
    (when (is x e) (return k)))
  (raise (PlanningError "internal: entry lost from its PCS frame")))

(defclass AssumptionMaker []
  "Makes the assumptions of one planner's search."
  (defn __init__ [self planner]
    ;; planner: its forbid (conditions not to be assumed), the step it is at
    ;; (current), its frames (sync-frame) and names (cgen)
    (setv self.planner planner self.db planner.db)
    ;; The assumptions refused because they rested on their own goal: (method condition goal).
    (setv self.refused []))

  (defn assume [self pcs e cond missing]
    "Try the assumption programs on cond, entry e of pcs; True when one made it an ASSUMPTION."
    ;; missing: the UNKNOWN-TESTER's verdict on cond
    (setv planner self.planner)
    (when (any (gfor f planner.options.forbid (equal f cond))) (return False))
    (for [#(m mb) (.matching-methods self.db -ASSUMPTION cond {})]
      (.sync-frame planner pcs)
      (setv r (.run-method self.db m mb {-FRAME (S pcs.name) -PRESENT planner.current.world
                                         -CONDITION (instantiate e.cond pcs.bindings)}))
      (when (is-not r None)
        ;; An assumption program returns (name TYPE frame).
        (.check-result self m r)
        (setv goal (.own-goal self pcs cond))
        (when (is-not goal None)
          ;; Assuming a goal in its own plan would send the EXECUTOR planning it again
          ;; inside itself whenever the assumption proved false: this alternative may not
          ;; rest on it (a route to a door through that door, say), others may serve.
          (.append self.refused #(m cond goal))
          (continue))
        (.record self (get pcs.entries (entry-index pcs e)) cond (str (car r)) (str (cadr r))
                 (when missing missing.result))
        (return True)))
    False)

  (defn check-result [self m r]
    "Raise a Lisp error at method m unless r is (name TYPE frame)."
    (when (not (and (isinstance r Cons) (isinstance r.car Symbol)
                    (isinstance r.cdr Cons) (isinstance r.cdr.car Symbol)))
      (raise (method-error m r "an assumption program must give NIL or (name TYPE frame)"))))

  (defn own-goal [self pcs cond]
    "The goal of pcs's plan that cond is, or None."
    ;; The goals are those sync-frame gave the frame (GOAL-LIST): no second walk of the plan.
    (setv frames self.db.frames)
    (for [g (lisp-items (.getprop frames (get frames (S pcs.name)) -GOAL-LIST))]
      (when (equal g cond) (return g)))
    None)

  (defn check-refused [self]
    "Raise, at its method, the first assumption refused for resting on its own goal, if any."
    ;; Called when a planning found no plan and no fact it lacked: the refusal is then
    ;; why, and a domain program's doing (an operator that needs what it achieves, say).
    (when self.refused
      (setv #(m cond g) (get self.refused 0))
      (raise (LispRuntimeError (+ f"{m.cls} method {m.name} assumes {(show cond)} in a plan for "
                                  f"{(show g)}: an assumption must not rest on its own goal")
                               (getattr m.form "pos" None)))))

  (defn take [self e cond atype [missing None]]
    "Make entry e an assumption of cond of type atype (OBSERVATION, HYPOTHESIS) in a new A frame."
    (.record self e cond (.cgen self.planner "A") atype missing))

  (defn record [self e cond name atype missing]
    "Make entry e the ASSUMPTION name of type atype on cond, resting on the observation environments missing."
    (setv e.kind ASSUMPTION e.cond cond e.name name e.atype atype e.missing missing)
    (when self.planner.trace-steps
      (.say self.planner.trace 2 "ASSUME" f"{name} {atype} {(to-string cond)}"))))
