"""``ltlteam-ros sim``: a kinematic simulator of the whole team in one
node. Each robot starts at its start region's point, publishes
``/<robot>/pose`` (``geometry_msgs/PoseStamped``, frame ``map``) at the
rate given, takes goals on ``/<robot>/goal_pose`` and drives straight to
the latest one at the speed given times a factor drawn for each leg
(log-normal with the jitter as sigma, seeded), then stops. It also takes
velocity commands on ``/<robot>/cmd_vel`` (``geometry_msgs/Twist``) and
integrates them (times the robot's factor, drawn again in each region it
enters): holonomic robots move by ``linear.x`` and ``linear.y`` in the map
frame, unicycles (``unicycle``) drive ``linear.x`` along their heading and
turn by ``angular.z``. A robot whose last command is older than half a
second stops; a goal pose after it drives it again. ``fail`` stops robots
for good at given times (a broken robot, for tests and demos); ``mute``
stops a robot and its pose messages at given times (a robot whose link
went down)."""

from __future__ import annotations

import math
import random
import time
from typing import Dict, List, Optional, Tuple

import rclpy
from geometry_msgs.msg import PoseStamped, Twist
from rclpy.node import Node

import ltlteam

from .geometry import Workspace


class Robot:
    def __init__(self, name: str, at: Tuple[float, float]) -> None:
        self.name = name
        self.x, self.y = at
        self.goal: Optional[Tuple[float, float]] = None
        self.factor = 1.0
        self.failed = False
        self.heading = 0.0
        # The last velocity command (linear x, linear y, angular z) and
        # when it came.
        self.command: Optional[Tuple[float, float, float]] = None
        self.command_at = 0.0
        self.region: Optional[str] = None


class Simulator(Node):
    def __init__(
        self,
        mission: ltlteam.Mission,
        speed: float = 1.0,
        jitter: float = 0.0,
        seed: int = 0,
        rate: float = 50.0,
        fail: Optional[Dict[str, float]] = None,
        unicycle: bool = False,
        mute: Optional[Dict[str, float]] = None,
    ) -> None:
        super().__init__("ltlteam_sim")
        geometry = mission.geometry()
        self.workspace = Workspace(mission)
        self.speed = speed
        self.jitter = jitter
        self.random = random.Random(seed)
        self.fail = dict(fail or {})
        self.unicycle = unicycle
        self.mute = dict(mute or {})
        start_of = {r["name"]: r["start"] for r in geometry["robots"]}
        self.robots: List[Robot] = []
        self.publishers_: Dict[str, object] = {}
        for name in mission.robots:
            robot = Robot(name, self.workspace.point(start_of[name]))
            self.robots.append(robot)
            self.publishers_[name] = self.create_publisher(PoseStamped, f"/{name}/pose", 10)
            self.create_subscription(
                PoseStamped, f"/{name}/goal_pose", lambda msg, r=robot: self._goal(r, msg), 10
            )
            self.create_subscription(
                Twist, f"/{name}/cmd_vel", lambda msg, r=robot: self._command(r, msg), 10
            )
        self.started = time.monotonic()
        self.last = self.started
        self.create_timer(1.0 / rate, self._step)

    def _goal(self, robot: Robot, msg: PoseStamped) -> None:
        goal = (msg.pose.position.x, msg.pose.position.y)
        if goal != robot.goal:
            robot.goal = goal
            robot.command = None
            robot.factor = self._draw()

    def _command(self, robot: Robot, msg: Twist) -> None:
        robot.command = (msg.linear.x, msg.linear.y, msg.angular.z)
        robot.command_at = time.monotonic()
        robot.goal = None

    def _draw(self) -> float:
        return math.exp(self.random.gauss(0.0, self.jitter)) if self.jitter > 0 else 1.0

    def _drive(self, r: Robot, dt: float) -> None:
        """Integrates the robot's velocity command over dt."""
        vx, vy, wz = r.command
        if self.jitter > 0:
            region = self.workspace.region_of((r.x, r.y), hint=[r.region] if r.region else [])
            if region != r.region:
                r.region = region
                r.factor = self._draw()
        f = r.factor
        if self.unicycle:
            # The exact motion of a unicycle at constant speed and turn rate.
            v, w = vx * f, wz * f
            if abs(w * dt) < 1e-9:
                r.x += v * math.cos(r.heading) * dt
                r.y += v * math.sin(r.heading) * dt
            else:
                h = r.heading + w * dt
                r.x += v / w * (math.sin(h) - math.sin(r.heading))
                r.y -= v / w * (math.cos(h) - math.cos(r.heading))
                r.heading = math.atan2(math.sin(h), math.cos(h))
        else:
            r.x += vx * f * dt
            r.y += vy * f * dt

    def _step(self) -> None:
        now = time.monotonic()
        dt = now - self.last
        self.last = now
        stamp = self.get_clock().now().to_msg()
        for r in self.robots:
            if r.name in self.fail and now - self.started >= self.fail[r.name]:
                r.failed = True
            if r.name in self.mute and now - self.started >= self.mute[r.name]:
                # Stopped, and heard no more.
                r.failed = True
                continue
            if r.command is not None and not r.failed:
                if now - r.command_at <= 0.5:
                    self._drive(r, dt)
            elif r.goal is not None and not r.failed:
                gx, gy = r.goal
                d = math.hypot(gx - r.x, gy - r.y)
                step = self.speed * r.factor * dt
                if d <= step:
                    r.x, r.y = gx, gy
                    r.goal = None
                else:
                    r.x += (gx - r.x) * step / d
                    r.y += (gy - r.y) * step / d
            msg = PoseStamped()
            msg.header.frame_id = "map"
            msg.header.stamp = stamp
            msg.pose.position.x = float(r.x)
            msg.pose.position.y = float(r.y)
            msg.pose.orientation.z = math.sin(r.heading / 2)
            msg.pose.orientation.w = math.cos(r.heading / 2)
            self.publishers_[r.name].publish(msg)


def run(mission_path: str, speed: float, jitter: float, seed: int, rate: float, fail: Dict[str, float],
        quiet: bool = False, unicycle: bool = False, mute: Optional[Dict[str, float]] = None) -> int:
    mission = ltlteam.Mission.load(mission_path)
    rclpy.init()
    node = Simulator(mission, speed=speed, jitter=jitter, seed=seed, rate=rate, fail=fail, unicycle=unicycle,
                     mute=mute)
    if not quiet:
        print(f"simulating {len(mission.robots)} robots of {mission_path} at {speed} per second: "
              f"poses on /<robot>/pose at {rate:g} Hz, goals taken on /<robot>/goal_pose, "
              f"velocities on /<robot>/cmd_vel ({'unicycles' if unicycle else 'holonomic'}); Ctrl-C stops",
              flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
    return 0
