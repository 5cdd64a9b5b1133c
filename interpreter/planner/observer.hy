;;; Observation (chapter 5, section 6.3): the robot learns a fact only by asking
;;; about it, only while it is in one of the fact's CONCLUSIVE rooms, only when
;;; the fact matters to a plan still open, and never twice.

(import collections [namedtuple]
        interpreter.planner.lisp [car cdr cadr S lisp-items]
        interpreter.planner.plan [walk-entries conclusive-rooms CondNode FACT ASSUMPTION PENDING SHORTCUT]
        interpreter.conniver.matcher [instantiate has-vars]
        interpreter.conniver.contexts [ground-key]
        interpreter.lisp.data [Cons lisp-list]
        interpreter.lisp.printer [to-string])

(defn question [fact]
  "The robot's question about fact, as the transcript shows it: IS (STATE D4-11 OPEN) ?"
  f"IS {(to-string fact)} ?")

(defn inconclusive-rooms [env]
  "The rooms of an observation environment's INCONCLUSIVE part (6.3), or [] when it has none."
  (setv items (list (lisp-items env)))
  (for [#(k x) (enumerate items)]
    (when (and (= x "INCONCLUSIVE") (< (+ k 1) (len items)))
      (return (list (lisp-items (get items (+ k 1)))))))
  [])

(defclass Question [(namedtuple "Question" #("room" "fact" "answer"))]
  "One question asked: the robot's room, the fact asked about, and the answer (True: yes)."
  (setv __slots__ #()))

(defclass Observer []
  "Asks the answer source about facts, and puts each answer into the real-world model."
  (defn __init__ [self session answers transcript]
    (setv self.session session
          self.answers answers       ; WorldAnswers, ScriptAnswers or TerminalAnswers
          self.transcript transcript
          self.asked (set)           ; every fact asked about
          self.replaced {}           ; id of a node a taken shortcut replaced -> the replacement EX running
          self.questions [])         ; each Question asked, in order (for --json)
    None)

  (defn conclusive-here? [self env]
    "True when the robot's room is among the CONCLUSIVE rooms of an environment."
    (in (.session.robot-room self) (or (conclusive-rooms env) [])))

  (defn observe-missing [self c env]
    "The planner's hook: ask about c now if the robot can see it; True when asked."
    ;; The planner's environment comes from its hypothetical world (a box it plans to
    ;; move is where the plan puts it); what the robot can see is decided by the real one.
    (.observe-if-possible self c))

  (defn observe-if-possible [self c]
    "Ask about c if it is unknown, observable here and not yet asked; True if asked."
    (when (has-vars c)
      ;; Where a thing is, its place a variable: asked of the robot's place (6.3).
      (return (.observe-sighting self c)))
    ;; The cheap tests first: the question already asked needs no unknown theorem run.
    (setv q (.session.domain.question self c))
    (when (in q self.asked)
      (.trace-why self c q "NOT ASKED, ASKED BEFORE")
      (return False))
    (setv t (.session.unknown-test self c))
    (cond (not t.missing) (.trace-why self c q "NOT ASKED, KNOWN")
          (.conclusive-here? self t.result) (do (.trace-why self c q "ASKED, VISIBLE HERE")
                                           (.ask self q)
                                           (return True))
          (.inconclusive-here? self t.result) (return (.observe-sighting self c))
          True (.trace-why self c q "NOT ASKED, NOT VISIBLE HERE"))
    False)

  (defn inconclusive-here? [self env]
    "True when the robot's room is among the INCONCLUSIVE rooms of an environment."
    (in (.session.robot-room self) (inconclusive-rooms env)))

  (defn sighting [self c]
    "The fact that puts c's thing at the robot's place, when c is a one-value fact of the place predicate; else None."
    ;; 6.3: a box whose room is unknown can be seen, or seen not to be, in every room;
    ;; what the robot looks at from where it stands is whether the thing is here.  The
    ;; domain's declaration says which facts those are: the agent's place predicate
    ;; (AGENT), of one value at a time (ONE-VALUE).  Not in the thesis: the policy's
    ;; search_unknown_places.
    (when (not self.session.policy.search-unknown-places) (return None))
    (setv vocab self.session.domain.vocabulary placed (.placed vocab c))
    (when (or (is placed None) (is (.one-value-key vocab c) None)) (return None))
    (setv room (.session.robot-room self))
    (when (is room None) (return None))
    (.thing-at vocab (get placed 0) room))

  (defn observe-sighting [self c]
    "Ask whether c's thing is at the robot's place, if that is unknown, visible here and not yet asked; True if asked."
    (setv s (.sighting self c))
    (when (or (is s None) (has-vars s)) (return False))
    (setv q (.session.domain.question self s))
    (when (in q self.asked)
      (.trace-why self c q "NOT ASKED, ASKED BEFORE")
      (return False))
    (setv t (.session.unknown-test self s))
    (when (not (and t.missing (.conclusive-here? self t.result)))
      (.trace-why self c q "NOT ASKED, NOT VISIBLE HERE")
      (return False))
    (.trace-why self c q "ASKED, WHERE IT IS")
    (.ask self q)
    True)

  (defn trace-why [self c q why]
    "Trace (level 2) why the question q about c is asked or not."
    (when (.session.trace.on? self 2)
      (.say self.session.trace 2 "OBSERVER"
            (+ f"{(to-string c)}: {why}"
               (if (= (to-string q) (to-string c)) "" f" ({(question q)})")
               f" IN {(.session.robot-room self)}"))))

  (defn look-around [self plans [goals []]]
    "On entering a room: ask about each fact the open plans rest on, then the goals, if visible here."
    (for [c (+ (.relevant-facts self plans) (list goals))]
      (.observe-if-possible self c)))

  (defn relevant-facts [self plans]
    "The ground conditions the plans assume, leave unplanned or take shortcuts on, once each."
    ;; plans: plan roots, and tuples of the roots of one goal's unresolved subplans (an OR).
    (setv seen (set) out [])
    (for [p plans]
      (for [#(k c b) (if (isinstance p tuple) (.or-facts self p) (.plan-facts self p))]
        (when (not-in k seen)
          (.add seen k) (.append out (instantiate c b)))))
    out)

  (defn or-facts [self roots]
    "[(key pattern bindings) ...] of a goal's unresolved subplans: those only some of them rest on first, then those all rest on."
    ;; Chapter 8: subplans are left unresolved so that new information may prune them
    ;; (6.8.1); what only some rest on is what can decide between them (9.1, R2 asks
    ;; (NEXTTO BOX1 D2-12), which only PCS27 rests on, before (STATE D2-12 OPEN)).
    (setv each (lfor r roots (.plan-facts self r))
          common (set.intersection #* (gfor fs each (set (gfor x fs (get x 0))))))
    (+ (lfor fs each x fs :if (not-in (get x 0) common) x)
       (lfor x (get each 0) :if (in (get x 0) common) x)))

  (defn plan-facts [self root]
    "[(key pattern bindings) ...] of the ground conditions one plan assumes, leaves unplanned or takes shortcuts on, in execution order."
    (setv out [])
    (defn visit [root]
      (for [#(pcs _ e) (walk-entries root (when self.replaced self.running-ex))]
        (when (in e.kind #(ASSUMPTION PENDING SHORTCUT))
          ;; Keyed by item-key (a tuple hashes and compares in C), the condition built
          ;; only when first met (relevant-facts): most are met again in another plan.
          (setv k (ground-key e.cond pcs.bindings))
          (when (is-not k None)
            (.append out #(k e.cond pcs.bindings))))
        ;; A shortcut's own plan matters as much as the shortcut (9.2, R11).
        (when (= e.kind SHORTCUT)
          (visit (CondNode "SC" e.name e.cond e.sub)))))
    (visit root)
    out)

  (defn running-ex [self node]
    "The EXECUTE frame that runs for node: a taken shortcut's in place of the part it replaced."
    ;; A part a taken shortcut replaced will not run, so what it assumes is not looked
    ;; for (chapter 8: the IF element removes it from the stack).
    (.get self.replaced (id node) node.ex))

  (defn ask [self c]
    "Ask IS c ? in the thesis's words, and incorporate the answer the model allows."
    (setv room (.session.robot-room self) key (to-string c) line (question c))
    (.add self.asked c)
    (.say self.transcript (.session.domain.say-where self room))
    (.say self.transcript line)
    ;; An answer contradicting the model is refused before anything is learned from it;
    ;; the source asks again (a person, a script) or stops the run (the world).
    (setv yes (.answers.answer self c line self.transcript.say
                               (fn [value] (.contradiction self c value))))
    (.append self.questions (Question room c yes))
    (setv tr self.session.trace)
    (when (.on? tr 1) (.say tr 1 "OBSERVER" f"{line} IN {room}: {(if yes "YES" "NO")}"))
    (if yes
        (do (.session.learn self c)
            (.say self.transcript key)
            (when (.on? tr 1) (.say tr 1 "OBSERVER" f"LEARNED {key}")))
        (do (.session.unlearn self c)
            (when (.on? tr 1) (.say tr 1 "OBSERVER" f"LEARNED (NOT {key})"))
            (for [d (.session.domain.denied self c)]
              (.session.learn self d)
              (.say self.transcript (to-string d))
              (when (.on? tr 1) (.say tr 1 "OBSERVER" f"LEARNED {(to-string d)}")))))
    yes)

  (defn contradiction [self c yes]
    "The refusal of the answer yes (True) or no to IS c ?, or None when the model allows it."
    (setv seen (.seen-against self c yes))
    (when (is-not seen None)
      (+ f"THAT CONTRADICTS WHAT {(to-string (.session.domain.agent self))} HAS SEEN: " (to-string seen))))

  (defn seen-against [self c yes]
    "What the real-world model holds that the answer contradicts, or None."
    ;; The domain's DENIED methods give what a no to c implies: its alternatives.
    ;; A yes contradicts an alternative known true, or c known false; a no contradicts
    ;; c known true, or an alternative known false (no would make it true).
    (setv known (fn [f] (.session.known self f))
          denied (.session.domain.denied self c))
    (if yes
        (do (for [d denied]
              (when (= (known d) "TRUE") (return d)))
            (when (= (known c) "FALSE") (return (lisp-list (S "NOT") c))))
        (do (when (= (known c) "TRUE") (return c))
            (for [d denied]
              (when (= (known d) "FALSE") (return (lisp-list (S "NOT") d))))))
    None))
