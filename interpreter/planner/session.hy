;;; A planning session: one Lisp world with the library and a domain loaded, the
;;; planner's Lisp primitives, and the plans made so far.

(require interpreter.planner.lisp [lq])
(import os
        interpreter.planner.lisp [car cdr cadr S lisp-items]
        interpreter.planner.domain [Domain]
        interpreter.planner.search [Planner]
        interpreter.planner.plan [walk-entries alternatives-form outline-text SUB PENDING executes]
        interpreter.conniver.matcher [match :as pmatch instantiate]
        interpreter.data [Cons Symbol from-iter lisp-list equal]
        interpreter.evaluator [Interpreter]
        interpreter.paths [repo-root])

(setv DEFAULT-DOMAIN ["domains/boxes-and-rooms.lisp" "domains/thesis-floor-plan.lisp"])

(defclass Session []
  "One Lisp world with a domain loaded, and the planner working in it."
  (defn __init__ [self [domain-files None] [interp None]]
    (setv self.interp (or interp (Interpreter)))
    (setv root (repo-root))
    ;; Each domain file LOADs the lib/ files it needs, relative to itself.
    (for [f (or domain-files (lfor f DEFAULT-DOMAIN (os.path.join root f)))]
      (.load self.interp f))
    (setv self.domain (Domain self.interp)
          self.planner None
          self.protected []          ; ((cond LEVEL) ...): satisfied main goals
          self.plans [])
    (.install-primitives self)
    None)

  (defn initial [self]
    "The INITIAL context: the model of the real world."
    (.named self.interp.db "INITIAL"))

  (defn plan-goal [self goal #** kw]
    "Plan one main goal from the initial model; return (name, alternatives)."
    (.check-goal self.domain goal)
    (setv self.planner (Planner self #** kw))
    (setv alts (.plan self.planner "MG" goal (.initial self)))
    (.append self.plans #(goal alts))
    alts)

  (defn outline [self alts]
    "The thesis-format outline (a Lisp datum) of a planned goal's alternatives."
    (alternatives-form (. (get alts 0) root name) alts instantiate))

  (defn outline-text [self alts [one-line False]]
    "The outline as text: one line as the thesis prints it, or indented for people."
    (import interpreter.printer [pretty to-string])
    (outline-text (.outline self alts) (if one-line to-string pretty)))

  ;; ------------------------------------------------------------------
  ;; Lisp primitives the thesis's programs call (Figure 6-2, Appendix III)

  (defn install-primitives [self]
    "Register PROTECTED?, WHERE-IS, LINKAID and the other planner primitives."
    (setv d self.interp.defprimitive)
    (d "PROTECTED?" (fn [i c [frame None]] (.protected? self c)) #(1 2))
    (d "WHERE-IS" (fn [i box [frame None]] (.where-is self box)) #(1 2))
    (d "LINKAID" (fn [i prefix c doors atype frame aname]
                   (.linkaid self prefix c doors atype frame aname)) #(6 6))
    (d "OPEN-DOOR-X?" (fn [i room door [frame None]] (.open-door self room door)) #(2 3))
    (d "PROTECTED-NEXTTO?" (fn [i box] (.protected-nextto? self box)) #(1 1))
    (d "DOMINATED?" (fn [i c frame] (.dominated? self c)) #(2 2))
    (d "FIRST-ACTION?" (fn [i frame] (.first-action? self)) #(1 1))
    (d "PLANNING-PHASE" (fn [i] (S (if self.planner self.planner.phase "MAINGOAL"))) #(0 0)))

  (defn protected? [self c]
    "(cond LEVEL) when c is protected in the planning environment, else NIL."
    (for [p self.protected]
      (when (equal (car p) c) (return p)))
    None)

  (defn protected-nextto? [self box]
    "A protected NEXTTO condition naming box, or NIL."
    (for [p self.protected]
      (setv c (car p))
      (when (and (= (car c) "NEXTTO") (in box (lisp-items (cdr c)))) (return p)))
    None)

  (defn where-is [self box]
    "The rooms where box is before the plan being made: the real world model's."
    (from-iter (lfor #(f b) (.interp.db.getall self (lisp-list (S "INROOM") box (S "?R")) (.initial self))
                     (get b (S "R")))))

  (defn open-door [self room door]
    "A door of room, other than door, known to be open; NIL if none."
    (for [#(f b) (.interp.db.getall self (lisp-list (S "CONNECTS") (S "?D") room (S "?")) (.initial self))]
      (setv d (get b (S "D")))
      (when (and (!= d door)
                 (.interp.db.here self (lisp-list (S "STATE") d (S "OPEN")) (.initial self)))
        (return d)))
    None)

  (defn linkaid [self prefix c doors atype frame aname]
    "Move the pending preconditions that start with prefix before the assumption, noting the LINKAID."
    (setv #(alt pcs here _) self.planner.current)
    (setv prefix (lisp-items prefix) moved [])
    (for [e pcs.entries]
      (when (and (= e.kind PENDING) (is-not e here))
        (setv ec (instantiate e.cond pcs.bindings) items (lisp-items ec))
        (when (and (>= (len items) (len prefix))
                   (all (gfor #(a b) (zip prefix items) (equal a b))))
          (.append moved e))))
    (for [e moved]
      (.remove pcs.entries e)
      (.append e.linkaids (lisp-list aname c doors)))
    (setv at (.index pcs.entries here))
    (setv (cut pcs.entries at at) moved)
    (from-iter (lfor e moved (instantiate e.cond pcs.bindings))))

  (defn first-action? [self]
    "T when no action of the plan comes before the precondition being satisfied."
    (setv #(alt pcs here _) self.planner.current)
    (for [#(p k e) (walk-entries alt.root)]
      (when (is e here) (return (S "T")))
      (when (= e.kind SUB) (return None)))
    (S "T"))

  (defn dominated? [self c]
    "T when the current operator dominates some operator that achieves c (6.4.3)."
    (setv #(alt pcs here _) self.planner.current)
    (setv own (lfor e pcs.entries :if (is-not e here)
                    (instantiate e.cond pcs.bindings)))
    (for [#(op2 mb) (.domain.operators-for self c)]
      (setv needed (lfor #(rank p) op2.preconditions :if (> rank 1) p))
      (when (.cover self needed mb own) (return (S "T"))))
    None)

  (defn cover [self needed b own]
    "True when each condition in needed is among own (or an unalterable fact), consistently."
    (when (not needed) (return True))
    (setv p (instantiate (get needed 0) b) rest (cut needed 1 None))
    (for [o own]
      (setv b2 (pmatch p o b self.interp))
      (when (and (is-not b2 None) (.cover self rest b2 own)) (return True)))
    (when (not (.domain.alterable? self p))
      (for [#(f b2) (.interp.db.getall self p (.initial self) b)]
        (when (.cover self rest b2 own) (return True))))
    False))
