;;; Explanations of a plan from its recorded reasons (6.7.1, Figure 6-5): why a step
;;; is there, what it rests on, and what became of the unknown-failures (6.7.2).
;;;
;;;   why STEP       the chain of reasons from a step up to the main goal:
;;;                  (ACTION X ...) -> (EXECUTE EX ... TO goal owner) -> the owner's
;;;                  (GOAL PC SATISFY PRECONDITION cond EX2 IN PCS) -> EX2 ... -> MG,
;;;                  each link fetched from the reasons with a CONNIVER pattern, as
;;;                  the thesis asks its questions of them ((6-25));
;;;   rests-on STEP  the assumptions the step depends on: those of its PCS and, for an
;;;                  action, all its sub-plan made (a shortcut's plan apart), each with
;;;                  its type, what it rests on (its tags, 6.5) and its LINKAIDs (7.2);
;;;   unknowns       each unknown-failure the planning met and whether the
;;;                  SHORTCUT-GENERATOR made a shortcut of it, or which of its three
;;;                  conditions failed.
;;;
;;; A STEP is a frame name of the plan (MG, PC, SC, LINK, EX, EXECUTE, PCS, G or A) or
;;; an action, as text: "PUSHTHRUDR BOX6 D12-13 R13" or "(PUSHTHRUDR BOX6 D12-13 R13)"
;;; -- frame numbers change from run to run, actions do not.
;;;
;;; Each function takes a main goal's alternatives (one subplan, or several under OR)
;;; and returns lines of text.  The verdicts on unknown-failures are worked out here
;;; with shortcut_generator.hy's own tests (find-node, observation-point) and the SC entries
;;; of the plan, not by running the generator again.

(require interpreter.planner.lisp [lq])
(import types [SimpleNamespace]
        interpreter.planner.lisp [S lisp-items]
        interpreter.planner.plan [walk-entries conclusive-rooms FACT ASSUMPTION SUB SHORTCUT PENDING]
        interpreter.planner.reasons [plan-reasons fetch-reasons]
        interpreter.planner.shortcut_generator [find-node observation-point]
        interpreter.conniver.matcher [instantiate]
        interpreter.lisp.data [Symbol from-iter equal]   ; Symbol and from-iter: what lq expands to
        interpreter.lisp.errors [PlanningError]
        interpreter.lisp.printer [to-string]
        interpreter.lisp.reader [read-all])

(defclass UnknownStep [PlanningError]
  "A step that names no frame and no action of the plan.")

(defn show [x] "A datum as printed." (to-string x))

(setv SPACE " ")

(defn plural-word [n word] "word, with an s unless n is 1." (if (= n 1) (str word) (+ (str word) "s")))

(defn plural [n word] "n and word, plural unless n is 1: 2 actions." (+ (str n) " " (plural-word n word)))

;;; ====================================================================
;;; The plan's frames, and the step a user names

(defn plan-index [root]
  "Every frame of the plan under root by name: #(kind object pcs ex).

   kind is \"cond\" (a condition frame: MG, PC, LINK), \"sc\" (a SHORTCUT entry),
   \"ex\" (an EXECUTE frame, under its EX, EXECUTE and PCS names) or \"entry\" (a G or
   A entry); pcs and ex are the PCS frame the object stands in and its EXECUTE frame."
  (setv idx {})
  (defn add-ex [ex]
    (for [n [ex.name ex.exec-name ex.pcs.name]]
      (setv (get idx n) #("ex" ex ex.pcs ex)))
    (for [e ex.pcs.entries]
      (cond
        (= e.kind SUB)
        (do (setv (get idx e.sub.name) #("cond" e.sub ex.pcs ex))
            (add-ex e.sub.ex))
        (= e.kind SHORTCUT)
        (do (setv (get idx e.name) #("sc" e ex.pcs ex))
            (add-ex e.sub))
        e.name
        (setv (get idx e.name) #("entry" e ex.pcs ex)))))
  (setv (get idx root.name) #("cond" root None None))
  (add-ex root.ex)
  idx)

(defn step-action [text]
  "The action a step given as text names, as a datum; None if it is not one."
  (setv t (.strip text))
  (when (not (.startswith t "(")) (setv t (+ "(" t ")")))
  (try (setv data (read-all t "<step>"))
       (except [PlanningError] (return None))
       (except [Exception] (return None)))
  (if (= (len data) 1) (get data 0) None))

(defn resolve-step [idx step]
  "The frame names of the plan that step names: itself, or each EXECUTE of that action."
  (setv name (.upper (.strip step)))
  (when (in name idx) (return [name]))
  (setv action (step-action step))
  (when (is action None) (return []))
  (setv out [])
  (for [#(n #(kind obj _ _)) (.items idx)]
    (when (and (= kind "ex") (= n obj.exec-name)
               (equal (.action obj instantiate) action))
      (.append out n)))
  out)

(defn valid-names [alts]
  "A few frame names and an action of the plan, for a message."
  (setv idx (plan-index (. (get alts 0) root)) seen {} action None)
  (for [#(n #(kind obj _ _)) (.items idx)]
    (setv prefix (.rstrip n "0123456789"))
    (when (not-in prefix seen) (setv (get seen prefix) n))
    (when (and (= kind "ex") (is action None) (= n obj.exec-name))
      (setv action (cut (show (.action obj instantiate)) 1 -1))))
  (+ (.join ", " (list (.values seen)))
     (if action (+ ", or an action such as \"" action "\"") "")))

(defn -steps [alts step]
  "#(alt names) for each alternative where step names something; UnknownStep if none."
  (setv found (lfor alt alts
                    :setv names (resolve-step (plan-index alt.root) step)
                    :if names #(alt names)))
  (when (not found)
    (raise (UnknownStep (+ f"no step {step} in the plan of {(show (. (get alts 0) root goal))}; "
                           f"give a frame name such as {(valid-names alts)}"))))
  found)

(defn -prefix [alts alt]
  "The label of a subplan when a goal has several (OR)."
  (if (> (len alts) 1) f"[subplan {alt.root.ex.name}] " ""))

;;; ====================================================================
;;; why: from a step up to the main goal, along the reasons

(defn fetch1 [reasons pattern]
  "The bindings of the first reason that matches pattern, as attributes (b.EX), or None."
  (setv hits (fetch-reasons reasons pattern))
  (if hits (bindings (get (get hits 0) 1)) None))

(defn bindings [b]
  "A match's bindings as an object: b.EX for ?EX."
  (SimpleNamespace #** (dfor #(k v) (.items b) (str k) v)))

(defn kind-phrase [kind] "How a root frame's kind reads." (.get KIND-PHRASES (str kind) "the goal"))

(setv KIND-PHRASES {"MAINGOAL" "the main goal" "LINKCONDITION" "the link condition"
                    "PRECONDITION" "the goal" "SHORTCUT" "the shortcut goal"})

(defn goal-phrase [reasons goal owner [depth 0]]
  "What achieving goal for condition frame owner serves, up to the root: a phrase."
  (setv g (show goal) o (S owner))
  (when (> depth 100) (return f"{g} [{owner}]"))
  (setv b (fetch1 reasons (lq (GOAL ~o SATISFY ?KIND ?G))))
  (when b
    (return f"{(kind-phrase b.KIND)} {g} [{owner}]"))
  (setv b (fetch1 reasons (lq (GOAL ~o SATISFY PRECONDITION ?C ?EX IN ?PCS))))
  (when b
    (return (+ f"{g} [{owner}], " (precondition-phrase reasons (str b.EX) (+ depth 1)))))
  (setv b (fetch1 reasons (lq (SHORTCUT ~o IF ?C REPLACE ?R))))
  (when b
    (return (+ f"{g} [{owner}] by the shortcut taken if {(show b.C)} is seen, "
               "instead of the plan of "
               (goal-phrase reasons goal (str b.R) (+ depth 1)))))
  f"{g} [{owner}]")

(defn precondition-phrase [reasons exn [depth 0]]
  "\"a precondition of EX (action), which achieves ...\" for the EXECUTE frame exn."
  (setv b (fetch1 reasons (lq (EXECUTE ~(S exn) ?A TO ?G ?O))))
  (when (is b None) (return f"a precondition of {exn}"))
  (+ f"a precondition of {exn} {(show b.A)}, which achieves "
     (goal-phrase reasons b.G (str b.O) depth)))

(defn entry-what [e]
  "What an entry is: a fact of its model, an assumption of its type, ..."
  (cond (= e.kind FACT) f"a fact of {(show e.db)}"
        (= e.kind ASSUMPTION) f"a {e.atype} assumption"
        (= e.kind SUB) "planned"
        (= e.kind PENDING) "not planned yet"
        True e.kind))

(defn tags-phrase [reasons name head]
  "\"; the LOGIC assumption c rests on it\" for each tag reason of frame name (6.5)."
  (setv out [] n (S name))
  (for [#(_ raw) (fetch-reasons reasons (lq (~(S head) ~n SATISFY ?T ?C ?AC)))]
    (setv b (bindings raw))
    (when (in (str b.T) #("PRECONDITION" "PRECONDITIONS" "MAINGOAL" "LINKCONDITION"))
      (continue))
    (setv p f"the {b.T} assumption {(show b.AC)}")
    (when (not-in p out) (.append out p)))
  (for [#(_ raw) (fetch-reasons reasons (lq (LINKCONDITION ~n ?C LINKAID ?DOORS ?AC)))]
    (setv b (bindings raw))
    (.append out f"LINKAID: the link must come through {(show b.DOORS)} for {(show b.AC)}"))
  (.join "" (lfor p out (if (.startswith p "LINKAID") f"; {p}" f"; {p} rests on it"))))

(defn why-one [reasons idx name]
  "The sentence that says why frame name is in the plan."
  (setv n (S name) #(kind obj pcs ex) (get idx name))
  ;; An EXECUTE action: (ACTION EXECUTE76 action TO goal PCS28 EX27)
  (setv b (fetch1 reasons (lq (ACTION ~n ?A TO ?G ?PCS ?EX))))
  (when b
    (setv o (fetch1 reasons (lq (EXECUTE ~b.EX ? TO ? ?O))))
    (return (+ f"{name} {(show b.A)} achieves "
               (goal-phrase reasons b.G (str o.O)))))
  ;; An EXECUTE frame: (EXECUTE EX27 action TO goal owner)
  (setv b (fetch1 reasons (lq (EXECUTE ~n ?A TO ?G ?O))))
  (when b
    (return (+ f"{name} {(show b.A)} achieves "
               (goal-phrase reasons b.G (str b.O)))))
  ;; A PCS frame: (GOAL PCS28 SATISFY PRECONDITIONS EX27 TO goal)
  (setv b (fetch1 reasons (lq (GOAL ~n SATISFY PRECONDITIONS ?EX TO ?G))))
  (when b
    (setv o (fetch1 reasons (lq (EXECUTE ~b.EX ?A TO ? ?O))))
    (return (+ f"{name} holds the preconditions of {b.EX} {(show o.A)}, which achieves "
               (goal-phrase reasons b.G (str o.O)))))
  ;; A shortcut: (SHORTCUT SC79 IF cond REPLACE MG1), its EXECUTE serving SC79
  (setv b (fetch1 reasons (lq (SHORTCUT ~n IF ?C REPLACE ?R))))
  (when b
    (setv x (fetch1 reasons (lq (EXECUTE ?EX ?A TO ?G ~n))))
    (return (+ f"{name}, taken if {(show b.C)} is seen, achieves {(show x.G)} by "
               f"{x.EX} {(show x.A)} instead of the plan of "
               (goal-phrase reasons x.G (str b.R)))))
  ;; A sub-plan's condition frame: (GOAL PC26 SATISFY PRECONDITION cond EX4 IN PCS5)
  (setv b (fetch1 reasons (lq (GOAL ~n SATISFY PRECONDITION ?C ?EX IN ?PCS))))
  (when b
    (return (+ f"{name} {(show b.C)} is "
               (precondition-phrase reasons (str b.EX))
               (tags-phrase reasons name "GOAL"))))
  ;; The root: (GOAL MG1 SATISFY MAINGOAL goal)
  (setv b (fetch1 reasons (lq (GOAL ~n SATISFY ?KIND ?G))))
  (when b
    (return f"{name} is {(kind-phrase b.KIND)} {(show b.G)}: it serves no other goal"))
  ;; A fact or an assumption: (PURPOSE G9 SATISFY PRECONDITION cond EX4 IN PCS5), or a
  ;; LINKAGE assumption's (LINKCONDITION A70 cond EX37 PCS43)
  (setv b (or (fetch1 reasons (lq (PURPOSE ~n SATISFY PRECONDITION ?C ?EX IN ?PCS)))
              (fetch1 reasons (lq (LINKCONDITION ~n ?C ?EX ?PCS)))))
  (when b
    (return (+ f"{name} {(show b.C)} ({(entry-what obj)}) is "
               (precondition-phrase reasons (str b.EX))
               (tags-phrase reasons name "PURPOSE"))))
  f"{name}: no reason recorded")

(defn explain-why [alts step]
  "Lines saying which goal each step named by step serves, up to the main goal."
  (setv out [])
  (for [#(alt names) (-steps alts step)]
    (setv reasons (plan-reasons alt.root instantiate) idx (plan-index alt.root))
    (for [n names]
      (.append out (+ (-prefix alts alt) (why-one reasons idx n)))))
  out)

;;; ====================================================================
;;; rests-on: the assumptions under a step

(defn ex-assumptions [ex]
  "#(assumptions shortcuts): the (pcs ex entry) of every assumption and unplanned
   precondition under EXECUTE frame ex, in execution order, and the SHORTCUT entries
   whose plans are left out."
  (setv out [] scs [])
  (for [e ex.pcs.entries]
    (cond
      (= e.kind SUB) (do (setv #(o s) (ex-assumptions e.sub.ex))
                         (.extend out o) (.extend scs s))
      (= e.kind SHORTCUT) (.append scs e)
      (in e.kind #(ASSUMPTION PENDING)) (.append out #(ex.pcs ex e))))
  #(out scs))

(defn entry-label [e pcs]
  "An entry's frame name and condition: G136 (INROOM HAIRRY-REASONER R12)."
  (cond (= e.kind SUB) f"{e.sub.name} {(show e.sub.goal)}"
        (= e.kind SHORTCUT) f"{e.name} IF {(show e.cond)}"
        (= e.kind PENDING) f"{e.rank}. {(show (instantiate e.cond pcs.bindings))}"
        True f"{e.name} {(show (instantiate e.cond pcs.bindings))}"))

(defn resting-on [pcs e]
  "The entries of pcs that assumption e rests on (their tags name it), each with the
   doors of its LINKAID if any."
  (setv out [])
  (for [o pcs.entries]
    (for [la o.linkaids]
      (setv #(aname _ doors) (lisp-items la))
      (when (and e.name (= (str aname) e.name))
        (setv label (+ (entry-label o pcs) f" ({(entry-what o)})"
                       (if doors f" with LINKAID {(show doors)}" "")))
        (when (not-in label out) (.append out label)))))
  out)

(defn assumption-line [pcs ex e]
  "One assumption of rests-on: name, type, condition, where, tags and LINKAIDs."
  (setv c (show (instantiate e.cond pcs.bindings))
        where f"in {pcs.name} of {ex.name} {(show (.action ex instantiate))}")
  (setv head (if (= e.kind PENDING)
                 f"{e.rank}. CRITICALITY {c} {where} (not planned yet: rank {e.rank} is below the threshold)"
                 f"{e.name} {e.atype} {c} {where}"))
  (setv more [])
  (for [la e.linkaids]
    (setv #(aname acond doors) (lisp-items la))
    (when doors
      (.append more f"LINKAID: the link must come through {(show doors)} for {aname} {(show acond)}")))
  (setv on (resting-on pcs e))
  (when on (.append more (+ "rests on " (.join ", " on))))
  (.join "; " (+ [head] more)))

(defn rests-on-one [idx name]
  "The lines of rests-on for frame name."
  (setv #(kind obj pcs ex) (get idx name))
  (when (= kind "entry")
    (when (= obj.kind FACT)
      (return [f"{(entry-label obj pcs)} is a fact of {(show obj.db)}: it rests on no assumption"]))
    (return [f"{name} rests on itself:" (+ "  " (assumption-line pcs ex obj))]))
  (setv top (cond (= kind "cond") obj.ex (= kind "sc") obj.sub True obj))
  (setv #(found scs) (ex-assumptions top))
  (setv what (+ name (if (= kind "ex") f" {(show (.action top instantiate))}" "")))
  (setv n (len found))
  (setv out [(if found
                 f"{what} rests on {(plural n 'assumption)}:"
                 f"{what} rests on no assumption: every precondition under it is a fact")])
  (for [#(p x e) found] (.append out (+ "  " (assumption-line p x e))))
  (for [sc scs]
    (.append out f"  (not counted: the plan of shortcut {sc.name}, taken if {(show sc.cond)} is seen; ask rests-on {sc.name})"))
  out)

(defn explain-rests-on [alts step]
  "Lines listing the assumptions each step named by step depends on."
  (setv out [])
  (for [#(alt names) (-steps alts step)]
    (setv idx (plan-index alt.root))
    (for [n names]
      (setv lines (rests-on-one idx n))
      (.append out (+ (-prefix alts alt) (get lines 0)))
      (.extend out (cut lines 1 None))))
  out)

;;; ====================================================================
;;; unknowns: each unknown-failure and the SHORTCUT-GENERATOR's verdict (6.7.2)

(defn failure-key [f]
  "What makes two unknown-failures the same for the SHORTCUT-GENERATOR."
  #((show f.cond) (show f.goal) (str f.op.name) (show (instantiate f.op.action f.bindings))))

(defn unique-failures [failures]
  "The failures without repeats, in the order met."
  (setv seen (set) out [])
  (for [f failures]
    (setv k (failure-key f))
    (when (not-in k seen) (.add seen k) (.append out f)))
  out)

(defn find-shortcut [root node cond]
  "#(pcs i entry) of the plan's SHORTCUT entry replacing node on cond, or None."
  (for [#(pcs i e) (walk-entries root)]
    (when (and (= e.kind SHORTCUT) (= e.replace node.name) (equal e.cond cond))
      (return #(pcs i e))))
  None)

(defn env-rooms [env]
  "The rooms of a CONCLUSIVE observation environment, or None."
  (setv rooms (conclusive-rooms env))
  (if (is rooms None) None (lfor r rooms (str r))))

(defn verdict [planner alt f]
  "#(made? text): what became of one unknown-failure in the plan of alt."
  (setv action (instantiate f.op.action f.bindings))
  (setv node (if f.goal (find-node alt.root f.goal) None))
  (when (is node None)
    (return #(False f"no shortcut: no node with the failed operator's goal {(show f.goal)} (condition 1, relevance)")))
  (setv sc (find-shortcut alt.root node f.cond))
  (when sc
    (setv #(pcs i e) sc
          after (if (> i 0) f", after {(entry-label (get pcs.entries (- i 1)) pcs)}" "")
          acts (lfor ex (executes-of e.sub) (show (.action ex instantiate)))
          same (and acts (= (get acts -1) (show action))))
    (return #(True (+ (if same f"became {e.name}" f"{e.name} (made from the same fact) stands for it")
                      f": IF {(show f.cond)} REPLACE {node.name}, in {pcs.name}{after}"
                      (if e.saving f"; it saves {(plural e.saving 'action)}" "")))))
  (setv rooms (env-rooms f.env))
  (when (is rooms None)
    (return #(False f"no shortcut: not observable before the goal is reached: its observation environment {(show f.env)} is not CONCLUSIVE (condition 2, observability)")))
  (setv point (observation-point planner node f.env))
  (when (is point None)
    (return #(False (+ f"no shortcut: not observable before the goal is reached: the plan of {node.name} "
                       f"brings the robot into none of {(.join SPACE rooms)} before its last action "
                       "(condition 2, observability)"))))
  (setv #(k evs) point #(_ pcs i e) (get evs k))
  (setv left (len (lfor ev (cut evs (+ k 1) None) :if (= (get ev 0) "action") ev)))
  #(False (+ f"no shortcut: no shorter plan: seen after {(entry-label e pcs)} in {pcs.name}, "
             f"{node.name} has {(plural left 'action)} left, and {(show action)} "
             "does not do it in fewer, or cannot be planned from there (condition 3, improvement)")))

(defn executes-of [ex]
  "The EXECUTE frames of an EXECUTE frame's plan in execution order (its own last)."
  (setv out [])
  (for [e ex.pcs.entries]
    (when (= e.kind SUB) (.extend out (executes-of e.sub.ex))))
  (.append out ex)
  out)

(defn explain-unknowns [planner alts [failures None]]
  "Lines listing each unknown-failure met planning alts, and whether it became a shortcut.

   planner is the Planner that made alts (its session places the robot); failures
   defaults to its failures."
  (setv failures (unique-failures (if (is failures None) planner.failures failures))
        root (. (get alts 0) root) out [])
  (when (not failures)
    (return [f"planning {(show root.goal)} [{root.name}] met no unknown-failure: no shortcut could be made"]))
  (for [alt alts]
    (setv lines [] made 0)
    (for [f failures]
      (setv #(ok text) (verdict planner alt f))
      (when ok (+= made 1))
      (.append lines f"  {(show f.cond)}, unknown for {(show (instantiate f.op.action f.bindings))} toward {(show f.goal)}: {text}"))
    (setv n (len failures))
    (.append out (+ (-prefix alts alt)
                    f"{(plural n 'unknown-failure)} met planning {(show root.goal)} [{root.name}]; "
                    f"{made} became {(plural-word made 'shortcut)}:"))
    (.extend out lines))
  out)
