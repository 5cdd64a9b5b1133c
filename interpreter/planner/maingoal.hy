;;; The MAINGOAL planner (chapter 4, 6.9.1): satisfies one main goal at a time.
;;; A goal already true in the real-world model is satisfied and protected; else
;;; the PLANNER makes a plan outline for it, in the intermediate model of the
;;; earlier plan that last changed its objects, those plans' goals protected.

(import interpreter.planner.lisp [car cdr S lisp-items]
        interpreter.planner.plan [plan-actions]
        interpreter.planner.hierarchical_planner [Planner]
        interpreter.conniver.matcher [instantiate]
        interpreter.lisp.data [Symbol lisp-list]
        interpreter.lisp.errors [PlanningError]
        interpreter.lisp.printer [to-string])

(defclass MainGoal []
  "One main goal of a run: its MG frame name, its plan's subplans and its state."
  (defn __init__ [self name goal alts]
    (setv self.name name self.goal goal self.alts alts
          self.deps []             ; main goals whose plans must be executed first (6-34)
          self.set-aside []        ; the alternatives its search left on backpoints (6.8.2)
          self.pruned []           ; its subplans pruned by a later plan (6.8.1) or a replan (7.3)
          self.planner None        ; the Planner that made (or last replanned) the plan
          self.model None          ; the intermediate model it was planned in (None: the initial)
          self.labels {}           ; that model's labels (fact -> the plan that put it there)
          self.executed False self.failed False self.replanned False)
    None))

(defclass MainGoalPlanner []
  "Plans the main goals of one run, each in the models the earlier plans leave."
  (defn __init__ [self run]
    (setv self.run run
          self.session run.session
          self.trace run.session.trace
          self.planner None          ; the last main-goal planning's Planner
          ;; Not in the thesis: the search steps the run may spend on main-goal plannings
          ;; tried again after a look that fail (plan-or-look), and the looks each goal may
          ;; take at most; the steps, not the looks, are what runs out on a large floor plan.
          self.retry-budget (* run.session.policy.main-retry-budget run.max-steps)
          self.retry-spent 0
          self.max-looks (if run.session.policy.go-to-look run.session.policy.max-main-looks 0))
    None)

  (defn say [self text]
    "One line of the transcript."
    (.run.transcript.say self text))

  (defn show [self x]
    "The printed form of a datum."
    (to-string x))

  (defn satisfy [self goal earlier]
    "Satisfy goal after the plans earlier: #(MainGoal None), #(None None) if it holds, #(None why) if no plan."
    (when (= (.session.known self goal) "TRUE")
      (.satisfied-in-present self goal)
      (return #(None None)))
    (.plan-or-look self goal earlier))

  (defn satisfied-in-present [self goal]
    "Say that goal holds in the real-world model, and protect it."
    (setv name (.session.cgen self "MG"))
    (.say self f"MAINGOAL {name} {(.show self goal)} SATISFIED IN PRESENT")
    (when (.trace.on? self 1)
      (.trace.say self 1 "MAINGOAL" f"{name} {(.show self goal)} holds in the present: protected"))
    (.session.protect self goal "MAINGOAL"))

  (defn plan-or-look [self goal earlier]
    "Plan goal; if that fails for want of facts (its own truth among them), go and look, then again."
    (setv #(mg failure) (.plan-main-goal self goal earlier) kept {} looker self.run.looker
          counted 0 n 0)
    (while (< counted self.max-looks)
      (when mg (return #(mg None)))
      (when (>= self.retry-spent self.retry-budget) (break))
      ;; Not in the thesis: what the planning lacked is looked for -- the goal itself
      ;; if its truth is unknown, else the facts its unknown-failures name -- by going
      ;; where they can be seen (chapter 5: observing is asking).
      (setv wanted (+ (if (= (.session.known self goal) "UNKNOWN") [goal] [])
                      (if self.planner (lfor f self.planner.failures f.cond) [])))
      (setv planner self.planner)
      (when (.trace.on? self 2)
        (.trace.say self 2 "MAINGOAL"
                    f"look {(+ n 1)} for {(.show self goal)}, for {(.join " " (map self.show wanted))}"))
      (setv hoped [])
      (when (not (.look-for looker wanted 0 (when planner (.guesser looker planner goal kept hoped))))
        (break))
      (+= n 1)
      (when (.counted-look? looker hoped) (+= counted 1))
      (when (= (.session.known self goal) "TRUE")
        (.satisfied-in-present self goal)
        (return #(None None)))
      (setv #(mg failure) (.plan-main-goal self goal earlier))
      (when (and (not mg) self.planner) (+= self.retry-spent self.planner.steps)))
    (when mg (return #(mg None)))
    (setv #(name err) failure)
    (when (.trace.on? self 1)
      (.trace.say self 1 "MAINGOAL" f"{name} {(.show self goal)}: no plan ({err.message})"))
    (.say self f"NO PLAN FOUND FOR {name} {(.show self goal)}")
    #(None err.message))

  (defn plan-main-goal [self goal earlier]
    "Plan goal as a main goal: #(MainGoal None), or #(None #(MG-name error)) when no plan is found."
    (setv name (.session.cgen self "MG"))
    (.say self f"INITIATING PLANNING {name} {(.show self goal)}")
    (setv prior (.prior-plan self goal earlier)
          others (if (and prior self.session.policy.overlay-objects)
                     (.others-last self goal prior earlier)
                     []))
    (try
      (with [(.nested self.trace)]
        (if prior
            (setv #(alt #(alts set-aside) model labels) (.plan-after self name goal prior earlier others))
            (setv alt None model None labels {}
                  #(alts set-aside) (.plan self name goal (.session.initial self) {} earlier))))
      (except [err PlanningError]
        (when (.trace.on? self 2)
          (.trace.say self 2 "MAINGOAL" f"{name} {(.show self goal)} failed: {err.message}"))
        (return #(None #(name err)))))
    (setv mg (MainGoal name goal alts))
    (setv mg.set-aside set-aside mg.planner self.planner mg.model model mg.labels labels)
    (when prior
      ;; The plan uses the other plan's output: that one goes first, and its other
      ;; subplans are pruned (9.1, 6:38:42).
      (.append mg.deps prior)
      (.extend prior.pruned (lfor a prior.alts :if (is-not a alt) a))
      (setv prior.alts [alt]))
    (for [#(_ o) others]
      ;; So do the plans that last moved the goal's other objects (overlay).
      (when (not-in o mg.deps) (.append mg.deps o))
      (.extend o.pruned (cut o.alts 1 None))
      (setv o.alts [(get o.alts 0)]))
    (when (.trace.on? self 1)
      (.trace.say self 1 "MAINGOAL"
                  (+ f"{name} {(.show self goal)}: {(len alts)} subplan(s) "
                     (.join " " (gfor a alts a.root.ex.pcs.name))
                     (if prior f", in the model {prior.name}'s {alt.root.ex.pcs.name} leaves" "")
                     (if others
                         f", {(.join " " (gfor #(x o) others (+ (str x) " where " o.name " leaves it")))}"
                         ""))))
    (.say self f"FINISHED PLANNING {name} {(.show self goal)}")
    #(mg None))

  (defn plan [self name goal world labels [earlier []] [models None]]
    "#(subplans set-aside) of goal planned as main goal name from world (or from each of models), earlier plans' goals protected."
    (setv protect (lfor mg earlier (lisp-list mg.goal (S "MAINGOAL")))
          max-steps self.run.max-steps shorten self.run.shorten)
    (setv planner (Planner self.session :max_steps max-steps :labels labels :protect protect
                           :shorten shorten)
          self.planner planner)
    (try (setv done (.plan planner "MG" goal world name models))
         (except [err PlanningError]
           (when (not protect) (raise))
           ;; The goals may conflict: plan this one on its own, as if alone.
           (when (.trace.on? self 2)
             (.trace.say self 2 "MAINGOAL" f"{name}: no plan keeps the earlier goals; planned as if alone"))
           (setv planner (Planner self.session :max_steps max-steps :labels labels
                                  :shorten shorten)
                 self.planner planner)
           (setv done (.plan planner "MG" goal world name models))))
    (setv self.planner planner)
    #(done planner.set-aside))

  ;; ------------------------------------------------------------------
  ;; The intermediate models of earlier plans (6.9.1)

  (defn objects [self goal]
    "The objects a goal is about, other than the robot: those the initial model gives a TYPE."
    ;; A value such as CLOSED in (STATE D1-3 CLOSED) names no object: two doors'
    ;; states are about different doors (Appendix I types every box, door and room).
    (setv initial (.session.initial self) agent (.session.domain.agent self))
    (lfor x (lisp-items (cdr goal))
          :if (and (isinstance x Symbol) (!= x agent)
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
    (setv chain self.session.policy.chain-intermediate-models
          base (or (and chain mg.model) (.session.initial self)))
    (setv planner (Planner self.session))
    (setv final (.push base) added (set))
    (.replay planner alt.root final added None None)
    (setv about (fn [f] (any (gfor x (lisp-items (cdr f)) (in x objs)))))
    (setv model (.push base) labels (if chain (dict mg.labels) {}) own 0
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
    "Plan goal in the models prior's subplans leave, in one search; keep the best: #(prior-subplan #(alts set-aside) model labels)."
    ;; 6.8.1: the search develops the approaches of every model in parallel; the
    ;; model whose best plan has the fewest actions is kept (the earlier subplan's
    ;; on a tie), and its plans with it.  The backpoints kept are those of that
    ;; model (6.8.2).  Afterwards the plans read their model from the planner, as a
    ;; plan made in one model does.
    (setv objs (.objects self goal) models [])
    (for [alt prior.alts]
      (setv #(model labels _) (.output-model self prior alt objs))
      (for [#(x mg) others] (.overlay self model labels mg x))
      (.append models #(model labels)))
    (setv #(done set-aside) (.plan self name goal (get models 0 0) {} earlier models))
    ;; A plan tied to no model (its facts alike in all) goes with any.
    (setv in-model (fn [a m] (or (is a.model None) (is a.model m)))
          cost (fn [m] (min (gfor a done :if (in-model a m) (len (plan-actions a.root instantiate)))
                            :default (float "inf")))
          k (min (range (len models)) :key (fn [j] (cost (get models j))))
          model (get models k) alts (lfor a done :if (in-model a model) a))
    (setv set-aside (lfor a set-aside :if (in-model a model) a))
    (for [a (+ done set-aside)] (setv a.model None))
    (setv self.planner.world (get model 0) self.planner.options.labels (get model 1)
          self.planner.models None)
    #((get prior.alts k) #(alts set-aside) #* model)))
