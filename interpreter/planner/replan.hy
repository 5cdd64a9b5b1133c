;;; Replanning (7.3): when no shortest link keeps a plan's LINKAIDs, only the part
;;; of the plan that rests on the broken assumption is planned again -- the
;;; condition node whose PRECONDITIONS frame holds the assumption -- from the
;;; world at that point of the plan, without that assumption.  The rest of the
;;; plan stays as it was (Figure 9-4), and an assumption that is still unknown
;;; comes back as a shortcut (Figure 7-1's SC592).

(import interpreter.planner.lisp [car cdr S lisp-items]
        interpreter.planner.plan [walk-entries node-named ASSUMPTION SUB PENDING SHORTCUT]
        interpreter.planner.hierarchical_planner [Planner UnknownFailure]
        interpreter.planner.shortcut_generator [add-shortcuts]
        interpreter.conniver.matcher [instantiate]
        interpreter.lisp.data [equal]
        interpreter.lisp.errors [PlanningError]
        interpreter.lisp.printer [to-string])

(defn broken-entry [alt broken]
  "(pcs entry) of the first ASSUMPTION of alt whose condition is among broken, or None."
  (for [#(pcs _ e) (walk-entries alt.root)]
    (when (and (= e.kind ASSUMPTION)
               (any (gfor b broken (equal b (instantiate e.cond pcs.bindings)))))
      (return #(pcs e))))
  None)

(defn holder [root pcs]
  "(parent-pcs index node) for the condition node whose PCS is pcs; parent None at the root."
  (when (is root.ex.pcs pcs) (return #(None None root)))
  (for [#(p i e) (walk-entries root)]
    (when (and (= e.kind SUB) (is e.sub.ex.pcs pcs)) (return #(p i e.sub))))
  None)

(defn resumable [session set-aside node broken]
  "The backpoints' alternatives for node's part that rest on none of broken nor on a fact known false: each a copy rooted at the part."
  (setv out [])
  (for [a set-aside]
    (setv n (node-named a.root node.name))
    (when (is n None) (continue))
    (setv ok True)
    (for [#(pcs _ e) (walk-entries n)]
      (when (= e.kind ASSUMPTION)
        (setv c (instantiate e.cond pcs.bindings))
        (when (or (any (gfor b broken (equal b c))) (= (.known session c) "FALSE"))
          (setv ok False)
          (break))))
    (when ok
      (setv b (.clone a))
      (setv b.root (node-named b.root node.name) b.world-at None)
      (.append out b)))
  out)

(defn replan-alternative [session alt broken max-steps [set-aside []] [failures []]]
  "(new alternatives, the Planner that made them) for alt, the part resting on broken planned again; None if none."
  ;; set-aside: the alternatives the plan's search left on backpoints; those for the
  ;; part are taken up again first (Figure 9-4: A90, (STATE D3-12 OPEN), assumed in
  ;; the first planning), and the part is planned afresh only when none completes.
  ;; failures: the unknown-failures of the planning that set them aside, which may
  ;; give the new plan shortcuts as they would a planning afresh.
  (setv found (broken-entry alt broken))
  (when (is found None) (return None))
  (setv #(pcs e) found)
  (setv #(parent i node) (holder alt.root pcs))
  (setv planner (Planner session :forbid broken :max_steps max-steps))
  ;; The world the part starts in: the real world now, with the plan's earlier steps.
  (setv planner.world (.initial session))
  (setv world (if parent (. (.local-world planner alt parent i) ctx) (.initial session)))
  (setv trace session.trace)
  (when (.on? trace 2)
    (.say trace 2 "CONTROLLER"
          (+ f"replanning {node.name} {(to-string node.goal)} without "
             (.join " " (map to-string broken)))))
  (setv parts [] again (resumable session set-aside node broken))
  (when again
    (.extend planner.failures failures)
    ;; A broken assumption still unknown is an unknown-failure, as a planning afresh
    ;; meets it: its shortcut runs the old plan (restore-old-plan).
    (for [#(p _ x) (walk-entries node)]
      (setv c (instantiate x.cond p.bindings))
      (when (and (= x.kind ASSUMPTION) x.missing (any (gfor b broken (equal b c)))
                 (= (.known session c) "UNKNOWN"))
        (.append planner.failures (UnknownFailure c x.missing p.name (.pcs-goal planner alt p) p.op
                                                  (dict p.bindings)))))
    (when (.on? trace 2)
      (.say trace 2 "CONTROLLER" f"{(len again)} alternative(s) for {node.name} taken up from the backpoints"))
    (try (setv parts (.resume planner again world))
         (except [PlanningError] (setv parts []))))
  (when (not parts)
    (try (setv parts (.plan planner "PC" node.goal world node.name))
         (except [PlanningError]
           (.say trace 2 "CONTROLLER" "no new plan for that part: the plan is kept")
           (return None))))
  (when (.on? trace 2)
    (.say trace 2 "CONTROLLER" f"{(len parts)} new way(s) for {node.name}"))
  (for [part parts] (restore-old-plan session part node broken))
  ;; One new alternative per way found for the part, the rest of the plan shared;
  ;; the part's unknown-failures may give shortcuts for the whole plan too (7.3:
  ;; "one shortcut (D15-16) was a direct consequence of the new planning").
  #((lfor part parts
          (do (setv new (.clone alt))
              (setv (. (named-node new.root node.name) ex) part.root.ex)
              (add-shortcuts planner new)
              new))
    planner))

(defn restore-old-plan [session part node broken]
  "Make a shortcut on a broken assumption run the old plan of the part (7.3, Figure 9-5)."
  ;; "Taking this shortcut would be equivalent to executing the original plan":
  ;; its LINKCONDITION is where the observation is made, and its unplanned
  ;; low-rank conditions become CRITICALITY assumptions (Figures 7-1, 9-5).
  (for [#(pcs _ e) (walk-entries part.root)]
    (when (and (= e.kind SHORTCUT) (= e.replace node.name)
               (any (gfor b broken (equal b e.cond))))
      (setv old (.clone node.ex) entries old.pcs.entries)
      (for [x entries]
        (cond (and (= x.kind ASSUMPTION) (= x.atype "LINKAGE"))
              (setv x.atype "OBSERVATION")
              (= x.kind PENDING)
              (setv x.kind ASSUMPTION x.atype "CRITICALITY" x.name (.cgen session "A"))))
      ;; The figures print the CRITICALITY assumption before the DOMINANCE one.
      (setv crit (lfor x entries :if (= x.atype "CRITICALITY") x))
      (for [x crit] (.remove entries x))
      (setv at (next (gfor #(k x) (enumerate entries) :if (= x.atype "DOMINANCE") k) (len entries)))
      (setv (cut entries at at) crit)
      (setv e.sub old))))

(defn named-node [root name]
  "The condition node of a plan called name."
  (when (= root.name name) (return root))
  (for [#(_ _ e) (walk-entries root)]
    (when (and (= e.kind SUB) (= e.sub.name name)) (return e.sub)))
  (raise (PlanningError f"internal: no node {name} in the plan")))
