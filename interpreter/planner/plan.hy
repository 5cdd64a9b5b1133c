;;; Plan trees (section 6.6): condition frames (MG, PC, LINK, SC), EXECUTE frames,
;;; PCS frames and their entries, and their printing in the thesis's outline format.
;;;
;;; A plan is a tree: a condition node holds one EXECUTE node; the EXECUTE node holds
;;; one PCS node (the chosen EXTENSION); the PCS node holds an ordered list of entries,
;;; one per precondition of the operator.  An entry is still PENDING (printed
;;; `(1. cond)` when its rank is below the threshold), or satisfied as a FACT in a
;;; database, by an ASSUMPTION, or by a SUB plan (a PC node with its own EXECUTE).

(require interpreter.planner.lisp [lq])
(import interpreter.planner.lisp [S lisp-items]
        interpreter.lisp.data [Symbol from-iter lisp-list])

(setv PENDING "PENDING" FACT "FACT" ASSUMPTION "ASSUMPTION" SUB "SUB" SHORTCUT "SHORTCUT"
      ;; A precondition to be planned by an action whose sub-plans are not made yet:
      ;; the marker a backpoint keeps in its PCS frame (6.8.2), expanded when resumed.
      DEFERRED "DEFERRED")

(defclass Entry []
  "One precondition of a PCS frame and how it is satisfied."
  (defn __init__ [self kind rank cond #** kw]
    (setv self.kind kind          ; PENDING, FACT, ASSUMPTION or SUB
          self.rank rank          ; the precondition's rank in the operator
          self.cond cond          ; the condition (a pattern while PENDING)
          self.name (.get kw "name")        ; G / A frame name once satisfied
          self.db (.get kw "db")            ; FACT: the model it held in
          self.atype (.get kw "atype")      ; ASSUMPTION: LOGIC, DOMINANCE, ...
          self.sub (.get kw "sub")          ; SUB: the PC condition node; SHORTCUT: the EX node
          self.ops (.get kw "ops")          ; DEFERRED: the operators (op bindings) to plan it by
          self.replace (.get kw "replace")  ; SHORTCUT: the name of the node it replaces
          self.saving (.get kw "saving" 0)  ; SHORTCUT: the actions it saves when taken
          self.linkaids (.get kw "linkaids" [])  ; ((assumption-name cond doors) ...)
          self.missing (.get kw "missing")))     ; observation environment if unknown
  (defn clone [self [track None]]
    "A copy whose sub-plan is copied too (track: as PcsNode.clone's)."
    ;; Without __init__, its attributes copied in one: the search clones entries at every step.
    (setv e (.__new__ Entry Entry) d (.copy self.__dict__))
    (setv (get d "linkaids") (list self.linkaids))
    (when self.sub (setv (get d "sub") (.clone self.sub track)))
    (setv e.__dict__ d)
    e))

(defclass PcsNode []
  "A PRECONDITIONS frame: the operator's preconditions, its alist, its entries."
  (defn __init__ [self name op bindings entries]
    (setv self.name name self.op op self.bindings bindings self.entries entries))
  (defn clone [self [track None]]
    "A copy with its entries copied; track, a list of [pcs entry None None], gets the copies of a pcs (and of its entry, if not None) in their last two places."
    (setv new (PcsNode self.name self.op (dict self.bindings)
                       (lfor e self.entries (.clone e track))))
    (when track
      (for [t track :if (is self (get t 0))]
        (setv (get t 2) new)
        (when (is-not (get t 1) None)
          (setv (get t 3) (get new.entries (next (gfor #(k x) (enumerate self.entries) :if (is x (get t 1)) k)))))))
    new))

(defclass ExNode []
  "An EXECUTE frame: applies one operator once its PCS is satisfied."
  (defn __init__ [self name exec-name op pcs]
    (setv self.name name self.exec-name exec-name self.op op self.pcs pcs))
  (defn clone [self [track None]]
    "A copy with its PCS copied (track: as PcsNode.clone's)."
    (ExNode self.name self.exec-name self.op (.clone self.pcs track)))
  (defn action [self instantiate]
    "The action form, instantiated with the PCS bindings."
    (instantiate self.op.action self.pcs.bindings)))

(defclass CondNode []
  "A condition frame (MAINGOAL, PRECONDITION, LINKCONDITION, SHORTCUT)."
  (defn __init__ [self kind name goal ex]
    (setv self.kind kind self.name name self.goal goal self.ex ex))
  (defn clone [self [track None]]
    "A copy of the whole plan below this condition (track: as PcsNode.clone's)."
    (CondNode self.kind self.name self.goal (.clone self.ex track))))

;;; ====================================================================
;;; Walking a plan in execution order

(defn walk-entries [node [ex-of None]]
  "Yield (pcs, index, entry) for every entry of the plan, in execution order; ex-of(node), if given, is the EXECUTE frame walked for a node."
  ;; With a stack, not a generator per level: a route across a large floor plan is
  ;; a plan nested as deep as it is long, and each yield would pass every level.
  ;; ex-of lets the EXECUTOR's observer walk a taken shortcut's plan in place of the
  ;; part it replaced.
  (setv ex (if ex-of (ex-of node) node.ex)
        stack [#(ex.pcs (enumerate ex.pcs.entries))] after [])
  (while stack
    (setv #(pcs it) (get stack -1) nxt (next it None))
    (cond (is nxt None)
          (do (.pop stack)
              (when after (yield (.pop after))))
          (= (. (get nxt 1) kind) SUB)
          (do (setv e (get nxt 1) sub (. (if ex-of (ex-of e.sub) e.sub.ex) pcs))
              (.append after #(pcs (get nxt 0) e))
              (.append stack #(sub (enumerate sub.entries))))
          True (yield #(pcs #* nxt)))))

(defn node-named [root name]
  "The condition node called name in the plan under root (root itself, or a sub-plan's), or None."
  (when (= root.name name) (return root))
  (for [#(_ _ e) (walk-entries root)]
    (when (and (= e.kind SUB) (= e.sub.name name)) (return e.sub)))
  None)

(defn first-pending [node threshold]
  "The first PENDING entry at or above threshold, in execution order: (pcs index entry), or None."
  (setv pcs node.ex.pcs)
  (for [#(i e) (enumerate pcs.entries)]
    (setv k e.kind)
    (when (= k SUB)
      (setv found (first-pending e.sub threshold))
      (when (is-not found None) (return found)))
    (when (and (= k PENDING) (>= e.rank threshold)) (return #(pcs i e))))
  None)

(defn conclusive-rooms [env]
  "The rooms of a CONCLUSIVE observation environment (6.3), or None for any other."
  (setv items (lisp-items env))
  (if (and (>= (len items) 2) (= (get items 0) "CONCLUSIVE"))
      (lisp-items (get items 1))
      None))

(defn executes [node]
  "The EXECUTE nodes of a plan in execution order (innermost first)."
  (executes-ex node.ex))

;;; ====================================================================
;;; Printing in the thesis's format (Figures 6-4, 9-1)

(defn entry-form [e instantiate bindings]
  "The outline form of one entry: (G9 FACT c INITIAL), (A22 ASSUMPTION c LOGIC), ..."
  (setv c (instantiate e.cond bindings))
  (cond
    (= e.kind FACT) (lq (~(S e.name) FACT ~c ~e.db))
    (= e.kind ASSUMPTION) (lq (~(S e.name) ASSUMPTION ~c ~(S e.atype)))
    (= e.kind SUB) (node-form e.sub instantiate)
    (= e.kind SHORTCUT) (lq (~(S e.name) IF ~e.cond (REPLACE ~(S e.replace) ~(ex-form e.sub instantiate))))
    True (lq (~e.rank ~c))))

(defn ex-form [ex instantiate]
  "The outline form of an EXECUTE node with its PCS."
  (setv pcs ex.pcs
        forms (lfor e pcs.entries (entry-form e instantiate pcs.bindings)))
  ;; An EXECUTE frame is named when its plan is complete (the planner's name-actions).
  (.append forms (lq (~(S (or ex.exec-name "EXECUTE")) ACTION ~(.action ex instantiate))))
  (lq (~(S ex.name) PROG (~(S pcs.name) PROG ~@forms))))

(defn node-form [node instantiate]
  "The outline form of a condition node: (MG1 PROG (EX4 PROG ...))."
  (lq (~(S node.name) PROG ~(ex-form node.ex instantiate))))

(defn alternatives-form [name alts instantiate]
  "The outline of a main goal planned as one or more subplans (OR)."
  (if (= (len alts) 1)
      (node-form (. (get alts 0) root) instantiate)
      (lq (~(S name) PROG (OR ~@(lfor a alts (ex-form a.root.ex instantiate)))))))

;;; ====================================================================
;;; Reading a plan back: its actions, link conditions and assumptions (for --json)

(defn plan-actions [node instantiate]
  "The plan's actions in execution order, each as a printed string."
  (lfor ex (executes node) (.action ex instantiate)))

(defn plan-shortcuts [node instantiate]
  "Every SHORTCUT entry of a plan: (name cond replaces actions)."
  (lfor #(pcs _ e) (walk-entries node) :if (= e.kind SHORTCUT)
        #(e.name e.cond e.replace (lfor ex (executes-ex e.sub) (.action ex instantiate)))))

(defn executes-ex [ex]
  "The EXECUTE nodes of an EXECUTE frame's plan in execution order (its own last)."
  (setv out [])
  (for [e ex.pcs.entries]
    (when (= e.kind SUB) (.extend out (executes e.sub))))
  (.append out ex)
  out)

(defn hypothesized [node inst]
  "The conditions a plan takes as true by HYPOTHESIS (hierarchical_planner.hy's hypothesize), by their actions' order."
  ;; Each is needed at the action of its own frame, which comes after that frame's
  ;; subplans: the route to a door comes before the door's state.
  (lfor ex (executes node) e ex.pcs.entries
        :if (and (= e.kind ASSUMPTION) (= e.atype "HYPOTHESIS"))
        (inst e.cond ex.pcs.bindings)))

(defn plan-assumptions [node instantiate]
  "Every ASSUMPTION entry of a plan: (name cond type entry)."
  (lfor #(pcs _ e) (walk-entries node) :if (= e.kind ASSUMPTION)
        #(e.name (instantiate e.cond pcs.bindings) e.atype e)))

(defn outline-text [datum to-text]
  "Print an outline as the thesis does, ranks with MACLISP's decimal point: (1. cond)."
  (import re)
  ;; The only numbers in an outline are the ranks of unplanned preconditions, and
  ;; each stands first in its list, so a number right after "(" is a rank.
  (re.sub r"\((\d+) " r"(\1. " (to-text datum)))
