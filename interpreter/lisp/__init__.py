"""The Lisp: reader, printer, evaluator, special forms and built-ins."""
