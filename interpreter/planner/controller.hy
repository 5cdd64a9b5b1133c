;;; The CONTROLLER (chapters 4 and 8): divides the main goals into classes, and for
;;; each class has the MAINGOAL planner (maingoal.hy) satisfy every goal, then links
;;; (linker.hy) and executes (executor.hy) the plans one at a time, replanning a
;;; goal whose plan a link breaks (7.3), until every goal holds; it ends with the
;;; REVIEW OF PLAN EXECUTED and the statistics.

(import time
        interpreter.planner.lisp [lisp-items]
        interpreter.planner.maingoal [MainGoalPlanner]
        interpreter.planner.observer [Observer]
        interpreter.planner.executor [Executor ExecutionError]
        interpreter.planner.looking [Looker]
        interpreter.planner.linker [Linker Choice]
        interpreter.planner.replan [replan-alternative]
        interpreter.lisp.printer [to-string])

(defclass Stats []
  "The counts the REVIEW ends with."
  (defn __init__ [self]
    (setv self.database 0 self.planned 0 self.shortcuts 0)
    None))

(defclass Run []
  "One run: plan, link and execute a list of main goals against the real world."
  (defn __init__ [self session answers transcript [world None] [max-steps None]]
    ;; max-steps: each planning's step limit; None: the session's default, which grows
    ;; with the floor plan (Session.default-steps)
    (setv self.session session
          self.trace session.trace     ; --trace: what the components do, on stderr
          self.transcript transcript
          self.world world           ; a simulated real world to act in, or None
          self.max-steps (or max-steps (.default-steps session))
          self.stats (Stats)
          self.review []             ; the actions executed, in order
          self.mgs []                ; every MainGoal planned
          self.link-roots []         ; the link plans made (for observation)
          self.goals []              ; the main goals of the run, as typed
          self.replans []            ; (MG-name outline) of each replanned plan (7.3)
          ;; Not in the thesis: a main goal's plan is replaced by a route set aside on a
          ;; backpoint that ends with at least this many fewer actions (hierarchical_planner.hy;
          ;; None: not).
          self.shorten session.policy.backpoint-shortening
          self.unmet [])             ; goals left unsatisfied, with why
    (setv self.observer (Observer session answers transcript)
          self.executor (Executor self)
          self.looker (Looker self)
          self.maingoal (MainGoalPlanner self)
          self.linker (Linker self))
    None)

  (defn say [self text]
    "One line of the transcript."
    (.transcript.say self text))

  (defn show [self x]
    "The printed form of a datum."
    (to-string x))

  (defn open-plans [self]
    "The plans whose facts matter now, in the order the robot asks about them (chapter 8)."
    ;; Our reading of "all relevant observations are made" (docs/fidelity.md): the
    ;; main goals' plans in the order they were planned, the running one in its place
    ;; (with the link and the plannings running for it), each followed by its subplans
    ;; pruned (6.8.1, 7.3); then the links being planned; then the backpoints of the
    ;; plans made in the initial model and never replanned.
    (setv running (list self.executor.open) ids (set (map id running)) placed False out [])
    (for [mg self.mgs :if (not mg.failed)]
      (setv here (any (gfor alt mg.alts (in (id alt.root) ids))))
      (when (and mg.executed (not here)) (continue))
      (when (and here (not placed))
        (.extend out running)
        (setv placed True))
      (setv live (lfor alt mg.alts :if (not-in (id alt.root) ids) alt.root))
      ;; A goal's subplans still unresolved (an OR) are looked at together (observer.hy).
      (if (and (not here) (> (len live) 1))
          (.append out (tuple live))
          (.extend out live))
      (.extend out (lfor alt mg.pruned :if (not-in (id alt.root) ids) alt.root)))
    (when (not placed) (.extend out running))
    (+ out
       self.link-roots
       (lfor mg self.mgs :if (not (or mg.failed mg.executed mg.replanned (is-not mg.model None)))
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
    (setv start (time.process-time) seen [] classes (.begin self goals) trace self.trace)
    (for [#(klass members) classes]
      (.extend seen members)
      (when (.on? trace 1) (.say trace 1 "CONTROLLER" f"class {klass} begun"))
      (with [(.nested trace)]
        (.execute-class self (.plan-class self members []))
        (.restore-goals self seen)))
    ;; A goal given up on for a while and met later (restore-goals) is not unmet.
    (setv self.unmet (lfor #(g why) self.unmet :if (!= (.session.known self g) "TRUE") #(g why)))
    (for [g goals]
      (when (and (!= (.session.known self g) "TRUE")
                 (not-in (.show self g) (lfor #(u _) self.unmet (.show self u))))
        (.append self.unmet #(g "it does not hold at the end"))))
    (.review-lines self (- (time.process-time) start))
    (not self.unmet))

  (defn begin [self goals]
    "Check the goals and take them as the run's; their classes, in the order they are planned (traced)."
    (for [g goals] (.session.domain.check-goal self g))
    (setv self.goals (list goals) classes (.classes self goals) trace self.trace)
    (when (.on? trace 1)
      (.say trace 1 "CONTROLLER" f"{(len classes)} goal class(es), planned in this order:")
      (with [(.nested trace)]
        (for [#(klass members) classes]
          (.say trace 1 "CONTROLLER" f"class {klass}: {(.join " " (map self.show members))}"))))
    classes)

  (defn plan-class [self members earlier]
    "Have the MAINGOAL planner satisfy each goal of a class in order, each after earlier and those before it: the MainGoals made."
    (setv planned [])
    (for [goal members]
      (setv #(mg why) (.maingoal.satisfy self goal (+ earlier planned)))
      (when mg (.append self.mgs mg) (.append planned mg))
      (when why (.append self.unmet #(goal why))))
    planned)

  (defn plan-only [self goals]
    "Plan goals class by class as solve does, linking and executing nothing: #(classes MainGoals)."
    ;; Nothing is executed, so a later class is planned in the models the earlier
    ;; classes' plans leave (not in the world their execution would leave), and the
    ;; robot does not go to look when a planning lacks facts.
    (setv self.maingoal.max-looks 0 classes (.begin self goals))
    (for [#(klass members) classes]
      (when (.trace.on? self 1) (.trace.say self 1 "CONTROLLER" f"class {klass} begun"))
      (with [(.nested self.trace)]
        (.plan-class self members (list self.mgs))))
    #(classes self.mgs))

  (defn restore-goals [self goals]
    "Plan again from the present world for each goal so far that does not hold now."
    ;; Not in the thesis: a later plan may undo an earlier goal (its protection only
    ;; covers what was planned together), or a goal's plan may have failed.
    (setv tried (set))
    (for [_ (range self.session.policy.restore-rounds)]
      (setv broken (lfor g goals :if (and (!= (.session.known self g) "TRUE")
                                          (not-in (.show self g) tried)) g))
      (when (not broken) (return))
      (when (.trace.on? self 1)
        (.trace.say self 1 "CONTROLLER"
                    f"goals restored (round {(+ _ 1)}), they do not hold now: {(.join " " (map self.show broken))}"))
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
  ;; Linking and executing a class

  (defn execute-class [self mgs]
    "Link and execute the class's plans one at a time (chapter 8)."
    (setv source "INITIAL" rounds 0 looks 0 bound (* self.session.policy.link-rounds (len mgs))
          ways-made (set))            ; the conditions made true to keep a sure way (make-way)
    (while True
      (setv pending (lfor mg mgs :if (not (or mg.executed mg.failed)) mg))
      (when (not pending) (break))
      (setv avail (lfor mg pending :if (all (gfor d mg.deps (or d.executed d.failed))) mg))
      ;; Each round links or gives up on a goal, or replans one (once); more rounds
      ;; than that would be a loop.
      (+= rounds 1)
      (when (.trace.on? self 2)
        (.trace.say self 2 "CONTROLLER"
                    (+ f"linking round {rounds}: may run now {(.join " " (gfor mg avail mg.name))}"
                       (if (> (len pending) (len avail))
                           f"; waiting {(.join " " (gfor mg pending :if (not-in mg avail) mg.name))}"
                           ""))))
      (when (or (not avail) (> rounds bound))
        (.give-up self pending "no link into its plan could be found")
        (break))
      (with [(.nested self.trace)]
        (setv choice (.linker.choose self avail source :pending pending)))
      (when (and (or (is choice None) choice.look-first) (< looks self.looker.max-looks)
                 (.look-before-linking self avail))
        (+= looks 1)
        (-= rounds 1)
        (continue))
      ;; Not in the thesis: the plan chosen would cut off a sure way to another plan's
      ;; start; the robot first makes another way (each condition once in a class), and
      ;; links again.
      (setv way (when choice (next (gfor c choice.ways :if (not-in (.show self c) ways-made) c) None)))
      (when way
        (.add ways-made (.show self way))
        (-= rounds 1)
        (.make-way self choice way)
        (continue))
      (when (and choice choice.broken (not (.replan-for-link self choice)))
        (continue))
      (when (is choice None)
        ;; No link could be planned into any plan: these goals cannot be reached.
        (.give-up self avail "no link into its plan could be planned")
        (continue))
      (when (.execute-choice self choice)
        (setv source choice.mg.name))))

  (defn make-way [self choice way]
    "Make way true before choice's plan, which would cut off a sure way that way keeps; True when it holds."
    (when (.trace.on? self 1)
      (.trace.say self 1 "CONTROLLER"
                  f"{choice.mg.name} would cut off a sure way: {(.show self way)} first, to keep one"))
    (with [(.nested self.trace)]
      (try (do (.executor.achieve self way 0) True)
           (except [err ExecutionError]
             (when (.trace.on? self 1)
               (.trace.say self 1 "CONTROLLER" f"{(.show self way)} not made: {err.message}"))
             False))))

  (defn give-up [self mgs why]
    "Report that no link into the plans of mgs was found, and mark their goals unmet for why."
    (when (.trace.on? self 1)
      (.trace.say self 1 "CONTROLLER" f"given up on {(.join " " (gfor mg mgs mg.name))}: {why}"))
    (for [mg mgs]
      (.say self f"NO LINK FOUND FOR {mg.name} {(.show self mg.goal)}")
      (.append self.unmet #(mg.goal why))
      (setv mg.failed True)))

  (defn look-before-linking [self avail]
    "Go where the facts the links into avail lacked can be seen and look; True when the robot looked."
    ;; Not in the thesis: no link could be planned for want of facts the robot
    ;; cannot see from here; it goes where one can be seen, and links again.
    (when (not self.session.policy.go-to-look) (return False))
    (setv wanted (+ (.unknown-goals self avail) self.linker.wanted))
    (when (.trace.on? self 1)
      (.trace.say self 1 "CONTROLLER" f"to look before linking, for {(.join " " (map self.show wanted))}"))
    (with [(.nested self.trace)]
      (.looker.look-for self wanted 0)))

  (defn replan-for-link [self choice]
    "Replan choice's goal to accept its link (7.3); True when a new subplan does, which choice then takes."
    (when (.trace.on? self 1)
      (.trace.say self 1 "CONTROLLER"
                  (+ f"{choice.mg.name} replanned for its link (7.3): the link breaks the LINKAIDs of "
                     (.join " " (map self.show choice.broken)))))
    (with [(.nested self.trace)]
      (.replan self choice.mg choice.alt choice.broken))
    (setv fits (lfor alt choice.mg.alts
                     :if (.linker.accepts? self alt choice.link choice.goal) alt))
    (when fits (setv choice.alt (get fits 0)))
    (when (.trace.on? self 1)
      (.trace.say self 1 "CONTROLLER"
                  (if fits
                      f"{choice.mg.name}'s new subplan {choice.alt.root.ex.pcs.name} accepts the link"
                      f"no new subplan of {choice.mg.name} accepts the link: linking again")))
    (bool fits))

  (defn execute-choice [self choice]
    "Run choice's link and then its subplan; True when the plan ran (its goal then protected)."
    (setv mg choice.mg)
    (when (.trace.on? self 2)
      (.trace.say self 2 "CONTROLLER"
                  (+ f"executing {mg.name} {(.show self mg.goal)} by {choice.alt.root.ex.pcs.name}"
                     (if choice.link f", after its link" ", already linked"))))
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
      True
      (except [err ExecutionError]
        (.say self f"EXECUTION OF {mg.name} {(.show self mg.goal)} FAILED: {err.message}")
        (.append self.unmet #(mg.goal err.message))
        (setv mg.failed True)
        False)))

  (defn unknown-goals [self mgs]
    "The goals of mgs whose truth is unknown, in order."
    ;; Not in the thesis: when no link can be planned, such a goal is looked at first,
    ;; as plan-or-look looks at a main goal's own truth first: seen to hold, its plan
    ;; and its link are dropped.
    (if self.session.policy.look-at-unknown-goals
        (lfor mg mgs :if (= (.session.known self mg.goal) "UNKNOWN") mg.goal)
        []))

  (defn replan [self mg alt broken]
    "Replan the part of the linked subplan that rests on the assumptions the link broke (7.3)."
    (setv mg.replanned True)
    (.say self f"INITIATING REPLAN {mg.name} {(.show self mg.goal)}")
    (setv made (replan-alternative self.session alt broken self.max-steps mg.set-aside
                                   (if mg.planner mg.planner.failures [])))
    (when (and made (get made 0))
      ;; The other subplans are pruned (9.1, 6:45:57: "Subplan PCS30 has been pruned").
      (.extend mg.pruned (lfor a mg.alts :if (is-not a alt) a))
      (setv #(mg.alts mg.planner) made))
    (.append self.replans #(mg.name (.session.outline self mg.alts)))
    (.say self f"FINISHED REPLAN {mg.name} {(.show self mg.goal)}"))

  ;; ------------------------------------------------------------------
  ;; The end

  (defn review-lines [self seconds]
    "The REVIEW OF PLAN EXECUTED and the statistics lines."
    (setv n self.session.limits-reached)
    (when n
      ;; Not in the thesis, whose searches have no limits: a goal left unmet may be
      ;; one a longer search would have planned.
      (.say self (+ f"SEARCH LIMIT REACHED IN {n} PLANNING{(if (= n 1) "" "S")}: "
                    f"{self.max-steps} STEPS"
                    (if self.session.max-seconds f", {self.session.max-seconds :g} CPU SECONDS" "")
                    " EACH")))
    (.say self "REVIEW OF PLAN EXECUTED")
    (for [#(i a) (enumerate self.review 1)]
      (.say self f"({i}) {(.join " " (map str (lisp-items a)))}"))
    (.say self f"PRECONDITIONS SATISFIED IN THE DATABASE: {self.stats.database}")
    (.say self f"PRECONDITION SATISFIED BY PLANNING DURING EXECUTION: {self.stats.planned}")
    (.say self f"SHORTCUTS TAKEN: {self.stats.shortcuts}")
    (setv self.seconds seconds)
    (.say self f"TOTAL RUNTIME: {seconds :.3f} seconds")))
