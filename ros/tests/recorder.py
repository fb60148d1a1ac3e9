"""Records every robot's pose and the executor's progress as JSON lines,
until stopped (SIGTERM or SIGINT): a process of its own, as a third
party on the DDS bus."""

import json
import math
import signal
import sys
import time

import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String

import ltlteam


def main() -> None:
    mission = ltlteam.Mission.load(sys.argv[1])
    out = open(sys.argv[2], "w", buffering=1, encoding="utf-8")
    rclpy.init()
    node = Node("ltlteam_recorder")

    def pose(name, msg):
        stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
        q = msg.pose.orientation
        heading = 2.0 * math.atan2(q.z, q.w)
        out.write(json.dumps({"pose": name, "stamp": stamp, "x": msg.pose.position.x, "y": msg.pose.position.y,
                              "h": heading}) + "\n")

    for name in mission.robots:
        node.create_subscription(PoseStamped, f"/{name}/pose", lambda m, n=name: pose(n, m), 100)
    node.create_subscription(
        String,
        "/ltlteam/progress",
        lambda m: out.write(json.dumps({"progress": json.loads(m.data), "t": time.time()}) + "\n"),
        QoSProfile(
            depth=1000,
            durability=DurabilityPolicy.TRANSIENT_LOCAL,
            reliability=ReliabilityPolicy.RELIABLE,
        ),
    )
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    out.write(json.dumps({"ready": True}) + "\n")
    while not stop:
        rclpy.spin_once(node, timeout_sec=0.05)
    out.close()
    node.destroy_node()
    rclpy.shutdown()


if __name__ == "__main__":
    main()
