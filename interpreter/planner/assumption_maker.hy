;;; The ASSUMPTION-MAKER (6.4, 6.5): whether a precondition the databases do not
;;; hold may be taken as satisfied, its planning deferred.  The domain's assumption
;;; programs decide (filed under ASSUMPTION, pattern-invoked by the precondition:
;;; CRITICALITY, LOGIC, DOMINANCE, LINKAGE, 6.4.1-6.4.4); the first that returns
;;; (name TYPE frame) makes the precondition an ASSUMPTION entry of its PCS frame
;;; (6.6), resting on the observation environments the UNKNOWN-TESTER found.  A
;;; program may add preconditions to the assumption (LINKAID moves them before it,
;;; 6.5) -- through the session's primitives, on the frame the planner is at.
;;;
;;; Three assumptions are made without a program: a shortcut's condition, taken as
;;; observed (OBSERVATION, 6.7.2), the planner's hypotheses (HYPOTHESIS, not in
;;; the thesis: a plan made only to read which unknown facts it rests on), and the
;;; places a thing whose place is unknown may be in (SEARCH, not in the thesis).

(import interpreter.planner.lisp [S car cadr lisp-items]
        interpreter.planner.plan [ASSUMPTION conclusive-rooms]
        interpreter.planner.domain [method-error]
        interpreter.conniver.matcher [instantiate var-name]
        interpreter.lisp.data [Cons Symbol equal lisp-list]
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
    (setv self.planner planner self.db planner.db))

  (defn assume [self pcs e cond missing]
    "Try the assumption programs on cond, entry e of pcs; True when one made it an ASSUMPTION."
    ;; missing: the UNKNOWN-TESTER's verdict on cond
    (setv planner self.planner)
    (when (and planner.options.forbid (any (gfor f planner.options.forbid (equal f cond)))) (return False))
    ;; The frame's name and the condition, made once: no program changes the entry's
    ;; condition or the frame's bindings (LINKAID only adds entries).
    (setv frame None condition None)
    (for [#(m mb) (.matching-methods self.db -ASSUMPTION cond {})]
      (.sync-frame planner pcs)
      (when (is frame None)
        (setv frame (S pcs.name) condition (instantiate e.cond pcs.bindings)))
      (setv r (.run-method self.db m mb {-FRAME frame -PRESENT planner.current.world
                                         -CONDITION condition}))
      (when (is-not r None)
        ;; An assumption program returns (name TYPE frame).
        (.check-result self m r)
        (when (.own-goal? self m pcs cond)
          ;; Assuming a goal in its own plan would send the EXECUTOR planning it again
          ;; inside itself whenever the assumption proved false: this alternative may not
          ;; rest on it (a route to a door through that door, say), others may serve,
          ;; as an operator is not applied to a goal above it (ancestor-goal?).
          (continue))
        (.record self (get pcs.entries (entry-index pcs e)) cond (str (car r)) (str (cadr r))
                 (when missing missing.result))
        (return True)))
    False)

  (defn search [self alt pcs i e cond missing]
    "Where a thing is, its place a variable and unknown: one alternative a place it may be in, each a SEARCH assumption; None if cond is none such."
    ;; Not in the thesis (the policy's search_unknown_places): a one-value fact of the
    ;; place predicate (the domain's AGENT and ONE-VALUE declarations) whose place is
    ;; left a variable, missing, is taken to hold at each place of its CONCLUSIVE
    ;; environment -- the places where it has not been seen not to be -- one alternative
    ;; each, so that the search finds the plan that goes there.  The EXECUTOR asks there
    ;; and, told no, plans again what rested on it (executor.hy, false-assumption).
    (setv planner self.planner vocab planner.domain.vocabulary placed (.placed vocab cond))
    (when (or (not planner.session.policy.search-unknown-places)
              (is missing None) (not missing.missing)
              (is placed None) (is (.one-value-key vocab cond) None))
      (return None))
    (setv name (var-name (get placed 1)))
    (when (is name None) (return None))
    (setv places (lfor p (or (conclusive-rooms missing.result) [])
                       :if (not (any (gfor f planner.options.forbid (equal f (instantiate cond {name p})))))
                       p)
          ;; The copies are made before alt itself is changed.
          targets (+ [#(alt pcs)] (lfor _ (cut places 1 None) (.clone alt pcs)))
          results [])
    (for [#(p #(target tpcs)) (zip places targets)]
      (setv c (instantiate cond {name p}))
      (when (is-not tpcs pcs) (setv tpcs.name (.cgen planner "PCS")))
      (setv (get tpcs.bindings name) p)
      (.take self (get tpcs.entries i) c "SEARCH" (lisp-list (S "CONCLUSIVE") (lisp-list p)))
      (.append results #("db" target)))
    (or results None))

  (defn check-result [self m r]
    "Raise a Lisp error at method m unless r is (name TYPE frame)."
    (when (not (and (isinstance r Cons) (isinstance r.car Symbol)
                    (isinstance r.cdr Cons) (isinstance r.cdr.car Symbol)))
      (raise (method-error m r "an assumption program must give NIL or (name TYPE frame)"))))

  (defn own-goal? [self m pcs cond]
    "True when cond is a goal above pcs in its plan; a Lisp error at method m when it is pcs's own."
    ;; The goals are those sync-frame gave the frame (GOAL-LIST), pcs's own first: no
    ;; second walk of the plan.  An operator that needs what it achieves, assumed so,
    ;; can only be a domain program's mistake.
    (setv frames self.db.frames
          goals (lisp-items (.getprop frames (get frames (S pcs.name)) -GOAL-LIST)))
    (when (and goals (equal (get goals 0) cond))
      (raise (LispRuntimeError (+ f"{m.cls} method {m.name} assumes {(show cond)} in a plan for "
                                  f"{(show cond)}: an assumption must not rest on its own goal")
                               (getattr m.form "pos" None))))
    (and self.planner.session.policy.refuse-assuming-goals-above
         (any (gfor g goals (equal g cond)))))

  (defn take [self e cond atype [missing None]]
    "Make entry e an assumption of cond of type atype (OBSERVATION, HYPOTHESIS, SEARCH) in a new A frame."
    (.record self e cond (.cgen self.planner "A") atype missing))

  (defn record [self e cond name atype missing]
    "Make entry e the ASSUMPTION name of type atype on cond, resting on the observation environments missing."
    (setv e.kind ASSUMPTION e.cond cond e.name name e.atype atype e.missing missing)
    (when self.planner.trace-steps
      (.say self.planner.trace 2 "ASSUME" f"{name} {atype} {(to-string cond)}"))))
