;;; The domain as the planner sees it: operators filed under TO (parsed, with their
;;; clauses checked, by operators.py's operator-from-method), ranks filed under
;;; RANK, unknown theorems under UNKNOWN and assumption programs under ASSUMPTION.
;;; All of them are CONNIVER methods written in Lisp in domains/ and lib/.

(import interpreter.planner.lisp [car cdr S lisp-items]
        interpreter.lisp.data [Cons Symbol]
        interpreter.conniver.matcher [match :as pmatch is-var other-predicate]
        interpreter.conniver.contexts [item-key]
        interpreter.lisp.errors [LispRuntimeError PlanningError]
        interpreter.lisp.printer [show]
        interpreter.planner.operators [operator-from-method])

(defn method-error [m gives wants]
  "The error for a method whose result the planner cannot use, at the method's form."
  (LispRuntimeError f"{m.cls} method {m.name} gives {(show gives)}: {wants}"
                    (getattr m.form "pos" None)))

(defn number-body [m wants]
  "The body of method m, which must be a number (a rank, an order)."
  (setv b m.body)
  (when (or (isinstance b bool) (not (isinstance b #(int float))))
    (raise (method-error m b wants)))
  b)

(defn fact-list [m result]
  "The facts of the list a method gave: a list of lists, else a positioned error."
  (setv out [] cell result)
  (while (isinstance cell Cons)
    (when (not (isinstance cell.car Cons))
      (raise (method-error m result "it must give a list of facts, each a list")))
    (.append out cell.car)
    (setv cell cell.cdr))
  (when (is-not cell None)
    (raise (method-error m result "it must give a list of facts, each a list")))
  out)

(defclass Domain []
  "The planner's view of the Lisp domain held in one interpreter's database."
  (defn __init__ [self interp]
    (setv self.interp interp
          self.db interp.db
          ;; Last filed, first tried: CONNIVER pushes new items on the front of its
          ;; lists, and Figures 9-1 and 9-2 list TO-NBB-2's subplan before TO-NBB-1's.
          self.operators (lfor m (reversed (.methods self.db (S "TO")))
                               (operator-from-method m.form))
          self.max-rank 5
          self.-rank-cache {}
          self.-by-predicate {}
          self.-always-alterable {})
    ;; What the planner reads of each method's body, checked once: a Lisp error at the
    ;; method's form, not a Python one deep inside a planning.
    (for [m (.methods self.db (S "RANK"))]
      (number-body m "a rank must be a number from 1 to 5"))
    (for [m (.methods self.db (S "GOAL-ORDER"))]
      (number-body m "a goal order must be a number"))
    (.check-initial self))

  (defn check-initial [self]
    "Raise unless every fact of the initial model is a list (ADD takes any datum)."
    (for [f (.facts (.named self.db "INITIAL"))]
      (when (not (isinstance f Cons))
        (raise (LispRuntimeError f"the initial model holds {(show f)}: a fact must be a list"
                                 (getattr f "pos" None))))))

  (defn operators-for [self goal]
    "Each operator whose pattern matches goal, with the operator-side bindings."
    ;; Not kept per condition: the restrictions' answers (BOX?, ROOM?, ...) are kept
    ;; exactly (conniver/restrictions.py), and keeping this as well saved nothing measurable.
    (setv out [])
    (for [op (.-operators-about self goal)]
      (setv r (.match-method self op.pattern goal))
      (when (is-not r None) (.append out #(op r))))
    out)

  (defn -operators-about [self goal]
    "The operators, in order, whose pattern could match goal by its predicate alone."
    ;; An operator whose pattern starts with another constant cannot match: the
    ;; planner asks this for every condition, so the list is kept per predicate.
    (setv head (if (isinstance goal Cons) (car goal) None))
    (when (or (not (isinstance head Symbol)) (is-var head)) (return self.operators))
    (setv hit (.get self.-by-predicate head))
    (when (is hit None)
      (setv hit (lfor op self.operators :if (not (other-predicate op.pattern head)) op))
      (setv (get self.-by-predicate head) hit))
    hit)

  (defn match-method [self pattern goal]
    "Two-way match of a method pattern with a ground goal; the method's bindings or None."
    (pmatch pattern goal {} self.interp))

  (defn rank [self cond]
    "The rank of a condition (Figure 6-1), from the RANK methods; 1 if none matches."
    ;; item-key has EQUAL's meaning: a tuple hashes and compares without a walk in Python.
    (setv key (item-key cond) hit (.get self.-rank-cache key))
    (when (is-not hit None) (return hit))
    (setv r 1)
    (for [m (.methods self.db (S "RANK"))]
      (when (is-not (.match-method self m.pattern cond) None)
        (setv r m.body)
        (break)))
    (setv (get self.-rank-cache key) r)
    r)

  (defn goal-class [self goal]
    "The class of a main goal (chapter 8), from the GOAL-CLASS methods; 1 if none matches."
    (.first-body self "GOAL-CLASS" goal 1))

  (defn goal-order [self goal]
    "Where a main goal goes among goals of its rank (6.8.3), from GOAL-ORDER methods; 1 if none."
    (.first-body self "GOAL-ORDER" goal 1))

  (defn first-body [self cls goal default]
    "The body of the first method of class cls whose pattern matches goal, else default."
    (for [m (.methods self.db (S cls))]
      (when (is-not (.match-method self m.pattern goal) None)
        (return m.body)))
    default)

  (defn question [self fact]
    "The fact the robot asks about to learn fact, from the QUESTION methods; fact itself if none."
    (for [#(m mb) (.db.matching-methods self (S "QUESTION") fact {})]
      (setv q (.db.run-method self m mb))
      (when (not (isinstance q Cons))
        (raise (method-error m q "a question must be a fact (a list)")))
      (return q))
    fact)

  (defn denied [self fact]
    "The facts that a no to IS fact ? implies, from the DENIED methods."
    (setv out [])
    (for [#(m mb) (.db.matching-methods self (S "DENIED") fact {})]
      (.extend out (fact-list m (.db.run-method self m mb))))
    out)

  (defn always-alterable? [self head]
    "True when every condition headed by the symbol head is alterable: no RANK method that could match one gives the maximum."
    (setv hit (.get self.-always-alterable head))
    (when (is hit None)
      (setv hit (< 1 self.max-rank))
      (for [m (.methods self.db (S "RANK"))]
        (setv p m.pattern)
        (when (and (or (not (isinstance p Cons)) (not (isinstance (car p) Symbol))
                       (is-var (car p)) (= (car p) head))
                   (>= m.body self.max-rank))
          (setv hit False)
          (break)))
      (setv (get self.-always-alterable head) hit))
    hit)

  (defn alterable? [self cond]
    "True when some operator can change a condition of this predicate (rank below the maximum)."
    ;; The planner asks this at every step: a predicate whose every rank is below the
    ;; maximum needs no rank looked up.
    (setv head (if (isinstance cond Cons) (car cond) None))
    (when (and (isinstance head Symbol) (not (is-var head)) (.always-alterable? self head))
      (return True))
    (< (.rank self cond) self.max-rank))

  (defn check-goal [self goal]
    "Raise PlanningError unless goal is a condition some rank or operator knows."
    (when (not (isinstance goal Cons))
      (raise (PlanningError f"a goal must be a list such as (INROOM BOX1 R2), not {(show goal)}"
                            (getattr goal "pos" None))))
    (setv pred (car goal))
    (setv known (set (lfor op self.operators (car op.pattern))))
    (for [m (.methods self.db (S "RANK"))] (.add known (car m.pattern)))
    (when (not-in pred known)
      (raise (PlanningError f"unknown predicate {(show pred)} in goal" (getattr goal "pos" None))))
    (for [x (lisp-items (cdr goal))]
      (when (and (isinstance x Symbol) (.startswith x "?"))
        (raise (PlanningError f"a main goal must be ground; {x} is a variable" (getattr goal "pos" None))))
      (when (and (isinstance x Symbol) (not (.known-object? self x)))
        (raise (PlanningError f"unknown object {x} in goal" (getattr goal "pos" None))))))

  (defn known-object? [self x]
    "True when x is mentioned by some fact of the initial model."
    (setv initial (.named self.db "INITIAL"))
    (for [f (.facts initial)]
      (when (in x (lisp-items (cdr f))) (return True)))
    (in x #("OPEN" "CLOSED"))))
