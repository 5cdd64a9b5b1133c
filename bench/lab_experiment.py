#!/usr/bin/env python3
"""hairry and the Fast Downward baselines over bench/run's worlds, as a Downward Lab experiment.

    .venv/bin/python bench/lab_experiment.py --all                  # this machine, a few small worlds
    .venv/bin/python bench/lab_experiment.py --suite full --all     # every FULL world
    .venv/bin/python bench/lab_experiment.py --slurm --suite full --all   # the same on a Slurm grid

Each run is one planner (hairry, replanner, optimum) on one world: `bench/run --one WORLD
--planner P`, which prints its figures one "name: value" a line; PARSER reads them into the
run's properties, and the report step writes an AbsoluteReport (Markdown) of actions, goals
met, planning CPU and questions.  Lab's steps (build, start, parse, fetch, report) can be
given by name instead of --all.  The experiment's files go to bench/data/lab_experiment/
(--path elsewhere), the report to bench/data/lab_experiment-eval/report.md.

`--slurm` selects HairrySlurmEnvironment (Lab's SlurmEnvironment; --partition, --qos,
--email, --memory-per-cpu, --time-limit-per-task set its job options), which submits
the runs as a Slurm array job with sbatch from the login node; without it the runs go to
LocalEnvironment on this machine.
"""

import argparse
import os
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE), str(HERE.parent)]

from lab.environments import LocalEnvironment, SlurmEnvironment  # noqa: E402
from lab.experiment import ARGPARSER, Experiment  # noqa: E402
from lab.parser import Parser  # noqa: E402
from lab.reports import Attribute  # noqa: E402
from downward.reports.absolute import AbsoluteReport  # noqa: E402

import worlds  # noqa: E402

PLANNERS = ("hairry", "replanner", "optimum")

# A few small worlds, each planner a few CPU seconds on it: what the local run shows.
SMALL = ("grid r14 s1 g1", "grid r14 s4 g3", "grid r50 s1 g3")

# CPU seconds Lab allows each run (the run's own limits are bench/run's LIMITS; this is a backstop).
TIME_LIMIT = {"small": 600, "full": 1800, "xl": 7200}
MEMORY_LIMIT = 4096      # MiB

# name in the run's output -> (property, type)
FIGURES = {"actions": int, "goals": int, "goals_met": int, "satisfied": int, "planning_cpu": float,
           "questions": int, "replans": int, "lower_bound": int, "capped": int, "rooms": int}

ATTRIBUTES = [Attribute("satisfied", absolute=True, min_wins=False),
              Attribute("goals_met", absolute=True, min_wins=False),
              Attribute("actions", absolute=False, min_wins=True),
              Attribute("planning_cpu", absolute=False, min_wins=True, function=sum),
              Attribute("questions", absolute=False, min_wins=True),
              Attribute("replans", absolute=False, min_wins=True),
              Attribute("lower_bound", absolute=False, min_wins=False),
              "goals", "rooms", "optimum_status", "skipped"]


class HairrySlurmEnvironment(SlurmEnvironment):
    """A Slurm grid: Lab's SlurmEnvironment with defaults any site can override from the command line."""

    DEFAULT_PARTITION = "normal"
    DEFAULT_QOS = "normal"
    DEFAULT_MEMORY_PER_CPU = "4G"
    DEFAULT_TIME_LIMIT_PER_TASK = "24:00:00"
    MAX_TASKS = 1000
    # The runs need the repository's venv: its bin first on PATH in each job.
    DEFAULT_EXPORT = ["PATH", "VIRTUAL_ENV"]

    @classmethod
    def is_present(cls):
        """True where sbatch exists (a Slurm login node)."""
        return any(os.access(os.path.join(d, "sbatch"), os.X_OK) for d in os.environ.get("PATH", "").split(os.pathsep))


def add_options(parser: argparse.ArgumentParser) -> None:
    """The experiment's own options, on Lab's argument parser (steps stay Lab's)."""
    parser.add_argument("--slurm", action="store_true", help="run on a Slurm grid (HairrySlurmEnvironment)")
    parser.add_argument("--suite", choices=("small", "full", "xl"), default="small",
                        help="the worlds: a few small ones (default), bench/run's FULL suite, or XL")
    parser.add_argument("--worlds", nargs="+", metavar="NAME", help="these worlds (exact names) instead")
    parser.add_argument("--planners", nargs="+", choices=PLANNERS, default=list(PLANNERS))
    parser.add_argument("--processes", type=int, default=1, help="local runs at once (default 1)")
    parser.add_argument("--path", help="the experiment directory (default bench/data/lab_experiment)")
    parser.add_argument("--partition", help="with --slurm: the partition")
    parser.add_argument("--qos", help="with --slurm: the quality of service")
    parser.add_argument("--email", help="with --slurm: mail the end of the jobs here")
    parser.add_argument("--memory-per-cpu", help="with --slurm: e.g. 4G")
    parser.add_argument("--time-limit-per-task", help="with --slurm: e.g. 24:00:00")


def environment(args: argparse.Namespace):
    """LocalEnvironment on this machine, or HairrySlurmEnvironment with --slurm."""
    if args.slurm:
        return HairrySlurmEnvironment(partition=args.partition, qos=args.qos, email=args.email,
                                      memory_per_cpu=args.memory_per_cpu,
                                      time_limit_per_task=args.time_limit_per_task,
                                      setup=f'export PATH="{Path(sys.executable).parent}:$PATH"')
    return LocalEnvironment(processes=args.processes)


def specs(args: argparse.Namespace):
    """The worlds the experiment runs."""
    every = worlds.FULL + worlds.XL
    if args.worlds:
        names = args.worlds
    elif args.suite == "small":
        names = SMALL
    else:
        return list(worlds.FULL if args.suite == "full" else worlds.XL)
    chosen = [s for s in every if s.name in names]
    missing = set(names) - {s.name for s in chosen}
    if missing:
        raise SystemExit(f"lab_experiment: no world named {', '.join(sorted(missing))}")
    return chosen


def parse_figures(content: str, props) -> None:
    """Copy the "name: value" lines `bench/run --one` prints into the run's properties."""
    for name, value in re.findall(r"^(\w+): (.*)$", content, flags=re.M):
        if name in FIGURES:
            try:
                props[name] = FIGURES[name](value)
            except ValueError:
                props.add_unexplained_error(f"{name}: not a number: {value!r}")
        elif name in ("optimum_status", "skipped", "stopped"):
            props[name] = value
        elif name == "error":           # the planner's run stopped with an error: a defect to see
            props.add_unexplained_error(f"the run stopped with an error: {value}")
    if "actions" not in props and "skipped" not in props:
        props.add_unexplained_error("no figures in the run's output")


def make_parser() -> Parser:
    """The parser of each run's output (run.log)."""
    parser = Parser()
    parser.add_function(parse_figures)
    return parser


def build(args: argparse.Namespace) -> Experiment:
    """The experiment: one run per (world, planner), the parse, fetch and report steps."""
    path = args.path or str(HERE / "data" / "lab_experiment")
    exp = Experiment(path=path, environment=environment(args))
    # A link, so that bench/run finds its modules (baselines, worlds) beside the file it resolves to;
    # not named "run", which is the name of Lab's own script in the experiment directory.
    exp.add_resource("bench_run", str(HERE / "run"), dest="bench-run", symlink=True)
    exp.add_parser(make_parser())
    limit = TIME_LIMIT[args.suite]
    for spec in specs(args):
        for planner in args.planners:
            run = exp.add_run()
            run.add_command("measure", [sys.executable, "{bench_run}", "--one", spec.name, "--planner", planner],
                            time_limit=limit, memory_limit=MEMORY_LIMIT)
            run.set_property("algorithm", planner)
            run.set_property("domain", "thesis" if spec.example else spec.layout)
            run.set_property("problem", spec.name)
            run.set_property("id", [planner, spec.name])
    exp.add_step("build", exp.build)
    exp.add_step("start", exp.start_runs)
    exp.add_step("parse", exp.parse)
    exp.add_fetcher(name="fetch")
    exp.add_report(AbsoluteReport(attributes=ATTRIBUTES, format="md"), name="report", outfile="report.md")
    return exp


def main() -> None:
    add_options(ARGPARSER)
    args, _ = ARGPARSER.parse_known_args()
    build(args).run_steps()


if __name__ == "__main__":
    main()
