"""Benchmark the CONNIVER database: ADD of 100,000 facts over a 10-layer context, then 100,000 HERE.

Run:  .venv/bin/python bench/bench_database.py [N]
Not a test; prints operations per second.
"""

import os
import random
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from interpreter.conniver import Context, Database  # noqa: E402
from interpreter.lisp.data import Symbol, lisp_list  # noqa: E402

LAYERS = 10


def facts(n):
    """n distinct facts over a few predicates: (INROOM BOXi Rj), (NEXTTO BOXi BOXj), (STATE Di s)."""
    preds = [Symbol("INROOM"), Symbol("NEXTTO"), Symbol("STATE"), Symbol("AT")]
    out = []
    for i in range(n):
        p = preds[i % 4]
        out.append(lisp_list(p, Symbol(f"OBJ{i}"), Symbol(f"R{i % 97}")))
    return out


def main(n=100_000):
    db = Database()
    ctx = db.named("INITIAL")
    for _ in range(LAYERS - 1):
        ctx = db.push_context(ctx)
    # views[k]: the context whose front layer is layer k (sharing the layers behind it),
    # so ADD through it files into layer k and spreads the facts over the 10 layers.
    views = [Context(ctx.layers[k:]) for k in range(LAYERS)]
    items = facts(n)
    t0 = time.perf_counter()
    for i, item in enumerate(items):
        db.add(item, views[i % LAYERS])
    t_add = time.perf_counter() - t0

    rng = random.Random(1)
    q = Symbol("?R")
    patterns = []
    for _ in range(n):
        i = rng.randrange(n)
        patterns.append(lisp_list(items[i].car, items[i].cdr.car, q))
    t0 = time.perf_counter()
    found = 0
    for pat in patterns:
        if db.here(pat, ctx) is not None:
            found += 1
    t_here = time.perf_counter() - t0
    assert found == n

    # Lookups by predicate only (first argument a variable) scan a bucket, so fewer of them.
    m = 200
    pats2 = [lisp_list(Symbol("STATE"), Symbol("?X"), Symbol(f"R{k % 97}")) for k in range(m)]
    t0 = time.perf_counter()
    for pat in pats2:
        db.here(pat, ctx)
    t_pred = time.perf_counter() - t0

    # The same HERE from Lisp: the evaluator's call plus the SETQ of ?R.
    t_lisp, k = lisp_here(ctx, items, min(n, 20_000))

    print(f"ADD  {n} facts over {LAYERS} layers: {t_add:.3f} s, {n / t_add:,.0f} ops/s")
    print(f"HERE {n} lookups (pred + first arg indexed): {t_here:.3f} s, {n / t_here:,.0f} ops/s")
    print(f"HERE {m} lookups (pred only, {n // 4} facts per predicate): {t_pred:.3f} s, "
          f"{m / t_pred:,.0f} ops/s")
    if t_lisp is not None:
        print(f"HERE {k} lookups from Lisp, (HERE '(pred arg ?R) CTX): {t_lisp:.3f} s, {k / t_lisp:,.0f} ops/s")


def lisp_here(ctx, items, k):
    """Time k Lisp calls (HERE '(P A ?R) CTX) against a 10-layer context with the bench's facts."""
    try:
        from interpreter.conniver import Interpreter
        from interpreter.lisp.reader import read_all
    except ImportError:
        return None, k
    interp = Interpreter()
    interp.setq(Symbol("CTX"), ctx)
    rng = random.Random(2)
    forms = []
    for _ in range(k):
        it = items[rng.randrange(len(items))]
        forms.append(read_all(f"(HERE '({it.car} {it.cdr.car} ?R) CTX)")[0])
    t0 = time.perf_counter()
    for f in forms:
        interp.eval(f)
    return time.perf_counter() - t0, k


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100_000)
