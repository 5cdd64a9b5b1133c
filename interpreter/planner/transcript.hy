;;; The run's output in the thesis's words (chapter 9): one event a line,
;;; optionally stamped with the clock as the PDP-10's terminal was.

(import time)

(defclass Transcript []
  "The lines a run prints, kept for the golden files and written as they come."
  (defn __init__ [self [out None] [clock False]]
    (setv self.out out          ; a text stream, or None to only keep the lines
          self.clock clock      ; stamp each line with H:M:S as the thesis does
          self.lines [])
    None)

  (defn say [self text [echo True]]
    "Record one line; write it too unless echo is False (the person typed it)."
    (.append self.lines text)
    (when (and echo self.out)
      (.write self.out (+ (if self.clock (+ (.stamp self) "\t") "") text "\n"))
      (.flush self.out)))

  (defn stamp [self]
    "The wall clock as the thesis prints it: 6:31:43."
    (setv t (time.localtime))
    f"{t.tm_hour}:{t.tm_min}:{t.tm_sec}")

  (defn text [self]
    "The whole transcript so far."
    (.join "" (gfor l self.lines (+ l "\n")))))
