"""ROS 2 nodes for ltlteam: ``sim`` (a kinematic simulator of the team),
``execute`` (the executor: goals by the plan's schedule, arrivals, progress,
revision on a blocked region or a lost robot) and ``demo``. See
docs/ros2.md."""

__all__ = ["geometry"]
