;;; The SHORTCUT-GENERATOR (6.7.2): after a plan is complete, each unknown-failure
;;; met while making it is tested against three conditions; when all hold, the
;;; failed operator's plan segment is inserted as (SCn IF cond (REPLACE tag plan))
;;; just after the point where cond can be observed.
;;;
;;;  1. Relevance: some node of the final plan still has the failed operator's goal.
;;;  2. Observability: before that node's action, the plan brings the robot into a
;;;     room of the fact's CONCLUSIVE observation environment.
;;;  3. Improvement: with the fact assumed seen there, the failed operator plans
;;;     from the world of that point with fewer actions than the node has left.
;;;
;;; The HIERARCHICAL-PLANNER applies it to the plans it completes (and replan.hy to
;;; the plans it remakes); the shortcut's own plan is made by a planner the given
;;; one makes (its sub-planner), so that this module does not import the search.

(import interpreter.planner.lisp [car cdr cadr S lisp-items]
        interpreter.planner.plan [Entry CondNode ExNode walk-entries executes conclusive-rooms
                                  SUB FACT ASSUMPTION SHORTCUT PENDING]
        interpreter.conniver.matcher [instantiate]
        interpreter.lisp.data [equal]
        interpreter.lisp.errors [PlanningError]
        interpreter.lisp.printer [to-string])

(defn add-shortcuts [planner alt]
  "Insert into alt every shortcut its planner's unknown-failures allow."
  (setv seen (set))
  (for [f planner.failures]
    (setv key #((to-string f.cond) (to-string f.goal) (str f.op.name)
                (to-string (instantiate f.op.action f.bindings))))
    (when (and f.goal (not-in key seen))
      (.add seen key)
      (try-shortcut planner alt f))))

(defn find-node [root goal]
  "The condition node of the plan whose goal is goal, outermost first; None if none."
  (when (equal root.goal goal) (return root))
  (for [#(pcs _ e) (walk-entries root)]
    (when (and (= e.kind SUB) (equal e.sub.goal goal)) (return e.sub)))
  None)

(defn events [node]
  "The plan under node in execution order: (\"entry\" pcs i e) and (\"action\" ex) events."
  (setv out [] pcs node.ex.pcs)
  (for [#(i e) (enumerate pcs.entries)]
    ;; A sub-plan's entry comes after its events: its goal holds from there on.
    (when (= e.kind SUB) (.extend out (events e.sub)))
    (.append out #("entry" pcs i e)))
  (.append out #("action" node.ex))
  out)

(defn observation-point [planner node env]
  "The first entry under node (a fact, an assumption or a sub-plan's goal) after which the robot is in env's rooms."
  (setv rooms (conclusive-rooms env))
  (when (is rooms None) (return None))
  (setv rooms (lfor r rooms (str r)))
  (setv evs (events node))
  ;; Any point before the node's own action (the last event) will do.
  (for [#(k ev) (enumerate (cut evs -1))]
    (when (= (get ev 0) "action") (continue))
    (setv #(_ pcs i e) ev)
    (when (in e.kind #(FACT ASSUMPTION SUB))
      (setv c (instantiate e.cond pcs.bindings))
      (when (.session.robot-at? planner c rooms)
        (return #(k evs)))))
  None)

(defn try-shortcut [planner alt f]
  "Test one unknown-failure against the three conditions; insert its shortcut if all hold."
  (setv node (find-node alt.root f.goal))
  (when (is node None) (return (say-rejected planner f "not relevant")))        ; 1. relevance
  (for [#(_ _ e) (walk-entries alt.root)]
    (when (and (= e.kind SHORTCUT) (= e.replace node.name) (equal e.cond f.cond))
      (return)))                                                  ; made already
  (setv point (observation-point planner node f.env))
  (when (is point None) (return (say-rejected planner f "not observable")))      ; 2. observability
  (setv #(k evs) point #(_ pcs i e) (get evs k))
  (setv left (len (lfor ev (cut evs (+ k 1) None) :if (= (get ev 0) "action") ev)))
  (setv world (.local-world planner alt pcs (+ i 1)))
  ;; The planner that met the failure makes the shortcut's planner: the search
  ;; depends on this module, not this module on the search.
  (setv sub (.sub-planner planner :phase "SHORTCUT" :observed [f.cond]
                          :labels (dfor a world.added a "PRESENT") :protect planner.options.protect
                          :max_steps planner.options.max-steps))
  (setv sub.world world.ctx)
  (setv root (CondNode "SC" (.cgen planner "SC") f.goal (or (resumed-ex planner f) (.make-ex sub f.op f.bindings))))
  (try (with [(.nested planner.trace)] (setv done (.search-roots sub [root])))
       (except [PlanningError] (return (say-rejected planner f "no plan from there"))))
  (when (not done) (return (say-rejected planner f "no plan from there")))
  (setv best (get done 0))
  (setv n (len (executes best.root)))
  (when (>= n left) (return (say-rejected planner f "no improvement")))       ; 3. improvement
  (.insert pcs.entries (+ i 1)
           (Entry SHORTCUT 0 f.cond :name best.root.name :replace node.name :sub best.root.ex
                  :saving (- left n)))
  (when (.on? planner.trace 1)
    (.say planner.trace 1 "SHORTCUT"
          f"{best.root.name} IF {(to-string f.cond)} REPLACE {node.name}, after entry {(+ i 1)} of {pcs.name}, actions saved {(- left n)}")))

(defn resumed-ex [planner f]
  "A new EXECUTE frame over the PCS frame in which f failed, its entries as they were; None if the frame cannot be taken up again."
  ;; 6.7: after an unknown-failure "the planning environment is still useful and is
  ;; maintained"; the shortcut goes on in it (Figure 6-6's SC79 EX80 holds PCS10 with
  ;; its G12 and G17 from the first search, Figure 9-3's SC345 EX346 holds PCS263).
  ;; Only entries no operator can alter are taken over: they hold at the point the
  ;; shortcut is planned from as well.
  (when (is f.pcs None) (return None))
  (for [e f.pcs.entries]
    (when (and (!= e.kind PENDING)
               (or (!= e.kind FACT) (.domain.alterable? planner (instantiate e.cond f.pcs.bindings))
                   e.linkaids))
      (return None)))
  (ExNode (.cgen planner "EX") None f.op (.clone f.pcs)))

(defn say-rejected [planner f why]
  "The trace line of an unknown-failure that gives no shortcut, and why (level 2)."
  (when (.on? planner.trace 2)
    (.say planner.trace 2 "SHORTCUT" f"none for {(to-string f.cond)} ({f.op.name}): {why}")))
