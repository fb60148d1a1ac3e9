"""The ``ltlteam-ros`` command: ``sim``, ``execute`` and ``demo``."""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from typing import Dict, List, Optional


def _fail(items: List[str], option: str = "--fail") -> Dict[str, float]:
    out = {}
    for item in items:
        robot, _, at = item.partition(":")
        try:
            out[robot] = float(at)
        except ValueError:
            raise SystemExit(f"error: {option} takes ROBOT:SECONDS, found '{item}'")
    return out


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(
        prog="ltlteam-ros",
        description="ROS 2 nodes for ltlteam: sim (a kinematic simulator of the team), "
        "execute (goals by the plan's schedule, progress, revision when a region is "
        "blocked or a robot stops) and demo (all of it on one mission). See docs/ros2.md.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    sim = sub.add_parser("sim", help="a kinematic simulator of the team",
                         description="Simulate the team: each robot drives to the goal poses "
                         "it is sent and publishes its pose.")
    sim.add_argument("mission", help="the mission file (YAML or JSON)")
    sim.add_argument("--speed", type=float, default=1.0, metavar="M_PER_S",
                     help="each robot's speed, map units per second (default 1)")
    sim.add_argument("--jitter", type=float, default=0.0, metavar="SIGMA",
                     help="relative spread of the robots' speeds, drawn per move (default 0)")
    sim.add_argument("--seed", type=int, default=0, help="the seed of the speed draws (default 0)")
    sim.add_argument("--rate", type=float, default=50.0, metavar="HZ",
                     help="how often poses are published and velocities integrated (default 50)")
    sim.add_argument("--fail", action="append", default=[], metavar="ROBOT:SECONDS",
                     help="stop a robot for good after this many seconds (repeatable)")
    sim.add_argument("--mute", action="append", default=[], metavar="ROBOT:SECONDS",
                     help="stop a robot and its pose messages after this many seconds (repeatable)")
    sim.add_argument("--unicycle", action="store_true",
                     help="robots are unicycles: velocity commands drive linear.x along the heading and "
                     "turn by angular.z (default: holonomic, linear.x and linear.y in the map frame)")
    sim.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    ex = sub.add_parser("execute", help="execute a plan on the team",
                        description="Send each robot its next goal pose as the schedule allows, "
                        "report progress, and revise the plan when a region is blocked on "
                        "/ltlteam/blocked or a robot stops.")
    ex.add_argument("mission", help="the mission file (YAML or JSON)")
    ex.add_argument("plan", help="the plan (JSON, as ltlteam plan -o writes it)")
    ex.add_argument("--schedule", metavar="SCHEDULE.json",
                    help="the schedule to follow (default: the minimal one, made from the plan)")
    ex.add_argument("--lockstep", action="store_true",
                    help="move the team step by step, everyone waiting for the slowest")
    ex.add_argument("--cycles", type=int, metavar="N",
                    help="stop after N rounds of the plan's cycle (default: run until stopped)")
    ex.add_argument("--tolerance", type=float, metavar="M",
                    help="how near a goal counts as arrived, map units (default: a tenth of the spacing of the region points)")
    ex.add_argument("-q", "--quiet", action="store_true",
                    help="no line per arrival, no start and end lines (errors still go to stderr)")
    ex.add_argument("--velocity", action="store_true",
                    help="drive by velocity (Twist on /<robot>/cmd_vel) under the plan's feedback "
                    "controllers instead of sending goal poses (docs/motion.md)")
    ex.add_argument("--speed", type=float, default=1.0, metavar="M_PER_S",
                    help="with --velocity: the controllers' speed bound, map units per second (default 1)")
    ex.add_argument("--unicycle", type=float, metavar="OFFSET",
                    help="drive unicycles by velocity: linear.x and angular.z for a point OFFSET ahead "
                    "of the axle (implies --velocity; the regions' walls move in by OFFSET)")
    ex.add_argument("--report", metavar="REPORT.json",
                    help="write what happened: the arrivals in the order they came, the revisions, "
                    "poses outside their move's regions, the smallest distance")
    ex.add_argument("--lost-after", type=float, metavar="SECONDS",
                    help="a robot that does not move for this long while it has a goal is lost, and the plan is revised without it (default: never)")
    demo = sub.add_parser("demo", help="plan, schedule, simulate and execute",
                          description="Plan the mission, then run the simulator and the executor "
                          "on it for a few cycles, and report.")
    demo.add_argument("mission", help="the mission file (YAML or JSON)")
    demo.add_argument("--cycles", type=int, default=2, metavar="N",
                      help="rounds of the plan's cycle to execute (default 2)")
    demo.add_argument("--speed", type=float, default=1.0, metavar="M_PER_S",
                      help="each robot's speed, map units per second (default 1)")
    demo.add_argument("--jitter", type=float, default=0.3, metavar="SIGMA",
                      help="relative spread of the robots' speeds (default 0.3)")
    args = parser.parse_args(argv)
    if args.command == "sim":
        from . import sim as s

        return s.run(args.mission, args.speed, args.jitter, args.seed, args.rate, _fail(args.fail),
                     quiet=args.quiet, unicycle=args.unicycle, mute=_fail(args.mute, "--mute"))
    if args.command == "execute":
        from . import executor as e

        if args.cycles is not None and args.cycles < 1:
            raise SystemExit("error: --cycles takes a number of cycles, 1 or more")
        if not (args.speed > 0 and math.isfinite(args.speed)):
            raise SystemExit(f"error: --speed takes a speed above 0, found {args.speed}")
        if args.unicycle is not None and not (args.unicycle > 0 and math.isfinite(args.unicycle)):
            raise SystemExit(f"error: --unicycle takes an offset above 0, found {args.unicycle}")
        return e.run(args.mission, args.plan, args.schedule, args.lockstep, args.cycles,
                     args.tolerance, args.lost_after, quiet=args.quiet, velocity=args.velocity,
                     speed=args.speed, unicycle=args.unicycle, report=args.report)
    return _demo(args)


def _demo(args) -> int:
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    import ltlteam

    from .executor import Executor
    from .sim import Simulator

    mission = ltlteam.Mission.load(args.mission)
    plan = ltlteam.plan(mission, time_limit=30)
    if plan.suffix is None:
        print(f"no plan: {plan.status}: {plan.reason}", file=sys.stderr)
        return 1
    print(f"plan: objective {plan.cost.objective}, {len(plan.prefix or [])} prefix and "
          f"{len(plan.suffix)} cycle configurations")
    rclpy.init()
    sim = Simulator(mission, speed=args.speed, jitter=args.jitter)
    node = Executor(mission, plan, None, False, args.cycles, None, None)
    spin = SingleThreadedExecutor()
    spin.add_node(sim)
    spin.add_node(node)
    started = time.monotonic()
    try:
        while node.exit_code is None:
            spin.spin_once(timeout_sec=0.05)
    except KeyboardInterrupt:
        node.exit_code = 130
    print(f"{node.events} arrivals in {time.monotonic() - started:.1f} s; exit {node.exit_code}")
    spin.shutdown()
    sim.destroy_node()
    node.destroy_node()
    rclpy.shutdown()
    return node.exit_code or 0


if __name__ == "__main__":
    sys.exit(main())
