;;; The policy: every behaviour of the planning system that is not the thesis's, as a
;;; named field of one record.  Each field says what it does and which entry of
;;; docs/fidelity.md ("Beyond the thesis") explains it.  `(Policy.thesis)` is the
;;; thesis's own system: every extension off.  A bound only stops a loop the thesis
;;; does not say ends (rule 1: no input runs unbounded); under --thesis it keeps its
;;; value, and no run of the thesis reaches it.

(import difflib)

(defn no-such [what name names]
  "The message for a name that is none of names: no WHAT NAME, with the closest one suggested."
  (setv close (difflib.get-close-matches name names 1))
  (+ f"no {what} {name}" (if close f"; did you mean {(get close 0)}?" "")))

(defclass Field []
  "One field of the policy: its name, its value by default and in the thesis, what it does."
  (defn __init__ [self name default thesis doc section [kind "extension"]]
    ;; section: the title of the docs/fidelity.md entry that explains it
    ;; kind: "extension" (off in the thesis) or "bound" (a loop's limit, kept)
    (setv self.name name self.default default self.thesis thesis self.doc doc
          self.section section self.kind kind)
    None))

(setv FIELDS
  #((Field "go_to_look" True False
           "when a planning fails for want of facts the robot cannot see, go where they can be seen, look, and plan again (off: no field of going to look has any effect)"
           "Going to look")
    (Field "max_looks" 12 0
           "looks one planning during execution, or one class before linking, may take"
           "Going to look")
    (Field "max_look_depth" 2 0
           "levels of looking while going to look"
           "Going to look")
    (Field "look_rings" 8 0
           "rings of viewpoints tried outwards from the robot when no route to a viewpoint can be planned"
           "Going to look")
    (Field "skip_unreachable_viewpoints" True False
           "a failed route to a viewpoint marks the rooms it planned to pass as tried"
           "Going to look")
    (Field "end_trip_when_seen" True False
           "a trip to look ends as soon as one of the facts it went for is known"
           "Going to look")
    (Field "hope_on_routes_to_look" True False
           "look first at the first fact a hypothetical plan rests on; when no known route reaches a room it can be seen from, go by a route that hopes each unknown fact on the way true, until one is seen false"
           "A route to look from hopes for what it cannot see")
    (Field "free_confirming_looks" True False
           "a look that finds a fact the hypothetical plan it was made for rests on true, and none false, is not counted against max_looks or max_main_looks"
           "A look that bears out its hypothesis is not counted")
    (Field "max_main_looks" 64 0
           "looks one main goal's planning may take"
           "Going to look")
    (Field "main_retry_budget" 2 0
           "search steps, in step limits, that a run's failed main-goal plannings after a look may spend"
           "Going to look")
    (Field "retry_budget" 2 0
           "search steps, in step limits, that a run's failed plannings during execution tried again (after a look, or with protections set aside) may spend"
           "Planning that failed is not repeated, and retries are budgeted")
    (Field "hypothesize_where_to_look" True False
           "look first for the facts a hypothetical plan (every unknown taken as true) rests on"
           "Where to look: the facts a hypothetical plan rests on")
    (Field "hypothesis_step_fraction" 0.1 0.0
           "the share of the step limit a hypothetical planning may spend"
           "Where to look: the facts a hypothetical plan rests on")
    (Field "hypothesis_failures_max" 2 0
           "hypothetical plannings of one goal that may fail running before it is not tried again"
           "Where to look: the facts a hypothetical plan rests on")
    (Field "keep_hypothesis" True False
           "within one loop of looks, use the last hypothetical plan's facts again instead of planning anew"
           "Where to look: the facts a hypothetical plan rests on")
    (Field "avoid_stranding" True False
           "a plan after which no link to another plan of its class could be planned waits"
           "Not shutting itself in")
    (Field "look_before_stranding" True False
           "look for the facts the other links lack before running a plan that strands the robot"
           "Looking before a plan that strands the robot")
    (Field "stranding_grades" True False
           "a plan that strands the robot for good goes after one that strands it only blindly"
           "A plan that cuts off a link the robot could take goes last")
    (Field "sure_way_on" True False
           "a plan that strands the robot and after which it is no longer sure to reach where another plan of its class starts, as the domain's REACHABLE methods say, when it is sure now, strands it for good; run all the same, it waits until one of the conditions the domain's WAY-BACK methods give is made true; a plan already linked is a trial link's goal too"
           "A plan that cuts off a sure way to another plan goes last")
    (Field "hoped_way_back" True False
           "with sure_way_on, when no WAY-BACK condition can be made on what the robot knows, the domain's WAY-BACK methods may name one that keeps a way only if the facts not yet known are as hoped (HOPED: the places the REACHABLE methods give with HOPE true); making it, the robot goes and sees"
           "A way back hoped for is made, and so seen")
    (Field "sure_way_after_others" True False
           "with sure_way_on, a plan that leaves every link plannable strands the robot blindly when, from where another plan of its class starts and with that plan's goal kept, a place a third starts from is sure to be reached now but not after it"
           "A plan that cuts the way another plan will need waits")
    (Field "stale_saved_links" True False
           "a saved link is planned again when a fact it found in the real world is false now"
           "A saved link is stale when a fact it found is false now")
    (Field "link_not_assuming_own_goal" True False
           "a link into a plan may not assume that plan's own goal holds"
           "Not shutting itself in")
    (Field "prefer_fewest_known_actions" True False
           "among the shortest links, prefer the subplan with the fewest actions as far as the world is known now"
           "Among the shortest links, the fewest actions as the world is known now")
    (Field "chain_intermediate_models" True False
           "the model left by an earlier plan is built on the model that plan was planned in"
           "Intermediate models of a chain of plans")
    (Field "overlay_objects" True False
           "each object of a goal stands where its own last plan leaves it"
           "Each object where its own last plan leaves it")
    (Field "backpoint_shortening" 2 None
           "after a plan is found, search the routes set aside on backpoints that could end this many operators shorter (None: not)"
           "Routes set aside on a backpoint that end shorter")
    (Field "transpose_after" 500 None
           "after this many search steps, drop routes that reach a condition another route has planned (None: never)"
           "Transposed routes are dropped in a large search")
    (Field "look_at_unknown_goals" True False
           "when no link can be planned, look first at a goal of unknown truth"
           "A goal of unknown truth is looked at when no link can be planned")
    (Field "relax_protections" True False
           "when no plan keeps every satisfied goal's protection, set them aside, least critical first, then all"
           "Protection set aside during execution")
    (Field "restore_rounds" 3 0
           "rounds of planning again, after each class, for goals that no longer hold"
           "Protection set aside during execution")
    (Field "remember_failed_plannings" True False
           "a planning during execution that failed is not repeated in the same model"
           "Planning that failed is not repeated, and retries are budgeted")
    (Field "forbid_unmakeable_assumptions" True False
           "an assumption known false that no plan can make true is not made again"
           "An assumption that cannot be made good is not made again")
    (Field "weigh_false_assumptions" True False
           "an assumption found false is made true or its frame's goal planned again, as the domain's FALSE-ASSUMPTION methods say (off: always made true)"
           "A false assumption is handled as the domain says")
    (Field "search_unknown_places" True False
           "a thing whose place is unknown and left a variable is planned for at each place it has not been seen not to be in, one alternative each (a SEARCH assumption)"
           "Searching for a thing whose place is unknown")
    (Field "refuse_assuming_goals_above" True False
           "an assumption of a goal above the condition in its plan is refused, and that alternative goes on without it"
           "An assumption of a goal above it in its plan is refused")
    (Field "limit_places" 14 14
           "the default search limits (a planning's steps and CPU seconds, a trial link's steps) are for a floor plan of this many places; one with more has them scaled by its places over this (None: not scaled)"
           "Search limits that grow with the floor plan" "bound")
    (Field "link_rounds" 3 3
           "linking rounds a main goal may take, replanned once for a link"
           "Bounded linking" "bound")
    (Field "max_execution_depth" 8 8
           "how deep plannings during execution may nest"
           "Bounded execution planning" "bound")
    (Field "max_precondition_rounds" 8 8
           "attempts to meet an action's preconditions"
           "Bounded execution planning" "bound")))

(setv NAMES (tuple (gfor f FIELDS f.name)))

(defclass PolicyError [ValueError]
  "A policy field that does not exist, or a value of the wrong kind.")

(defclass Policy []
  "Every behaviour that is not the thesis's, one named field each (FIELDS)."
  (setv __slots__ NAMES)

  (defn __init__ [self #** values]
    (for [f FIELDS] (object.__setattr__ self f.name f.default))
    (for [#(k v) (.items values)] (setattr self k v))
    None)

  (defn [classmethod] thesis [cls]
    "The thesis's own system: every extension off, the bounds kept."
    (cls #** (dfor f FIELDS f.name f.thesis)))

  (defn __setattr__ [self name value]
    (when (not-in name NAMES)
      (raise (PolicyError (no-such "policy field" name NAMES))))
    (object.__setattr__ self name value))

  (defn changed [self #** values]
    "A copy with some fields changed."
    (Policy #** (| (dfor n NAMES n (getattr self n)) values)))

  (defn off [self]
    "Bounded execution planning"
    (lfor f FIELDS :if (and (= f.kind "extension") (= (getattr self f.name) f.thesis)) f.name))

  (defn __eq__ [self other]
    (and (isinstance other Policy)
         (all (gfor n NAMES (= (getattr self n) (getattr other n))))))

  (defn __repr__ [self]
    (+ "Policy(" (.join ", " (gfor n NAMES f"{n}={(getattr self n)!r}")) ")")))
