;;; The plan's REASONS (6.7.1, Figure 6-5): a HACKER-type reason for every segment
;;; of a plan, kept as Lisp data and queried with CONNIVER patterns (6.7.2, (6-25)).
;;;
;;; Our reading of Figure 6-5.  A plan tree gives these forms, in the figure's order
;;; (a condition frame, its EXECUTE, its PCS, the PCS's entries in execution order --
;;; a sub-plan's reasons where its PC entry stands -- and last the PCS's ACTION):
;;;
;;;   (GOAL MG1 SATISFY MAINGOAL (INROOM BOX6 R16))          the root condition frame;
;;;        LINK roots say LINKCONDITION, SC roots SHORTCUT, PC roots PRECONDITION
;;;   (EXECUTE EX4 (PUSHTHRUDR BOX6 D13-16 R16) TO (INROOM BOX6 R16) MG1)
;;;                                                          an EXECUTE frame, its action,
;;;        the goal it achieves and the condition frame it serves
;;;   (GOAL PCS5 SATISFY PRECONDITIONS EX4 TO (INROOM BOX6 R16))
;;;   (PURPOSE G9 SATISFY PRECONDITION (CONNECTS D13-16 R16 R13) EX4 IN PCS5)
;;;                                                          a FACT or ASSUMPTION entry
;;;   (GOAL PC26 SATISFY PRECONDITION (INROOM BOX6 R13) EX4 IN PCS5)
;;;                                                          a SUB entry (a planned PC)
;;;   (LINKCONDITION A70 (INROOM HAIRRY-REASONER R11) EX37 PCS43)
;;;                                                          a LINKAGE assumption, in
;;;        the place of its PURPOSE ... PRECONDITION; and for each of its LINKAIDs that
;;;        names doors (the linkage restriction the LINKER checks, 7.2):
;;;   (LINKCONDITION A70 (INROOM HAIRRY-REASONER R11) LINKAID (D11-12) (STATE D11-12 OPEN))
;;;   (PURPOSE G72 SATISFY LOGIC (INROOM HAIRRY-REASONER R12) (STATE D12-13 OPEN))
;;;   (PURPOSE G72 SATISFY DOMINANCE (INROOM HAIRRY-REASONER R12) (NEXTTO BOX6 D12-13))
;;;                                                          an entry an assumption of
;;;        its PCS rests on (a tag, 6.5): the assumption's type and condition; a SUB
;;;        entry says GOAL for PURPOSE, (GOAL PC26 SATISFY LOGIC ...) as in the figure
;;;   (ACTION EXECUTE75 (PUSHTHRUDR BOX6 D11-12 R12) TO (INROOM BOX6 R12) PCS43 EX37)
;;;   (SHORTCUT SC79 IF (STATE D12-16 OPEN) REPLACE MG1)    a shortcut (6.7.2), followed
;;;        by the reasons of its plan segment (EXECUTE ... SC79, its PCS, ...)
;;;
;;; Unplanned preconditions (the `1.` entries) have no frame and no reason yet.
;;;
;;; Where the tags come from.  A LINKAID call notes (assumption-name cond doors) on
;;; each pending entry whose condition it names, moved or already before the
;;; assumption (Entry.linkaids, (6-19)); the assumption's type is on its own entry.
;;;
;;; Figure 6-5 prints EX4's action as (PUSHTHRUDR BOX6 R16) and EX37's as (PUSHTHRUDR
;;; BOX6 R12), the door left out, but EX27's in full; we print every action in full.
;;; It names EX4's PCS both PCS5 and PCS7; we use the PCS frame's one name.

(require interpreter.planner.lisp [lq])
(import interpreter.planner.lisp [S lisp-items]
        interpreter.planner.plan [walk-entries node-named FACT ASSUMPTION SUB SHORTCUT PENDING]
        interpreter.conniver.matcher [match :as pmatch]
        interpreter.lisp.data [Symbol from-iter equal])

(setv KIND-WORDS {"MG" "MAINGOAL" "PC" "PRECONDITION" "LINK" "LINKCONDITION" "SC" "SHORTCUT"})

(defn plan-reasons [root instantiate]
  "The reasons (Lisp forms) of one plan tree, in the order of Figure 6-5."
  (setv out [(lq (GOAL ~(S root.name) SATISFY ~(S (.get KIND-WORDS root.kind root.kind))
                       ~root.goal))])
  (ex-reasons root.ex root.goal root.name root instantiate out)
  out)

(defn ex-reasons [ex goal owner root instantiate out]
  "Append the reasons of an EXECUTE frame, its PCS and all below, serving frame owner."
  (setv pcs ex.pcs
        action (.action ex instantiate)
        exn (S ex.name) pcsn (S pcs.name))
  (.append out (lq (EXECUTE ~exn ~action TO ~goal ~(S owner))))
  (.append out (lq (GOAL ~pcsn SATISFY PRECONDITIONS ~exn TO ~goal)))
  (for [e pcs.entries]
    (when (in e.kind #(PENDING)) (continue))
    (when (= e.kind SHORTCUT)
      (.append out (lq (SHORTCUT ~(S e.name) IF ~e.cond REPLACE ~(S e.replace))))
      (setv replaced (find-goal root e.replace))
      (ex-reasons e.sub (if (is replaced None) goal replaced) e.name root instantiate out)
      (continue))
    (setv c (instantiate e.cond pcs.bindings)
          name (S (if (= e.kind SUB) e.sub.name e.name))
          head (if (= e.kind SUB) (S "GOAL") (S "PURPOSE")))
    (if (and (= e.kind ASSUMPTION) (= e.atype "LINKAGE"))
        (do (.append out (lq (LINKCONDITION ~name ~c ~exn ~pcsn)))
            (for [la e.linkaids]
              (setv #(_ acond doors) (lisp-items la))
              (when doors
                (.append out (lq (LINKCONDITION ~name ~c LINKAID ~doors ~acond))))))
        (.append out (lq (~head ~name SATISFY PRECONDITION ~c ~exn IN ~pcsn))))
    ;; The tags: what each assumption of this PCS that rests on the entry is.
    (setv seen (set))
    (for [#(aname acond) (lfor la e.linkaids (cut (lisp-items la) 2))]
      (setv a (find-entry pcs (str aname)))
      (when (or (is a None) (in (str aname) seen)) (continue))
      (.add seen (str aname))
      (.append out (lq (~head ~name SATISFY ~(S a.atype) ~c ~acond))))
    (when (= e.kind SUB)
      (ex-reasons e.sub.ex e.sub.goal e.sub.name root instantiate out)))
  (.append out (lq (ACTION ~(S ex.exec-name) ~action TO ~goal ~pcsn ~exn)))
  None)

(defn find-entry [pcs name]
  "The entry of pcs whose frame is named name, or None."
  (for [e pcs.entries]
    (when (= e.name name) (return e)))
  None)

(defn find-goal [root name]
  "The goal of the condition frame named name in the plan under root, or None."
  (setv node (node-named root name))
  (when node node.goal))

(defn fetch-reasons [reasons pattern [interp None]]
  "Every (reason bindings) whose reason matches the CONNIVER pattern, in order."
  (setv out [])
  (for [r reasons]
    (setv b (pmatch pattern r {} interp))
    (when (is-not b None) (.append out #(r b))))
  out)
