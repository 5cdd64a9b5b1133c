;;; The HIERARCHICAL-PLANNER (chapter 6): rank passes, APPROACH-LISTs, and the
;;; breadth-first search over alternatives with backpoints (6.8).  It holds the
;;; UNKNOWN-TESTER (unknown_tester.hy) it asks when no database has a condition, and
;;; the ASSUMPTION-MAKER (assumption_maker.hy) it asks to take one as satisfied.
;;;
;;; An alternative is one whole plan tree.  Every step, each live alternative
;;; satisfies its next pending precondition (the first, in execution order, whose
;;; rank is at or above its threshold).  When in one step some alternatives satisfy
;;; their subgoal from a database or by assumption and others need an action, the
;;; latter are set aside as a backpoint (6.8.2).  When an alternative has nothing
;;; left at its threshold, the threshold is lowered, down to the phase's minimum.

(import time copy
        interpreter.planner.policy [no-such]
        collections [namedtuple]
        interpreter.planner.lisp [car cdr S lisp-items]
        interpreter.planner.plan [Entry PcsNode ExNode CondNode walk-entries first-pending executes
                                  PENDING FACT ASSUMPTION SUB SHORTCUT DEFERRED]
        interpreter.planner.unknown_tester [MISSING PROTECTED]
        interpreter.planner.assumption_maker [AssumptionMaker]
        interpreter.planner.shortcut_generator [add-shortcuts]
        interpreter.conniver.matcher [match :as pmatch instantiate has-vars is-ground constant-heads other-predicate UNBOUND]
        interpreter.planner.domain [method-error]
        interpreter.conniver.contexts [Context]
        interpreter.lisp.data [Symbol Cons from-iter equal]
        interpreter.lisp.errors [PlanningError]
        interpreter.lisp.printer [to-string])

(setv -POSSIBILITIES (S "POSSIBILITIES") -FRAME (S "FRAME") -PRESENT (S "PRESENT")
      -CONDITION (S "CONDITION"))

(defclass LocalWorld [(namedtuple "LocalWorld" #("ctx" "added"))]
  "The world at a point of a plan (6.9.2): its context, and the facts the plan added to it."
  (setv __slots__ #()))

(defclass StepAt [(namedtuple "StepAt" #("alt" "pcs" "entry" "world"))]
  "Where a search step is: the alternative, the PCS frame, the entry being satisfied, the local world's context."
  ;; A tuple as well: the session's primitives take it apart as (alt pcs entry world).
  (setv __slots__ #()))

(defclass WorldAt [(namedtuple "WorldAt" #("pcs" "entry" "bindings" "local" "stamp" "world_stamp"))]
  "The local world of an alternative's last step, and what it was made from (carry-world)."
  ;; bindings: pcs's then; stamp, world-stamp: its context's and the planning world's then
  (setv __slots__ #()))

(defclass Alternative []
  "One candidate plan for a goal: its tree, its rank threshold and its unknown-failures."
  (defn __init__ [self root threshold]
    ;; expanded: the conditions this plan or its ancestors planned by an action
    ;; world-at: the local world of its last search step (Planner.local-world)
    ;; deferred: #(PCS-name index) of its DEFERRED entry, whose sub-plans are made
    ;; when the search takes it up (Planner.expand); None when it has none
    ;; model: #(context labels) of the intermediate model it is planned in, when a
    ;; search plans in several (6.8.1); None: the planner's world and labels
    ;; possible: #(PCS-name index hits) of the database possibilities a backpoint set
    ;; aside at that entry, to be taken up when the search resumes it; None if none
    (setv self.root root self.threshold threshold self.failures [] self.expanded #{}
          self.world-at None self.deferred None self.model None self.possible None))
  (defn clone [self [pcs None]]
    "A copy that can go its own way; given pcs, a PCS frame of the plan, #(the copy, pcs's copy in it)."
    ;; Its last step's local world goes with it, a copy on the copied frames, so that
    ;; its next step's world is carried on from there as the original's would be,
    ;; not replayed from the root of a plan as long as the route.
    (setv at self.world-at
          world (when (and at (= (.stamp at.local.ctx) at.stamp)) [at.pcs at.entry None None])
          frame [pcs None None None]
          track (lfor t [world frame] :if (and t (is-not (get t 0) None)) t))
    (setv a (Alternative (.clone self.root track) self.threshold))
    (setv a.failures (list self.failures) a.expanded (set self.expanded) a.deferred self.deferred
          a.model self.model a.possible self.possible)
    (when (and world (is-not (get world 2) None))
      (setv ctx (Context (+ [(.copy (get at.local.ctx.layers 0))] (cut at.local.ctx.layers 1 None))))
      (setv a.world-at (WorldAt (get world 2) (get world 3) at.bindings
                                (LocalWorld ctx (set at.local.added)) (.stamp ctx) at.world-stamp)))
    (if (is pcs None) a #(a (get frame 2))))
  (defn operators [self]
    "How many operators the plan has, a deferred one counted."
    (+ (len (executes self.root)) (if (is self.deferred None) 0 1))))

(defclass UnknownFailure []
  "A path that failed only for missing information (6.7): kept for shortcuts."
  (defn __init__ [self cond env pcs-name goal op bindings [pcs None]]
    ;; pcs: the PCS frame as it was when the precondition failed, its planning
    ;; environment "still useful and ... maintained" (6.7) for a shortcut to go on
    ;; with; None when there is none to go on with
    (setv self.cond cond self.env env self.pcs-name pcs-name self.goal goal self.op op
          self.bindings bindings self.pcs pcs)))

(defclass SearchGroup []
  "The search for one goal: its live alternatives, its backpoints, its completions."
  (defn __init__ [self live]
    ;; expanded: condition -> the fewest operators a plan had when it planned it by an action
    ;; bound: the most operators a plan of this search may have (None: no bound)
    (setv self.live live self.backpoints [] self.done [] self.finished False self.expanded {}
          self.bound None)
    None))

(defclass PlannerOptionError [TypeError]
  "A Planner option that does not exist.")

(defclass Option []
  "One option of a planning: its name, its default, what it is."
  (setv __slots__ #("name" "default" "doc" "from_session"))
  (defn __init__ [self name default doc [from-session None]]
    ;; from-session: where the default is the session's (a function of it); a list or
    ;; dict default is copied for each planner
    (setv self.name name self.default default self.doc doc self.from-session from-session)
    None))

;; Three are not in the thesis: hypothesize makes a plan not to execute, only to read
;; which unknown facts the shortest plan would rest on (where to go and look);
;; transpose_after keeps a floor plan with cycles from being reached by exponentially
;; many routes, while a small search keeps every route as the thesis's does; shorten
;; takes up the routes the backpoints set aside (policy.hy: transpose_after,
;; backpoint_shortening).
(setv OPTIONS
  #((Option "min_rank" 2 "the lowest rank threshold the search lowers to (6.1)")
    (Option "max_steps" 20000 "the most search steps one planning may take (the session's default-steps)" (fn [s] (.default-steps s)))
    (Option "max_seconds" None "a limit on one planning's CPU seconds (None: none)" (fn [s] s.max-seconds))
    (Option "phase" "MAINGOAL" "MAINGOAL, LINK, EXECUTION or SHORTCUT: the planning's part in the run")
    (Option "observe" None "called with (cond env) on a missing fact; True when it has just been observed (5.)")
    (Option "labels" {} "facts of an intermediate model (6.9.1) -> their tag, (MG132 PCS136)")
    (Option "protect" [] "((cond LEVEL) ...) held for this planning beside the session's satisfied main goals")
    (Option "ignore_protection" False "plan as if no satisfied main goal were protected (True), or only those ranked at least this")
    (Option "forbid" [] "conditions not to be assumed (a replan around a broken LINKAID, 7.3)")
    (Option "observed" [] "conditions a shortcut plan takes as seen true (6.7.2)")
    (Option "hypothesize" False "take every fact not known (nor protected) as true, a HYPOTHESIS: where to look")
    (Option "transpose_after" 500 "after this many steps, drop routes reaching a condition another has planned" (fn [s] s.policy.transpose-after))
    (Option "shorten" None "after a plan is found, search the backpoints' routes that could end this many operators shorter")))

(setv OPTION-NAMES (tuple (gfor o OPTIONS o.name)))

(defclass PlannerOptions []
  "The options of one planning (OPTIONS): the Planner's keywords, each checked, the rest defaulted."
  (setv __slots__ OPTION-NAMES)

  (defn __init__ [self session given]
    ;; given: the keywords the Planner was made with
    (for [name given]
      (when (not-in name OPTION-NAMES)
        (raise (PlannerOptionError (no-such "planner option" name OPTION-NAMES)))))
    (for [o OPTIONS]
      (setattr self o.name
               (cond (in o.name given) (get given o.name)
                     o.from-session (o.from-session session)
                     (isinstance o.default #(list dict)) (copy.copy o.default)
                     True o.default)))
    None)

  (defn __repr__ [self]
    (+ "PlannerOptions(" (.join ", " (gfor n OPTION-NAMES f"{n}={(getattr self n)!r}")) ")")))

(defclass Planner []
  "Plans a condition from a world model, hierarchically by rank."
  (defn __init__ [self session #** kw]
    ;; kw: the options (OPTIONS), as keywords: (Planner session :phase "LINK" :min_rank 2)
    (setv self.session session
          self.interp session.interp
          self.db session.interp.db
          self.domain session.domain
          self.unknown-tester session.unknown-tester
          self.options (PlannerOptions session kw)
          self.trace session.trace
          self.trace-steps False     ; True while a search writes its steps (trace level 2)
          self.current None          ; the StepAt being satisfied now
          self.searching False       ; True while search-goals runs (the Lisp primitives may use current)
          self.group None            ; the SearchGroup whose round is being taken
          self.synced-at None        ; the step (current) and PCS frame whose frame
          self.synced-pcs None       ; sync-frame last filled
          self.failures []           ; every unknown-failure met, for shortcuts and messages
          self.acted-on (set)        ; the conditions (printed) it planned by an action
          self.set-aside []          ; the alternatives left on backpoints by the last search
          self.started None          ; when this planner began searching (CPU seconds)
          self.models None           ; [#(context labels) ...] a search plans in at once (plan's models)
          self.steps 0)              ; steps taken, against max-steps
    (setv self.assumption-maker (AssumptionMaker self)))

  ;; ------------------------------------------------------------------
  ;; Entry point

  (defn plan [self kind goal world [name None] [models None]]
    "Plan goal from world (a context), or from each of models at once; return the completed alternatives, best first."
    ;; models: [#(context labels) ...], the intermediate models of an earlier plan's
    ;; subplans: "two parallel approaches will be developed ... with local planning
    ;; world models W2,1/1,1 and W2,2/1,2" (6.8.1), in one breadth-first search.
    ;; A plan is tied to a model by the first fact it takes from one model only
    ;; (by-fact); until then it is planned in the first.
    (setv self.models models self.world (if models (get models 0 0) world))
    (setv name (or name (.cgen self kind)))
    (setv roots (.roots self kind name goal))
    (when (not roots)
      (raise (PlanningError
               (if (.domain.operators-for self goal)
                   f"every operator that achieves {(.show self goal)} would undo a protected goal"
                   f"no operator can achieve {(.show self goal)}"))))
    (setv done (.search-roots self roots))
    (.shortcuts self done)
    (when (= self.options.phase "MAINGOAL") (setv done (.without-inferior self done)))
    (when (not done)
      (setv unknown (sorted (set (lfor f self.failures (.show self f.cond)))))
      (raise (PlanningError
               (+ f"no plan found for {(.show self goal)}"
                  (if unknown
                      (+ "; it depends on facts not yet known: " (.join ", " unknown))
                      "")))))
    done)

  (defn plan-many [self kind named-goals world]
    "Plan several goals from world at once, breadth first in parallel, until some are done."
    (setv self.world world)
    (setv dones (.search-goals self (lfor #(name goal) named-goals (.roots self kind name goal))
                               :first-only True))
    (for [done dones] (.shortcuts self done))
    dones)

  (defn roots [self kind name goal]
    "One plan root per operator that achieves goal."
    (lfor #(op mb) (.operators-for self goal self.world) (CondNode kind name goal (.make-ex self op mb))))

  (defn shortcuts [self done]
    "Give completed plans their shortcuts (6.7.2), in the phases that make them."
    (when (and done (in self.options.phase #("MAINGOAL" "LINK")))
      (for [alt done] (add-shortcuts self alt))))

  (defn without-inferior [self done]
    "The completed plans less those another of as many operators beats on shortcuts and their savings."
    ;; 6.8: "The system examines the number of shortcuts as well as the possible
    ;; potential savings in terms of operations by these shortcuts.  Plans which are
    ;; determined to be inferior according to these criteria are eliminated."
    (setv scores (lfor a done
                       #((len (executes a.root))
                         (len (setx cuts (lfor #(_ _ e) (walk-entries a.root) :if (= e.kind SHORTCUT) e)))
                         (sum (gfor e cuts e.saving)))))
    (setv beaten (lfor #(n k s) scores
                       (any (gfor #(n2 k2 s2) scores
                                  (and (= n2 n) (>= k2 k) (>= s2 s) (or (> k2 k) (> s2 s)))))))
    (lfor #(a b) (zip done beaten) :if (not b) a))

  (defn sub-planner [self #** kw]
    "A new planner in the same session with these options (the SHORTCUT-GENERATOR's plans)."
    (Planner self.session #** kw))

  (defn search-roots [self roots]
    "Search from these plan roots; the completed alternatives."
    (get (.search-goals self [roots]) 0))

  (defn plannable? [self kind goal world]
    "True when some plan for goal from world completes; the search ends at the first."
    ;; For a yes or no (can the robot still be linked there?) neither the rest of the
    ;; round, nor the other alternatives, nor their shortcuts are needed.
    (setv self.world world)
    (setv roots (.roots self kind (.cgen self kind) goal))
    (bool (and roots (any (.search-goals self [roots] :until-done True)))))

  (defn resume [self alts world]
    "Go on with the search from alts (alternatives a backpoint set aside) in world; the completed alternatives."
    ;; 7.3: "The information on the backpoint list can be used to isolate the
    ;; appropriate approaches": their frames are taken up again as they were.
    (setv self.world world)
    (setv done (get (.search-alternatives self [(.expand self alts)] [(lfor a alts a.root)]) 0))
    (.shortcuts self done)
    done)

  (defn search-goals [self root-lists [first-only False] [until-done False]]
    "Search for several goals at once, in lockstep (links, 7.1); each goal's completions."
    (.search-alternatives self (lfor roots root-lists (lfor r roots (Alternative r self.domain.max-rank)))
                          root-lists first-only until-done))

  (defn search-alternatives [self alt-lists root-lists [first-only False] [until-done False]]
    "Search from each list of alternatives at once, in lockstep; each list's completions."
    ;; With first-only the search ends with the round in which some goal is done:
    ;; "all of these linkages have the same number of planned operators" (7.1).
    ;; With until-done it ends with the round in which some plan completes.
    (setv groups (lfor alts alt-lists (SearchGroup alts)))
    ;; The session's Lisp primitives (LINKAID, FIRST-ACTION?, ...) work on the
    ;; planner that is running.
    (setv outer self.session.planner self.session.planner self
          was-searching self.searching self.searching True
          start (time.process-time))
    (when (is self.started None) (setv self.started start))
    (setv trace self.trace steps self.steps found None
          was-tracing self.trace-steps self.trace-steps (.on? trace 2)
          outer-lookup self.db.on-lookup)
    (when (.on? trace 1) (.say-begun self root-lists))
    (when (.on? trace 3) (setv self.db.on-lookup self.say-lookup))
    (try
      (with [(.nested trace)] (.search-rounds self groups first-only until-done))
      (setv found (sum (gfor g groups (len g.done))))
      (finally (setv self.session.planner outer self.searching was-searching
                     self.trace-steps was-tracing self.db.on-lookup outer-lookup)
               (+= self.session.planning-seconds (- (time.process-time) start))
               (when (.on? trace 1) (.say-ended self (- self.steps steps) found))))
    ;; The paths set aside are kept: a replan may resume them, and what they rest on
    ;; may still be worth seeing.  Possibilities set aside because they need a goal
    ;; above them (set-aside-loops) are not: they lead nowhere once the search is over.
    (setv self.set-aside (lfor g groups bp g.backpoints a bp :if (is a.possible None) a))
    (for [g groups] (.name-actions self g.done))
    (lfor g groups g.done))

  (defn name-actions [self alts]
    "Name the EXECUTE frames of completed plans: the last plan first, each in execution order."
    ;; As the thesis's outlines: an EXECUTE frame is named when its plan is output
    ;; (Figure 9-1's EXECUTE125-127 are its second subplan's, 128-130 its first's).
    (for [alt (reversed alts) ex (executes alt.root) :if (is ex.exec-name None)]
      (setv ex.exec-name (.cgen self "EXECUTE"))))

  (defn world-of [self alt]
    "The world alt is planned from: its model's context, or the planner's world."
    (if alt.model (get alt.model 0) self.world))

  (defn search-rounds [self groups first-only until-done]
    "Take rounds of every unfinished goal's search until they end (search-goals), then shorten."
    ;; Breadth first and "parallel": one round of every unfinished goal in turn,
    ;; so the robot meets the unknowns of all of them nearest first.
    (while (not (all (gfor g groups g.finished)))
      (for [g groups]
        (when (not g.finished) (.search-round self g)))
      (when (and first-only (any (gfor g groups (and g.finished g.done))))
        (break))
      (when (and until-done (any (gfor g groups g.done)))
        (break)))
    (when (and self.options.shorten (not first-only))
      (for [g groups] (.shorten-from-backpoints self g))))

  (defn shorten-from-backpoints [self g]
    "Search on g's set-aside alternatives that could beat its plans; keep shorter plans found."
    ;; Not in the thesis: the backpoints (6.8.2) set aside a route that needs an
    ;; action while others go on by assumption, so the plan found first may be much
    ;; longer than a route set aside early (a box pushed round a ring of doors).
    (when (not g.done) (return))
    (setv bound (- (min (gfor a g.done (len (executes a.root)))) self.options.shorten))
    (setv live (lfor bp g.backpoints a bp :if (<= (.operators a) bound) (.clone a)))
    (when (not live) (return))
    (setv nfail (len self.failures) steps self.steps max-steps self.options.max-steps
          sub (SearchGroup live))
    (setv sub.bound bound self.options.max-steps (min max-steps (+ steps (max 1000 steps))))
    (when self.trace-steps
      (.say self.trace 2 "PLANNER" f"shortening: {(len live)} routes set aside, to at most {bound} operators"))
    ;; A trial: its frames and their names are kept only with a shorter plan.
    (with [trial (.fork self.db.frames)]
      (setv sub.live (.expand self sub.live))
      (try
        (while (not sub.finished) (.search-round self sub))
        (except [err PlanningError]
          (when (is (getattr err "limit" None) None) (raise))
          ;; The trial's own bound, after a plan was found: no planning was cut short.
          (-= self.session.limits-reached 1))
        (finally (setv self.options.max-steps max-steps)))
      (when sub.done (.keep trial)))
    (if sub.done
        (setv g.done sub.done)
        ;; Nothing shorter: the search left no trace (frames, names, failures) behind.
        (setv (cut self.failures nfail None) [])))

  (defn search [self live]
    "Breadth-first search until some alternatives are complete; return those."
    (setv g (SearchGroup live))
    (while (not g.finished) (.search-round self g))
    g.done)

  (defn limit-error [self limit message]
    "The PlanningError of a search cut short; its limit (steps or seconds) says which."
    ;; Callers tell a search that ended without a plan from one stopped by a limit;
    ;; the session counts them, for the run to say so at its end.
    (+= self.session.limits-reached 1)
    (setv err (PlanningError message))
    (setv err.limit limit)
    err)

  (defn search-round [self g]
    "One breadth-first round of a goal's search; marks the group finished when it is over."
    (when (not g.live)
      (when (or g.done (not g.backpoints))
        (setv g.finished True)
        (return))
      (setv g.live (.expand self (.pop g.backpoints)))
      (when self.trace-steps
        (.say self.trace 2 "PLANNER" f"backpoint resumed, alternatives {(len g.live)}")))
    (setv results [] self.group g)
    (for [#(k alt) (enumerate g.live)]
      (+= self.steps 1)
      (when (> self.steps self.options.max-steps)
        (raise (.limit-error self "steps" f"search limit of {self.options.max-steps} steps reached")))
      ;; The CPU clock is a system call: read every 8th step, a few milliseconds apart at most.
      (when (and self.options.max-seconds (not (% self.steps 8))
                 (> (- (time.process-time) self.started) self.options.max-seconds))
        (raise (.limit-error self "seconds" f"search limit of {self.options.max-seconds} CPU seconds reached")))
      (.extend results (.step self alt k)))
    (when (is-not g.bound None)
      (setv results (lfor #(k a) results :if (<= (.operators a) g.bound) #(k a))))
    (setv db-like (lfor #(k a) results :if (in k #("db" "lowered")) a)
          actions (lfor #(k a) results :if (= k "action") a))
    (.extend g.done (lfor #(k a) results :if (= k "complete") a))
    ;; Paths that need an action while others go on from a database or by
    ;; assumption are set aside as a backpoint (6.8.2), their sub-plans not made:
    ;; "the j paths would be terminated and the nodes saved".
    (if (and actions (or db-like g.done))
        (do (.append g.backpoints actions) (setv g.live db-like)
            (when self.trace-steps
              (.say self.trace 2 "PLANNER"
                    f"backpoint: set aside {(len actions)} needing an action, going on with {(len db-like)}")))
        (setv g.live (+ db-like (.expand self actions))))
    ;; Alternatives of equal promise finish in the same round; later ones are longer.
    (when (and g.done (not g.live)) (setv g.finished True)))

  ;; ------------------------------------------------------------------
  ;; One step of one alternative

  (defn step [self alt [k 0]]
    "Satisfy the alternative's next pending precondition; return [(kind alt) ...]."
    ;; k: the alternative's place in its round (the trace's name for it)
    (setv found (.next-pending self alt))
    (when (is found None) (return (.lower-or-complete self alt k)))
    (setv #(pcs i e) found)
    (setv cond (instantiate e.cond pcs.bindings))
    (setv world (.local-world self alt pcs i e))
    ;; The Lisp programs run below see this entry and this world (LINKAID only moves
    ;; pending entries, which change no world, so the world stays valid).
    (setv self.current (StepAt alt pcs e world.ctx))
    (setv results
          (if (and self.options.observed (any (gfor o self.options.observed (equal o cond))))
              ;; A shortcut's condition: it will have been seen true when the plan runs.
              (do (.take self.assumption-maker e cond "OBSERVATION") [#("db" alt)])
              (.by-approaches self alt pcs i e cond world)))
    (when self.trace-steps (.say-step self k pcs e cond results))
    results)

  (defn lower-or-complete [self alt k]
    "An alternative with nothing pending at its threshold: lowered a rank, or complete at the phase's minimum."
    (setv lower (> alt.threshold self.options.min-rank))
    (when self.trace-steps
      (.say self.trace 2 "PLANNER"
            (if lower
                f"step {self.steps} alternative {(+ k 1)}: nothing pending at rank {alt.threshold}: lowered to {(- alt.threshold 1)}"
                f"step {self.steps} alternative {(+ k 1)}: complete, operators {(len (executes alt.root))}")))
    (if lower
        (do (-= alt.threshold 1) [#("lowered" alt)])
        [#("complete" alt)]))

  (defn by-approaches [self alt pcs i e cond world]
    "Try cond's APPROACH-LIST (6.2) in order; the step's results."
    (setv approaches (.approach-list self cond e) missing None)
    (while approaches
      (setv approach (.pop approaches 0))
      (cond
        (= approach "FACT")
        (do (setv #(results missing) (.by-fact self alt pcs i e cond world))
            (when (is-not results None) (return results))
            (when (is missing.verdict MISSING)
              ;; 6.2: no ACTION when information is missing and no assumption applies
              (setv approaches (lfor a approaches :if (!= a "ACTION") a))))
        (= approach "ASSUMPTION")
        (do (when (.assume self.assumption-maker pcs e cond missing)
              (return [#("db" alt)]))
            ;; A thing whose place is unknown: the places it may be in (SEARCH).
            (setv found (.search self.assumption-maker alt pcs i e cond missing))
            (when found (return found)))
        (= approach "ACTION")
        (when (not (has-vars cond))
          (return (.use-operators self alt pcs i e cond)))))
    (.unsatisfied self alt pcs e cond missing))

  (defn by-fact [self alt pcs i e cond world]
    "FACT: the databases, then the UNKNOWN-TESTER (and a look, when the phase observes); (results or None, verdict)."
    (setv kept alt.possible)
    (when (and kept (= (get kept 0) pcs.name) (= (get kept 1) i))
      ;; Taken up from a backpoint: the possibilities it set aside, each a new EXTENSION.
      (setv alt.possible None)
      (return #((.use-facts self alt pcs i e (get kept 2) True) None)))
    (setv hits (.model-facts self alt pcs i cond world))
    (when hits
      (return #((.use-facts self alt pcs i e (.possibilities self pcs cond (.set-aside-loops self alt pcs i hits world) world))
                None)))
    (setv missing (.unknown self cond pcs))
    (when (and (is missing.verdict MISSING) self.options.observe (self.options.observe cond missing.result))
      ;; Just observed: the answer is in the real-world model now.
      (setv hits (.model-facts self alt pcs i cond world))
      (when hits (return #((.use-facts self alt pcs i e hits) None)))
      (setv missing (.unknown self cond pcs)))
    ;; A protection violation ends the alternative: nothing is missing, nothing to assume.
    (when (is missing.verdict PROTECTED) (return #([] missing)))
    #(None missing))

  (defn unsatisfied [self alt pcs e cond missing]
    "No approach satisfied cond: a HYPOTHESIS when hypothesizing, else its unknown-failure if a fact is missing; the results."
    (when (and missing (is missing.verdict MISSING))
      (when self.options.hypothesize
        (.take self.assumption-maker e cond "HYPOTHESIS" missing.result)
        (return [#("db" alt)]))
      (setv failure (UnknownFailure cond missing.result pcs.name
                                    (.pcs-goal self alt pcs) pcs.op (dict pcs.bindings) pcs))
      (.append alt.failures failure)
      (.append self.failures failure))
    [])

  (defn approach-list [self cond e]
    "The APPROACH-LIST (6.2) of a condition in this phase."
    (cond
      (not (.domain.alterable? self cond)) ["FACT"]
      (has-vars cond) ["FACT" "ASSUMPTION"]
      True ["FACT" "ASSUMPTION" "ACTION"]))

  (defn next-pending [self alt]
    "The first pending entry, in execution order, at or above the threshold."
    (first-pending alt.root alt.threshold))

  ;; ------------------------------------------------------------------
  ;; FACT: the databases

  (defn find-facts [self cond world [labels None]]
    "Every (fact bindings label) that satisfies cond in the local world (labels: its model's, or the planning's)."
    (when (is labels None) (setv labels self.options.labels))
    ;; other: the label of a fact no model holds, which depends on cond alone: asked once.
    ;; An empty set or dict is not asked: asking hashes the fact first, a walk of its cells.
    (setv out [] other None added world.added learned self.session.learned)
    (for [#(fact b) (.db.getall self cond world.ctx)]
      (setv label (cond (and added (in fact added)) "PRESENT"
                        (and labels (in fact labels)) (get labels fact)
                        (and learned (in fact learned)) "REAL-PRESENT"
                        True (do (when (is other None)
                                   (setv other (if (and (has-vars cond) (.domain.alterable? self cond))
                                                   "REAL-PRESENT" "INITIAL")))
                                 other)))
      (.append out #(fact b label)))
    out)

  (defn model-facts [self alt pcs i cond world]
    "Every (fact bindings label model) for cond: model is the one of the search's models it holds in alone, else None."
    ;; 6.8.1: "satisfying a precondition leads to an inspection of W1,1 and W1,2.  If
    ;; the precondition is satisfied in two different ways (one for each subplan), two
    ;; parallel approaches will be developed".  A fact alike in every model ties the
    ;; plan to none.
    (when (or (is-not alt.model None) (not self.models))
      (return (lfor #(f b l) (.find-facts self cond world (when alt.model (get alt.model 1)))
                    #(f b l None))))
    (setv per (lfor #(k m) (enumerate self.models)
                    (.find-facts self cond
                                 (if (= k 0) world (.world-in self alt pcs i (get m 0)))
                                 (get m 1)))
          key (fn [h] #((.show self (get h 0)) (.show self (get h 2))))
          keys (lfor hits per (set (map key hits)))
          common (set.intersection #* keys))
    (+ (lfor #(f b l) (get per 0) :if (in (key #(f b l)) common) #(f b l None))
       (lfor #(m hits) (zip self.models per) #(f b l) hits :if (not-in (key #(f b l)) common)
             #(f b l m))))

  (defn possibilities [self pcs cond hits world]
    "The hits less those the domain's POSSIBILITIES methods eliminate (6.8.3)."
    ;; 6.8.3: "For each precondition, multiple approaches would first be manifest on a
    ;; POSSIBILITIES-LIST.  When these lists indicate that more than one possibility
    ;; has been determined, procedures are invoked which can inspect the planning
    ;; environment and world models to eliminate entries from the POSSIBILITIES-LIST.
    ;; These procedures are, of course, dependent upon the domain."  A method filed
    ;; under POSSIBILITIES, pattern-invoked by the precondition, runs with FRAME,
    ;; PRESENT (the local world), CONDITION and POSSIBILITIES (the facts found) bound,
    ;; and gives the facts to go on with.
    (when (< (len hits) 2) (return hits))
    (for [#(m mb) (.db.matching-methods self -POSSIBILITIES cond {})]
      (.sync-frame self pcs)
      (setv facts (from-iter (lfor h hits (get h 0)))
            kept (.db.run-method self m mb {-FRAME (S pcs.name) -PRESENT world.ctx
                                               -CONDITION cond -POSSIBILITIES facts}))
      (when (and (is-not kept None) (not (isinstance kept Cons)))
        (raise (method-error m kept "it must give a list of the facts to go on with")))
      (setv kept (lisp-items kept)
            hits (lfor h hits :if (any (gfor f kept (equal f (get h 0)))) h))
      (when (< (len hits) 2) (break)))
    hits)

  (defn set-aside-loops [self alt pcs i hits world]
    "The hits to go on with: those that loop (looping?) are set aside as a backpoint while others remain."
    ;; 6.8.2: "certain possibilities are eliminated, not because of any failure, but
    ;; because there are more promising approaches available.  In order to maintain
    ;; the information about eliminated paths, a backpoint is formed associated with
    ;; the choice point."  Their frames are made if the search takes them up again.
    (when (< (len hits) 2) (return hits))
    (setv goals (.goal-chain self alt pcs)
          loops (lfor h hits (.looping? self pcs i h world goals))
          rest (lfor #(h l) (zip hits loops) :if (not l) h))
    (when (or (= (len rest) (len hits)) (not rest)) (return hits))
    (setv c (.clone alt))
    (setv c.possible #(pcs.name i (lfor #(h l) (zip hits loops) :if l h)))
    (.append self.group.backpoints [c])
    (when self.trace-steps
      (.say self.trace 2 "PLANNER"
            f"backpoint: set aside {(- (len hits) (len rest))} possibilities of {pcs.name} that need a goal above it"))
    rest)

  (defn looping? [self pcs i hit world goals]
    "True when, hit taken, a later precondition of pcs is one of goals (those above it) that neither holds in world nor is missing."
    ;; The plan would need that goal inside itself, as a box pushed out of the room a
    ;; goal above wants it in only to be pushed back: no operator is applied to a goal
    ;; above it (ancestor-goal?).  A goal about which information is missing (a box
    ;; whose room is unknown) would end in an unknown-failure worth having (6.7).
    (setv binds (| pcs.bindings (.bare-bindings self (get hit 1)))
          heads (constant-heads goals))
    (for [x (cut pcs.entries (+ i 1) None)]
      (when (!= x.kind PENDING) (continue))
      ;; A condition whose predicate no goal has can equal none: not instantiated.
      (when (other-predicate x.cond heads) (continue))
      (setv c (instantiate x.cond binds))
      ;; A list's `in` is EQUAL's test (Cons.__eq__), without a generator.
      (when (and (in c goals) (not (has-vars c))
                 (not (.db.getall self c world.ctx))
                 (is-not (. (.unknown self c pcs) verdict) MISSING))
        (return True)))
    False)

  (defn use-facts [self alt pcs i e hits [fresh False]]
    "Satisfy entry i by the first hit; each further hit becomes an EXTENSION (6.6.3); with fresh, the first as well."
    ;; fresh: hits a backpoint set aside, whose PCS frame's name the alternative that
    ;; went on has kept
    (setv results [])
    (for [#(k #(fact b label model)) (enumerate hits)]
      (if (= k 0)
          (setv target alt tpcs pcs)
          (setv #(target tpcs) (.clone alt pcs)))
      (when (or fresh (> k 0)) (setv tpcs.name (.cgen self "PCS")))
      (when (is-not model None) (setv target.model model target.world-at None))
      (.update tpcs.bindings (.bare-bindings self b))
      (setv te (get tpcs.entries i))
      (setv te.kind FACT te.cond fact te.db (if (isinstance label str) (S label) label)
            te.name (.cgen self "G"))
      (.append results #("db" target)))
    results)

  (defn unknown [self cond pcs]
    "The UNKNOWN-TESTER's verdict (6.3) on cond, a precondition of pcs, in this step's world."
    (setv verdict (.test self.unknown-tester cond (S pcs.name) self.current.world (fn [] (.sync-frame self pcs))))
    (when self.trace-steps
      (.say self.trace 2 "UNKNOWN"
            (+ f"{(.show self cond)} in {pcs.name}: {verdict.verdict}"
               (if (is verdict.result None) "" f" {(.show self verdict.result)}"))))
    verdict)

  ;; ------------------------------------------------------------------
  ;; ACTION: operators

  (defn use-operators [self alt pcs i e cond]
    "Mark entry i to be satisfied by the relevant operators (their sub-plans made by expand)."
    (when (.ancestor-goal? self alt pcs cond) (return []))
    (when (.transposed? self alt cond) (return []))
    (setv ops (.operators-for self cond self.current.world))
    (when (not ops) (return []))
    (setv e.kind DEFERRED e.cond cond e.ops ops alt.deferred #(pcs.name i))
    [#("action" alt)])

  (defn expand [self alts]
    "The alternatives with each DEFERRED entry made a sub-plan, one alternative per operator."
    ;; The frames of an action are made when the search goes on with it, not when a
    ;; backpoint sets it aside (6.8.2).
    (setv out [])
    (for [alt alts]
      (when (is alt.deferred None) (.append out alt) (continue))
      (setv #(name i) alt.deferred alt.deferred None
            pcs (.find-pcs self alt name)
            ops (. (get pcs.entries i) ops)
            targets (+ [#(alt pcs)] (lfor _ (cut ops 1 None) (.clone alt pcs))))
      (for [#(#(target tpcs) #(op mb)) (zip targets ops)]
        (setv te (get tpcs.entries i))
        (setv te.kind SUB te.ops None
              te.sub (CondNode "PC" (.cgen self "PC") te.cond (.make-ex self op mb)))
        (.append out target)))
    out)

  (defn transposed? [self alt cond]
    "True when another plan of this search planned cond by an action with no more operators so far."
    ;; Not in the thesis: two routes that reach the same condition go on alike from
    ;; there, so the search keeps the first and shortest; without this the rooms of
    ;; a floor plan with cycles are reached by exponentially many routes.  A plan
    ;; needing cond again itself (its own lineage planned it) is not dropped.
    (setv key (.show self cond) n (len (executes alt.root)) g self.group)
    (.add self.acted-on key)
    (when (in key alt.expanded) (return False))
    (setv before (.get g.expanded key))
    (setv after self.options.transpose-after)
    (when (and (is-not before None) (<= before n) (is-not after None) (> self.steps after)) (return True))
    (when (or (is before None) (< n before)) (setv (get g.expanded key) n))
    (.add alt.expanded key)
    False)

  (defn operators-for [self cond [world None]]
    "The operators that achieve cond without undoing a protected condition (that holds in world)."
    (.in-action-order self
      (lfor #(op mb) (.domain.operators-for self cond) :if (not (.violates? self op mb world)) #(op mb))))

  (defn in-action-order [self ops]
    "ops, the instances of one action in the order of their printed actions, the actions in the domain's order."
    ;; Two methods may give one action for a goal's two argument orders (Appendix II's
    ;; TO-NBB-1 and TO-NBB-2); which is first must not depend on how the goal was
    ;; typed: Examples I and II, given (NEXTTO BOX4 BOX2) and (NEXTTO BOX2 BOX4), make
    ;; the same subplans (PCS136 and PCS139) and the same first links.
    (setv head (fn [op] (str (if (isinstance op.action Cons) (car op.action) op.name)))
          firsts {})
    (for [#(k #(op _)) (enumerate ops)] (.setdefault firsts (head op) k))
    (sorted ops :key (fn [x] #((get firsts (head (get x 0)))
                               (.show self (instantiate (. (get x 0) action) (.bare-bindings self (get x 1))))))))

  (defn violates? [self op mb [world None]]
    "True when op (bound by mb) deletes a protected condition it does not add back."
    ;; A satisfied main goal that no longer holds where the operator would be applied
    ;; (it is being planned for again) cannot be undone; the goals planned before this
    ;; one in its class are held wherever they are (their plans have not run yet).
    (setv held (+ (lfor p (.held-protections self)
                        :if (or (is world None) (.db.here-item self (car p) world)) p)
                  self.options.protect))
    ;; Nothing held, nothing to undo; the additions are made only for a deletion that matches.
    (when (not held) (return False))
    (setv adds None
          heads (constant-heads (gfor p held (car p))))
    (for [#(_ d) op.deletions]
      ;; A deletion of a predicate no held condition has matches none of them.
      (when (other-predicate d heads) (continue))
      (setv pattern (instantiate d mb))
      ;; A deletion about no particular object could match anything; only one
      ;; naming an object is held against the protections.
      (when (any (gfor x (lisp-items (cdr pattern))
                       (and (isinstance x Symbol) (not (.startswith x "?")))))
        (for [p held]
          (setv c (car p))
          (when (is-not (pmatch pattern c {} self.interp) None)
            (when (is adds None) (setv adds (lfor #(_ a) op.additions (instantiate a mb))))
            (when (not (any (gfor a adds (equal a c))))
              (return True))))))
    False)

  (defn held-protections [self]
    "The satisfied main goals' protections this planning holds (ignore-protection: all, or a rank)."
    (setv ip self.options.ignore-protection)
    (cond (is ip True) []
          (or (is ip False) (is ip None)) self.session.protected
          True (lfor p self.session.protected :if (>= (.domain.rank self (car p)) ip) p)))

  (defn make-ex [self op mb]
    "A new EXECUTE frame with its PCS frame, every precondition pending."
    (setv entries (lfor #(rank c) op.preconditions (Entry PENDING rank c)))
    (ExNode (.cgen self "EX") None op
            (PcsNode (.cgen self "PCS") op (.bare-bindings self mb) entries)))

  (defn ancestor-goal? [self alt pcs cond]
    "True when cond is already a goal above pcs (planning it again would loop)."
    (for [g (.goal-chain self alt pcs)]
      (when (equal g cond) (return True)))
    False)

  ;; ------------------------------------------------------------------
  ;; World models (6.9.2): the local world at a point of a plan

  (defn local-world [self alt pcs i [e None]]
    "The LocalWorld just before entry i of pcs."
    ;; e: the entry at i, for a search step; the world is then kept on the alternative
    ;; and the next step's carried on from it where it can be (carry-world).
    (setv w (when e (.carry-world self alt pcs i)))
    (when (is w None) (setv w (.world-in self alt pcs i (.world-of self alt))))
    (when e
      (setv alt.world-at (WorldAt pcs e (dict pcs.bindings) w (.stamp w.ctx) (.stamp (.world-of self alt)))))
    w)

  (defn world-in [self alt pcs i base]
    "The LocalWorld just before entry i of pcs, alt's plan replayed on the context base."
    (setv ctx (.push base) added (set))
    (.replay self alt.root ctx added pcs i)
    (LocalWorld ctx added))

  (defn carry-world [self alt pcs i]
    "The world before entry i of pcs carried on from the one the alternative's last step had, or None."
    ;; Exactly what replay gives when only that step's entry (and its frame's
    ;; bindings) changed the plan before i: i is later in the same frame, in the new
    ;; subplan that satisfied the entry, or later in a frame above, the step's frame
    ;; and those between complete before it.  Anything else, or a world or context
    ;; changed meanwhile (an observation, a Lisp program), is replayed from the root.
    (setv at alt.world-at)
    (when (is at None) (return None))
    (setv p at.pcs e at.entry #(ctx added) at.local up None)
    (when (or (!= (.stamp ctx) at.stamp) (!= (.stamp (.world-of self alt)) at.world-stamp)) (return None))
    (setv j (next (gfor #(k x) (enumerate p.entries) :if (is x e) k) None))
    (cond (is j None) (return None)
          (and (is pcs p) (< j i)) (setv start j)
          (and (= e.kind SUB) (is pcs e.sub.ex.pcs)) (setv start 0)
          True (do (setv up (.frames-above self alt.root p pcs i))
                   (when (is up None) (return None))))
    ;; New bindings of e's frame may make an earlier assumption of it ground.
    (when (and (!= p.bindings at.bindings)
               (any (gfor x (cut p.entries 0 j) (= x.kind ASSUMPTION))))
      (return None))
    (when (is up None)
      (.replay-entries self pcs start i ctx added)
      (return (LocalWorld ctx added)))
    ;; The rest of each frame from p's up, and its action, then pcs's entries up to i.
    (setv from j)
    (for [#(node k) up]
      (.replay-entries self node.ex.pcs from (len node.ex.pcs.entries) ctx added)
      (.apply-effects self node.ex ctx added)
      (setv from (+ k 1)))
    (.replay-entries self pcs from i ctx added)
    (LocalWorld ctx added))

  (defn frames-above [self root p pcs i]
    "[#(node k) ...]: the plan nodes from p's up to below pcs's, each with the index of its entry in the frame above; None unless pcs is above p and i after p's subplan."
    (setv path (.path-to self root p))
    (when (is path None) (return None))
    (setv n (next (gfor #(n #(node _)) (enumerate path) :if (is node.ex.pcs pcs) n) None))
    (when (or (is n None) (= n (- (len path) 1)) (>= (get path n 1) i)) (return None))
    ;; Each node's k is the index, in the frame above it, of the entry it is the subplan of.
    (lfor m (range (- (len path) 1) n -1) #((get path m 0) (get path (- m 1) 1))))

  (defn path-to [self node p]
    "[#(node k) ...]: the plan nodes from node down to p's, each with the index of the entry leading down (p's None); None if p is not in node's plan."
    (setv q node.ex.pcs)
    (when (is q p) (return [#(node None)]))
    (for [#(k x) (enumerate q.entries)]
      (when (= x.kind SUB)
        (setv below (.path-to self x.sub p))
        (when (is-not below None) (return (+ [#(node k)] below)))))
    None)

  (defn replay-entries [self pcs start end ctx added]
    "Apply the effects of pcs's entries start to end (not end): their subplans whole, their ground assumptions."
    (for [k (range start end)]
      (setv x (get pcs.entries k))
      (cond
        (= x.kind SUB) (.replay self x.sub ctx added None None)
        (= x.kind ASSUMPTION)
        (do (setv c (instantiate x.cond pcs.bindings))
            (when (not (has-vars c)) (.add-assumed self ctx added c))))))

  (defn replay [self node ctx added stop-pcs stop-i]
    "Apply the effects of everything before the stop point; True once it is reached."
    (setv p node.ex.pcs)
    (for [#(k e) (enumerate p.entries)]
      (when (and (is p stop-pcs) (= k stop-i)) (return True))
      (cond
        (= e.kind SUB)
        (when (.replay self e.sub ctx added stop-pcs stop-i) (return True))
        (= e.kind ASSUMPTION)
        (do (setv c (instantiate e.cond p.bindings))
            (when (not (has-vars c)) (.add-assumed self ctx added c)))))
    ;; A stop point just after the frame's last entry is before the frame's own action.
    (when (is p stop-pcs) (return True))
    (.apply-effects self node.ex ctx added)
    False)

  (defn add-assumed [self ctx added c]
    "Add an assumed fact to a local world; a value of a one-value predicate replaces the others."
    ;; The courier assumed at RB is no longer at RA, where the initial model has it.
    (setv i (.domain.one-value self (car c)) items (lisp-items c))
    (when (and (is-not i None) (< i (len items)))
      (setv (get items i) (S "?"))
      (for [#(fact _) (.db.getall self (from-iter items) ctx)]
        (when (not (equal fact c)) (.remove ctx fact) (.discard added fact))))
    (.add ctx c)
    (.add added c))

  (defn apply-effects [self ex ctx added]
    "Apply an operator's DELETION and ADDITION lists to a context."
    (setv b ex.pcs.bindings)
    (for [#(_ d) ex.op.deletions]
      (setv p (instantiate d b))
      ;; A ground deletion is the one fact it names: no search of the context.
      (if (is-ground p)
          (when (.contains ctx p) (.remove ctx p) (.discard added p))
          (for [#(fact _) (.db.getall self p ctx)]
            (.remove ctx fact) (.discard added fact))))
    (for [#(_ a) ex.op.additions]
      (setv c (instantiate a b))
      (when (not (has-vars c)) (.add ctx c) (.add added c))))

  ;; ------------------------------------------------------------------
  ;; The trace (trace.hy): PLANNER lines, level 1 a planning, 2 its steps, 3 its lookups

  (defn say-begun [self root-lists]
    "The trace line of a planning begun: its phase and goals."
    (setv goals (lfor roots root-lists :if roots (.show self (. (get roots 0) goal))))
    (.say self.trace 1 "PLANNER" f"{self.options.phase} planning begun: {(.join ", " goals)}"))

  (defn say-ended [self steps found]
    "The trace line of a planning ended: the steps taken and the plans found (None: stopped by an error)."
    (.say self.trace 1 "PLANNER"
          (+ f"{self.options.phase} planning ended: steps {steps}, "
             (if (is found None) "stopped by an error" f"plans found {found}"))))

  (defn say-step [self k pcs e cond results]
    "The trace line of one search step: the alternative, the condition, how it was satisfied."
    (setv n (len results)
          how (cond (= e.kind FACT)
                    (+ f"database {e.name} {(.show self e.cond)}" (if (> n 1) f", extensions {(- n 1)}" ""))
                    (= e.kind ASSUMPTION) f"assumption {e.name} ({e.atype})"
                    (= e.kind DEFERRED) f"action, operators {(len e.ops)}"
                    True "not satisfied: the alternative ends"))
    (.say self.trace 2 "PLANNER"
          f"step {self.steps} alternative {(+ k 1)}: {(.show self cond)} in {pcs.name}: {how}"))

  (defn say-lookup [self pattern ctx answers]
    "The trace line of one database lookup (the CONNIVER database's on-lookup)."
    (.say self.trace 3 "PLANNER" f"lookup {(.show self pattern)}: answers {(len answers)}"))

  ;; ------------------------------------------------------------------
  ;; Helpers

  (defn cgen [self prefix]
    "A new frame name from the session's shared counter."
    (.session.cgen self prefix))

  (defn find-pcs [self alt name]
    "The PCS node called name in alt's tree."
    (for [#(p _ _) (walk-entries alt.root)]
      (when (= p.name name) (return p)))
    (setv p alt.root.ex.pcs)
    (when (= p.name name) (return p))
    (raise (PlanningError f"internal: no PCS frame {name}")))

  (defn goal-chain [self alt pcs]
    "The goals from pcs's own condition up to the main goal."
    (setv chain [])
    (defn visit [node]
      (when (is node.ex.pcs pcs) (.append chain node.goal) (return True))
      (for [e node.ex.pcs.entries]
        (when (and (= e.kind SUB) (visit e.sub))
          (.append chain node.goal)
          (return True)))
      False)
    (visit alt.root)
    chain)

  (defn pcs-goal [self alt pcs]
    "The condition that pcs's operator is applied to achieve."
    (setv chain (.goal-chain self alt pcs))
    (if chain (get chain 0) None))

  (defn sync-frame [self pcs]
    "Give the PCS frame the properties Lisp programs read: ALIST, GOAL-LIST, OPERATOR."
    ;; Once a step: the step's unknown theorem and assumption programs read one frame,
    ;; and nothing they do changes its bindings or the goals above it.
    (when (and (is self.synced-at self.current) (is self.synced-pcs pcs)) (return))
    (setv self.synced-at self.current self.synced-pcs pcs)
    (setv alt self.current.alt)
    (setv f (get self.db.frames (S pcs.name)))
    (setv f.alist (dict pcs.bindings))
    (.putprop self.db.frames f (from-iter (.goal-chain self alt pcs)) (S "GOAL-LIST"))
    (.putprop self.db.frames f (S pcs.op.name) (S "OPERATOR")))

  (defn bare-bindings [self b]
    "Bindings with values only (links and unbound markers dropped)."
    (dict (lfor #(k v) (.items b) :if (and (is-not v UNBOUND) (not (hasattr v "root"))) #(k v))))

  (defn show [self x]
    "The printed form of a datum."
    (to-string x)))

;; The other components read a planner's options as its own fields (planner.phase,
;; planner.max-steps): one read-only view per option, the record holding the value.
(for [name OPTION-NAMES]
  (setattr Planner name (property (fn [self [n name]] (getattr self.options n))
                                  :doc (. (get OPTIONS (.index OPTION-NAMES name)) doc))))
