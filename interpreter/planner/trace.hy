;;; The trace: what each component of Figure 4-1 does, one line each on stderr,
;;; tagged with the component and indented by depth.  Level 0 says nothing, 1 the
;;; decisions (goal order, the link chosen, a replan), 2 the search's steps, 3 every
;;; database lookup.  GTPyhop's verbosity levels are the model.

(import sys contextlib [contextmanager])

(setv TAGS #("CONTROLLER" "MAINGOAL" "PLANNER" "UNKNOWN" "ASSUME" "SHORTCUT" "LINKER"
             "EXECUTOR" "OBSERVER"))
(setv LEVELS #(0 1 2 3))
(setv TAG-WIDTH (max (gfor t TAGS (len t))))

(defclass Trace []
  "Writes the trace lines of one session up to a level (0: none)."
  (defn __init__ [self [level 0] [out None]]
    ;; out: where the lines go (None: sys.stderr at the time of writing, so that a
    ;; test's capture or a redirected stderr gets them)
    (when (not-in level LEVELS)
      (raise (ValueError f"trace level {(repr level)}: give one of 0, 1, 2, 3")))
    (setv self.level level self.out out self.depth 0)
    None)

  (defn on? [self level]
    "True when lines of this level are written; test it before building a costly line."
    (>= self.level level))

  (defn say [self level tag text]
    "Write text as a line of tag's at this level, when the trace goes that deep."
    (when (>= self.level level)
      (when (not-in tag TAGS) (raise (ValueError f"trace tag {(repr tag)} is not one of {TAGS}")))
      (.write (or self.out sys.stderr)
              (+ (.ljust tag TAG-WIDTH) " " (* "  " self.depth) text "\n"))))

  (defn [contextmanager] nested [self]
    "Indent the lines written inside by one step."
    (+= self.depth 1)
    (try (yield)
         (finally (-= self.depth 1)))))

