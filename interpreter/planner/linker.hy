;;; The LINKER (chapter 7): plans links from where the robot is to the
;;; LINKCONDITIONs of the main-goal plans that may go next, checks each link
;;; against the plan's LINKAIDs, and chooses one plan to link (shortest link,
;;; then the one-in-one-out rule).

(require interpreter.planner.lisp [lq])
(import interpreter.planner.lisp [car cdr S lisp-items]
        interpreter.planner.plan [walk-entries plan-actions SUB FACT ASSUMPTION SHORTCUT]
        interpreter.planner.hierarchical_planner [Planner]
        interpreter.planner.domain [method-error]
        interpreter.conniver.matcher [instantiate]
        interpreter.lisp.data [Cons Symbol T from-iter lisp-list equal]
        interpreter.lisp.errors [PlanningError]
        interpreter.lisp.printer [to-string])

;; The step limit of a trial link (can the robot still be linked there?), for the
;; thesis's floor plan: a yes or no needs less search than a link to run.
(setv TRIAL-STEPS 3000)

(defclass Choice []
  "The main goal linked next: its chosen subplan and the link plan to run first (or None)."
  (defn __init__ [self mg alt link [broken []] [goal None] [look-first False]]
    (setv self.mg mg self.alt alt self.link link
          self.ways []              ; conditions that would keep a sure way it cuts off: one is made true first
          self.broken broken        ; assumptions whose LINKAIDs the link breaks: replan (7.3)
          self.goal goal            ; the link's goal, the LINKCONDITION a replan must keep
          self.look-first look-first) ; look for the facts other links lacked before running it
    None))

(defn in-actions [n]
  "n actions, in words."
  (if (= n 1) "1 action" f"{n} actions"))

(defclass LinkCondition []
  "A plan's LINKAGE assumption: its name, its condition and its LINKAIDs."
  (setv __slots__ #("name" "cond" "aids"))
  (defn __init__ [self name cond aids]
    (setv self.name name self.cond cond self.aids aids)
    None))

(defclass Pair []
  "A subplan that needs a link: its main goal, the subplan, its first LinkCondition."
  (setv __slots__ #("mg" "alt" "lc"))
  (defn __init__ [self mg alt lc]
    (setv self.mg mg self.alt alt self.lc lc)
    None))

(defclass LinkFrame []
  "One distinct link (from the robot's room to a LINKCONDITION): its LINK frame's name and the link alternatives."
  (setv __slots__ #("name" "alts"))
  (defn __init__ [self name [alts None]]
    (setv self.name name self.alts (or alts []))
    None))

(defclass Candidate []
  "A planned link into a subplan: its actions, the main goal, the subplan, the link alternative, its LINK name, the LINKAIDs it breaks."
  (setv __slots__ #("cost" "mg" "alt" "la" "name" "broken"))
  (defn __init__ [self cost mg alt la name broken]
    (setv self.cost cost self.mg mg self.alt alt self.la la self.name name
          self.broken broken)      ; the assumed conditions whose LINKAIDs the link breaks
    None))

(defclass Wrap []
  "A bare plan root in the place of an alternative."
  (defn __init__ [self root] (setv self.root root) None))

(defclass Linker []
  "Chooses the next main-goal plan to execute and plans the link into it."
  (defn __init__ [self run]
    (setv self.run run
          self.session run.session
          self.transcript run.transcript
          self.trace run.session.trace  ; --trace: LINKER lines on stderr
          self.saved {}             ; (from, to) -> link alternatives planned before (7.2)
          self.live {}              ; id of a main goal -> a link into it can be planned now
          self.cut-off {}           ; ids of the main goals a plan was found to cut off, in this choice
          self.sure-now None        ; the places the robot is sure to reach now, in this choice
          self.hoped-now None       ; those it may reach now if the unknown is as hoped (hoped_way_back)
          self.sure-from {}         ; (place, id of a main goal) -> the places sure from there now, its goal kept
          self.sure-cuts {}         ; id of a subplan -> the conditions that keep the sure way it cuts off
          self.wanted [])           ; the unknown facts the last link planning failed on
    None)

  (defn linkconditions [self alt]
    "The LINKAGE assumptions of a plan, as LinkConditions."
    (lfor #(pcs _ e) (walk-entries alt.root)
          :if (and (= e.kind ASSUMPTION) (= e.atype "LINKAGE"))
          (LinkCondition e.name (instantiate e.cond pcs.bindings) e.linkaids)))

  (defn output-linkage [self lc]
    "The fact of the real-world model that lc's link starts from: (INROOM HAIRRY-REASONER R4)."
    (setv items (lisp-items lc))
    (setv pattern (from-iter (+ (cut items 2) (lfor _ (cut items 2 None) (S "?")))))
    (setv hits (.session.interp.db.getall self pattern (.session.initial self)))
    (if hits (get (get hits 0) 0) pattern))

  (defn choose [self mgs source [pending None]]
    "Link one of mgs: a Choice (its broken LINKAIDs, if any, call for a replan, 7.3), or None."
    ;; pending: every plan of the class still to run (mgs are those that may run now)
    (setv self.sure-now None self.hoped-now None self.sure-from {} self.sure-cuts {})
    (setv choice (.choose-one self mgs source pending))
    ;; Not in the thesis: the plan chosen cuts off a sure way to another plan's start
    ;; (every plan strands the robot); the robot first makes another way, if it can.
    (when choice
      (setv choice.ways (.get self.sure-cuts (id choice.alt) [])))
    choice)

  (defn choose-one [self mgs source pending]
    "The Choice of choose, before a sure way is looked at."
    (setv pending (or pending mgs) self.wanted [] self.live {} self.cut-off {})
    (setv #(free pairs) (.sort-subplans self mgs))
    (when (.trace.on? self 2)
      (.trace.say self 2 "LINKER"
                  (+ "already linked: " (or (.join ", " (gfor #(m a) free (.about self m a))) "none")
                     "; to link: " (or (.join ", " (gfor p pairs (.about self p.mg p.alt))) "none"))))
    (setv fallback None fallback-level None)
    (when free
      (setv #(fallback fallback-level) (.choose-linked self free pending))
      (when (or (= fallback-level 0) (not pairs)) (return fallback)))
    (when (not pairs) (return None))
    (setv links (.plan-links self pairs source)
          candidates (.candidates self pairs links))
    (when (.trace.on? self 1) (.trace-links self pairs links candidates))
    (when (not candidates) (return fallback))
    (setv pick (.pick-shortest self candidates) look-first False)
    (setv level (.strands? self pick.mg pick.alt pick.la.root pending))
    (when level
      (when (.trace.on? self 1)
        (.trace.say self 1 "LINKER" f"{pick.name} into {(.about self pick.mg pick.alt)} {(.verdict self level)}"))
      (setv #(pick look-first)
            (.pick-not-stranding self pick level pairs links candidates pending fallback-level))
      (when (is pick None) (return fallback)))
    (when (.trace.on? self 1)
      (.trace.say self 1 "LINKER"
                  (+ f"link chosen: {pick.name} into {(.about self pick.mg pick.alt)}"
                     (if look-first ", after a look for the facts the other links lacked" ""))))
    (.say self.transcript f"LINKS SUCCESSFULLY PLANNED ({pick.name})")
    ;; A goal is replanned once; after that its link is taken as it is.
    (Choice pick.mg pick.alt pick.la.root (if (not pick.mg.replanned) pick.broken [])
            pick.la.root.goal look-first))

  (defn sort-subplans [self mgs]
    "#(free pairs): the subplans of mgs already linked as #(mg alt), and the Pairs of those that need a link."
    (setv free [] pairs [])
    (for [mg mgs]
      (for [alt mg.alts]
        (setv lcs (.linkconditions self alt))
        (if (or (not lcs) (= (.session.known self (. (get lcs 0) cond)) "TRUE"))
            (.append free #(mg alt))
            (.append pairs (Pair mg alt (get lcs 0))))))
    #(free pairs))

  (defn choose-linked [self free pending]
    "#(Choice level) for the subplan already linked to run next, level its stranding verdict (strands?)."
    ;; Already linked: the LINKCONDITION holds where the robot is (9.1, 6:42:34).
    (setv #(mg alt) (.one-in-one-out self free))
    (setv level (.strands? self mg alt None pending))
    (when (.trace.on? self 1)
      (.trace.say self 1 "LINKER"
                  (+ f"{(.about self mg alt)} is already linked: its LINKCONDITION holds here"
                     (if level f"; it {(.verdict self level)}" ""))))
    (when level
      ;; Not in the thesis: a plan after which the robot could not be linked to
      ;; the other plans of the class (a door it closes shuts it in) waits, if
      ;; another can go first and leave the robot a way on.
      ;; The first that does is taken: the rest are not graded.
      (setv other (next (gfor #(m a) free :if (not (.strands? self m a None pending True)) #(m a)) None))
      (when other
        (when (.trace.on? self 1)
          (.trace.say self 1 "LINKER" f"{(.about self #* other)} goes first: it leaves the robot a way on"))
        (return #((Choice #* other None) 0))))
    #((Choice mg alt None) level))

  (defn candidates [self pairs links]
    "A Candidate for every link planned into a pair's subplan."
    (lfor p pairs
          :setv entry (get links (.pair-key self p.lc.cond))
          la entry.alts
          (.candidate self p la entry.name)))

  (defn candidate [self p la name]
    "The Candidate of link alternative la (of LINK frame name) into pair p's subplan."
    (Candidate (len (plan-actions la.root instantiate)) p.mg p.alt la name
               (.broken-linkaids self la p.lc.aids)))

  (defn pick-shortest [self candidates]
    "The candidate chosen by 7.2: a shortest link keeping its LINKAIDs, else one to replan for (7.3)."
    ;; Only the shortest links are considered (7.2); when none of them keeps its
    ;; plan's LINKAIDs, that plan is replanned to accept the link (7.3).
    (setv shortest (min (gfor c candidates c.cost)))
    (setv best-ones (lfor c candidates :if (= c.cost shortest) c))
    (setv ok (lfor c best-ones :if (not c.broken) c))
    (when (not ok)
      ;; No shortest link keeps its plan's LINKAIDs: the link is chosen all the same
      ;; and the plan is replanned to accept it (7.3), unless that was tried.
      (setv fresh (lfor c best-ones :if (not c.mg.replanned) c))
      (if fresh
          (setv ok [(get fresh 0)])
          (setv kept (lfor c candidates :if (not c.broken) c)
                ok (if kept
                       (lfor c kept :if (= c.cost (min (gfor k kept k.cost))) c)
                       best-ones))))
    (setv pick (get (.one-in-one-out self (lfor c ok #(c.mg c))) 1))
    (when (.trace.on? self 1)
      (.trace.say self 1 "LINKER"
                  (+ f"by 7.2, {pick.name} into {(.about self pick.mg pick.alt)} ({(in-actions pick.cost)}): "
                     (cond (and (not pick.broken) (> pick.cost shortest))
                           "no shortest link keeps its LINKAIDs and a replan was tried: the shortest that does"
                           (not pick.broken)
                           (if (> (len ok) 1)
                               f"a shortest link that keeps its LINKAIDs, chosen of {(len ok)} (one-in-one-out, then the fewest known actions)"
                               "the shortest link that keeps its LINKAIDs")
                           (not pick.mg.replanned)
                           f"no shortest link keeps its LINKAIDs; {pick.mg.name} is to be replanned for it (7.3)"
                           True
                           "no link keeps its LINKAIDs and a replan was tried; taken as it is"))))
    pick)

  (defn pick-not-stranding [self pick level pairs links candidates pending fallback-level]
    "#(candidate look-first) to run instead of pick, which strands the robot (level); None: the plan already linked."
    ;; As above: another link that keeps its plan's LINKAIDs and leaves the robot
    ;; a way on goes first; if there is none, the plan already linked does.
    ;; Not in the thesis: the links planned together end with the first found, so
    ;; a plan whose link is longer may have none yet; its link is planned on its own.
    ;; fallback-level: the verdict of the plan already linked (None: there is none)
    (.extend candidates (.more-links self pairs links candidates))
    ;; Graded cheapest first: the first that leaves a way on is the answer, and the
    ;; rest (each a look-ahead planning per other plan) are graded only for the trace.
    ;; Once the least verdict is 1, only one of 0 changes the answer: the rest are
    ;; asked only whether they strand the robot at all.
    (setv graded [] all-of-them (.trace.on? self 2) least level)
    (for [c (sorted candidates :key (fn [c] c.cost)) :if (and (not c.broken) (is-not c pick))]
      (setv at-all (and (not all-of-them) (<= least 1))
            l (.strands? self c.mg c.alt c.la.root pending at-all))
      (when (or (= l 0) (not at-all))
        (.append graded #(l c))
        (setv least (min least l)))
      (when (and (= l 0) (not all-of-them)) (break)))
    (setv others (lfor #(l c) graded :if (= l 0) c))
    (when (.trace.on? self 2)
      (for [#(l c) graded]
        (.trace.say self 2 "LINKER" f"{c.name} into {(.about self c.mg c.alt)} {(.verdict self l)}")))
    (when (.trace.on? self 1)
      (.trace.say self 1 "LINKER"
                  (cond others f"{(. (get others 0) name)} goes first: it leaves the robot a way on"
                        (and (is-not fallback-level None) (<= fallback-level least))
                        "the plan already linked goes first: it strands the robot no worse"
                        (< least level)
                        f"{(. (get (lfor #(l c) graded :if (= l least) c) 0) name)} goes first: it strands the robot less"
                        True "no other plan strands the robot less")))
    (cond others #((get others 0) False)
          ;; Not in the thesis: when every plan strands the robot, one that cuts off
          ;; only links that cannot be planned now either goes before one that cuts
          ;; off a link the robot could take now (a door closed behind it for good).
          (and (is-not fallback-level None) (<= fallback-level least)) #(None False)
          True
          (do (when (< least level)
                (setv pick (get (lfor #(l c) graded :if (= l least) c) 0)))
              ;; Not in the thesis: every plan strands the robot, and some link failed
              ;; for want of facts; the caller looks for them before running this one.
              #(pick (bool (and self.wanted self.session.policy.look-before-stranding))))))

  (defn about [self mg alt]
    "The names of a main goal and one of its subplans, for the trace."
    f"{mg.name} {alt.root.ex.pcs.name}")

  (defn verdict [self level]
    "A strands? verdict in words, for the trace."
    (get #("leaves the robot a way on" "strands the robot blindly (links not plannable now either)"
           "strands the robot for good (a link plannable now is cut off)")
         level))

  (defn trace-links [self pairs links candidates]
    "Trace the links planned (level 1) and each candidate (level 2)."
    (for [entry (.values links)]
      (setv into (list (dict.fromkeys (gfor p pairs :if (is (get links (.pair-key self p.lc.cond)) entry)
                                            (.about self p.mg p.alt))))
            costs (sorted (set (gfor c candidates :if (= c.name entry.name) c.cost))))
      (.trace.say self 1 "LINKER"
                  (+ f"link {entry.name} into {(.join ", " into)}: "
                     (if entry.alts
                         f"{(len entry.alts)} alternative(s) of {(.join "/" (map str costs))} action(s)"
                         "none planned"))))
    (when (.trace.on? self 2)
      (for [c candidates]
        (.trace.say self 2 "LINKER"
                    (+ f"candidate {c.name} into {(.about self c.mg c.alt)}: {(in-actions c.cost)}, "
                       (if c.broken
                           f"breaks the LINKAIDs of {(.join " " (map to-string c.broken))}"
                           "keeps its LINKAIDs"))))))

  (defn more-links [self pairs links candidates]
    "Candidates for the pairs whose links were not planned (the search ended first), each planned alone."
    (setv have (set (gfor c candidates (id c.alt))) out [])
    (for [p pairs]
      (setv key (.pair-key self p.lc.cond) entry (get links key))
      (when (and (not entry.alts) (not-in (id p.alt) have))
        (setv planner (Planner self.session :phase "LINK" :min_rank 2
                               :observe self.run.observer.observe-missing
                               :max_steps self.run.max-steps))
        (try (setv alts (.plan planner "LINK" p.lc.cond (.session.initial self) entry.name))
             (except [PlanningError] (setv alts [])))
        (setv entry.alts alts (get self.saved key) alts)
        (setv self.run.link-roots (+ self.run.link-roots (lfor a alts a.root)))
        (for [la alts] (.append out (.candidate self p la entry.name)))))
    out)

  (defn strands? [self mg alt link mgs [at-all False]]
    "0 if after link and alt every other plan of mgs can be linked; 2 if one linkable now cannot, else 1 (at-all: 1 for either)."
    ;; The plans found cut off before, in this choice, are tried first: the verdict
    ;; does not depend on the order, and each try is a planning.
    (setv others (lfor m mgs :if (is-not m mg) m) policy self.session.policy
          others (+ (lfor m others :if (in (id m) self.cut-off) m)
                    (lfor m others :if (not-in (id m) self.cut-off) m)))
    (when (or (not others) (not policy.avoid-stranding)) (return 0))
    ;; The world the plan leaves, as the plan expects it (6.9.2's OUT-WORLD), with
    ;; the real world under it; nothing is asked about a world not yet there.
    (setv planner (Planner self.session :phase "LINK" :min_rank 2 :max_steps (.scaled self.session TRIAL-STEPS)))
    (setv ctx (.push (.session.initial self)) added (set))
    (when link (.replay planner link ctx added None None))
    (.replay planner alt.root ctx added None None)
    ;; The trial links are thrown away: their frames are dropped and the names they
    ;; took given out again, so that the run's names are those of the plans it keeps.
    (setv level (.link-verdict self others ctx at-all))
    ;; Not in the thesis: a plan that strands the robot and after which it is no longer
    ;; sure to reach a place another plan starts from, whatever the unknown facts are,
    ;; when it is sure now, strands it for good (a door closed behind it, the others
    ;; opening towards it); the ways to keep one are noted (cuts-sure-way?).
    (cond (and level policy.sure-way-on (.cuts-sure-way? self mg alt others ctx))
          (if (or at-all (not policy.stranding-grades)) 1 2)
          ;; Not in the thesis either (sure_way_after_others): a plan that leaves every
          ;; link plannable may still cut the way another plan will need once it has run.
          (and (not level) policy.sure-way-on policy.sure-way-after-others
               (.cuts-later-way? self mg others ctx))
          1
          True level))

  (defn link-verdict [self others ctx at-all]
    "The verdict of strands? by trial links from ctx into others."
    (setv level 0 policy self.session.policy)
    (with [_ (.fork self.session.interp.db.frames)]
      (for [m others]
        (setv goals (.start-goals self m))
        ;; A link that cannot be planned now either only makes the verdict 1; one is enough.
        (when (and goals (or (= level 0) (.linkable-now? self m goals))
                   (not (any (gfor g goals (.session.interp.db.here-item self g ctx))))
                   (not (any (gfor g goals (.can-link? self g ctx [m.goal])))))
          (setv (get self.cut-off (id m)) True)
          ;; Without the grades, the first plan cut off is the verdict.
          (when (or at-all (not policy.stranding-grades)) (return 1))
          (if (.linkable-now? self m goals) (return 2) (setv level 1)))))
    level)

  (defn start-goals [self m]
    "The LINKCONDITIONs of m's subplans; with sure_way_on, a subplan needing no link gives the robot's place its plan found."
    ;; Not in the thesis (sure_way_on): a plan already linked is cut off too when the
    ;; robot can no longer get back to where it starts.
    (lfor a m.alts
          :setv lcs (.linkconditions self a)
          :setv g (cond lcs (. (get lcs 0) cond)
                        self.session.policy.sure-way-on
                        (let [p (.start-place self a)] (when (is-not p None) (.session.robot-in self p))))
          :if (is-not g None)
          g))

  (defn cuts-sure-way? [self mg alt others world]
    "True when a place one of others starts from is sure to be reached now but not from world, left by mg's plan alt."
    (when (is self.sure-now None)
      (setv self.sure-now (or (.sure-places self (.session.initial self) []) #())))
    (when (not self.sure-now) (return False))
    (setv after (.sure-places self world [mg.goal]))
    (when (is after None) (return False))
    (for [m others]
      (setv places (lfor a m.alts :setv p (.start-place self a) :if (is-not p None) (str p)))
      (when (and places (any (gfor p places (in p self.sure-now)))
                 (not (any (gfor p places (in p after)))))
        (setv (get self.cut-off (id m)) True
              (get self.sure-cuts (id alt))
              (.ways-back self world [mg.goal] (next (gfor p places :if (in p self.sure-now) p))))
        (when (.trace.on? self 2)
          (.trace.say self 2 "LINKER" f"after {mg.name}, the robot is no longer sure to reach where {m.name} starts"))
        (return True)))
    False)

  (defn cuts-later-way? [self mg others world]
    "True when, from where one of others starts and with its goal kept, a place another starts from is sure now but not from world, left by mg's plan."
    (setv starts (dfor m others :setv p (.first-start self m) :if (is-not p None) (id m) p))
    (for [q others :if (in (id q) starts)]
      (setv from (get starts (id q)) key #(from (id q)))
      (when (not-in key self.sure-from)
        (setv (get self.sure-from key) (or (.sure-places self (.session.initial self) [q.goal] :place from) #())))
      (setv now (get self.sure-from key))
      (setv cut (lfor m others :if (and (is-not m q) (in (id m) starts)
                                        (in (str (get starts (id m))) now)) m))
      (when (not cut) (continue))
      (setv after (or (.sure-places self world [mg.goal q.goal] :place from) #()))
      (for [m cut]
        (when (not-in (str (get starts (id m))) after)
          (setv (get self.cut-off (id m)) True)
          (when (.trace.on? self 2)
            (.trace.say self 2 "LINKER"
                        f"after {mg.name} and then {q.name}, the robot is no longer sure to reach where {m.name} starts"))
          (return True))))
    False)

  (defn first-start [self m]
    "The place m's first subplan starts from (start-place), or None."
    (next (gfor a m.alts :setv p (.start-place self a) :if (is-not p None) p) None))

  (defn start-place [self alt]
    "The place alt starts from: its LINKCONDITION's, else the place of the robot it found as a fact; None if neither."
    (setv lcs (.linkconditions self alt))
    (if lcs
        (.session.domain.agent-place self (. (get lcs 0) cond))
        (next (gfor #(pcs _ e) (walk-entries alt.root)
                    :if (= e.kind FACT)
                    :setv p (.session.domain.agent-place self (instantiate e.cond pcs.bindings))
                    :if (is-not p None)
                    p)
              None)))

  (defn run-way-methods [self cls world keep [more {}] [place None]]
    "The lists the domain's cls methods give for where world puts the robot (or for place), keep kept (more: other bindings); None if no method runs."
    (setv db self.session.interp.db
          pattern (.session.robot-in self (if (is place None) (S "?PLACE") place)))
    (when (is pattern None) (return None))
    (if (is place None)
        (do (setv hits (.getall db pattern world))
            (when (not hits) (return None))
            (setv fact (get (get hits 0) 0)))
        (setv fact pattern))
    (setv out None)
    (for [#(m mb) (.matching-methods db (S cls) fact {})]
      (setv got (.run-method db m mb (| {(S "PRESENT") world (S "KEEP") (from-iter keep) (S "HOPE") None} more)))
      (when (and (is-not got None) (not (isinstance got Cons)))
        (raise (method-error m got "it must give a list")))
      (setv out (+ (or out []) (list (lisp-items got)))))
    out)

  (defn sure-places [self world keep [hope False] [place None]]
    "The names of the places the domain's REACHABLE methods say the robot is sure to reach from where world puts it (or from place), keep kept (hope: may reach, the unknown as hoped); None if none says."
    (setv places (.run-way-methods self "REACHABLE" world keep {(S "HOPE") (if hope T None)} place))
    (when (is-not places None) (set (map str places))))

  (defn ways-back [self world keep place]
    "The conditions the domain's WAY-BACK methods say would, made true now, keep the robot a sure way from world to place."
    ;; Not in the thesis either (hoped_way_back): with no sure way to make, the methods
    ;; may name ways through rooms the robot reaches only if the unknown is as hoped;
    ;; making one, it goes and sees.
    (when (is self.hoped-now None)
      (setv self.hoped-now (if self.session.policy.hoped-way-back
                               (or (.sure-places self (.session.initial self) [] :hope True) #())
                               #())))
    (or (.run-way-methods self "WAY-BACK" world keep {(S "TO") (S place)
                                                       (S "NOW") (from-iter (map S (sorted self.sure-now)))
                                                       (S "HOPED") (from-iter (map S (sorted self.hoped-now)))})
        []))

  (defn linkable-now? [self m goals]
    "True when a link into m (one of its LINKCONDITIONs goals) can be planned from the present world."
    ;; Kept for one choice: the world does not change while the LINKER chooses.
    (when (not-in (id m) self.live)
      (setv world (.session.initial self))
      (setv (get self.live (id m))
            (or (any (gfor g goals (.session.interp.db.here-item self g world)))
                (any (gfor g goals (.can-link? self g world [m.goal]))))))
    (get self.live (id m)))

  (defn can-link? [self goal world [forbid []]]
    "True when a link to goal can be planned from world, assuming none of forbid."
    ;; Not in the thesis: a link into a plan may not assume that plan's own goal holds
    ;; (a door to be opened, assumed open to pass through on the way to open it).
    (setv planner (Planner self.session :phase "LINK" :min_rank 2 :max_steps (.scaled self.session TRIAL-STEPS)
                           :forbid (if self.session.policy.link-not-assuming-own-goal forbid [])))
    (try (.plannable? planner "LINK" goal world)
         (except [PlanningError] False)))

  (defn caveats [self alt]
    "The caveats of a link into alt (7.2): (cond doors) of each LINKAID with doors."
    (setv lcs (.linkconditions self alt))
    (if lcs
        (lfor aid (. (get lcs 0) aids)
              :setv #(aname c doors) (lisp-items aid)
              :if doors
              #(c (lfor d (lisp-items doors) (str d))))
        []))

  (defn accepts? [self alt link goal]
    "True when a (replanned) subplan's LINKCONDITION is goal and link keeps its LINKAIDs."
    (setv lcs (.linkconditions self alt))
    (and lcs (equal (. (get lcs 0) cond) goal)
         (not (.broken-linkaids self (Wrap link) (. (get lcs 0) aids)))))

  (defn one-in-one-out [self options]
    "Among (mg x) options, one whose main goal has a single subplan, else any; the likeliest."
    (setv single (lfor o options :if (= (len (. (get o 0) alts)) 1) o))
    ;; Ties left are broken by what is known now (our reading, docs/fidelity.md):
    ;; the subplan expected to need the fewest actions.
    (if self.session.policy.prefer-fewest-known-actions
        (min (or single options) :key (fn [o] (.option-cost self (get o 1))))
        (get (or single options) 0)))

  (defn option-cost [self x]
    "The expected actions of a subplan, or of a Candidate's link and subplan."
    (if (isinstance x Candidate)
        (+ (.expected-cost self x.la) (.expected-cost self x.alt))
        (.expected-cost self x)))

  (defn expected-cost [self alt]
    "The actions the subplan is expected to take, as far as the real world is known now."
    (get (.estimate-node self alt.root) 0))

  (defn estimate-node [self node]
    "(actions jump) for a condition node; jump is (tag replacement-actions) still unwinding."
    (setv #(n jump) (.estimate-ex self node.ex))
    (if (and jump (= (get jump 0) node.name))
        #((+ n (get jump 1)) None)
        #(n jump)))

  (defn estimate-ex [self ex]
    "(actions jump) for an EXECUTE frame: a shortcut seen open is taken, a false assumption costs one more."
    (setv n 0 pcs ex.pcs)
    (for [e pcs.entries]
      (cond (= e.kind SUB)
            (do (setv #(m jump) (.estimate-node self e.sub))
                (+= n m)
                (when jump (return #(n jump))))
            (and (= e.kind SHORTCUT) (= (.session.known self e.cond) "TRUE"))
            (return #(n #(e.replace (get (.estimate-ex self e.sub) 0))))
            (and (= e.kind ASSUMPTION)
                 (= (.session.known self (instantiate e.cond pcs.bindings)) "FALSE"))
            (+= n 1)))
    #((+ n 1) None))

  (defn pair-key [self lc]
    "The key of a link pair: from the robot's present position to lc."
    #((to-string (.output-linkage self lc)) (to-string lc)))

  (defn plan-links [self pairs source]
    "Announce the link pairs and plan each distinct one from the present world: {pair-key LinkFrame}."
    ;; CONNIVER lists grow at the front: each main goal's pairs are pushed as a
    ;; block, so the last goal's come first, and names are given from the end
    ;; (9.1, 6:38:43: LINK372 for MG132 is printed before LINK357 for MG1).
    (setv blocks {})
    (for [p pairs] (.append (.setdefault blocks p.mg.name []) p))
    (setv ordered (lfor b (reversed (list (.values blocks))) p b p))
    (setv links {})
    (for [p (reversed ordered)]
      (setv key (.pair-key self p.lc.cond))
      (when (not-in key links)
        (setv (get links key) (LinkFrame (.session.cgen self "LINK")))))
    ;; One entry per LINK frame (9.1, 6:44:17): subplans that need the same link
    ;; share its frame, and the first of them stands for it.
    (setv firsts {})
    (for [p ordered] (.setdefault firsts (. (get links (.pair-key self p.lc.cond)) name) p))
    (setv shown (lfor #(name p) (.items firsts)
                      :setv lc p.lc.cond
                      (lq (~(S name) (~(.output-linkage self lc) ~lc)
                           (~(S source) ~None ~(S p.mg.name) ~(S p.lc.name) ~(S p.alt.root.ex.pcs.name))))))
    (.say self.transcript (+ "INITIATE LINK PLANNING " (.join " " (gfor f shown (to-string f)))))
    (setv todo [])
    (for [#(key entry) (.items links)]
      (setv saved (.get self.saved key))
      (if (and saved (all (gfor la saved (.still-valid? self la))))
          (setv entry.alts saved)
          (.append todo #(key entry))))
    (setv self.wanted [])
    (when todo
      ;; Every link is planned at once, breadth first in "parallel" (7.1).
      (setv planner (Planner self.session :phase "LINK" :min_rank 2
                             :observe self.run.observer.observe-missing
                             :max_steps self.run.max-steps))
      (setv goals (lfor #(key entry) todo
                        #(entry.name (get (lfor p pairs :if (= (to-string p.lc.cond) (get key 1)) p.lc.cond)
                                          0))))
      (try (setv dones (.plan-many planner "LINK" goals (.session.initial self)))
           (except [PlanningError] (setv dones (lfor _ todo []))))
      (setv self.wanted (lfor f planner.failures f.cond))
      (for [#(#(key entry) alts) (zip todo dones)]
        (setv entry.alts alts (get self.saved key) alts)
        (setv self.run.link-roots (+ self.run.link-roots (lfor a alts a.root)))))
    links)

  (defn still-valid? [self la]
    "True when no assumption of a saved link, nor a fact it found in the real world, is now known false."
    ;; Not in the thesis: a door the link passed, open when it was planned, may have
    ;; been closed since (a goal met on the way); the link is planned again.
    (setv facts-too self.session.policy.stale-saved-links)
    (for [#(pcs _ e) (walk-entries la.root)]
      (when (and (or (= e.kind ASSUMPTION)
                     (and facts-too (= e.kind FACT) (!= (str e.db) "PRESENT")))
                 (= (.session.known self (instantiate e.cond pcs.bindings)) "FALSE"))
        (return False)))
    True)

  (defn broken-linkaids [self la aids]
    "The assumed conditions whose LINKAIDs link la breaks (7.2): it passes none of their doors."
    (setv actions (plan-actions la.root instantiate))
    (setv mentioned (set (gfor a actions x (lisp-items a) (str x))))
    (setv broken [])
    (for [aid aids]
      (setv #(aname c doors) (lisp-items aid))
      (when (and doors (!= (.session.known self c) "TRUE")
                 (not (any (gfor d (lisp-items doors) (in (str d) mentioned)))))
        (.append broken c)))
    broken)

  (defn say [self text]
    "One line of the transcript."
    (.transcript.say self text)))
