;;; A planning session: one Lisp world with the library and a domain loaded, the
;;; planner's Lisp primitives, and the plans made so far.

(require interpreter.planner.lisp [lq])
(import os
        interpreter.planner.lisp [car cdr cadr S lisp-items]
        interpreter.planner.domain [Domain]
        interpreter.planner.policy [Policy]
        interpreter.planner.trace [Trace]
        interpreter.planner.hierarchical_planner [Planner]
        interpreter.planner.unknown_tester [UnknownTester]
        interpreter.planner.plan [walk-entries alternatives-form outline-text SUB PENDING executes]
        interpreter.conniver.matcher [match :as pmatch instantiate is-var]
        interpreter.conniver.contexts [item-key]
        interpreter.lisp.data [Cons Symbol from-iter lisp-list equal]
        interpreter.conniver [Interpreter]
        interpreter.lisp.printer [show]
        interpreter.lisp.errors [LispRuntimeError]
        interpreter.lisp.builtins.lists [_elements :as -elements]
        interpreter.lisp.paths [repo-root]
        interpreter.lisp.printer [pretty to-string])

(setv DEFAULT-DOMAIN ["domains/boxes-and-rooms.lisp" "domains/thesis-floor-plan.lisp"])

;; The default search limits of one planning, set for the thesis's floor plan; a
;; floor plan with more places has them scaled (Session.scaled, the policy's
;; limit_places).
(setv STEP-LIMIT 20000 SECONDS-LIMIT 60.0)

(defn -lisp-error [message]
  "A run-time error the evaluator positions at the calling form."
  (setv err (LispRuntimeError message))
  (setv err.named False)
  err)

(defn -frame-arg [interp name frame]
  "A Lisp error unless frame is NIL or a frame (its name)."
  (when (and (is-not frame None) (is (.get interp.db.frames frame) None))
    (raise (-lisp-error f"{name}: {(show frame)} is not a frame"))))

(defn -list-arg [name x]
  "A Lisp error unless x is a proper list (NIL included)."
  (-elements name x))

(defclass Session []
  "One Lisp world with a domain loaded, and the planner working in it."
  (defn __init__ [self [domain-files None] [interp None] [policy None] [trace None]]
    (setv self.interp (or interp (Interpreter))
          self.policy (or policy (Policy))   ; what the system does beyond the thesis
          self.trace (or trace (Trace)))     ; what each component says on stderr (--trace)
    (setv root (repo-root))
    ;; Each domain file LOADs the lib/ files it needs, relative to itself.
    (for [f (or domain-files (lfor f DEFAULT-DOMAIN (os.path.join root f)))]
      (.load self.interp f))
    (setv self.domain (Domain self.interp)
          self.unknown-tester (UnknownTester self.interp.db)
          self.planner None
          self.planning-seconds 0.0  ; CPU time spent searching for plans
          self.max-seconds None      ; a CPU limit for each planning, if any (--max-seconds)
          self.learned (set)         ; facts learned by looking or acting: REAL-PRESENT
          self.protected []          ; ((cond LEVEL) ...): satisfied main goals
          self.plans []
          self.-negations #(None {})  ; (stamp of INITIAL, negations by predicate)
          self.-dominated #(None {})  ; (stamp of INITIAL, DOMINATED?'s answers in it)
          self.limits-reached 0      ; plannings stopped by their step or CPU limit
          self.-places None          ; how many places the initial model declares, counted on first use
          self.-robot-pattern None)   ; #(the agent's place fact with ?PLACE), made on first use
    (.install-primitives self)
    None)

  (defn initial [self]
    "The INITIAL context: the model of the real world."
    (.named self.interp.db "INITIAL"))

  (defn places [self]
    "How many places (the domain's PLACE facts) the initial model declares."
    ;; Counted once: a run learns door states and where things are, not new places.
    (when (is self.-places None)
      (setv place-of self.domain.vocabulary.place-of
            self.-places (len (sfor f (.facts (.initial self)) :setv p (place-of f) :if (is-not p None) p))))
    self.-places)

  (defn scaled [self limit]
    "A search limit set for the thesis's floor plan, scaled by the places this one declares (never below limit)."
    ;; A breadth-first search for a route grows with the rooms it may pass; a limit
    ;; meant for 14 rooms cuts a 500-room floor plan's searches short.
    (setv per self.policy.limit-places)
    (if (and per (> (.places self) per))
        ((type limit) (* limit (/ (.places self) per)))
        limit))

  (defn default-steps [self]
    "The step limit of a planning when none is given: STEP-LIMIT, scaled."
    (.scaled self STEP-LIMIT))

  (defn default-seconds [self]
    "The CPU-seconds limit of a planning when none is given: SECONDS-LIMIT, scaled."
    (.scaled self SECONDS-LIMIT))

  (defn plan-goal [self goal #** kw]
    "Plan one main goal from the initial model; return (name, alternatives)."
    (.check-goal self.domain goal)
    (setv self.planner (Planner self #** kw))
    (setv alts (.plan self.planner "MG" goal (.initial self)))
    (.append self.plans #(goal alts))
    alts)

  ;; ------------------------------------------------------------------
  ;; The model of the real world (INITIAL): what the robot knows now

  (defn known [self c]
    "TRUE, FALSE or UNKNOWN: what the real-world model says of condition c."
    (setv initial (.initial self))
    (when (.interp.db.here-item self c initial) (return "TRUE"))
    (when (.known-false? self c) (return "FALSE"))
    (if (. (.unknown-test self c) missing) "UNKNOWN" "FALSE"))

  (defn known-false? [self c]
    "True when the real-world model holds (NOT p) for a pattern p that c matches."
    (setv head (if (isinstance c Cons) c.car None)
          index (.negations self))
    ;; Only the patterns with c's predicate, or with none, can match: skip the matcher.
    (for [p (if (is head None) (.get index None []) (+ (.get index head []) (.get index None [])))]
      (when (is-not (pmatch p c {} self.interp) None) (return True)))
    False)

  (defn negations [self]
    "The p of each (NOT p) in the real-world model, by p's constant predicate (None: any)."
    ;; Kept until the model changes: the planner asks this of every condition it tests.
    (setv initial (.initial self) stamp (.stamp initial))
    (when (= (get self.-negations 0) stamp) (return (get self.-negations 1)))
    (setv index {})
    (for [f (.candidates initial (S "NOT"))]
      (when (not (and (isinstance f.cdr Cons) (is f.cdr.cdr None))) (continue))
      (setv p f.cdr.car
            head (if (isinstance p Cons) p.car None))
      (.append (.setdefault index (if (and (isinstance head Symbol) (not (is-var head))) head None) [])
               p))
    (setv self.-negations #(stamp index))
    index)

  (defn unknown-test [self c [present None]]
    "The UNKNOWN-TESTER's verdict on c in the real-world model, outside planning (an UnknownTest)."
    (.test self.unknown-tester c None (or present (.initial self))))

  (defn learn [self fact]
    "Make fact true in the real-world model (and forget that it was false)."
    (setv initial (.initial self))
    (.remove initial (lisp-list (S "NOT") fact))
    (.add self.learned fact)
    (.add initial fact))

  (defn unlearn [self fact]
    "Make fact false in the real-world model."
    (setv initial (.initial self))
    (.remove initial fact)
    (.add initial (lisp-list (S "NOT") fact)))

  (defn unlearn-pattern [self pattern]
    "Make every fact matching pattern false: the robot's own action deleted them all."
    (setv initial (.initial self))
    (for [#(f _) (.interp.db.getall self pattern initial)]
      (.remove initial f))
    (.add initial (lisp-list (S "NOT") pattern)))

  ;; The agent and its place are the domain's declared words (docs/domains.md, AGENT):
  ;; the methods keep the planner's word, the robot.

  (defn robot-room [self]
    "The place the domain's agent is at, by the real-world model; None if the model places it nowhere."
    ;; The pattern is made once: the EXECUTOR and the Observer ask this at every step.
    (when (is self.-robot-pattern None)
      (setv self.-robot-pattern #((.robot-in self (S "?PLACE")))))
    (setv c (get self.-robot-pattern 0))
    (when (is c None) (return None))
    (setv hits (.interp.db.getall self c (.initial self)))
    (when hits (get (get (get hits 0) 1) (S "PLACE"))))

  (defn robot-in [self room]
    "The condition that puts the agent at room, as the domain declares it; None if it declares no agent."
    (.domain.vocabulary.agent-at self room))

  (defn robot-at? [self c rooms]
    "True when condition c puts the agent at one of rooms (names as strings)."
    (setv place (.domain.agent-place self c))
    (and (is-not place None) (in (str place) rooms)))

  (defn cgen [self prefix]
    "A new frame name from the shared counter (MG1, EX4, LINK357, ...)."
    (str (. (.interp.db.frames.cgen self prefix) name)))

  (defn protect [self c level]
    "Protect condition c at level (a satisfied main goal: MAINGOAL)."
    (.append self.protected (lisp-list c (S level))))

  (defn outline [self alts]
    "The thesis-format outline (a Lisp datum) of a planned goal's alternatives."
    (alternatives-form (. (get alts 0) root name) alts instantiate))

  (defn outline-text [self alts [one-line False]]
    "The outline as text: one line as the thesis prints it, or indented for people."
    (outline-text (.outline self alts) (if one-line to-string pretty)))

  ;; ------------------------------------------------------------------
  ;; Lisp primitives the thesis's programs call (Figure 6-2, Appendix III)

  (defn install-primitives [self]
    "Register PROTECTED?, WHERE-IS, LINKAID and the other planner primitives."
    ;; Those that read facts of the domain (WHERE-IS, PASSABLE-CONNECTION?) find them by its
    ;; declaration; the thesis's boxes-only ones are Lisp in domains/boxes-and-rooms.lisp.
    ;; Each checks its arguments first (-frame-arg, -list-arg) and those that work on the
    ;; condition being satisfied ask for it with -current: called from a domain's Lisp at
    ;; the wrong time or with the wrong data, they give a Lisp error, not a Python one.
    (setv d self.interp.defprimitive)
    (d "PROTECTED?" (fn [i c [frame None]] (-frame-arg i "PROTECTED?" frame) (.protected? self c)) #(1 2))
    (d "WHERE-IS" (fn [i box [frame None]] (-frame-arg i "WHERE-IS" frame) (.where-is self box)) #(1 2))
    (d "LINKAID" (fn [i prefix c doors atype frame aname]
                   (-list-arg "LINKAID" prefix) (-list-arg "LINKAID" doors) (-frame-arg i "LINKAID" frame)
                   (.current self "LINKAID")
                   (.linkaid self prefix c doors atype frame aname)) #(6 6))
    (d "PASSABLE-CONNECTION?" (fn [i place via [frame None]] (-frame-arg i "PASSABLE-CONNECTION?" frame)
                                (.passable-connection self place via)) #(2 3))
    (d "PROTECTIONS" (fn [i] (from-iter self.protected)) #(0 0))
    (d "DOMINATED?" (fn [i c frame] (-frame-arg i "DOMINATED?" frame) (.current self "DOMINATED?")
                      (.dominated? self c)) #(2 2))
    (d "FIRST-ACTION?" (fn [i frame] (-frame-arg i "FIRST-ACTION?" frame) (.current self "FIRST-ACTION?")
                         (.first-action? self)) #(1 1))
    (d "KNOWN-FALSE?" (fn [i c] (if (.known-false? self c) (S "T") None)) #(1 1))
    (d "PLANNING-PHASE" (fn [i] (S (if self.planner self.planner.phase "MAINGOAL"))) #(0 0)))

  (defn current [self name]
    "The (alternative pcs entry world) being satisfied; a Lisp error for `name` when no planning is at one."
    (setv planner self.planner)
    (when (or (is planner None) (not planner.searching) (is planner.current None))
      (raise (-lisp-error f"{name} works only while a plan is being made (in an operator's or assumption's program)")))
    planner.current)

  (defn protected? [self c]
    "(cond LEVEL) when c is protected in the planning environment, else NIL."
    (for [p self.protected]
      (when (equal (car p) c) (return p)))
    None)

  (defn where-is [self thing]
    "The places where thing is before the plan being made, by the real-world model's place facts."
    (setv c (.domain.vocabulary.thing-at self thing (S "?PLACE")))
    (when (is c None) (return None))
    (from-iter (lfor #(f b) (.interp.db.getall self c (.initial self)) (get b (S "PLACE")))))

  (defn passable-connection [self place via]
    "A connection of place, other than via, that the real-world model says can be passed; NIL if none."
    (setv vocab self.domain.vocabulary initial (.initial self))
    (for [d (.of vocab "CONNECTION")]
      (setv pattern (instantiate d.pattern {(S "FROM") place}))
      (for [#(f b) (.interp.db.getall self pattern initial)]
        (setv other (get b (S "VIA")) fact (.passable-fact vocab other))
        (when (and (!= other via) (is-not fact None) (.interp.db.here-item self fact initial))
          (return other))))
    None)

  (defn linkaid [self prefix c doors atype frame aname]
    "Move the pending preconditions that start with prefix before the assumption, noting the LINKAID."
    (setv step self.planner.current pcs step.pcs here step.entry)
    (setv prefix (lisp-items prefix) moved [])
    ;; Only entries after the assumption move: an earlier tag already put them
    ;; before it, and "this system finds the first tag" (6.5).
    (setv at (.index pcs.entries here))
    (for [#(k e) (enumerate pcs.entries)]
      (when (and (= e.kind PENDING) (!= k at))
        (setv ec (instantiate e.cond pcs.bindings) items (lisp-items ec))
        (when (and (>= (len items) (len prefix))
                   (all (gfor #(a b) (zip prefix items) (equal a b))))
          ;; Every such entry carries the tag, as (6-19) shows M2 beside M1.
          (.append e.linkaids (lisp-list aname c doors))
          (when (> k at) (.append moved e)))))
    (for [e moved]
      (.remove pcs.entries e))
    (setv at (.index pcs.entries here))
    (setv (cut pcs.entries at at) moved)
    (from-iter (lfor e moved (instantiate e.cond pcs.bindings))))

  (defn first-action? [self]
    "T when no action of the plan comes before the precondition being satisfied."
    (setv step self.planner.current here step.entry)
    (for [#(p k e) (walk-entries step.alt.root)]
      (when (is e here) (return (S "T")))
      (when (= e.kind SUB) (return None)))
    (S "T"))

  (defn dominated? [self c]
    "(T pending...) when the current operator dominates one that achieves c (6.4.3), else NIL."
    ;; The pending conditions listed are those of the cover still to be planned:
    ;; the assumption rests on them, so they are planned before it (6.5, tag M2).
    (setv step self.planner.current pcs step.pcs here step.entry)
    (setv own (lfor e pcs.entries :if (is-not e here)
                    #((instantiate e.cond pcs.bindings) e)))
    ;; The answer rests on c, the other entries (as written, and which are still
    ;; pending) and the model's unalterable facts: kept while the model is unchanged,
    ;; for every planning: alternatives reach the same operator's frame for the same
    ;; door or room often, and the LINKER's look-ahead plannings plan alike again.
    ;; Keyed by item-key: tuples hash and compare in C, Cons cells walk in Python.
    (setv key #((item-key c) (tuple (gfor #(oc e) own #((item-key oc) (= e.kind PENDING)))))
          stamp (.stamp (.initial self)))
    (when (!= (get self.-dominated 0) stamp) (setv self.-dominated #(stamp {})))
    (setv memo (get self.-dominated 1))
    (when (in key memo) (return (get memo key)))
    (setv (get memo key) (.dominated-by self c own))
    (get memo key))

  (defn dominated-by [self c own]
    "(T pending...) when the frame whose other entries are own dominates an operator that achieves c, else NIL."
    ;; The entries by predicate: a condition is matched only against its own kind.
    (setv by-head {})
    (for [#(oc e) own]
      (.append (.setdefault by-head (if (isinstance oc Cons) (car oc) None) []) #(oc e)))
    (for [#(op2 mb) (.domain.operators-for self c)]
      (setv needed (lfor #(rank p) op2.preconditions :if (> rank 1) p))
      ;; A needed condition of a predicate no other entry has, and that no model fact can
      ;; meet (always alterable), is met by no cover: the search is not made.
      (when (any (gfor p needed
                       :setv head (if (isinstance p Cons) (car p) None)
                       (and (isinstance head Symbol) (not (is-var head)) (not-in head by-head)
                            (.domain.always-alterable? self head))))
        (continue))
      (setv used (.cover self needed mb own by-head))
      (when (is-not used None)
        (return (from-iter (+ [(S "T")]
                              (lfor #(oc e) used :if (= e.kind PENDING) oc))))))
    None)

  (defn cover [self needed b own [by-head None]]
    "The (cond entry) pairs of own that meet each condition in needed consistently, or None."
    ;; An unalterable fact of the initial model meets a condition as well.
    (when (not needed) (return []))
    (setv p (instantiate (get needed 0) b) rest (cut needed 1 None))
    ;; A condition headed by a constant can only match own entries with that head
    ;; (by-head holds them in own's order); a variable head tries them all.
    (setv head (if (isinstance p Cons) (car p) None))
    (setv candidates (if (and by-head (isinstance head Symbol) (not (is-var head)))
                         (.get by-head head [])
                         own))
    (for [#(oc e) candidates]
      (setv b2 (pmatch p oc b self.interp))
      (when (is-not b2 None)
        (setv more (.cover self rest b2 own by-head))
        (when (is-not more None) (return (+ [#(oc e)] more)))))
    (when (not (.domain.alterable? self p))
      (for [#(f b2) (.interp.db.getall self p (.initial self) b)]
        (setv more (.cover self rest b2 own by-head))
        (when (is-not more None) (return more))))
    None))
