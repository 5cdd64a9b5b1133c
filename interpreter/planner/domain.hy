;;; The domain as the planner sees it: operators filed under TO (parsed, with their
;;; clauses checked, by operators.py's operator-from-method), ranks filed under
;;; RANK, unknown theorems under UNKNOWN and assumption programs under ASSUMPTION.
;;; All of them are CONNIVER methods written in Lisp in domains/ and lib/.  The
;;; declaration (classes AGENT, ONE-VALUE, PLACE, CONNECTION, OPENS-INTO, PASSABLE,
;;; IMPASSABLE, WORLD-DEFAULT, ADJACENT, SAY; docs/domains.md) is read by Vocabulary.

(import interpreter.planner.lisp [car cdr S lisp-items]
        interpreter.lisp.data [Cons Symbol lisp-list]
        interpreter.conniver.matcher [match :as pmatch is-var constant-head other-predicate instantiate var-name]
        interpreter.conniver.contexts [item-key]
        interpreter.lisp.errors [LispRuntimeError PlanningError]
        interpreter.lisp.printer [show]
        interpreter.planner.operators [operator-from-method _filed-method MAX-RANK])

(defn method-error [m gives wants]
  "The error for a method whose result the planner cannot use, at the method's form."
  (LispRuntimeError f"{m.cls} method {m.name} gives {(show gives)}: {wants}"
                    (getattr m.form "pos" None)))

(defn number-body [m wants [low None] [high None]]
  "The body of method m, which must be a number (a rank, an order), from low to high where given."
  (setv b m.body)
  (when (or (isinstance b bool) (not (isinstance b #(int float)))
            (and (is-not low None) (< b low)) (and (is-not high None) (> b high)))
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

;;; ------------------------------------------------------------------
;;; The declaration: the domain's words, as the general code reads them
;;; ------------------------------------------------------------------

(setv DECLARATION-CLASSES #("AGENT" "ONE-VALUE" "PLACE" "CONNECTION" "OPENS-INTO"
                            "PASSABLE" "IMPASSABLE" "WORLD-DEFAULT" "ADJACENT" "SAY"))

(defclass Declared []
  "One declaration method: its class, name, pattern, body and the form to report errors at."
  (defn __init__ [self cls name pattern body form]
    (setv self.cls cls self.name name self.pattern pattern self.body body self.form form)))

(defn declaration-error [d why]
  "The error for a declaration method that cannot be read, at its form."
  (LispRuntimeError f"{d.cls} method {d.name} {(show d.pattern)}: {why}" (getattr d.form "pos" None)))

(defn role-index [d role [required True]]
  "The index in d's pattern of the variable ?role (the predicate is index 0); None if absent and not required."
  (setv items (lisp-items d.pattern))
  (for [#(i x) (enumerate items)]
    (when (and (> i 0) (= (var-name x) role)) (return i)))
  (when required
    (raise (declaration-error d f"its pattern must mark the {role} with ?{role}")))
  None)

(defn fact-head [d]
  "The predicate of d's pattern, which must be a symbol."
  (setv head (car d.pattern))
  (when (or (not (isinstance head Symbol)) (is-var head))
    (raise (declaration-error d "its pattern must start with a predicate")))
  head)

(defn -items [fact]
  "The elements of a fact as a Python list, or None for an atom or a dotted list."
  (when (not (isinstance fact Cons)) (return None))
  (setv out [] cell fact)
  (while (isinstance cell Cons) (.append out cell.car) (setv cell cell.cdr))
  (if (is cell None) out None))

(defn constant-symbols [x out]
  "Add every symbol of x that is not a pattern variable to the set out; return out."
  (while (isinstance x Cons)
    (constant-symbols x.car out)
    (setv x x.cdr))
  (when (and (isinstance x Symbol) (not (is-var x))) (.add out x))
  out)

(defclass Vocabulary []
  "What a domain declares of its words: its agent and place, one-value facts, places, connections, defaults and transcript words."

  (defn __init__ [self declared [operators #()]]
    (setv self.declared declared
          self.operators (list operators)
          self.-constants None)
    (setv agents (.of self "AGENT"))
    (when (> (len agents) 1)
      (raise (declaration-error (get agents 1) "a domain declares one agent")))
    (setv self.agent None self.place-predicate None self.place-index None
          self.agent-pattern None self.agent-index None)
    (when agents
      (setv d (get agents 0)
            self.agent-pattern d.pattern
            self.place-predicate (fact-head d)
            self.place-index (role-index d "PLACE"))
      (setv names (lfor #(i x) (enumerate (lisp-items (cdr d.pattern)))
                        :if (and (isinstance x Symbol) (not (is-var x))) x))
      (when (!= (len names) 1)
        (raise (declaration-error d "its pattern must name the agent, one constant beside ?PLACE")))
      (setv self.agent (get names 0)
            self.agent-index (+ 1 (.index (list (lisp-items (cdr d.pattern))) self.agent))))
    (setv self.one-values {})
    (for [d (.of self "ONE-VALUE")]
      (setv (get self.one-values (fact-head d)) (role-index d "VALUE")))
    (for [cls #("PLACE" "CONNECTION" "OPENS-INTO" "PASSABLE" "IMPASSABLE" "WORLD-DEFAULT")]
      (for [d (.of self cls)] (fact-head d)))
    (for [d (.of self "PLACE")] (role-index d "PLACE"))
    (for [d (.of self "ADJACENT")] (fact-head d) (role-index d "THING") (role-index d "OTHER"))
    (for [d (.of self "CONNECTION")] (for [r #("VIA" "FROM" "TO")] (role-index d r)))
    (for [d (.of self "OPENS-INTO")] (for [r #("VIA" "TO")] (role-index d r)))
    (for [d (+ (.of self "PASSABLE") (.of self "IMPASSABLE"))] (role-index d "VIA"))
    (for [d (.of self "WORLD-DEFAULT")]
      (when (not (isinstance d.body Cons))
        (raise (declaration-error d "its body must be the pattern of the floor plan's facts it holds for"))))
    (for [d (.of self "SAY")]
      (when (not (isinstance d.body Cons))
        (raise (declaration-error d "its body must be the list of the line's words")))))

  (defn [classmethod] from-db [cls db [operators #()]]
    "The vocabulary declared by the methods filed in database db."
    (cls (lfor c DECLARATION-CLASSES m (.methods db (S c))
               (Declared c m.name m.pattern m.body m.form))
         operators))

  (defn [classmethod] from-forms [cls forms [operators #()]]
    "The vocabulary declared by the (ADD '(IF-NEEDED name pattern body) 'class) forms among forms, read without running them."
    (setv forms (list forms) out [])
    (for [c DECLARATION-CLASSES f forms]
      (setv item (_filed-method f c))
      (when (is-not item None)
        (setv parts (-items item))
        (when (or (is parts None) (< (len parts) 4))
          (raise (LispRuntimeError f"malformed {c} method {(show item)}" (getattr item "pos" None))))
        (.append out (Declared c (get parts 1) (get parts 2) (get parts 3) item))))
    (cls out operators))

  (defn of [self cls]
    "The declaration methods of class cls, in the order filed."
    (lfor d self.declared :if (= d.cls cls) d))

  ;; -- the agent ----------------------------------------------------------

  (defn agent-at [self place]
    "The fact that puts the agent at place, e.g. (INROOM HAIRRY-REASONER R4); None if no agent is declared."
    (when (is-not self.agent None)
      (instantiate self.agent-pattern {(S "PLACE") place})))

  (defn thing-at [self thing place]
    "The fact of the place predicate that puts thing (the agent or another) at place; None if no agent is declared."
    (when (is-not self.agent None)
      (setv items (list (lisp-items self.agent-pattern)))
      (setv (get items self.agent-index) thing (get items self.place-index) place)
      (lisp-list #* items)))

  (defn agent-place [self fact]
    "The place a fact puts the agent at, or None when it is no such fact."
    (setv items (-items fact))
    (when (and items (is-not self.agent None) (= (get items 0) self.place-predicate)
               (> (len items) (max self.place-index self.agent-index))
               (= (get items self.agent-index) self.agent))
      (get items self.place-index)))

  (defn placed [self fact]
    "#(thing place) for a fact of the place predicate (the agent's or another thing's), else None."
    (setv items (-items fact))
    (when (and items (is-not self.place-predicate None) (= (get items 0) self.place-predicate)
               (> (len items) (max self.place-index self.agent-index)))
      #((get items self.agent-index) (get items self.place-index))))

  ;; -- one value at a time -------------------------------------------------

  (defn one-value [self pred]
    "The index of the value in a fact of pred that holds one value at a time (predicate at 0), else None."
    (.get self.one-values pred))

  (defn one-value-key [self fact]
    "The key of a one-value fact: its elements but the value, as a tuple; None for another fact."
    (setv items (-items fact))
    (when (not items) (return None))
    (setv i (.one-value self (get items 0)))
    (when (or (is i None) (>= i (len items))) (return None))
    (tuple (+ (cut items 0 i) (cut items (+ i 1) None))))

  (defn value-of [self fact]
    "The value of a one-value fact (the element at the declared index)."
    (get (-items fact) (.one-value self (car fact))))

  ;; -- places and connections ----------------------------------------------

  (defn -roles [self cls fact]
    "The role bindings (names without ?) of the first cls declaration fact matches, else None."
    (for [d (.of self cls)]
      (setv b (pmatch d.pattern fact {}))
      (when (is-not b None) (return b)))
    None)

  (defn place-of [self fact]
    "The place a fact declares (a PLACE fact), else None."
    (setv b (.-roles self "PLACE" fact))
    (when b (get b (S "PLACE"))))

  (defn connection [self fact]
    "#(via from to) for a CONNECTION fact, else None."
    (setv b (.-roles self "CONNECTION" fact))
    (when b #((get b (S "VIA")) (get b (S "FROM")) (get b (S "TO")))))

  (defn opens-into [self fact]
    "#(via place) for an OPENS-INTO fact, else None."
    (setv b (.-roles self "OPENS-INTO" fact))
    (when b #((get b (S "VIA")) (get b (S "TO")))))

  (defn passable [self fact]
    "The connection a fact says can be passed, else None."
    (setv b (.-roles self "PASSABLE" fact))
    (when b (get b (S "VIA"))))

  (defn impassable [self fact]
    "The connection a fact says cannot be passed, else None."
    (setv b (.-roles self "IMPASSABLE" fact))
    (when b (get b (S "VIA"))))

  (defn passable-fact [self via [passable True]]
    "The fact that says via can (or, with passable False, cannot) be passed; None if none is declared."
    (setv ds (.of self (if passable "PASSABLE" "IMPASSABLE")))
    (when ds (instantiate (. (get ds 0) pattern) {(S "VIA") via})))

  ;; -- what a world file leaves unsaid -------------------------------------

  (defn world-default [self pred]
    "The WORLD-DEFAULT declarations of facts of pred, as #(pattern selector) pairs."
    (lfor d (.of self "WORLD-DEFAULT") :if (= (car d.pattern) pred) #(d.pattern d.body)))

  (defn world-defaults [self floor given]
    "The facts the declared defaults add: for each floor fact a selector matches, the default fact, unless given holds its key."
    ;; given: the facts the floor plan and the world file state.
    (setv keys (set) facts (set) out [])
    (for [f given]
      (setv k (.one-value-key self f))
      (if (is k None) (.add facts f) (.add keys k)))
    (for [d (.of self "WORLD-DEFAULT") f floor]
      (setv b (pmatch d.body f {}))
      (when (is-not b None)
        (setv fact (instantiate d.pattern b) k (.one-value-key self fact))
        (when (not (if (is k None) (in fact facts) (in k keys)))
          (.append out fact)
          (if (is k None) (.add facts fact) (.add keys k)))))
    out)

  ;; -- the transcript's words ------------------------------------------------

  (defn say-where [self place [agent None]]
    "The transcript line before a question: the SAY method's words for (WHERE agent place)."
    (setv agent (if (is agent None) self.agent agent))
    (for [d (.of self "SAY")]
      (setv b (pmatch d.pattern (lisp-list (S "WHERE") agent place) {}))
      (when (is-not b None)
        (return (.join " " (lfor x (lisp-items (instantiate d.body b)) (show x))))))
    f"{(show agent)} AT {(show place)}")

  (defn noun [self kind [n 1]]
    "The domain's word, in lower case, for n things of kind (PLACE, CONNECTION or THING): its SAY method's for (NAME kind)."
    ;; (IF-NEEDED SAY-PLACE (NAME PLACE) (ROOM ROOMS)) 'SAY: the singular, then the plural.
    (setv words None)
    (for [d (.of self "SAY")]
      (when (is-not (pmatch d.pattern (lisp-list (S "NAME") (S kind)) {}) None)
        (setv words (list (lisp-items d.body)))
        (break)))
    (when (or (not words) (not (all (gfor w words (isinstance w Symbol)))))
      (setv words [(.lower kind) (+ (.lower kind) "S")]))
    (.lower (str (get words (if (and (!= n 1) (> (len words) 1)) 1 0)))))

  (defn state-word [self [passable True]]
    "The word, in lower case, of a PASSABLE (or IMPASSABLE) fact's constant value, e.g. open; else passable / impassable."
    (setv ds (.of self (if passable "PASSABLE" "IMPASSABLE")))
    (when ds
      (setv words (lfor x (lisp-items (cdr (. (get ds 0) pattern)))
                        :if (and (isinstance x Symbol) (not (is-var x))) x))
      (when (= (len words) 1) (return (.lower (str (get words 0))))))
    (if passable "passable" "impassable"))

  (defn require-agent [self what]
    "Raise a Lisp error unless the domain declares an agent, which what (e.g. solving) needs."
    (when (is self.agent None)
      (raise (LispRuntimeError
               (+ f"the domain declares no agent, and {what} needs one: add an AGENT method, "
                  "(ADD '(IF-NEEDED name (predicate agent ?PLACE) T) 'AGENT) (docs/domains.md)")
               None))))

  ;; -- the domain's constants ------------------------------------------------

  (defn constants [self]
    "Every constant an operator adds: the symbols of the ADDITION clauses that are not variables."
    (when (is self.-constants None)
      (setv out (set))
      (for [op self.operators #(_ form) op.additions] (constant-symbols form out))
      (setv self.-constants out))
    self.-constants))

(defclass Domain []
  "The planner's view of the Lisp domain held in one interpreter's database."
  (defn __init__ [self interp]
    (setv self.interp interp
          self.db interp.db
          ;; Last filed, first tried: CONNIVER pushes new items on the front of its
          ;; lists, and Figures 9-1 and 9-2 list TO-NBB-2's subplan before TO-NBB-1's.
          self.operators (lfor m (reversed (.methods self.db (S "TO")))
                               (operator-from-method m.form))
          self.max-rank MAX-RANK
          self.-rank-cache {}
          self.-by-predicate {}
          self.-always-alterable {})
    (setv self.vocabulary (Vocabulary.from-db self.db self.operators))
    ;; What the planner reads of each method's body, checked once: a Lisp error at the
    ;; method's form, not a Python one deep inside a planning.
    (for [m (.methods self.db (S "RANK"))]
      (number-body m f"a rank must be a number from 1 to {self.max-rank}" 1 self.max-rank))
    (for [m (.methods self.db (S "GOAL-ORDER"))]
      (number-body m "a goal order must be a number"))
    (.check-initial self))

  ;; The declaration, as the rest of the planner asks for it (docs/domains.md).
  (defn agent [self] "The agent the domain declares (HAIRRY-REASONER), or None." self.vocabulary.agent)
  (defn place-predicate [self] "The predicate that gives the agent's place (INROOM), or None." self.vocabulary.place-predicate)
  (defn agent-at [self place] "The fact that puts the agent at place." (.agent-at self.vocabulary place))
  (defn agent-place [self fact] "The place fact puts the agent at, or None." (.agent-place self.vocabulary fact))
  (defn one-value [self pred] "The index of the value of a one-value predicate, or None." (.one-value self.vocabulary pred))
  (defn world-default [self pred] "The declared defaults of pred's facts: #(pattern selector) pairs." (.world-default self.vocabulary pred))
  (defn say-where [self place] "The transcript line that says where the agent is." (.say-where self.vocabulary place))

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
    (setv head (constant-head goal))
    (when (is head None) (return self.operators))
    (setv hit (.get self.-by-predicate head))
    (when (is hit None)
      (setv hit (lfor op self.operators :if (not (other-predicate op.pattern #{head})) op))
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

  (defn on-false [self c [default "MAKE-TRUE"]]
    "What the executor does with an assumption c found false: MAKE-TRUE, REPLAN or CHEAPER (FALSE-ASSUMPTION methods), else default."
    (for [m (.methods self.db (S "FALSE-ASSUMPTION"))]
      (when (is-not (.match-method self m.pattern c) None)
        (when (not-in (show m.body) #("MAKE-TRUE" "REPLAN" "CHEAPER"))
          (raise (method-error m m.body "it must be MAKE-TRUE, REPLAN or CHEAPER")))
        (return (show m.body))))
    default)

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
      (raise (PlanningError f"a goal must be a list such as (PREDICATE OBJECT ...), not {(show goal)}"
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
    "True when x is mentioned by some fact of the initial model, or is a constant some operator adds."
    (setv initial (.named self.db "INITIAL"))
    (for [f (.facts initial)]
      (when (in x (lisp-items (cdr f))) (return True)))
    (in x (.constants self.vocabulary))))
