;;; The EXECUTOR (chapter 8): carries out a plan tree in order, checking each
;;; condition against the real-world model, planning in detail from the present
;;; world for every condition that was assumed and does not hold ("EXECUTION
;;; PLANNING BEGINNING"), checking an operator's preconditions before its action,
;;; and taking the shortcuts whose conditions are seen true.  When such a planning
;;; lacks facts the robot cannot see from here, looking.hy goes where they can be.

(import interpreter.planner.lisp [lisp-items]
        interpreter.planner.plan [SUB SHORTCUT ASSUMPTION executes executes-ex]
        interpreter.planner.hierarchical_planner [Planner]
        interpreter.conniver.matcher [instantiate has-vars is-ground]
        interpreter.lisp.errors [HairryError PlanningError]
        interpreter.planner.operators [ActionRefused]
        interpreter.lisp.printer [to-string])

(setv UNCOUNTED #("DOMINANCE" "OBSERVATION"))   ; assumptions the REVIEW's first figure leaves out

(defclass ExecutionError [HairryError]
  "An action that cannot be carried out, or a condition that cannot be planned for.")

(defclass TakeShortcut [Exception]
  "Unwinds execution to the node a shortcut replaces (chapter 8: the IF element)."
  (defn __init__ [self tag ex]
    (.__init__ (super) tag)
    (setv self.tag tag self.ex ex)
    None))

(defclass GoalHolds [Exception]
  "Unwinds execution to a node whose goal has come to hold (chapter 8: the PROG is dropped)."
  (defn __init__ [self node]
    (.__init__ (super) node.name)
    (setv self.node node)
    None))

(defclass Planning []
  "One planning during execution: its alternatives (None if it failed), its Planner, the error, whether it searched."
  ;; searched False: a failure remembered from the same model, given without a search.
  (setv __slots__ #("alts" "planner" "err" "searched"))
  (defn __init__ [self alts planner err searched]
    (setv self.alts alts self.planner planner self.err err self.searched searched)
    None))

(defn actions-after [entries k]
  "The actions a frame has left after its entry k: those of the sub-plans after it, and its own."
  (+ 1 (sum (gfor e (cut entries (+ k 1) None) :if (= e.kind SUB) (len (executes e.sub))))))

(defclass Executor []
  "Executes plans against the real world (simulated or asked), planning as it goes."
  (defn __init__ [self run]
    (setv self.run run
          self.session run.session
          self.transcript run.transcript
          self.observer run.observer
          self.stats run.stats
          self.open []              ; the plans being executed, outermost first
          self.nodes []             ; the condition nodes being executed, outermost first
          self.caveats []           ; (cond doors) of the LINKAIDs the running link must keep
          self.started 0            ; where the running plan's actions begin in the review
          self.failed {}            ; (goal level model-version forbid) -> the Planning that failed there
          self.forbid [])           ; conditions execution planning may not assume (found unplannable)
    None)

  (defn known [self c]
    "TRUE, FALSE or UNKNOWN in the real-world model."
    (.session.known self c))

  ;; ------------------------------------------------------------------
  ;; PROG, FACT, ASSUMPTION and ACTION (chapter 8)

  (defn execute [self root [caveats []] [serves None]]
    "Execute one plan (a link, with the caveats of the plan it links, or a main goal)."
    ;; serves: the main-goal plan a link leads into; when its goal comes to hold on
    ;; the way, the link is dropped with it.
    (.append self.open root)
    (when serves (.append self.nodes serves))
    (setv self.caveats caveats self.started (len self.run.review) tr self.session.trace)
    (when (.on? tr 1)
      (.say tr 1 "EXECUTOR" (+ f"EXECUTING {root.name} {(.show self root.goal)}"
                               (if serves f", A LINK INTO {serves.name}" ""))))
    (try (.execute-node self root 0)
         (except [g GoalHolds]
           (when (or (is serves None) (is-not g.node serves)) (raise)))
         (finally (.remove self.open root)
                  (when serves (.remove self.nodes serves))
                  (setv self.caveats []))))

  (defn forbidden? [self e]
    "True when a caveat forbids the shortcut e (7.2): taking it would break a LINKAID."
    ;; A caveat is in force while its condition is not seen true and the link has not
    ;; yet passed one of its doors; the shortcut may go when its own plan passes one.
    (setv passed (set (gfor a (cut self.run.review self.started None) x (lisp-items a) (str x))))
    (setv ahead (set (gfor ex (executes-ex e.sub) x (lisp-items (.action ex instantiate)) (str x))))
    (for [#(c doors) self.caveats]
      (when (and (!= (.known self c) "TRUE")
                 (not (any (gfor d doors (or (in d passed) (in d ahead))))))
        (return True)))
    False)

  (defn execute-node [self node depth]
    "A condition PROG: dropped when its goal already holds, else its EXECUTE frame is run."
    (when (= (.known self node.goal) "TRUE")
      (when (.session.trace.on? self 2)
        (.say self.session.trace 2 "EXECUTOR" f"{node.name} {(.show self node.goal)} HOLDS: DROPPED"))
      (return))
    (.append self.nodes node)
    (try (try (.execute-ex self node.ex depth)
              (except [sc TakeShortcut]
                ;; Everything down to the tagged node is dropped; the replacement runs.
                (when (!= sc.tag node.name) (raise))
                (+= self.stats.shortcuts 1)
                (when (.session.trace.on? self 1)
                  (.say self.session.trace 1 "EXECUTOR" f"SHORTCUT TAKEN: {node.name} {(.show self node.goal)} REPLACED"))
                ;; What the robot looks for from now on is the replacement, not the part replaced.
                (setv (get self.observer.replaced (id node)) sc.ex)
                (try (.execute-ex self sc.ex depth)
                     (finally (.pop self.observer.replaced (id node) None)))))
         (except [g GoalHolds]
           (when (is-not g.node node) (raise)))
         (finally (.pop self.nodes))))

  (defn plan-for-false [self c depth [ahead None]]
    "A condition found false: plan for it, unless a goal it serves has come to hold meanwhile."
    ;; ahead: for an assumption, where it stands, (entries index) of its frame
    ;; E.g. a door to be closed, its state assumed (6.4.2), is seen closed already:
    ;; the PROG whose goal holds is dropped (chapter 8), outermost first.
    (for [node self.nodes]
      (when (= (.known self node.goal) "TRUE")
        (when (.session.trace.on? self 1)
          (.say self.session.trace 1 "EXECUTOR" f"{node.name} {(.show self node.goal)} HOLDS NOW: ABANDONED"))
        (raise (GoalHolds node))))
    (if (is ahead None) (.achieve self c depth) (.false-assumption self c depth ahead)))

  (defn false-assumption [self c depth ahead]
    "An assumption found false: make it true, or plan again the goal of a frame enclosing it, as the domain says."
    ;; Not in the thesis, which always makes it true: the domain's FALSE-ASSUMPTION
    ;; methods say MAKE-TRUE, REPLAN, or CHEAPER.  A goal planned again is the one, of the
    ;; frames of this plan that enclose the assumption, whose new plan and what is left
    ;; above it take the fewest actions; CHEAPER weighs making c true among them.
    ;; A SEARCH assumption (a place a thing may be in) found false is planned again, unless
    ;; the domain says otherwise: the thing is not there, and bringing it there is no search.
    (setv search (= (. (get #* ahead) atype) "SEARCH")
          how (cond self.session.policy.weigh-false-assumptions
                      (.session.domain.on-false self c (if search "REPLAN" "MAKE-TRUE"))
                    search "REPLAN"
                    True "MAKE-TRUE"))
    (when (= how "MAKE-TRUE") (return (.achieve self c depth)))
    (setv frames (.enclosing self) options [])
    (when (= how "CHEAPER")
      (setv make (.plan-for self c))
      (when make.alts
        (.append options #((+ (len (executes (. (get make.alts 0) root))) (actions-after #* ahead)
                              (get (get frames 0) 1))
                           None))))
    (for [#(node above) frames]
      (setv again (.plan-for self node.goal))
      (when again.alts
        (.append options #((+ (len (executes (. (get again.alts 0) root))) above) node))))
    ;; Ties go to making it true, then to the innermost frame.
    (setv node (if options (get (min options :key (fn [o] (get o 0))) 1) None))
    (when (.session.trace.on? self 1)
      (.say self.session.trace 1 "EXECUTOR"
            (+ f"ASSUMPTION {(.show self c)} FALSE: "
               (if node f"{node.name} {(.show self node.goal)} PLANNED AGAIN" "MADE TRUE"))))
    (when (is node None) (return (.achieve self c depth)))
    (.achieve self node.goal depth)
    (raise (GoalHolds node)))

  (defn enclosing [self]
    "The frames of the running plan from the innermost out: (node, actions its enclosing frames have left after it)."
    ;; Up to the plan's root: a plan made during execution is no sub-plan of the frame it serves.
    (setv chain [(get self.nodes -1)] rest [])
    (for [node (cut self.nodes -2 None -1)]
      (setv entries node.ex.pcs.entries
            k (next (gfor #(i e) (enumerate entries) :if (and (= e.kind SUB) (is e.sub (get chain -1))) i) None))
      (when (is k None) (break))
      (.append rest (actions-after entries k))
      (.append chain node))
    ;; rest[j]: the actions chain[j+1] has left once chain[j]'s goal holds
    (lfor #(i node) (enumerate chain) #(node (sum (cut rest i None)))))

  (defn execute-ex [self ex depth]
    "Run an EXECUTE frame: its preconditions in order, then its action."
    (setv pcs ex.pcs deferred [] entries (list pcs.entries))
    (for [#(k e) (enumerate entries)]
      (.settle self deferred depth)
      (cond (= e.kind SUB) (.execute-node self e.sub depth)
            (= e.kind SHORTCUT) (.consider-shortcut self e)
            True (.check-entry self e (instantiate e.cond pcs.bindings) deferred depth
                               (when (= e.kind ASSUMPTION) #(entries k)))))
    (.settle self deferred depth)
    (.perform self ex depth))

  (defn check-entry [self e c deferred depth [ahead None]]
    "A FACT or ASSUMPTION entry e (its condition c): go on if c holds, plan for it if not, wait if it is unknown."
    ;; ahead: for an ASSUMPTION, (entries index) of where it stands (plan-for-false).
    ;; A pattern (an unbound variable) is left to the action's own check.
    (when (has-vars c) (return))
    (setv k (.known self c))
    (when (and (= k "UNKNOWN") (.observer.observe-if-possible self c))
      (setv k (.known self c)))
    (.trace-condition self "CONDITION" c k)
    (cond (= k "TRUE") (.count-satisfied self e depth)
          (= k "FALSE") (.plan-for-false self c depth ahead)
          ;; Unknown and not visible here: decide once it is seen, or at the action.
          True (.append deferred #(c e ahead))))

  (defn consider-shortcut [self e]
    "An IF element: take the shortcut when its condition is seen true."
    (setv k (.known self e.cond))
    (when (and (= k "UNKNOWN") (.observer.observe-if-possible self e.cond))
      (setv k (.known self e.cond)))
    (.trace-condition self "SHORTCUT CONDITION" e.cond k)
    (when (and (= k "TRUE") (not (.forbidden? self e)))
      (raise (TakeShortcut e.replace e.sub))))

  (defn settle [self deferred depth]
    "Deal with each deferred condition whose truth has become known since."
    (for [d (list deferred)]
      (setv #(c e ahead) d k (.known self c))
      (when (!= k "UNKNOWN")
        (.trace-condition self "DEFERRED CONDITION" c k)
        (.remove deferred d)
        (if (= k "TRUE") (.count-satisfied self e depth) (.plan-for-false self c depth ahead)))))

  (defn trace-condition [self what c k]
    "Trace (level 2) a condition checked in the real-world model and its truth there."
    (when (.session.trace.on? self 2)
      (.say self.session.trace 2 "EXECUTOR" f"{what} {(.show self c)}: {k}")))

  (defn count-satisfied [self e depth]
    "Count entry e of a main-goal or link plan found true when it came to be executed."
    ;; Our reading of the REVIEW's first figure (docs/fidelity.md, "The REVIEW's
    ;; figures"): not the entries of plans made during execution, just planned from
    ;; the present world; not a DOMINANCE assumption, which stands for the dominated
    ;; operator (6.4.3), not for a fact of any model; not an OBSERVATION assumption
    ;; of a shortcut's plan, which stands for the observation the shortcut is taken
    ;; at (6.7.2: planned in the world "expected to exist after the observation").
    (when (and (= depth 0) (not-in e.atype UNCOUNTED))
      (+= self.stats.database 1)))

  (defn perform [self ex depth]
    "Check the operator's preconditions in the real world, meet the unmet, then act."
    (setv action (.action ex instantiate) op ex.op)
    (for [_ (range self.session.policy.max-precondition-rounds)]
      (setv #(unmet b) (.first-unmet self op (dict ex.pcs.bindings)))
      (when (is unmet None)
        (.act self action op b)
        (return))
      (when (has-vars unmet)
        (raise (ExecutionError f"cannot execute {(.show self action)}: nothing satisfies {(.show self unmet)}")))
      (.plan-for-false self unmet depth))
    (raise (ExecutionError f"cannot execute {(.show self action)}: its preconditions cannot all be met")))

  (defn first-unmet [self op b]
    "The first precondition of op (highest rank first) not true in the real world, and the bindings."
    (setv initial (.session.initial self))
    (for [#(rank p) (sorted op.preconditions :key (fn [rp] (- (get rp 0))))]
      (setv c (instantiate p b))
      (if (has-vars c)
          (do (setv hits (.session.interp.db.getall self c initial b))
              (if hits
                  (setv b (dict (get (get hits 0) 1)))
                  (return #(c b))))
          (do (setv k (.known self c))
              (when (and (= k "UNKNOWN") (.observer.observe-if-possible self c))
                (setv k (.known self c)))
              (.trace-condition self "PRECONDITION" c k)
              (when (!= k "TRUE") (return #(c b))))))
    #(None b))

  (defn act [self action op b]
    "Execute one action: announce it, change the world and the model, then look around."
    (setv room (.session.robot-room self))
    (.say self.transcript (+ "*****EXECUTE ACTION: " (.join " " (map str (lisp-items action)))))
    (when (.session.trace.on? self 1)
      (.say self.session.trace 1 "EXECUTOR" f"ACTION {(.show self action)} IN {room}"))
    (when self.run.world
      (try (.run.world.execute self action self.session.domain.operators self.session.interp)
           (except [err ActionRefused]
             (raise (ExecutionError (+ "the real world refused the action: " err.message))))))
    (setv initial (.session.initial self) db self.session.interp.db)
    (for [#(_ d) op.deletions]
      (setv pattern (instantiate d b))
      (if (is-ground pattern)
          (.session.unlearn self pattern)
          (.session.unlearn-pattern self pattern)))
    (for [#(_ a) op.additions]
      (.session.learn self (instantiate a b)))
    (.append self.run.review action)
    (when (!= room (.session.robot-room self))
      (.observer.look-around self (.run.open-plans self) (.run.open-goals self))
      (.run.looker.check-trips self)))

  ;; ------------------------------------------------------------------
  ;; Planning during execution

  (defn achieve [self c depth]
    "Plan c in detail from the present world (EXECUTION PLANNING) and execute the plan."
    (when (>= depth self.session.policy.max-execution-depth)
      (raise (ExecutionError f"cannot satisfy {(.show self c)}: execution planning nested too deep")))
    (+= self.stats.planned 1)
    (.say self.transcript f"EXECUTION PLANNING BEGINNING {(.show self c)}")
    (setv tr self.session.trace)
    (when (.on? tr 1) (.say tr 1 "EXECUTOR" f"EXECUTION PLANNING {(.show self c)}"))
    (with [(.nested tr)]
      (setv alts (try (.run.looker.plan-or-look self c depth)
                      (except [err ExecutionError]
                        (when (.on? tr 1) (.say tr 1 "EXECUTOR" f"NO PLAN: {err.message}"))
                        (raise))))
      (setv root (. (get alts 0) root))
      (.say self.transcript f"FINISHED PLANNING {root.name} {(.show self c)}")
      (when (.on? tr 1) (.say tr 1 "EXECUTOR" f"PLANNED {root.name} {(.show self c)}"))
      (.execute-planned self c root depth)))

  (defn execute-planned [self c root depth]
    "Execute root, planned for c; if it assumed what cannot be made good, plan c again without it."
    (.append self.open root)
    (try (.execute-node self root (+ depth 1))
         (except [err ExecutionError]
           (setv bad (.unmakeable self c err))
           (when (is bad None) (raise))
           (when (.session.trace.on? self 1)
             (.say self.session.trace 1 "EXECUTOR"
                   f"{(.show self bad)} CANNOT BE MADE TRUE: {(.show self c)} PLANNED AGAIN WITHOUT ASSUMING IT"))
           (.remove self.open root)
           (.append self.forbid bad)
           (try (return (.achieve self c depth))
                (except [again ExecutionError]
                  ;; Tried again once: the planning that encloses this one does not.
                  (setv again.cond None)
                  (raise))
                (finally (.remove self.forbid bad)
                         (.append self.open root))))
         (finally (.remove self.open root))))

  (defn unmakeable [self c err]
    "The assumption known false that no plan can make true behind err, when c may be planned without it."
    ;; Not in the thesis: the plan assumed a condition now known false that no plan
    ;; can make true; c is planned again without assuming it (once).
    (setv bad (getattr err "cond" None))
    (if (or (not self.session.policy.forbid-unmakeable-assumptions)
            (is bad None) (= (.show self bad) (.show self c))
            (!= (.known self bad) "FALSE")
            (in (.show self bad) (lfor f self.forbid (.show self f))))
        None
        bad))

  (defn model-version [self]
    "What the real-world model and the protections are now, as far as planning is concerned."
    ;; The model's stamp changes with every fact added to or removed from it (asking,
    ;; acting); the protections are compared as written, so one set aside and another
    ;; added in between is a change too.
    #((.stamp (.session.initial self))
      (tuple (lfor p self.session.protected (.show self p)))))

  (defn plan-for [self c [ignore-protection False] [max-steps None]]
    "Plan c in detail from the present world: a Planning, with the plan or the planner that failed and why."
    ;; ignore-protection: True sets every satisfied goal's protection aside; a number
    ;; sets aside those of goals ranked below it.  A planning that failed is not run
    ;; again while the model it failed in is unchanged: it would fail again.
    (setv remember self.session.policy.remember-failed-plannings
          version (when remember (.model-version self))
          key (when remember
                #((.show self c) (str ignore-protection) version
                  (tuple (lfor f self.forbid (.show self f))))))
    (when (in key self.failed)
      (setv failed (get self.failed key))
      (return (Planning None failed.planner failed.err False)))
    (setv planner (Planner self.session :phase "EXECUTION" :min_rank 1
                           :observe self.observer.observe-missing
                           :max_steps (or max-steps self.run.max-steps)
                           :ignore-protection ignore-protection :forbid (list self.forbid)))
    (try (Planning (.plan planner "MG" c (.session.initial self)) planner None True)
         (except [err PlanningError]
           (setv failed (Planning None planner err True))
           ;; Only a planning that saw nothing new on the way failed in that model; a
           ;; planning cut short by a smaller step limit may succeed with the full one,
           ;; and one stopped by its CPU limit, on a less loaded machine.
           (when (and remember (= version (.model-version self)) (is max-steps None)
                      (!= (getattr err "limit" None) "seconds"))
             (setv (get self.failed key) failed))
           failed)))

  (defn show [self x]
    "The printed form of a datum."
    (to-string x)))
