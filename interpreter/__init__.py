"""hairry's interpreter: a CONNIVER-dialect Lisp (reader, evaluator, database) and its planner."""
