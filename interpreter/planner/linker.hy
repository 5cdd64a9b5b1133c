;;; The LINKER (chapter 7): plans links from where the robot is to the
;;; LINKCONDITIONs of the main-goal plans that may go next, checks each link
;;; against the plan's LINKAIDs, and chooses one plan to link (shortest link,
;;; then the one-in-one-out rule).

(require interpreter.planner.lisp [lq])
(import interpreter.planner.lisp [car cdr S lisp-items]
        interpreter.planner.plan [walk-entries plan-actions SUB FACT ASSUMPTION SHORTCUT]
        interpreter.planner.hierarchical_planner [Planner]
        interpreter.conniver.matcher [instantiate]
        interpreter.lisp.data [Cons Symbol from-iter lisp-list equal]
        interpreter.lisp.errors [PlanningError]
        interpreter.lisp.printer [to-string])

(defclass Choice []
  "The main goal linked next: its chosen subplan and the link plan to run first (or None)."
  (defn __init__ [self mg alt link [broken []] [goal None] [look-first False]]
    (setv self.mg mg self.alt alt self.link link
          self.broken broken        ; assumptions whose LINKAIDs the link breaks: replan (7.3)
          self.goal goal            ; the link's goal, the LINKCONDITION a replan must keep
          self.look-first look-first) ; look for the facts other links lacked before running it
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
          self.saved {}             ; (from, to) -> link alternatives planned before (7.2)
          self.live {}              ; id of a main goal -> a link into it can be planned now
          self.wanted [])           ; the unknown facts the last link planning failed on
    None)

  (defn linkconditions [self alt]
    "The LINKAGE assumptions of a plan: [(assumption-name cond linkaids) ...]."
    (lfor #(pcs _ e) (walk-entries alt.root)
          :if (and (= e.kind ASSUMPTION) (= e.atype "LINKAGE"))
          #(e.name (instantiate e.cond pcs.bindings) e.linkaids)))

  (defn output-linkage [self lc]
    "The fact of the real-world model that lc's link starts from: (INROOM HAIRRY-REASONER R4)."
    (setv items (lisp-items lc))
    (setv pattern (from-iter (+ (cut items 2) (lfor _ (cut items 2 None) (S "?")))))
    (setv hits (.session.interp.db.getall self pattern (.session.initial self)))
    (if hits (get (get hits 0) 0) pattern))

  (defn choose [self mgs source [strict True] [pending None]]
    "Link one of mgs: a Choice (its broken LINKAIDs, if any, call for a replan, 7.3), or None."
    ;; pending: every plan of the class still to run (mgs are those that may run now)
    (setv pending (or pending mgs))
    (setv free [] pairs [] self.wanted [] self.live {})
    (for [mg mgs]
      (for [alt mg.alts]
        (setv lcs (.linkconditions self alt))
        (if (or (not lcs) (= (.session.known self (get (get lcs 0) 1)) "TRUE"))
            (.append free #(mg alt))
            (.append pairs #(mg alt (get lcs 0))))))
    (setv fallback None)
    (when free
      ;; Already linked: the LINKCONDITION holds where the robot is (9.1, 6:42:34).
      (setv #(mg alt) (.one-in-one-out self free))
      (setv fallback-level (.strands? self mg alt None pending))
      (if fallback-level
          ;; Not in the thesis: a plan after which the robot could not be linked to
          ;; the other plans of the class (a door it closes shuts it in) waits, if
          ;; another can go first and leave the robot a way on.
          (do (setv others (lfor #(m a) free :if (not (.strands? self m a None pending)) #(m a)))
              (cond others (return (Choice #* (get others 0) None))
                    pairs (setv fallback (Choice mg alt None))
                    True (return (Choice mg alt None))))
          (return (Choice mg alt None))))
    (when (not pairs) (return fallback))
    (setv links (.plan-links self pairs source))
    ;; (cost mg alt link-alternative link-name keeps-linkaids?) for every planned link
    (setv candidates [])
    (for [#(mg alt #(aname lc aids)) pairs]
      (setv #(name alts) (get links (.pair-key self lc)))
      (for [la alts]
        (.append candidates #((len (plan-actions la.root instantiate)) mg alt la name
                              (.broken-linkaids self la aids)))))
    (when (not candidates) (return fallback))
    ;; Only the shortest links are considered (7.2); when none of them keeps its
    ;; plan's LINKAIDs, that plan is replanned to accept the link (7.3).
    (setv shortest (min (gfor c candidates (get c 0))))
    (setv best-ones (lfor c candidates :if (= (get c 0) shortest) c))
    (setv ok (lfor c best-ones :if (not (get c 5)) c))
    (when (not ok)
      ;; No shortest link keeps its plan's LINKAIDs: the link is chosen all the same
      ;; and the plan is replanned to accept it (7.3), unless that was tried.
      (setv fresh (lfor c best-ones :if (not (. (get c 1) replanned)) c))
      (if (and fresh strict)
          (setv ok [(get fresh 0)])
          (setv kept (lfor c candidates :if (not (get c 5)) c)
                ok (if kept
                       (lfor c kept :if (= (get c 0) (min (gfor k kept (get k 0)))) c)
                       best-ones))))
    (setv pick (get (.one-in-one-out self (lfor c ok #((get c 1) c))) 1) look-first False)
    (setv level (.strands? self (get pick 1) (get pick 2) (. (get pick 3) root) pending))
    (when level
      ;; As above: another link that keeps its plan's LINKAIDs and leaves the robot
      ;; a way on goes first; if there is none, the plan already linked does.
      ;; Not in the thesis: the links planned together end with the first found, so
      ;; a plan whose link is longer may have none yet; its link is planned on its own.
      (.extend candidates (.more-links self pairs links candidates))
      (setv graded (lfor c (sorted candidates :key (fn [c] (get c 0)))
                         :if (and (not (get c 5)) (is-not c pick))
                         #((.strands? self (get c 1) (get c 2) (. (get c 3) root) pending) c)))
      (setv others (lfor #(l c) graded :if (= l 0) c)
            least (min (+ [level] (lfor #(l c) graded l))))
      (cond others (setv pick (get others 0))
            ;; Not in the thesis: when every plan strands the robot, one that cuts off
            ;; only links that cannot be planned now either goes before one that cuts
            ;; off a link the robot could take now (a door closed behind it for good).
            (and fallback (<= fallback-level least)) (return fallback)
            True
            (do (when (< least level)
                  (setv pick (get (lfor #(l c) graded :if (= l least) c) 0)))
                ;; Not in the thesis: every plan strands the robot, and some link failed
                ;; for want of facts; the caller looks for them before running this one.
                (when self.wanted (setv look-first True)))))
    (setv #(_ mg alt la name broken) pick)
    (.say self.transcript f"LINKS SUCCESSFULLY PLANNED ({name})")
    ;; A goal is replanned once; after that its link is taken as it is.
    (Choice mg alt la.root (if (and strict (not mg.replanned)) broken []) la.root.goal look-first))

  (defn more-links [self pairs links candidates]
    "Candidates for the pairs whose links were not planned (the search ended first), each planned alone."
    (setv have (set (gfor c candidates (id (get c 2)))) out [])
    (for [#(mg alt #(aname lc aids)) pairs]
      (setv key (.pair-key self lc) #(name alts) (get links key))
      (when (and (not alts) (not-in (id alt) have))
        (setv planner (Planner self.session :phase "LINK" :min_rank 2
                               :observe self.run.observer.observe-missing
                               :max_steps self.run.max-steps))
        (try (setv alts (.plan planner "LINK" lc (.session.initial self) name))
             (except [PlanningError] (setv alts [])))
        (setv (get links key) #(name alts) (get self.saved key) alts)
        (setv self.run.link-roots (+ self.run.link-roots (lfor a alts a.root)))
        (for [la alts]
          (.append out #((len (plan-actions la.root instantiate)) mg alt la name
                         (.broken-linkaids self la aids))))))
    out)

  (defn strands? [self mg alt link mgs]
    "0 if after link and alt every other plan of mgs can be linked; 2 if one linkable now cannot, else 1."
    (setv others (lfor m mgs :if (is-not m mg) m))
    (when (not others) (return 0))
    ;; The world the plan leaves, as the plan expects it (6.9.2's OUT-WORLD), with
    ;; the real world under it; nothing is asked about a world not yet there.
    (setv planner (Planner self.session :phase "LINK" :min_rank 2 :max_steps 3000))
    (setv ctx (.push (.session.initial self)) added (set))
    (when link (.replay planner link ctx added None None))
    (.replay planner alt.root ctx added None None)
    ;; The trial links are thrown away: their frames are dropped and the names they
    ;; took given out again, so that the run's names are those of the plans it keeps.
    (setv level 0)
    (with [_ (.fork self.session.interp.db.frames)]
      (for [m others]
        (setv goals (lfor a m.alts :setv lcs (.linkconditions self a) :if lcs (get (get lcs 0) 1)))
        ;; A link that cannot be planned now either only makes the verdict 1; one is enough.
        (when (and goals (or (= level 0) (.linkable-now? self m goals))
                   (not (any (gfor g goals (.session.interp.db.here-item self g ctx))))
                   (not (any (gfor g goals (.can-link? self g ctx [m.goal])))))
          (if (.linkable-now? self m goals) (return 2) (setv level 1)))))
    level)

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
    (setv planner (Planner self.session :phase "LINK" :min_rank 2 :max_steps 3000
                           :forbid forbid))
    (try (.plannable? planner "LINK" goal world)
         (except [PlanningError] False)))

  (defn caveats [self alt]
    "The caveats of a link into alt (7.2): (cond doors) of each LINKAID with doors."
    (setv lcs (.linkconditions self alt))
    (if lcs
        (lfor aid (get (get lcs 0) 2)
              :setv #(aname c doors) (lisp-items aid)
              :if doors
              #(c (lfor d (lisp-items doors) (str d))))
        []))

  (defn accepts? [self alt link goal]
    "True when a (replanned) subplan's LINKCONDITION is goal and link keeps its LINKAIDs."
    (setv lcs (.linkconditions self alt))
    (and lcs (equal (get (get lcs 0) 1) goal)
         (not (.broken-linkaids self (Wrap link) (get (get lcs 0) 2)))))

  (defn one-in-one-out [self options]
    "Among (mg x) options, one whose main goal has a single subplan, else any; the likeliest."
    (setv single (lfor o options :if (= (len (. (get o 0) alts)) 1) o))
    ;; Ties left are broken by what is known now (our reading, docs/fidelity.md):
    ;; the subplan expected to need the fewest actions.
    (min (or single options) :key (fn [o] (.option-cost self (get o 1)))))

  (defn option-cost [self x]
    "The expected actions of a subplan, or of a (cost mg subplan link ...) candidate's link and subplan."
    (if (isinstance x tuple)
        (+ (.expected-cost self (get x 3)) (.expected-cost self (get x 2)))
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
    "Announce the link pairs and plan each distinct one from the present world."
    ;; CONNIVER lists grow at the front: each main goal's pairs are pushed as a
    ;; block, so the last goal's come first, and names are given from the end
    ;; (9.1, 6:38:43: LINK372 for MG132 is printed before LINK357 for MG1).
    (setv blocks {})
    (for [p pairs] (.append (.setdefault blocks (. (get p 0) name) []) p))
    (setv ordered (lfor b (reversed (list (.values blocks))) p b p))
    (setv links {})
    (for [#(mg alt #(aname lc aids)) (reversed ordered)]
      (setv key (.pair-key self lc))
      (when (not-in key links)
        (setv (get links key) [(.session.cgen self "LINK") []])))
    (setv shown (lfor #(mg alt #(aname lc aids)) ordered
                      (lq (~(S (get (get links (.pair-key self lc)) 0)) (~(.output-linkage self lc) ~lc)
                           (~(S source) ~None ~(S mg.name) ~(S aname) ~(S alt.root.ex.pcs.name))))))
    (.say self.transcript (+ "INITIATE LINK PLANNING " (.join " " (gfor f shown (to-string f)))))
    (setv todo [])
    (for [#(key entry) (.items links)]
      (setv saved (.get self.saved key))
      (if (and saved (all (gfor la saved (.still-valid? self la))))
          (setv (get entry 1) saved)
          (.append todo #(key entry))))
    (setv self.wanted [])
    (when todo
      ;; Every link is planned at once, breadth first in "parallel" (7.1).
      (setv planner (Planner self.session :phase "LINK" :min_rank 2
                             :observe self.run.observer.observe-missing
                             :max_steps self.run.max-steps))
      (setv goals (lfor #(key entry) todo
                        #((get entry 0) (get (lfor #(mg alt #(a c d)) pairs
                                                   :if (= (to-string c) (get key 1)) c) 0))))
      (try (setv dones (.plan-many planner "LINK" goals (.session.initial self)))
           (except [PlanningError] (setv dones (lfor _ todo []))))
      (setv self.wanted (lfor f planner.failures f.cond))
      (for [#(#(key entry) alts) (zip todo dones)]
        (setv (get entry 1) alts (get self.saved key) alts)
        (setv self.run.link-roots (+ self.run.link-roots (lfor a alts a.root)))))
    (dfor #(k v) (.items links) k (tuple v)))

  (defn still-valid? [self la]
    "True when no assumption of a saved link, nor a fact it found in the real world, is now known false."
    ;; Not in the thesis: a door the link passed, open when it was planned, may have
    ;; been closed since (a goal met on the way); the link is planned again.
    (for [#(pcs _ e) (walk-entries la.root)]
      (when (and (or (= e.kind ASSUMPTION) (and (= e.kind FACT) (!= (str e.db) "PRESENT")))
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
