;;; The CONTROLLER (chapter 8): divides the main goals into classes, and for each
;;; class plans every goal (in the intermediate models of the goals planned
;;; before it, 6.9.1), then links and executes the plans one at a time, until
;;; every goal holds; it ends with the REVIEW OF PLAN EXECUTED and the statistics.

(require interpreter.planner.lisp [lq])
(import time
        interpreter.planner.lisp [car cdr S lisp-items]
        interpreter.planner.plan [plan-actions]
        interpreter.planner.hierarchical_planner [Planner]
        interpreter.planner.observer [Observer]
        interpreter.planner.executor [Executor ExecutionError]
        interpreter.planner.linker [Linker Choice]
        interpreter.planner.replan [replan-alternative]
        interpreter.conniver.matcher [instantiate]
        interpreter.lisp.data [Symbol lisp-list]
        interpreter.lisp.errors [PlanningError]
        interpreter.lisp.printer [to-string])

(setv ROBOT "HAIRRY-REASONER")

(defclass MainGoal []
  "One main goal of a run: its MG frame name, its plan's subplans and its state."
  (defn __init__ [self name goal alts]
    (setv self.name name self.goal goal self.alts alts
          self.deps []             ; main goals whose plans must be executed first (6-34)
          self.set-aside []        ; alternatives pruned or left on backpoints
          self.planner None        ; the Planner that made (or last replanned) the plan
          self.model None          ; the intermediate model it was planned in (None: the initial)
          self.labels {}           ; that model's labels (fact -> the plan that put it there)
          self.executed False self.failed False self.replanned False)
    None))

(defclass Stats []
  "The counts the REVIEW ends with."
  (defn __init__ [self]
    (setv self.database 0 self.planned 0 self.shortcuts 0)
    None))

(defclass Run []
  "One run: plan, link and execute a list of main goals against the real world."
  (defn __init__ [self session answers transcript [world None] [max-steps 20000]]
    (setv self.session session
          self.transcript transcript
          self.world world           ; a simulated real world to act in, or None
          self.max-steps max-steps
          self.stats (Stats)
          self.review []             ; the actions executed, in order
          self.mgs []                ; every MainGoal planned
          self.link-roots []         ; the link plans made (for observation)
          self.goals []              ; the main goals of the run, as typed
          self.replans []            ; (MG-name outline) of each replanned plan (7.3)
          self.set-aside []          ; the last main-goal planning's backpoint alternatives
          self.planner None          ; the last main-goal planning's Planner
          self.no-plan None          ; (MG-name error) of the last main goal that found no plan
          ;; Not in the thesis: the search steps the run may spend on main-goal plannings
          ;; tried again after a look that fail (plan-or-look), and the looks each goal may
          ;; take at most; the steps, not the looks, are what runs out on a large floor plan.
          self.main-retry-budget (* 2 max-steps)
          self.main-retry-spent 0
          self.max-main-looks 64
          ;; Not in the thesis: a main goal's plan is replaced by a route set aside on a
          ;; backpoint that ends with at least this many fewer actions (search.hy).
          self.shorten 2
          self.unmet [])             ; goals left unsatisfied, with why
    (setv self.observer (Observer session answers transcript)
          self.executor (Executor self)
          self.linker (Linker self))
    None)

  (defn say [self text]
    "One line of the transcript."
    (.transcript.say self text))

  (defn show [self x]
    "The printed form of a datum."
    (to-string x))

  (defn open-plans [self]
    "The plans whose facts matter now: the main goals' still to run, those running, the links."
    ;; This order puts the questions of 9.1 in the thesis's order in R2 and R12.
    (setv running (set (map id self.executor.open)))
    (+ (lfor mg self.mgs :if (not (or mg.executed mg.failed))
             alt mg.alts :if (not-in (id alt.root) running) alt.root)
       (list self.executor.open)
       self.link-roots
       (lfor mg self.mgs :if (not mg.failed) :if (not (and mg.executed (not-in mg.name (.running-names self))))
             alt mg.set-aside alt.root)))

  (defn running-names [self]
    "The names of the main goals whose plans are being executed now."
    (lfor r self.executor.open r.name))

  (defn open-goals [self]
    "The main goals not yet known to hold: the robot looks at them too."
    (lfor g self.goals :if (!= (.session.known self g) "TRUE") g))

  ;; ------------------------------------------------------------------
  ;; The run

  (defn solve [self goals]
    "Plan, link and execute goals (ground conditions); True when all hold at the end."
    (setv start (time.process-time))
    (for [g goals] (.session.domain.check-goal self g))
    (setv self.goals (list goals) seen [])
    (for [#(klass members) (.classes self goals)]
      (.extend seen members)
      (setv planned [])
      (for [goal members]
        (if (= (.session.known self goal) "TRUE")
            (do (.say self f"MAINGOAL {(.session.cgen self "MG")} {(.show self goal)} SATISFIED IN PRESENT")
                (.session.protect self goal "MAINGOAL"))
            (do (setv mg (.plan-or-look self goal planned))
                (when mg (.append planned mg)))))
      (.execute-class self planned)
      (.restore-goals self seen))
    ;; A goal given up on for a while and met later (restore-goals) is not unmet.
    (setv self.unmet (lfor #(g why) self.unmet :if (!= (.session.known self g) "TRUE") #(g why)))
    (for [g goals]
      (when (and (!= (.session.known self g) "TRUE")
                 (not-in (.show self g) (lfor #(u _) self.unmet (.show self u))))
        (.append self.unmet #(g "it does not hold at the end"))))
    (.review-lines self (- (time.process-time) start))
    (not self.unmet))

  (defn restore-goals [self goals]
    "Plan again from the present world for each goal so far that does not hold now."
    ;; Not in the thesis: a later plan may undo an earlier goal (its protection only
    ;; covers what was planned together), or a goal's plan may have failed.
    (setv tried (set))
    (for [_ (range 3)]
      (setv broken (lfor g goals :if (and (!= (.session.known self g) "TRUE")
                                          (not-in (.show self g) tried)) g))
      (when (not broken) (return))
      (for [g broken]
        (try (.executor.achieve self g 0)
             (except [err ExecutionError]
               ;; Tried once and failed: not again in this class.
               (.say self f"CANNOT SATISFY {(.show self g)}: {err.message}")
               (.add tried (.show self g)))))))

  (defn classes [self goals]
    "The goals grouped by class, lowest first; in a class, by rank, GOAL-ORDER, last typed first."
    (setv d self.session.domain groups {})
    (for [#(i g) (enumerate goals)]
      (.append (.setdefault groups (.goal-class d g) []) #(i g)))
    (defn key [ig]
      (setv #(i g) ig)
      #((- (.rank d g)) (.goal-order d g) (- i)))
    (lfor k (sorted groups)
          #(k (lfor #(i g) (sorted (get groups k) :key key) g))))

  ;; ------------------------------------------------------------------
  ;; Planning main goals, in the intermediate models of earlier plans (6.9.1)

  (defn plan-or-look [self goal earlier]
    "Plan goal; if that fails for want of facts (its own truth among them), go and look, then again."
    (setv mg (.plan-main-goal self goal earlier :report False) kept {})
    (for [_ (range self.max-main-looks)]
      (when mg (return mg))
      (when (>= self.main-retry-spent self.main-retry-budget) (break))
      ;; Not in the thesis: what the planning lacked is looked for -- the goal itself
      ;; if its truth is unknown, else the facts its unknown-failures name -- by going
      ;; where they can be seen (chapter 5: observing is asking).
      (setv wanted (+ (if (= (.session.known self goal) "UNKNOWN") [goal] [])
                      (if self.planner (lfor f self.planner.failures f.cond) [])))
      (setv planner self.planner)
      (when (not (.executor.look-for self wanted 0
                                     (when planner (fn [] (.executor.hypotheses self planner goal kept)))))
        (break))
      (when (= (.session.known self goal) "TRUE")
        (.say self f"MAINGOAL {(.session.cgen self "MG")} {(.show self goal)} SATISFIED IN PRESENT")
        (.session.protect self goal "MAINGOAL")
        (return None))
      (setv mg (.plan-main-goal self goal earlier :report False))
      (when (and (not mg) self.planner) (+= self.main-retry-spent self.planner.steps)))
    (when (not mg)
      (setv #(name err) self.no-plan)
      (.say self f"NO PLAN FOUND FOR {name} {(.show self goal)}")
      (.append self.unmet #(goal err.message)))
    mg)

  (defn plan-main-goal [self goal earlier [report True]]
    "Plan goal as a main goal; None (and, if report, the reason noted) when no plan is found."
    (setv name (.session.cgen self "MG"))
    (.say self f"INITIATING PLANNING {name} {(.show self goal)}")
    (setv prior (.prior-plan self goal earlier)
          others (if prior (.others-last self goal prior earlier) []))
    (try
      (if prior
          (setv #(alt alts model labels) (.plan-after self name goal prior earlier others))
          (setv alt None model None labels {}
                alts (.plan self name goal (.session.initial self) {} earlier)))
      (except [err PlanningError]
        (setv self.no-plan #(name err))
        (when report
          (.say self f"NO PLAN FOUND FOR {name} {(.show self goal)}")
          (.append self.unmet #(goal err.message)))
        (return None)))
    (setv mg (MainGoal name goal alts))
    (setv mg.set-aside self.set-aside mg.planner self.planner mg.model model mg.labels labels)
    (when prior
      ;; The plan uses the other plan's output: that one goes first, and its other
      ;; subplans are pruned (9.1, 6:38:42).
      (.append mg.deps prior)
      (.extend prior.set-aside (lfor a prior.alts :if (is-not a alt) a))
      (setv prior.alts [alt]))
    (for [#(_ o) others]
      ;; So do the plans that last moved the goal's other objects (overlay).
      (when (not-in o mg.deps) (.append mg.deps o))
      (.extend o.set-aside (cut o.alts 1 None))
      (setv o.alts [(get o.alts 0)]))
    (.append self.mgs mg)
    (.say self f"FINISHED PLANNING {name} {(.show self goal)}")
    mg)

  (defn plan [self name goal world labels [earlier []]]
    "The subplans of goal planned as main goal name from world, earlier plans' goals protected."
    (setv protect (lfor mg earlier (lisp-list mg.goal (S "MAINGOAL"))))
    (setv planner (Planner self.session :max_steps self.max-steps :labels labels :protect protect
                           :shorten self.shorten)
          self.planner planner)
    (try (setv done (.plan planner "MG" goal world name))
         (except [err PlanningError]
           (when (not protect) (raise))
           ;; The goals may conflict: plan this one on its own, as if alone.
           (setv planner (Planner self.session :max_steps self.max-steps :labels labels
                                  :shorten self.shorten)
                 self.planner planner)
           (setv done (.plan planner "MG" goal world name))))
    (setv self.set-aside planner.set-aside self.planner planner)
    done)

  (defn objects [self goal]
    "The objects a goal is about, other than the robot: those the initial model gives a TYPE."
    ;; A value such as CLOSED in (STATE D1-3 CLOSED) names no object: two doors'
    ;; states are about different doors (Appendix I types every box, door and room).
    (setv initial (.session.initial self))
    (lfor x (lisp-items (cdr goal))
          :if (and (isinstance x Symbol) (!= x ROBOT)
                   (.session.interp.db.here-item self (lisp-list (S "TYPE") x (S "?")) initial))
          x))

  (defn prior-plan [self goal earlier]
    "The last earlier plan that changes a fact about goal's objects, or None."
    (setv objs (.objects self goal))
    (for [mg (reversed earlier)]
      (when (any (gfor alt mg.alts (get (.output-model self mg alt objs) 2)))
        (return mg)))
    None)

  (defn output-model [self mg alt objs]
    "The model mg was planned in, the facts about objs as alt leaves them: (context labels changed?)."
    ;; Not in the thesis's words: mg's own intermediate model is the base, so that a
    ;; chain of plans (a box moved by one, pushed to another by the next) is followed.
    (setv base (or mg.model (.session.initial self)))
    (setv planner (Planner self.session))
    (setv final (.push base) added (set))
    (.replay planner alt.root final added None None)
    (setv about (fn [f] (any (gfor x (lisp-items (cdr f)) (in x objs)))))
    (setv model (.push base) labels (dict mg.labels) own 0
          tag (lisp-list (S mg.name) (S alt.root.ex.pcs.name)))
    (for [f (list (.facts base))]
      (when (and (about f) (not (.contains final f)))
        (.remove model f) (setv (get labels f) tag) (+= own 1)))
    (for [f added]
      (when (and (about f) (not (.contains base f)))
        (.add model f) (setv (get labels f) tag) (+= own 1)))
    #(model labels (> own 0)))

  (defn others-last [self goal prior earlier]
    "[(object plan) ...]: each of goal's objects prior leaves alone, with the last earlier plan that moves it."
    (setv out [])
    (for [x (.objects self goal)]
      (when (not (any (gfor alt prior.alts (get (.output-model self prior alt [x]) 2))))
        (for [mg (reversed earlier)]
          (when (and (is-not mg prior) (get (.output-model self mg (get mg.alts 0) [x]) 2))
            (.append out #(x mg))
            (break)))))
    out)

  (defn overlay [self model labels mg x]
    "Put into model (and labels) the facts about x as mg's first subplan leaves them."
    ;; Not in the thesis: 6.9.1 names one earlier plan; a goal about two boxes last
    ;; moved by different plans must see each where its own last plan leaves it.
    (setv #(out out-labels _) (.output-model self mg (get mg.alts 0) [x]))
    (setv about (fn [f] (in x (lisp-items (cdr f)))))
    (for [f (list (.facts model))]
      (when (and (about f) (not (.contains out f))) (.remove model f)))
    (for [f (list (.facts out))]
      (when (and (about f) (not (.contains model f)))
        (.add model f)
        (when (in f out-labels) (setv (get labels f) (get out-labels f))))))

  (defn plan-after [self name goal prior earlier others]
    "Plan goal once after each subplan of prior; keep the best: (prior-subplan alts)."
    (setv best None objs (.objects self goal) err None)
    (for [alt prior.alts]
      (setv #(model labels _) (.output-model self prior alt objs))
      (for [#(x mg) others] (.overlay self model labels mg x))
      (try (setv alts (.plan self name goal model labels earlier))
           (except [e PlanningError] (setv err e) (continue)))
      (setv cost (len (plan-actions (. (get alts 0) root) instantiate)))
      (when (or (is best None) (< cost (get best 0)))
        (setv best #(cost alt alts model labels))))
    (when (is best None) (raise err))
    (cut best 1 None))

  ;; ------------------------------------------------------------------
  ;; Linking and executing a class

  (defn execute-class [self mgs]
    "Link and execute the class's plans one at a time (chapter 8)."
    (setv source "INITIAL" rounds 0 looks 0)
    (while True
      (setv pending (lfor mg mgs :if (not (or mg.executed mg.failed)) mg))
      (when (not pending) (break))
      (setv avail (lfor mg pending :if (all (gfor d mg.deps (or d.executed d.failed))) mg))
      ;; Each round links or gives up on a goal, or replans one (once); more rounds
      ;; than that would be a loop.
      (+= rounds 1)
      (when (or (not avail) (> rounds (* 3 (len mgs))))
        (for [mg pending]
          (.say self f"NO LINK FOUND FOR {mg.name} {(.show self mg.goal)}")
          (.append self.unmet #(mg.goal "no link into its plan could be found"))
          (setv mg.failed True))
        (break))
      (setv choice (.linker.choose self avail source :pending pending))
      (when (and (or (is choice None) choice.look-first) (< looks self.executor.max-looks)
                 (.executor.look-for self (+ (.unknown-goals self avail) self.linker.wanted) 0))
        ;; Not in the thesis: no link could be planned for want of facts the robot
        ;; cannot see from here; it has gone where one can be seen, and links again.
        (+= looks 1)
        (-= rounds 1)
        (continue))
      (when (and choice choice.broken)
        ;; Replan the goal to accept the link; if the new plan does not, link again.
        (.replan self choice.mg choice.alt choice.broken)
        (setv fits (lfor alt choice.mg.alts
                         :if (.linker.accepts? self alt choice.link choice.goal) alt))
        (when (not fits) (continue))
        (setv choice.alt (get fits 0)))
      (when (is choice None)
        ;; No link could be planned into any plan: these goals cannot be reached.
        (for [mg avail]
          (.say self f"NO LINK FOUND FOR {mg.name} {(.show self mg.goal)}")
          (.append self.unmet #(mg.goal "no link into its plan could be planned"))
          (setv mg.failed True))
        (continue))
      (setv mg choice.mg)
      (setv mg.alts [choice.alt] self.link-roots [])
      (try
        (when choice.link
          (.executor.execute self choice.link (.linker.caveats self choice.alt) :serves choice.alt.root))
        (.executor.execute self choice.alt.root)
        (when (!= (.session.known self mg.goal) "TRUE")
          ;; The plan ran but its goal does not hold: plan it afresh from here.
          (.executor.achieve self mg.goal 0))
        (setv mg.executed True)
        (.session.protect self mg.goal "MAINGOAL")
        (setv source mg.name)
        (except [err ExecutionError]
          (.say self f"EXECUTION OF {mg.name} {(.show self mg.goal)} FAILED: {err.message}")
          (.append self.unmet #(mg.goal err.message))
          (setv mg.failed True)))))

  (defn unknown-goals [self mgs]
    "The goals of mgs whose truth is unknown, in order."
    ;; Not in the thesis: when no link can be planned, such a goal is looked at first,
    ;; as plan-or-look looks at a main goal's own truth first: seen to hold, its plan
    ;; and its link are dropped.
    (lfor mg mgs :if (= (.session.known self mg.goal) "UNKNOWN") mg.goal))

  (defn replan [self mg alt broken]
    "Replan the part of the linked subplan that rests on the assumptions the link broke (7.3)."
    (setv mg.replanned True)
    (.say self f"INITIATING REPLAN {mg.name} {(.show self mg.goal)}")
    (setv made (replan-alternative self.session alt broken self.max-steps))
    (when (and made (get made 0))
      ;; The other subplans are pruned (9.1, 6:45:57: "Subplan PCS30 has been pruned").
      (setv #(mg.alts mg.planner) made))
    (.append self.replans #(mg.name (.session.outline self mg.alts)))
    (.say self f"FINISHED REPLAN {mg.name} {(.show self mg.goal)}"))

  ;; ------------------------------------------------------------------
  ;; The end

  (defn review-lines [self seconds]
    "The REVIEW OF PLAN EXECUTED and the statistics lines."
    (.say self "REVIEW OF PLAN EXECUTED")
    (for [#(i a) (enumerate self.review 1)]
      (.say self f"({i}) {(.join " " (map str (lisp-items a)))}"))
    (.say self f"PRECONDITIONS SATISFIED IN THE DATABASE: {self.stats.database}")
    (.say self f"PRECONDITION SATISFIED BY PLANNING DURING EXECUTION: {self.stats.planned}")
    (.say self f"SHORTCUTS TAKEN: {self.stats.shortcuts}")
    (setv self.seconds seconds)
    (.say self f"TOTAL RUNTIME: {seconds :.3f} seconds")))
