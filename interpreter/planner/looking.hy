;;; Going to look (not in the thesis): when a planning fails for want of facts the
;;; robot cannot see from where it is, it plans a route to a room they can be seen
;;; from (their CONCLUSIVE environments, 6.3), goes there as EXECUTION PLANNING,
;;; asks, and the planning is tried again (chapter 5: observing is asking).  Used by
;;; the EXECUTOR's planning during execution, the MAINGOAL planner and the CONTROLLER.
;;; The policy (policy.hy) decides each part: go_to_look turns it all off, so that a
;;; planning that fails for want of facts fails as in the thesis.

(import interpreter.planner.lisp [car]
        interpreter.planner.plan [conclusive-rooms hypothesized]
        interpreter.planner.hierarchical_planner [Planner]
        interpreter.planner.executor [ExecutionError]
        interpreter.conniver.matcher [instantiate]
        interpreter.lisp.errors [PlanningError]
        interpreter.lisp.printer [to-string])

(defclass Trip []
  "A trip to look under way: the facts, still unknown when it set out, that it went for, and those its route hopes true."
  (setv __slots__ #("facts" "hoped"))
  (defn __init__ [self facts [hoped #()]]
    (setv self.facts facts self.hoped hoped)
    None))

(defclass LookDone [Exception]
  "Unwinds a trip to look (look-for) once a fact it went for has been learned on the way."
  (defn __init__ [self trip]
    (.__init__ (super) "look done")
    (setv self.trip trip)
    None))

(defclass Looker []
  "Goes where the facts a planning lacks can be seen, and plans again with what it learns."
  (defn __init__ [self run]
    (setv self.run run
          self.session run.session
          self.transcript run.transcript
          self.observer run.observer
          self.executor run.executor
          self.stats run.stats
          self.looking 0            ; how deep in going to look we are
          self.trips []             ; the Trips to look under way, outermost first
          self.no-hypotheses {}     ; goal (printed) -> its hypothetical plannings failed in a row
          self.hypotheses-kept 0    ; times a hypothetical plan's facts were used again, not planned
          self.retry-spent 0)       ; search steps spent on failed plannings tried again
    None)

  (defn [property] max-looks [self]
    "The looks one planning during execution may take (the policy's max_looks)."
    self.session.policy.max-looks)

  (defn [property] retry-budget [self]
    "The search steps the run may spend on failed plannings during execution tried again."
    ;; Tried again after a look, or with protections set aside; once spent, such a
    ;; planning is not tried again (the policy's retry_budget, in step limits).
    (* self.session.policy.retry-budget self.run.max-steps))

  (defn known [self c]
    "TRUE, FALSE or UNKNOWN in the real-world model."
    (.session.known self c))

  (defn show [self x]
    "The printed form of a datum."
    (to-string x))

  ;; ------------------------------------------------------------------
  ;; Planning during execution, looking when facts are missing

  (defn plan-or-look [self c depth]
    "Plan c; when that fails for want of facts, look for them and try again (not in the thesis)."
    ;; What the satisfied goals protect may be what stands in the way: if no plan
    ;; keeps them all, the least critical protections are set aside first (6.1:
    ;; rank is criticality), then all; the CONTROLLER plans again for a goal undone.
    ;; At each of these, what is missing is looked for before going on: with it
    ;; known, the plan may keep more.  Every look learns a fact, so this ends; the
    ;; plannings tried again share the run's retry budget, so it ends soon.
    (setv looks 0 first-err None spent False kept {})
    (for [level (+ [False] (.relaxations self))]
      (.trace-relaxed self c level)
      (while True
        (setv tried (if (is first-err None)
                        (.executor.plan-for self c :ignore-protection level)
                        (.retry self c level)))
        (when (is tried None)
          (when (.session.trace.on? self 1)
            (.say self.session.trace 1 "EXECUTOR" f"RETRY BUDGET SPENT: {(.show self c)} NOT PLANNED AGAIN"))
          (setv spent True)
          (break))
        (when tried.alts (return tried.alts))
        (when (is first-err None) (setv first-err tried.err))
        (setv hoped [])
        (when (or (>= looks self.max-looks) (>= self.looking self.session.policy.max-look-depth)
                  (not (.look-for self (lfor f tried.planner.failures f.cond) depth
                                  (.guesser self tried.planner c kept hoped))))
          (break))
        (when (.counted-look? self hoped) (+= looks 1)))
      (when spent (break)))
    (setv err (ExecutionError (+ f"cannot satisfy {(.show self c)}: " first-err.message
                                 (if spent
                                     f" (the run's budget of {self.retry-budget} search steps for plannings tried again is spent)"
                                     ""))))
    (setv err.cond c)
    (raise err))

  (defn trace-relaxed [self c level]
    "Trace (level 1) the protections set aside for planning c at this level of relaxation."
    (when (and (is-not level False) (.session.trace.on? self 1))
      (.say self.session.trace 1 "EXECUTOR"
            (+ (if (is level True)
                   "EVERY PROTECTION SET ASIDE"
                   f"PROTECTIONS OF GOALS RANKED BELOW {level} SET ASIDE")
               f" TO PLAN {(.show self c)}"))))

  (defn retry [self c level]
    "Plan c again (after a look, or with protections set aside) within the run's retry budget: a Planning, or None when spent."
    ;; A failing planning here may spend its whole step limit every time, and on a
    ;; large floor plan going to look may go on for long; the steps spent on retries
    ;; that fail are counted, and once the budget is spent none is tried.
    (setv left (- self.retry-budget self.retry-spent))
    (when (<= left 0) (return None))
    (setv tried (.executor.plan-for self c :ignore-protection level
                                    :max-steps (when (< left self.run.max-steps) left)))
    (when (and (not tried.alts) tried.searched) (+= self.retry-spent tried.planner.steps))
    tried)

  (defn relaxations [self]
    "The ways to set protections aside, least first: rank thresholds, then True (all)."
    (if (and self.session.policy.relax-protections self.session.protected)
        (+ (cut (sorted (set (gfor p self.session.protected
                                   (.session.domain.rank self (car p)))))
                1 None)
           [True])
        []))

  (defn hypotheses [self planner c [kept None]]
    "The unknown facts the shortest plan for c would rest on, in execution order, were they true."
    ;; Planned like planner planned c, taking every unknown fact as true (and asking
    ;; nothing); the plan is not executed, only read for where to look.  Its search is
    ;; cut short at a share of the step limit (the policy's hypothesis_step_fraction):
    ;; taking everything unknown as true opens every route, and a long search here
    ;; would cost more than a look.  A goal whose hypothetical planning failed
    ;; hypothesis_failures_max times running is not planned so again.
    ;; kept: a dict the caller's loop of looks keeps; the last plan's facts are used
    ;; again while none has been found false and some are still unknown (the robot
    ;; keeps to its hypothesis; only looking was done in between).
    (setv key (.show self c) policy self.session.policy
          steps (int (* planner.max-steps policy.hypothesis-step-fraction)))
    (when (or (<= steps 0) (>= (.get self.no-hypotheses key 0) policy.hypothesis-failures-max))
      (return []))
    (setv mark #(key planner.phase planner.min-rank (str planner.ignore-protection)
                 (tuple (lfor f planner.forbid (.show self f)))
                 (tuple (lfor p planner.protect (.show self p)))))
    (when (and policy.keep-hypothesis kept (= (get kept "mark") mark) (is (get kept "world") planner.world))
      (setv hs (get kept "facts") ks (lfor h hs (.known self h)))
      (when (and (not-in "FALSE" ks) (in "UNKNOWN" ks))
        (+= self.hypotheses-kept 1)
        (return (lfor #(h k) (zip hs ks) :if (= k "UNKNOWN") h))))
    (setv h (Planner self.session :phase planner.phase :min_rank planner.min-rank
                     :max_steps steps :labels planner.labels :protect planner.protect
                     :ignore-protection planner.ignore-protection :forbid planner.forbid
                     :hypothesize True :shorten self.run.shorten))
    (try (setv done (.plan h "MG" c planner.world))
         (except [PlanningError]
           (setv (get self.no-hypotheses key) (+ (.get self.no-hypotheses key 0) 1))
           (return [])))
    (setv (get self.no-hypotheses key) 0)
    (setv hs (hypothesized (. (get done 0) root) instantiate))
    (when (is-not kept None)
      (.update kept {"mark" mark "world" planner.world "facts" hs}))
    hs)

  (defn guesser [self planner c kept hoped]
    "A function giving the hypotheses for c (as planner planned it) and keeping in hoped those still unknown."
    (fn []
      (setv hs (.hypotheses self planner c kept))
      (setv (cut hoped) (lfor h hs :if (= (.known self h) "UNKNOWN") h))
      hs))

  (defn counted-look? [self hoped]
    "Whether a look counts against its loop's looks: not when it found a fact of hoped true and none false."
    ;; Not in the thesis (the policy's free_confirming_looks): a look that bears out the
    ;; hypothetical plan it was made for is a step along that plan's way, as a free-space
    ;; replanner walks on while what it sees agrees with its plan; only a look that breaks
    ;; the plan, or was made without one, is counted.  Each look not counted learns one of
    ;; the plan's facts, and the plan has finitely many, so the loop still ends.
    (setv ks (lfor h hoped (.known self h)))
    (not (and self.session.policy.free-confirming-looks (in "TRUE" ks) (not-in "FALSE" ks))))

  ;; ------------------------------------------------------------------
  ;; Going to look

  (defn look-for [self facts depth [guess None]]
    "Learn one of the facts planning wanted: ask if it is visible here, else go where it is."
    ;; guess: a function giving the unknown facts the shortest plan would rest on were
    ;; they true (hypotheses); before going anywhere, those are looked for first, in the
    ;; order that plan would meet them.
    (when (not self.session.policy.go-to-look) (return False))
    (setv facts (.distinct self facts) tr self.session.trace)
    (when (.on? tr 1)
      (.say tr 1 "EXECUTOR" (+ "GOING TO LOOK FOR " (.join ", " (map self.show facts)))))
    (when (.ask-here self facts) (return True))
    (setv hs [])
    (when (and guess self.session.policy.hypothesize-where-to-look
               (.viewpoints self facts #{(.session.robot-room self)}))
      (setv hs (lfor h (guess) :if (= (.known self h) "UNKNOWN") h))
      (when (.ask-here self hs) (return True))
      (setv facts (.distinct self (+ hs facts))))
    (setv before (len self.observer.asked))
    (+= self.looking 1)
    (try (.go-look self facts depth (and hs self.session.policy.hope-on-routes-to-look))
         (finally (-= self.looking 1)))
    (> (len self.observer.asked) before))

  (defn ask-here [self facts]
    "Ask about the first of facts the robot can see from where it is; True when one was asked."
    (for [f facts]
      (when (.observer.observe-if-possible self f) (return True)))
    False)

  (defn go-look [self facts depth [hope False]]
    "Go to a room one of facts can be seen from, ring by ring outwards, until something is seen."
    ;; Each room the facts can be seen from (their CONCLUSIVE environments) in turn,
    ;; as EXECUTION PLANNING.  When no route to any of them can be planned for want
    ;; of facts, the rooms those can be seen from are tried next, and so on outwards
    ;; from the robot; the caller plans again with what it has learned.
    (setv before (len self.observer.asked) tried #{(.session.robot-room self)} seen (set facts))
    (for [ring (range self.session.policy.look-rings)]
      (setv rooms (.viewpoints self facts tried) early [])
      (when (not rooms) (break))
      (when (and (= ring 0) hope)
        ;; The first fact a hypothetical plan rests on is looked at first, by a known
        ;; route or else by a hoped one (hope-for-ring), before the other facts.
        (setv firsts (next (gfor f facts :setv vs (.viewpoints self [f] tried) :if vs vs))
              early (.visit-ring self firsts tried seen before depth))
        (when (or (is early None) (.hope-for-ring self firsts seen before depth)) (break)))
      (setv wanted (.visit-ring self rooms tried seen before depth))
      (when (is wanted None) (break))
      (setv wanted (+ early wanted)
            facts (lfor f (.distinct self wanted) :if (not-in f seen) f))
      (.update seen facts))
    (for [f facts] (.observer.observe-if-possible self f)))

  (defn visit-ring [self rooms tried seen before depth]
    "Try each room of rooms not yet tried to look from: None once something is seen, else the facts their routes lacked."
    (setv wanted [])
    (for [r rooms]
      (when (in r tried) (continue))
      (.add tried r)
      (setv route (.route-to self r rooms tried))
      (if route.alts
          ;; A trip that failed on the way goes on to the next room.
          (when (not (.take-trip self route.alts r seen depth)) (continue))
          (.extend wanted (lfor f route.planner.failures f.cond)))
      ;; Something was seen while planning or going: the caller plans again.
      (when (or route.alts (> (len self.observer.asked) before)) (return None)))
    wanted)

  (defn route-to [self r rooms tried]
    "Plan the robot's way into room r (EXECUTION PLANNING): the Planning."
    (setv goal (.session.robot-in self r))
    (+= self.stats.planned 1)
    (.say self.transcript f"EXECUTION PLANNING BEGINNING {(.show self goal)}")
    (setv route (.executor.plan-for self goal))
    (when (not route.alts)
      (when (.session.trace.on? self 1)
        (.say self.session.trace 1 "EXECUTOR" f"NO ROUTE TO {r} TO LOOK FROM: {route.err.message}"))
      (.skip-unreachable self route.planner route.err rooms tried))
    route)

  (defn hope-for-ring [self rooms seen before depth]
    "Go to the first of rooms a route reaches that hopes every unknown fact true: True once something is seen."
    ;; Not in the thesis: no route to a room the facts can be seen from could be
    ;; planned for want of facts.  Rather than look for those facts, ring by ring
    ;; outwards (often far from the robot), the robot sets out as a free-space
    ;; replanner does, hoping each unknown fact on the way true (an ASSUMPTION of type
    ;; HYPOTHESIS, looked at where it can be seen); the trip ends at the first seen
    ;; false (check-trips), and the caller plans again with what was seen.
    (for [r rooms]
      (setv goal (.session.robot-in self r)
            h (Planner self.session :phase "EXECUTION" :min_rank 1 :max_steps self.run.max-steps
                       :forbid (list self.executor.forbid) :hypothesize True))
      (+= self.stats.planned 1)
      (.say self.transcript f"EXECUTION PLANNING BEGINNING {(.show self goal)}")
      (setv alts (try (.plan h "MG" goal (.session.initial self))
                      (except [PlanningError] None)))
      (when alts
        (when (.session.trace.on? self 1)
          (.say self.session.trace 1 "EXECUTOR"
                (+ f"ROUTE TO {r} TO LOOK FROM HOPES FOR: "
                   (.join ", " (map self.show (hypothesized (. (get alts 0) root) instantiate))))))
        (.take-trip self alts r seen depth)
        (return (> (len self.observer.asked) before))))
    False)

  (defn take-trip [self alts r seen depth]
    "Execute the route alts into room r to look for the facts of seen still unknown; False if it failed."
    (setv root (. (get alts 0) root) tr self.session.trace
          trip (Trip (lfor f seen :if (= (.known self f) "UNKNOWN") f)
                     (hypothesized root instantiate)))
    (.say self.transcript f"FINISHED PLANNING {root.name} {(.show self (.session.robot-in self r))}")
    (when (.on? tr 1)
      (.say tr 1 "EXECUTOR" (+ f"TRIP TO LOOK: TO {r} BY {root.name} FOR "
                               (.join ", " (map self.show trip.facts)))))
    (.append self.executor.open root)
    (.append self.trips trip)
    (setv made True)
    (try (with [(.nested tr)] (.executor.execute-node self root (+ depth 1)))
         (except [ExecutionError] (setv made False))
         (except [d LookDone] (when (is-not d.trip trip) (raise)))
         (finally (.remove self.executor.open root) (.pop self.trips)))
    made)

  (defn check-trips [self]
    "End the outermost trip to look whose facts have one now known, or whose route hoped for a fact now false: the caller plans again."
    ;; The rest of the way to the viewpoint was for facts now known; a route that
    ;; hoped for a fact seen false is planned again from here, with it known.
    (setv seen self.session.policy.end-trip-when-seen)
    (for [trip self.trips]
      (setv known (if seen (lfor f trip.facts :if (!= (.known self f) "UNKNOWN") f) [])
            broken (lfor f trip.hoped :if (= (.known self f) "FALSE") f))
      (when (or known broken)
        (when (.session.trace.on? self 1)
          (.say self.session.trace 1 "EXECUTOR"
                (if known
                    (+ "TRIP TO LOOK ENDED, NOW KNOWN: " (.join ", " (map self.show known)))
                    (+ "TRIP TO LOOK ENDED, HOPED FOR IN VAIN: " (.join ", " (map self.show broken))))))
        (raise (LookDone trip)))))

  (defn skip-unreachable [self planner err rooms tried]
    "Mark tried the rooms of rooms that the failed route planning passed through: no route reaches them either."
    ;; A route to room A that failed, searched to the end, planned getting to B by an
    ;; action on the way; from here, in this model, a route to B could then be carried
    ;; on to A, so there is none, and B is not planned again.
    (when (or (not self.session.policy.skip-unreachable-viewpoints) (getattr err "limit" None))
      (return))
    (for [r rooms]
      (when (in (.show self (.session.robot-in self r)) planner.acted-on) (.add tried r))))

  (defn distinct [self xs]
    "xs without repeats, in order."
    (lfor #(k x) (enumerate xs) :if (not-in x (cut xs 0 k)) x))

  (defn viewpoints [self facts tried]
    "The rooms, not in tried, from which one of facts can be seen (CONCLUSIVE), in order."
    (setv rooms [])
    (for [f facts]
      (setv t (.session.unknown-test self f))
      (for [r (or (and t.missing (conclusive-rooms t.result)) [])]
        (when (and (not-in r tried) (not-in r rooms)) (.append rooms r))))
    rooms))
