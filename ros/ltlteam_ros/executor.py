"""``ltlteam-ros execute``: the executor. It sends each robot its next
waypoint on ``/<robot>/goal_pose`` as soon as the schedule allows (its
``before`` orderings and ``together`` sets; the minimal schedule when none
is given, the lockstep one with ``lockstep``) and the region is free (no
other robot is in it or on its way there); between two regions with
polygons it goes through a point of their shared border. A robot has
arrived when its pose lies in the region it was sent to (polygons) or
within the tolerance of its point. It publishes the plan, each robot's path
and markers for RViz (transient-local QoS, again after every revision) and
the progress at each arrival. A robot whose pose does not change for
``lost_after`` seconds while it has a goal, or a region name on
``/ltlteam/blocked``, makes it revise the plan from the team's state
(``Plan.revise``); an infeasible revision stops every robot where it is.

With ``velocity``, it drives by velocity instead: ``geometry_msgs/Twist``
on ``/<robot>/cmd_vel`` at 50 Hz, the velocity of the feedback controller
of the robot's region and move (``ltlteam.VelocityField``, docs/motion.md)
at its pose, or of staying in its region while it waits. A robot has then
arrived when its pose has crossed into the next region. Unicycles
(``unicycle``, the offset of their controlled point ahead of the axle) get
``linear.x`` and ``angular.z`` by feedback linearisation at that point. It
counts the poses seen outside the regions of a robot's move or wait (a
wrong facet) and the smallest distance between two robots."""

from __future__ import annotations

import json
import math
import sys
import time
from typing import Dict, List, Optional, Set, Tuple

import rclpy
from geometry_msgs.msg import Point as PointMsg
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Path
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String
from visualization_msgs.msg import Marker, MarkerArray

import ltlteam

from .geometry import Workspace, distance_to_segment

# How long a robot is seen out of place before the plan is revised.
DISPLACED_AFTER = 0.5

LATCHED = QoSProfile(
    depth=1,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
    reliability=ReliabilityPolicy.RELIABLE,
)
RELIABLE = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
# Progress is kept for late subscribers too: the last 1000 messages.
PROGRESS = QoSProfile(
    depth=1000,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
    reliability=ReliabilityPolicy.RELIABLE,
)


class RobotState:
    def __init__(self, name: str, region: str) -> None:
        self.name = name
        self.region = region
        self.g = 0
        self.target: Optional[str] = None
        self.via: Optional[Tuple[float, float]] = None
        self.goal: Optional[Tuple[float, float]] = None
        self.pose: Optional[Tuple[float, float]] = None
        self.heading = 0.0
        self.outside = False
        self.moved_at = time.monotonic()
        # When its last pose came, and since when it has been seen in a
        # region that is neither its own nor its move's.
        self.heard_at = time.monotonic()
        self.displaced_since: Optional[float] = None
        self.lost = False
        self.finished = False


class Executor(Node):
    def __init__(
        self,
        mission: ltlteam.Mission,
        plan: ltlteam.Plan,
        schedule: Optional[dict] = None,
        lockstep: bool = False,
        cycles: Optional[int] = None,
        tolerance: Optional[float] = None,
        lost_after: Optional[float] = None,
        revise_time_limit: float = 30.0,
        talk: bool = False,
        velocity: bool = False,
        speed: float = 1.0,
        unicycle: Optional[float] = None,
    ) -> None:
        super().__init__("ltlteam_executor")
        # A line on stdout per arrival (the command's, unless --quiet).
        self.talk = talk
        self.mission = mission
        self.workspace = Workspace(mission)
        self.lockstep = lockstep
        self.cycles = cycles
        self.tolerance = tolerance if tolerance is not None else self.workspace.spacing / 10
        self.lost_after = lost_after
        self.revise_time_limit = revise_time_limit
        self.exit_code: Optional[int] = None
        self.reason = ""
        self.events = 0
        # The last round of the cycle the whole team has been through, said
        # once each.
        self.rounds_said = 0
        self.began = time.monotonic()
        self.revisions: List[dict] = []
        # Every arrival as it happened, in order: the observed interleaving.
        self.arrivals: List[dict] = []
        self.pending_blocks: List[str] = []
        # Regions blocked by the revisions so far.
        self.blocked: Set[str] = set()
        self.pending_lost: Set[str] = set()
        # Robots seen elsewhere than the plan has them (a simulator or a
        # robot restarted, a robot pushed): robot to the region it is in.
        self.pending_displaced: Dict[str, str] = {}
        self.resent_at = 0.0
        self.revising = False
        self.listening = False
        self.velocity = velocity or unicycle is not None
        self.speed = speed
        self.unicycle = unicycle
        # Poses seen outside the regions of the robot's move or wait, and
        # the smallest distance between two robots' poses.
        self.wrong_facets: List[dict] = []
        self.min_distance = math.inf
        self.ticks = 0
        self.halted = False
        names = mission.robots
        self.cmd_pub = (
            {n: self.create_publisher(Twist, f"/{n}/cmd_vel", 10) for n in names} if self.velocity else {}
        )
        self.goal_pub = {n: self.create_publisher(PoseStamped, f"/{n}/goal_pose", 10) for n in names}
        self.path_pub = {n: self.create_publisher(Path, f"/{n}/plan", LATCHED) for n in names}
        self.plan_pub = self.create_publisher(String, "/ltlteam/plan", LATCHED)
        self.marker_pub = self.create_publisher(MarkerArray, "/ltlteam/markers", LATCHED)
        self.progress_pub = self.create_publisher(String, "/ltlteam/progress", PROGRESS)
        for n in names:
            self.create_subscription(PoseStamped, f"/{n}/pose", lambda m, n=n: self._pose(n, m), 10)
        self.create_subscription(String, "/ltlteam/blocked", self._blocked, RELIABLE)
        self.robots: List[RobotState] = []
        self._start(plan, schedule)
        self.create_timer(0.02, self._tick)

    # The plan in force.

    def _start(self, plan: ltlteam.Plan, schedule: Optional[dict]) -> None:
        if plan.status not in ("found", "limit") or plan.suffix is None:
            raise ValueError(f"the plan has no configurations to execute (status {plan.status})")
        self.plan = plan
        if self.velocity:
            self.field = ltlteam.VelocityField(
                self.mission, plan, speed=self.speed, radius=self.unicycle or 0.0
            )
        if schedule is None:
            schedule = ltlteam.schedule(self.mission, plan, lockstep=self.lockstep)
        self.schedule = ltlteam.Schedule(schedule)
        if self.schedule.robots != self.mission.robots:
            raise ValueError("the schedule's robots are not the mission's")
        self.done: Dict[Tuple[int, int], int] = {}
        old = {r.name: r for r in self.robots}
        self.robots = []
        for i, name in enumerate(self.mission.robots):
            r = RobotState(name, self.schedule.region(i, 0))
            if name in old:
                r.pose, r.lost, r.moved_at = old[name].pose, old[name].lost, time.monotonic()
                r.heading, r.heard_at = old[name].heading, old[name].heard_at
            self.robots.append(r)
            self._skip_stays(i)
        self._publish_plan()

    def _end(self) -> Optional[int]:
        if self.cycles is None:
            return None
        return self.schedule.prefix_steps + self.cycles * self.schedule.cycle_steps

    def _skip_stays(self, i: int) -> None:
        """Moves robot i's counter past steps where it stays (no event)."""
        s, r = self.schedule, self.robots[i]
        end = self._end()
        if r.g >= s.prefix_steps and not s.cycle_moves(i):
            r.finished = True
            return
        while not s.moves(i, r.g) and (end is None or r.g < end):
            r.g += 1
            if r.g >= s.prefix_steps and not s.cycle_moves(i):
                r.finished = True
                return
        if end is not None and r.g >= end:
            r.finished = True

    # Inputs.

    def _pose(self, name: str, msg: PoseStamped) -> None:
        r = self.robots[self.mission.robots.index(name)]
        p = (msg.pose.position.x, msg.pose.position.y)
        if r.pose is None or math.dist(p, r.pose) > 1e-4:
            r.moved_at = time.monotonic()
        r.pose = p
        r.heard_at = time.monotonic()
        q = msg.pose.orientation
        r.heading = 2.0 * math.atan2(q.z, q.w)
        # By velocity, each pose is answered at once (a command computed
        # from an older pose is a step of delay).
        if self.velocity and self.exit_code is None:
            self._steer(r)

    def _blocked(self, msg: String) -> None:
        region = msg.data.strip()
        if region not in self.mission.regions:
            self.get_logger().error(f"/ltlteam/blocked: no region '{region}' in the mission; ignored")
            return
        # The same region again (a repeated message): one revision.
        if region in self.blocked or region in self.pending_blocks:
            self.get_logger().info(f"/ltlteam/blocked: {region} is blocked already; ignored")
            return
        self.pending_blocks.append(region)

    # The loop.

    def _tick(self) -> None:
        self._advance()
        self._drive()

    def _advance(self) -> None:
        if self.exit_code is not None:
            return
        now = time.monotonic()
        for i, r in enumerate(self.robots):
            if r.target is not None and r.pose is not None:
                if self.velocity:
                    self._cross(i, r)
                else:
                    self._follow(i, r)
            if self.lost_after is not None and not r.lost:
                # Still while it has a goal, or silent: lost.
                why = None
                if r.target is not None and now - r.moved_at > self.lost_after:
                    why = f"has not moved for {self.lost_after} s"
                elif r.pose is not None and now - r.heard_at > self.lost_after:
                    why = f"has sent no pose for {self.lost_after} s"
                if why is not None:
                    self.get_logger().warn(f"{r.name} {why}: lost")
                    r.lost = True
                    self.pending_lost.add(r.name)
            self._watch_place(r, now)
        if self.pending_blocks or self.pending_lost or self.pending_displaced:
            # Revise once every robot still moving has arrived (or is lost,
            # or is somewhere else); goals are sent again meanwhile, for a
            # driver that restarted without them.
            if all(r.target is None or r.lost or r.name in self.pending_displaced for r in self.robots):
                self._revise()
            elif not self.velocity and now - self.resent_at > 1.0:
                self.resent_at = now
                for r in self.robots:
                    if r.target is not None and r.goal is not None and not r.lost:
                        self._send(r, r.goal)
            return
        if all(r.finished or r.lost for r in self.robots):
            self.exit_code = 0
            return
        # Nothing starts before every robot's pose is known and its driver
        # listens for goals (a goal published before would be lost).
        if any(r.pose is None for r in self.robots):
            return
        if not self.listening:
            drivers = self.cmd_pub if self.velocity else self.goal_pub
            self.listening = all(p.get_subscription_count() > 0 for p in drivers.values())
            if not self.listening:
                return
        self._dispatch()

    def _seen(self, r: RobotState) -> Optional[str]:
        """The region the robot's point is in (with polygons), or whose
        point it is at (within the tolerance); None between regions."""
        p = self._controlled(r)
        if self.workspace.has_polygons():
            return self.workspace.region_of(p, hint=[r.region] + ([r.target] if r.target else []))
        # On its way between its two points (it drives straight): in
        # neither, and not out of place; else the nearest point.
        a = self.workspace.point(r.region)
        b = self.workspace.point(r.target) if r.target else a
        if distance_to_segment(p, a, b) <= self.tolerance:
            return None if math.dist(p, a) > self.tolerance else r.region
        q = self.workspace.region_of(p)
        return q if math.dist(p, self.workspace.point(q)) <= self.tolerance else None

    def _watch_place(self, r: RobotState, now: float) -> None:
        """A robot seen for half a second in a region that is neither its
        own nor its move's (its simulator or itself restarted, it was
        pushed) makes the executor revise from where it is."""
        if r.pose is None or r.lost or r.name in self.pending_displaced:
            return
        seen = self._seen(r)
        if seen is None or seen == r.region or seen == r.target:
            r.displaced_since = None
            return
        if r.displaced_since is None:
            r.displaced_since = now
        elif now - r.displaced_since >= DISPLACED_AFTER:
            self.get_logger().warn(
                f"{r.name} is in {seen}, not in {r.region}"
                + (f" nor {r.target}" if r.target else "")
                + ": revising from where the team is"
            )
            self.pending_displaced[r.name] = seen

    def _drive(self) -> None:
        """Velocity mode: each robot's command from the controller of its
        move (or of staying), the wrong facets and the distances seen."""
        if self.exit_code is not None:
            return
        points = []
        for r in self.robots:
            if r.pose is None:
                continue
            p = self._controlled(r)
            points.append(p)
            if not self.velocity or not self.workspace.has_polygons():
                continue
            inside = self.workspace.contains(r.region, p) or (
                r.target is not None and self.workspace.contains(r.target, p)
            )
            depth = 0.0 if inside else min(
                self.workspace.outside_by(q, p) for q in ([r.region] + ([r.target] if r.target else []))
            )
            if not inside and not r.outside:
                # Once per time out (the controller brings it back), with
                # how far out it went.
                self.wrong_facets.append({"robot": r.name, "region": r.region, "target": r.target,
                                          "at": [round(p[0], 4), round(p[1], 4)],
                                          "in": self.workspace.region_of(p),
                                          "t": round(time.monotonic() - self.began, 3), "depth": depth})
            elif not inside:
                last = self.wrong_facets[-1]
                last["depth"] = max(last["depth"], depth)
            r.outside = not inside
        # Every tick for a small team, twice a second for a large one
        # (all pairs).
        self.ticks += 1
        if len(points) <= 64 or self.ticks % 25 == 0:
            for a in range(len(points)):
                for b in range(a + 1, len(points)):
                    self.min_distance = min(self.min_distance, math.dist(points[a], points[b]))

    def _steer(self, r: RobotState) -> None:
        """Velocity mode: the robot's command from the controller of its
        move, or of staying (zero once stopped or lost)."""
        if r.pose is None:
            return
        if self.halted or r.lost:
            self._command(r, 0.0, 0.0)
            return
        p = self._controlled(r)
        ux, uy = self.field.velocity(r.region, r.target, p[0], p[1])
        self._command(r, ux, uy)

    def _controlled(self, r: RobotState) -> Tuple[float, float]:
        """The point the controllers drive: the pose, or a unicycle's point
        ahead of its axle."""
        assert r.pose is not None
        if self.unicycle is None:
            return r.pose
        return (r.pose[0] + self.unicycle * math.cos(r.heading), r.pose[1] + self.unicycle * math.sin(r.heading))

    def _command(self, r: RobotState, ux: float, uy: float) -> None:
        msg = Twist()
        if self.unicycle is None:
            msg.linear.x, msg.linear.y = float(ux), float(uy)
        else:
            # Feedback linearisation: the point ahead moves at (ux, uy).
            c, s = math.cos(r.heading), math.sin(r.heading)
            msg.linear.x = float(c * ux + s * uy)
            msg.angular.z = float((-s * ux + c * uy) / self.unicycle)
        self.cmd_pub[r.name].publish(msg)

    def _cross(self, i: int, r: RobotState) -> None:
        """Velocity mode: the robot has arrived once its controlled point
        lies in the next region and no longer in its own."""
        assert r.target is not None and r.pose is not None
        p = self._controlled(r)
        if self.workspace.has_polygons():
            arrived = self.workspace.contains(r.target, p) and not self.workspace.contains(r.region, p)
        else:
            arrived = math.dist(p, self.workspace.point(r.target)) <= self.tolerance
        if arrived:
            self._arrive(i, r)

    def _follow(self, i: int, r: RobotState) -> None:
        assert r.target is not None and r.pose is not None
        poly = self.workspace.polygons.get(r.target)
        if r.via is not None:
            # On to the region's point once inside it, at the border's
            # point, or near that point when the straight way from here
            # stays in the two regions (a border a few centimetres long
            # beside a third region: cutting the corner from a tolerance
            # away would pass through the third).
            d = math.dist(r.pose, r.via)
            inside = poly and self.workspace.contains(r.target, r.pose)
            near = d <= self.tolerance and (
                not poly or d == 0.0 or self._way_stays(r.region, r.target, r.pose, self.workspace.point(r.target))
            )
            if inside or near:
                r.via = None
                self._send(r, self.workspace.point(r.target))
        # Arrived at the region's point: a pose on the border would count as
        # inside both regions, and a robot that turned back there would
        # never have been in the region.
        arrived = math.dist(r.pose, self.workspace.point(r.target)) <= self.tolerance and (
            not poly or self.workspace.contains(r.target, r.pose)
        )
        if not arrived:
            return
        if r.via is not None:
            r.via = None
            self._send(r, self.workspace.point(r.target))
        self._arrive(i, r)

    def _way_stays(self, a: str, b: str, p: Tuple[float, float], q: Tuple[float, float]) -> bool:
        """Whether the segment from ``p`` to ``q`` stays in regions ``a`` and
        ``b`` (sampled every twentieth of the tolerance, at most 256 points)."""
        length = math.dist(p, q)
        n = min(256, max(2, int(length / (self.tolerance / 20)) + 1))
        for k in range(n + 1):
            t = k / n
            x = (p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t)
            if not (self.workspace.contains(a, x) or self.workspace.contains(b, x)):
                return False
        return True

    def _arrive(self, i: int, r: RobotState) -> None:
        s = self.schedule
        step = s.step(r.g)
        self.done[(i, step)] = self.done.get((i, step), 0) + 1
        self.arrivals.append({"robot": r.name, "from": r.region, "region": r.target, "step": step,
                              "t": round(time.monotonic() - self.began, 3)})
        r.region, r.target = r.target, None
        r.g += 1
        self.events += 1
        if self.talk:
            print(f"{time.monotonic() - self.began:7.1f} s  {r.name} in {r.region} (step {step})", flush=True)
        self._skip_stays(i)
        self._progress(r, i)

    def _ready(self, i: int) -> bool:
        """Whether robot i's next move may start, by the schedule."""
        s, r = self.schedule, self.robots[i]
        if r.finished or r.lost or r.target is not None:
            return False
        t, k = s.step(r.g), s.occurrence(r.g)
        for a, s1, lag in s.before.get((i, t), []):
            need = 1
            if s1 >= s.prefix_steps and t >= s.prefix_steps:
                if k - lag < 0:
                    continue
                need = k - lag + 1
            elif t >= s.prefix_steps and k > 0:
                continue
            if self.done.get((a, s1), 0) < need:
                return False
        return True

    def _dispatch(self) -> None:
        s = self.schedule
        started: Set[int] = set()
        for i, r in enumerate(self.robots):
            if i in started or not self._ready(i):
                continue
            t, k = s.step(r.g), s.occurrence(r.g)
            members = s.together.get((i, t))
            batch = [i]
            if members is not None:
                mixed = any(m[1] < s.prefix_steps for m in members) and any(m[1] >= s.prefix_steps for m in members)
                if not (mixed and k > 0):
                    batch = []
                    for j, step in members:
                        rj = self.robots[j]
                        if not self._ready(j) or s.step(rj.g) != step or s.occurrence(rj.g) != k:
                            batch = []
                            break
                        batch.append(j)
                    if not batch:
                        continue
            if not self._free(batch):
                continue
            for j in batch:
                self._go(j)
                started.add(j)
        # Nobody moving and nobody started: a rotation waits on itself.
        if not started and all(r.target is None for r in self.robots if not r.lost):
            self._rotate()

    def _rotate(self) -> bool:
        """Moves robots that rotate in one step (each into the region the
        next one leaves) together: one at a time, none would ever find its
        region free. Whether some did."""
        s = self.schedule
        ready = [i for i in range(len(self.robots)) if self._ready(i)]
        want = {i: s.region(i, self.robots[i].g + 1) for i in ready}
        at = {r.region: j for j, r in enumerate(self.robots)}
        ring = rotation(want, at)
        if ring is None or not self._free(ring):
            return False
        names = ", ".join(self.robots[j].name for j in ring)
        self.get_logger().info(f"{names} rotate in one step: moving them together")
        for j in ring:
            self._go(j)
        return True

    def _free(self, batch: List[int]) -> bool:
        s = self.schedule
        targets = {s.region(j, self.robots[j].g + 1) for j in batch}
        for j, r in enumerate(self.robots):
            if j in batch:
                continue
            if r.region in targets or (r.target is not None and r.target in targets):
                return False
        return True

    def _go(self, i: int) -> None:
        r = self.robots[i]
        r.target = self.schedule.region(i, r.g + 1)
        r.moved_at = time.monotonic()
        if self.velocity:
            return
        r.via = self.workspace.border(r.region, r.target)
        self._send(r, r.via if r.via is not None else self.workspace.point(r.target))

    def _send(self, r: RobotState, p: Tuple[float, float]) -> None:
        r.goal = p
        msg = PoseStamped()
        msg.header.frame_id = "map"
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.pose.position.x, msg.pose.position.y = float(p[0]), float(p[1])
        msg.pose.orientation.w = 1.0
        self.goal_pub[r.name].publish(msg)

    def _progress(self, r: RobotState, i: int) -> None:
        s = self.schedule
        robots = {}
        for j, x in enumerate(self.robots):
            g = x.g
            robots[x.name] = {
                "step": s.step(g),
                "cycle": max(0, (g - s.prefix_steps) // s.cycle_steps) if g >= s.prefix_steps else 0,
                "region": x.region,
            }
        last_g = r.g
        done_step = None
        # The step of the move just completed.
        for g in range(last_g - 1, -1, -1):
            if s.moves(i, g):
                done_step = (s.step(g), s.occurrence(g))
                break
        doc = {
            "robots": robots,
            "events": self.events,
            "last": {
                "robot": r.name,
                "region": r.region,
                "move": None if done_step is None else {"step": done_step[0], "occurrence": done_step[1]},
            },
            "revisions": len(self.revisions),
        }
        self.progress_pub.publish(String(data=json.dumps(doc)))
        rounds = min(x["cycle"] for x in robots.values())
        if rounds > self.rounds_said:
            self.rounds_said = rounds
            self.get_logger().info(
                f"the team is through round {rounds} of the cycle: {self.events} arrivals, "
                f"{len(self.revisions)} revisions, {time.monotonic() - self.began:.1f} s"
            )

    # Revision.

    def _revise(self) -> None:
        s = self.schedule
        lost = sorted(self.pending_lost)
        blocks = list(dict.fromkeys(self.pending_blocks))
        displaced = dict(self.pending_displaced)
        self.pending_lost.clear()
        self.pending_blocks.clear()
        self.pending_displaced.clear()
        # Where each robot is: its region; for a robot seen elsewhere, the
        # region it is in; for a lost robot caught between two, the region
        # its pose lies in.
        where = []
        for r in self.robots:
            region = r.region
            if r.name in displaced:
                region = displaced[r.name]
                r.target = None
                r.displaced_since = None
            elif r.target is not None and r.pose is not None:
                found = self.workspace.region_of(self._controlled(r), hint=[r.region, r.target])
                region = found if found is not None else r.region
                r.target = None
            where.append(region)
        step = min(r.g for r in self.robots)
        planned = self._configuration(step)
        placed = {r.name: where[i] for i, r in enumerate(self.robots) if where[i] != planned[i]}
        started = time.monotonic()
        try:
            revised = self.plan.revise(
                self.mission,
                at=step,
                block=blocks,
                lose=lost,
                at_region=placed,
                time_limit=self.revise_time_limit,
            )
        except ValueError as e:
            self._stop(f"the revision was refused: {e}")
            return
        record = {
            "at": step,
            "block": blocks,
            "lose": lost,
            "displaced": displaced,
            "at_region": placed,
            "status": revised.status,
            "ms": round((time.monotonic() - started) * 1e3, 3),
        }
        self.revisions.append(record)
        if revised.suffix is not None:
            self.blocked.update(blocks)
        self.get_logger().info(f"revised: {json.dumps(record)}")
        if revised.suffix is None:
            self._stop(f"the revision is {revised.status}: {revised.reason}")
            return
        for r in self.robots:
            r.region = where[self.robots.index(r)]
            r.g = 0
            r.finished = False
            r.target = None
        self._start(revised, None)

    def report(self, code: int) -> dict:
        """What the run did: the arrivals in the order they happened, the
        revisions, the wrong facets and the smallest distance."""
        return {
            "schema": "ltlteam/execution-report/v1",
            "robots": list(self.mission.robots),
            "mode": ("unicycle" if self.unicycle is not None else "velocity") if self.velocity else "goal",
            "exit": code,
            "reason": self.reason or None,
            "seconds": round(time.monotonic() - self.began, 3),
            "arrivals": self.arrivals,
            "revisions": self.revisions,
            "wrong_facets": self.wrong_facets,
            "min_distance": None if self.min_distance == math.inf else self.min_distance,
        }

    def _configuration(self, g: int) -> List[str]:
        p = self.plan
        k = g if g < len(p.prefix or []) else None
        if k is not None:
            return list(p.prefix[k])
        suffix = p.suffix or []
        return list(suffix[(g - len(p.prefix or [])) % len(suffix)])

    def _stop(self, why: str) -> None:
        self.halted = True
        for r in self.robots:
            if self.velocity and r.pose is not None:
                self._command(r, 0.0, 0.0)
                continue
            if r.pose is not None:
                self._send(r, r.pose)
        self.reason = why
        self.get_logger().error(why)
        self.exit_code = 1

    # Outputs for RViz and late subscribers.

    def _publish_plan(self) -> None:
        p = self.plan
        self.plan_pub.publish(String(data=p.to_json(indent=None)))
        s = self.schedule
        stamp = self.get_clock().now().to_msg()
        markers = MarkerArray()
        clear = Marker()
        clear.action = Marker.DELETEALL
        markers.markers.append(clear)
        mid = 0
        for name, poly in self.workspace.polygons.items():
            m = _marker(mid, "regions", Marker.LINE_STRIP, stamp, (0.5, 0.5, 0.5))
            m.scale.x = self.workspace.spacing / 40
            m.points = [_point(x, y) for x, y in poly + [poly[0]]]
            markers.markers.append(m)
            mid += 1
        if not self.workspace.polygons:
            for name, (x, y) in self.workspace.points.items():
                m = _marker(mid, "regions", Marker.SPHERE, stamp, (0.6, 0.6, 0.6))
                m.pose.position.x, m.pose.position.y = x, y
                m.scale.x = m.scale.y = m.scale.z = self.workspace.spacing / 4
                markers.markers.append(m)
                mid += 1
        palette = [(0.0, 0.45, 0.7), (0.84, 0.37, 0.0), (0.0, 0.62, 0.45), (0.8, 0.47, 0.65), (0.9, 0.62, 0.0)]
        for i, name in enumerate(s.robots):
            path = Path()
            path.header.frame_id = "map"
            path.header.stamp = stamp
            points = [self.workspace.point(q) for q in s.paths[i]]
            for x, y in points:
                pose = PoseStamped()
                pose.header.frame_id = "map"
                pose.header.stamp = stamp
                pose.pose.position.x, pose.pose.position.y = x, y
                pose.pose.orientation.w = 1.0
                path.poses.append(pose)
            self.path_pub[name].publish(path)
            colour = palette[i % len(palette)]
            line = _marker(mid, "paths", Marker.LINE_STRIP, stamp, colour)
            line.scale.x = self.workspace.spacing / 15
            line.points = [_point(x, y) for x, y in points]
            markers.markers.append(line)
            mid += 1
            robot = _marker(mid, "robots", Marker.SPHERE, stamp, colour)
            x, y = points[0]
            robot.pose.position.x, robot.pose.position.y = x, y
            robot.scale.x = robot.scale.y = robot.scale.z = self.workspace.spacing / 2
            markers.markers.append(robot)
            mid += 1
        self.marker_pub.publish(markers)


def _point(x: float, y: float) -> PointMsg:
    q = PointMsg()
    q.x, q.y = float(x), float(y)
    return q


def _marker(mid: int, ns: str, kind: int, stamp, colour) -> Marker:
    m = Marker()
    m.header.frame_id = "map"
    m.header.stamp = stamp
    m.ns = ns
    m.id = mid
    m.type = kind
    m.action = Marker.ADD
    m.pose.orientation.w = 1.0
    m.color.r, m.color.g, m.color.b = colour
    m.color.a = 1.0
    return m


def rotation(want: Dict[int, str], at: Dict[str, int]) -> Optional[List[int]]:
    """A ring of robots each wanting the region the next one stands in
    (`want`: robot to the region it moves into; `at`: region to the robot
    standing there), of at least three robots (two would swap, which plans
    never do), the first found from the lowest robot; None if there is
    none."""
    for first in sorted(want):
        ring, j = [], first
        while j is not None and j in want and j not in ring:
            ring.append(j)
            j = at.get(want[j])
        if j == first and len(ring) >= 3:
            return ring
    return None


def run(
    mission_path: str,
    plan_path: str,
    schedule_path: Optional[str],
    lockstep: bool,
    cycles: Optional[int],
    tolerance: Optional[float],
    lost_after: Optional[float],
    quiet: bool = False,
    velocity: bool = False,
    speed: float = 1.0,
    unicycle: Optional[float] = None,
    report: Optional[str] = None,
) -> int:
    mission = ltlteam.Mission.load(mission_path)
    with open(plan_path, encoding="utf-8") as f:
        doc = json.load(f)
    check = ltlteam.verify(mission, doc)
    if not check.valid:
        print(f"error: {plan_path}: the plan does not hold for this mission: {check.message}", file=sys.stderr)
        return 2
    plan = ltlteam.Plan(doc, mission)
    schedule = None
    if schedule_path is not None:
        with open(schedule_path, encoding="utf-8") as f:
            schedule = json.load(f)
    rclpy.init()
    try:
        node = Executor(mission, plan, schedule, lockstep, cycles, tolerance, lost_after, talk=not quiet,
                        velocity=velocity, speed=speed, unicycle=unicycle)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        rclpy.shutdown()
        return 2
    kind = "lockstep" if lockstep else ("the given schedule" if schedule is not None else "the minimal schedule")
    rounds = f"{cycles} rounds of the cycle" if cycles is not None else "until stopped (Ctrl-C)"
    if not quiet:
        how = (f"velocities on /<robot>/cmd_vel ({'unicycles' if unicycle is not None else 'holonomic'}, "
               f"at most {speed:g} per second)" if node.velocity else "goals on /<robot>/goal_pose")
        print(f"executing {plan_path} for {len(mission.robots)} robots by {kind}, {rounds}: "
              f"{how}, progress on /ltlteam/progress", flush=True)
    try:
        while rclpy.ok() and node.exit_code is None:
            rclpy.spin_once(node, timeout_sec=0.05)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        node.exit_code = 130
    except Exception:
        # A signal ended the context while it waited.
        if rclpy.ok():
            raise
        node.exit_code = 130
    code = node.exit_code if node.exit_code is not None else 0
    if code == 1:
        print(f"error: {node.reason}", file=sys.stderr)
    elif not quiet:
        distance = "" if node.min_distance == math.inf else f"; smallest distance between robots {node.min_distance:.3f}"
        facets = f"; {len(node.wrong_facets)} poses outside their move's regions" if node.velocity else ""
        print(f"{node.events} arrivals, {len(node.revisions)} revisions in "
              f"{time.monotonic() - node.began:.1f} s{distance}{facets}; exit {code}", flush=True)
    if report is not None:
        with open(report, "w", encoding="utf-8") as f:
            json.dump(node.report(code), f, indent=1)
    # Let the last messages go out (and the robots stop, by velocity).
    end = time.monotonic() + 0.3
    try:
        while rclpy.ok() and time.monotonic() < end:
            for r in node.robots:
                if node.velocity and r.pose is not None:
                    node._command(r, 0.0, 0.0)
            rclpy.spin_once(node, timeout_sec=0.05)
    except Exception:
        if rclpy.ok():
            raise
    node.destroy_node()
    if rclpy.ok():
        rclpy.shutdown()
    return code
