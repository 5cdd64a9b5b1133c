;;; Lisp data from Hy: a quasiquote that builds Cons lists, and list helpers.
;;; The planner's plans and reasons are Lisp data (interpreter.lisp.data), so that
;;; the Lisp layer, the printer and the thesis's own code read them as printed.

(import interpreter.lisp.data [Cons Symbol from-iter lisp-list equal])

(defn -template [x]
  "Compile one element of an lq template into code yielding a Lisp datum."
  (cond
    (and (isinstance x hy.models.Expression) x (= (get x 0) 'unquote))
    (get x 1)
    (isinstance x hy.models.Expression)
    (-list-template x)
    (isinstance x hy.models.Symbol)
    `(Symbol ~(.upper (str x)))
    (isinstance x hy.models.Integer) `~x
    (isinstance x hy.models.String) `~x
    True `~x))

(defn -list-template [xs]
  "Compile a template list, honouring ~@ splices, into code building a Cons list."
  (setv parts [])
  (for [x xs]
    (if (and (isinstance x hy.models.Expression) x (= (get x 0) 'unquote-splice))
        (.append parts `(lisp-items ~(get x 1)))
        (.append parts `[~(-template x)])))
  `(from-iter (+ [] ~@parts)))

(defmacro lq [template]
  "Lisp quasiquote: (lq (MG ~name PROG ~@body)) builds that list of Cons cells."
  (-template template))

(defn lisp-items [x]
  "The elements of a Lisp list (NIL gives []); a Python list passes through."
  (cond (is x None) []
        (isinstance x list) x
        True (list x)))

(defn car [x] "CAR of a cons, NIL of NIL." (if (is x None) None x.car))
(defn cdr [x] "CDR of a cons, NIL of NIL." (if (is x None) None x.cdr))
(defn cadr [x] "Second element." (car (cdr x)))
(defn caddr [x] "Third element." (car (cdr (cdr x))))
(defn nth-elt [x n] "The nth element (0-based) of a Lisp list."
  (for [_ (range n)] (setv x (cdr x)))
  (car x))
(defn predicate [cond] "The predicate symbol of a condition." (car cond))
(setv -symbols {})
(defn S [name]
  "The symbol of this name (upper-cased)."
  ;; Symbols are immutable, so one per name serves every caller (the planner makes
  ;; thousands of the same few).
  (setv s (.get -symbols name))
  (when (is s None)
    (setv s (Symbol (.upper name)) (get -symbols name) s))
  s)
