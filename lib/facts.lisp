;;; lib/facts.lisp -- helpers for domain files that state ground facts.
;;;
;;; The thesis files every fact of its domain into the INITIAL context with ADD
;;; (section 6.9: contexts as layers; Appendix I lists the facts).  A domain file
;;; states its facts as quoted lists and hands them to ADD-FACTS, one group a form.

;;; ==================================================================
;;; Adding facts
;;; ==================================================================

;; ADD each fact of FACTS to CONTEXT in order (section 6.9's ADD); returns how many.
(DEFUN ADD-FACTS (CONTEXT FACTS)
  (MAPC (FUNCTION (LAMBDA (FACT) (ADD FACT CONTEXT))) FACTS)
  (LENGTH FACTS))
