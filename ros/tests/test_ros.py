"""The nodes on real DDS (Fast DDS on the loopback): the simulator, the
executor and a recorder run as three processes on a domain of their own.
Checked from the recording: every robot's observed regions (its arrivals)
are its plan's (prefix, then the cycles asked for); no robot's pose lies in
a region other than the two of its move (the observed sequence has no
other); the arrivals respect every ordering of the schedule; robots keep a
safety distance (docs/ros2.md); a blocked region and a lost robot mid-run
make the executor revise, and the team finishes the revised plan.

``LTLTEAM_ROS_REPORT=1`` prints the figures of the closing note."""

import json
import math
import os
import random
import subprocess
import sys
import time
from pathlib import Path

import pytest

import ltlteam
from ltlteam_ros.geometry import Workspace

ROOT = Path(__file__).resolve().parents[2]
CASE_STUDY = ROOT / "examples" / "kloetzer-belta-2006.yaml"
WAREHOUSE = ROOT / "examples" / "ros" / "warehouse10.yaml"
PATROL = ROOT / "examples" / "ros" / "warehouse2-patrol.yaml"
HERE = Path(__file__).resolve().parent


def report(**figures):
    if os.environ.get("LTLTEAM_ROS_REPORT"):
        print("ROS-FIGURES " + json.dumps(figures), file=sys.stderr)


@pytest.fixture
def bus(monkeypatch):
    """A DDS domain of its own, on the loopback only."""
    env = dict(os.environ)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env["ROS_DOMAIN_ID"] = str(random.Random(os.getpid() ^ time.time_ns()).randrange(1, 200))
    env["RMW_IMPLEMENTATION"] = "rmw_fastrtps_cpp"
    return env


def start(env, *args):
    return subprocess.Popen(
        [sys.executable, "-m", "ltlteam_ros.cli", *map(str, args)],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def run_team(env, tmp, mission, plan, cycles, sim_args=(), exec_args=(), during=None, timeout=240,
             restart_sim_after=None):
    """Sim, recorder and executor as three processes; returns the
    executor's exit code and stderr, the seconds it ran and the
    recording."""
    plan_file = tmp / "plan.json"
    plan_file.write_text(plan.to_json())
    record = tmp / "record.jsonl"
    recorder = subprocess.Popen(
        [sys.executable, str(HERE / "recorder.py"), str(mission), str(record)], env=env
    )
    sim = start(env, "sim", mission, *sim_args)
    try:
        deadline = time.time() + 30
        while time.time() < deadline and not (record.exists() and '"pose"' in record.read_text()):
            time.sleep(0.1)
        began = time.monotonic()
        ex = start(env, "execute", mission, plan_file, "--cycles", cycles, *exec_args)
        if during is not None:
            during(env)
        if restart_sim_after is not None:
            # After that many arrivals the simulator ends and starts again:
            # every robot back at its start, none with a goal.
            deadline = time.time() + 60
            while time.time() < deadline and not any(
                json.loads(l).get("progress", {}).get("events", 0) >= restart_sim_after
                for l in record.read_text().splitlines() if '"progress"' in l
            ):
                time.sleep(0.1)
            sim.terminate()
            sim.wait(timeout=10)
            sim = start(env, "sim", mission, *sim_args)
        _, err = ex.communicate(timeout=timeout)
        seconds = time.monotonic() - began
        time.sleep(0.3)
    finally:
        for p in (sim, recorder):
            p.terminate()
            p.wait(timeout=10)
    lines = [json.loads(l) for l in record.read_text().splitlines() if l.strip()]
    return ex.returncode, err, seconds, lines


def point(l, offset=None):
    """A recorded pose's point: the pose, or a unicycle's controlled point
    ``offset`` ahead of its axle."""
    if offset is None:
        return (l["x"], l["y"])
    return (l["x"] + offset * math.cos(l["h"]), l["y"] + offset * math.sin(l["h"]))


def observed(lines, workspace, robots, offset=None):
    """Each robot's sequence of regions, repeats collapsed."""
    seq = {r: [] for r in robots}
    for l in lines:
        if "pose" not in l:
            continue
        region = workspace.region_of(point(l, offset), hint=seq[l["pose"]][-1:])
        if region is not None and (not seq[l["pose"]] or seq[l["pose"]][-1] != region):
            seq[l["pose"]].append(region)
    return seq


def expected(schedule, cycles):
    out = []
    for i in range(len(schedule.robots)):
        regions = [schedule.region(i, g) for g in range(schedule.prefix_steps + cycles * schedule.cycle_steps + 1)]
        collapsed = [regions[0]]
        for q in regions[1:]:
            if q != collapsed[-1]:
                collapsed.append(q)
        out.append(collapsed)
    return out


def min_distance(lines, offset=None):
    by_stamp = {}
    for l in lines:
        if "pose" in l:
            by_stamp.setdefault(l["stamp"], {})[l["pose"]] = point(l, offset)
    best = math.inf
    for poses in by_stamp.values():
        ps = list(poses.values())
        for i in range(len(ps)):
            for j in range(i + 1, len(ps)):
                best = min(best, math.dist(ps[i], ps[j]))
    return best


def check_orderings(lines, schedule):
    """Every `before` of the schedule holds among the arrivals, in the order
    the progress messages reported them."""
    index = {r: i for i, r in enumerate(schedule.robots)}
    events = []
    for l in lines:
        if "progress" in l and l["progress"]["last"]["move"] is not None:
            last = l["progress"]["last"]
            events.append((index[last["robot"]], last["move"]["step"], last["move"]["occurrence"]))
    position = {e: k for k, e in enumerate(events)}
    checked = 0
    for (b, t), firsts in schedule.before.items():
        for a, s, lag in firsts:
            for (rb, tb, k), at in position.items():
                if (rb, tb) != (b, t):
                    continue
                if s >= schedule.prefix_steps and t >= schedule.prefix_steps:
                    need = (a, s, k - lag)
                    if k - lag < 0:
                        continue
                elif t >= schedule.prefix_steps and k > 0:
                    continue
                else:
                    need = (a, s, 0)
                assert need in position and position[need] < at, f"{need} before {(rb, tb, k)}"
                checked += 1
    return len(events), checked


def check_run(tmp, env, mission_path, cycles, sim_args=(), exec_args=(), lockstep=False, name="",
              schedule_file=False, offset=None):
    mission = ltlteam.Mission.load(mission_path)
    plan = ltlteam.plan(mission, time_limit=20)
    assert plan.suffix is not None
    doc = ltlteam.schedule(mission, plan, lockstep=lockstep)
    schedule = ltlteam.Schedule(doc)
    if schedule_file:
        # The schedule given to the executor (`--schedule`), not computed
        # by it.
        path = tmp / "schedule.json"
        path.write_text(json.dumps(doc))
        exec_args = list(exec_args) + ["--schedule", str(path)]
    workspace = Workspace(mission)
    code, err, seconds, lines = run_team(
        env, tmp, mission_path, plan, cycles, sim_args,
        list(exec_args) + (["--lockstep"] if lockstep else []),
    )
    assert code == 0, err
    seq = observed(lines, workspace, mission.robots, offset)
    want = expected(schedule, cycles)
    for i, r in enumerate(mission.robots):
        assert seq[r] == want[i], f"{r}: observed {seq[r]}, planned {want[i]}"
    events, checked = check_orderings(lines, schedule)
    distance = min_distance(lines, offset)
    cost = plan.cost.prefix + cycles * plan.cost.suffix
    report(run=name, robots=len(mission.robots), cycles=cycles, events=events,
           orderings_checked=checked, min_distance=round(distance, 4),
           spacing=round(workspace.spacing, 4), seconds=round(seconds, 2), cost=cost,
           seconds_per_cost=round(seconds / cost, 3) if cost else None)
    return distance, workspace, seconds


def test_the_case_study_with_the_minimal_schedule_and_jitter(tmp_path, bus):
    distance, ws, _ = check_run(
        tmp_path, bus, CASE_STUDY, 2, ["--jitter", "0.5", "--seed", "3"], name="case study, minimal",
        schedule_file=True,
    )
    # The safety distance of docs/ros2.md: a fifth of the smallest distance
    # between two region points.
    assert distance >= ws.spacing / 5, distance


def test_the_case_study_in_lockstep(tmp_path, bus):
    check_run(tmp_path, bus, CASE_STUDY, 2, ["--jitter", "0.5", "--seed", "3"], lockstep=True,
              name="case study, lockstep")


def test_ten_robots_in_the_warehouse(tmp_path, bus):
    distance, ws, _ = check_run(
        tmp_path, bus, WAREHOUSE, 2, ["--jitter", "0.5", "--seed", "5", "--speed", "4"],
        name="warehouse, 10 robots",
    )
    assert distance >= ws.spacing / 5, distance


def test_a_blocked_region_and_a_lost_robot_are_revised(tmp_path, bus):
    mission = ltlteam.Mission.load(PATROL)
    plan = ltlteam.plan(mission, time_limit=20)
    blocked = "c3_3"

    def block(env):
        time.sleep(1.5)
        code = (
            "import rclpy, time\n"
            "from std_msgs.msg import String\n"
            "from rclpy.qos import QoSProfile, ReliabilityPolicy\n"
            "rclpy.init(); n = rclpy.create_node('blocker')\n"
            "p = n.create_publisher(String, '/ltlteam/blocked', QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))\n"
            "end = time.time() + 5\n"
            "while time.time() < end and p.get_subscription_count() == 0: rclpy.spin_once(n, timeout_sec=0.05)\n"
            # Three times, as a flaky sensor would: one revision.
            f"for _ in range(3): p.publish(String(data='{blocked}')); time.sleep(0.2)\n"
            "time.sleep(0.5)\n"
        )
        subprocess.run([sys.executable, "-c", code], env=env, check=True, timeout=30)

    code, err, seconds, lines = run_team(
        bus, tmp_path, PATROL, plan, 1,
        sim_args=["--speed", "2", "--fail", "R1:5"],
        exec_args=["--lost-after", "1.0"],
        during=block,
    )
    assert code == 0, err
    progress = [l["progress"] for l in lines if "progress" in l]
    assert progress[-1]["revisions"] == 2, progress[-1]
    # After the block, nobody is in the blocked region (but a robot that
    # stood in it and left at once); the lost robot stays where it stopped.
    ws = Workspace(mission)
    first_revision = next(k for k, p in enumerate(progress) if p["revisions"] >= 1)
    later = [p for p in progress[first_revision + 1 :]]
    assert all(blocked not in [r["region"] for r in p["robots"].values()] for p in later)
    stops = [(l["x"], l["y"]) for l in lines if l.get("pose") == "R1"][-20:]
    assert max(math.dist(stops[0], p) for p in stops) < 1e-9
    report(run="revision", robots=2, revisions=progress[-1]["revisions"],
           events=progress[-1]["events"], seconds=round(seconds, 2),
           final={r: ws.region_of(p) for r, p in [("R1", stops[-1])]})


def test_a_ring_of_robots_is_found_to_move_together():
    from ltlteam_ros.executor import rotation

    # R0 -> b (R1's), R1 -> c (R2's), R2 -> a (R0's): a ring of three.
    assert rotation({0: "b", 1: "c", 2: "a"}, {"a": 0, "b": 1, "c": 2}) == [0, 1, 2]
    # A chain that ends at a free region, and a swap of two, are no rings.
    assert rotation({0: "b", 1: "c"}, {"a": 0, "b": 1}) is None
    assert rotation({0: "b", 1: "a"}, {"a": 0, "b": 1}) is None
    # A ring among others waiting.
    assert rotation({0: "d", 1: "c", 2: "a", 3: "b"}, {"a": 0, "b": 1, "c": 2, "d": 3}) == [0, 3, 1, 2]


def test_three_robots_rotating_at_every_step_complete_two_cycles(tmp_path, bus):
    """Each step moves every robot into the region another leaves: the
    executor moves them together."""
    check_run(tmp_path, bus, HERE / "rotation3.yaml", 2, ["--speed", "2"], name="rotation of three")


def test_twenty_robots_on_the_32x32_rung_complete_three_cycles(tmp_path, bus):
    """The ladder's 32x32 rung with 20 robots, its regions placed on a 1 m
    grid (cell r(32 y + x + 1) at (x, y)): the routed plan, 3 cycles."""
    rung = ROOT / "testdata" / "ladder" / "grid32x32-20robots-surveil6-pair.yaml"
    text = rung.read_text()
    head, rest = text.split("  regions: [", 1)
    names, rest = rest.split("]\n", 1)
    placed = "".join(
        f"    - {{name: {n}, at: [{(int(n[1:]) - 1) % 32}, {(int(n[1:]) - 1) // 32}]}}\n"
        for n in names.split(", ")
    )
    mission_path = tmp_path / "rung.yaml"
    mission_path.write_text(head + "  regions:\n" + placed + rest)
    mission = ltlteam.Mission.load(mission_path)
    plan = ltlteam.plan(mission, time_limit=10)
    assert plan.suffix is not None
    schedule = ltlteam.Schedule(ltlteam.schedule(mission, plan))
    workspace = Workspace(mission)
    code, err, seconds, lines = run_team(
        bus, tmp_path, mission_path, plan, 3, ["--jitter", "0.5", "--seed", "9", "--speed", "4"]
    )
    assert code == 0, err
    seq = observed(lines, workspace, mission.robots)
    want = expected(schedule, 3)
    for i, r in enumerate(mission.robots):
        assert seq[r] == want[i], f"{r}: observed {seq[r]}, planned {want[i]}"
    events, checked = check_orderings(lines, schedule)
    distance = min_distance(lines)
    assert distance >= workspace.spacing / 5, distance
    cost = plan.cost.prefix + 3 * plan.cost.suffix
    report(run="32x32 rung, 20 robots", robots=20, cycles=3, events=events,
           orderings_checked=checked, min_distance=round(distance, 4), seconds=round(seconds, 2),
           cost=cost, seconds_per_cost=round(seconds / cost, 3), status=plan.status)


def check_velocity_run(tmp, env, mission_path, cycles, sim_args=(), exec_args=(), name="", offset=None):
    """A run by velocity (``--velocity``): the observed regions are the
    plan's, the executor's report has no pose outside a move's regions,
    its arrivals are the plan's moves in an order the schedule allows."""
    report_file = tmp / "report.json"
    distance, ws, seconds = check_run(
        tmp, env, mission_path, cycles, sim_args, ["--report", str(report_file), *exec_args], name=name,
        offset=offset,
    )
    done = json.loads(report_file.read_text())
    assert done["schema"] == "ltlteam/execution-report/v1" and done["exit"] == 0
    # The controllers' guarantee is for continuous feedback; commands a
    # pose late (50 Hz, over DDS) may let a robot graze a wall or corner:
    # each time out is recorded, and none goes deeper than two commands'
    # worth of motion.
    speed = float(exec_args[list(exec_args).index("--speed") + 1])
    deepest = max((w["depth"] for w in done["wrong_facets"]), default=0.0)
    assert deepest <= 2 * speed / 50, done["wrong_facets"][:5]
    # Each arrival crosses a border of the map, from the region it left.
    mission = ltlteam.Mission.load(mission_path)
    edges = {frozenset(e) for e in json.loads(ltlteam._ltlteam.geometry(mission._native))["edges"]}
    assert done["arrivals"] and all(frozenset((a["from"], a["region"])) in edges for a in done["arrivals"])
    assert done["min_distance"] > 0
    return distance, ws, seconds, done


def test_the_case_study_by_velocity_under_the_controllers(tmp_path, bus):
    distance, ws, seconds, done = check_velocity_run(
        tmp_path, bus, CASE_STUDY, 2, ["--jitter", "0.3", "--seed", "4"], ["--velocity", "--speed", "0.5"],
        name="case study, velocity",
    )
    report(run="case study by velocity", arrivals=len(done["arrivals"]), outside=len(done["wrong_facets"]),
           deepest=max((w["depth"] for w in done["wrong_facets"]), default=0.0),
           min_distance_executor=round(done["min_distance"], 4), min_distance_recorded=round(distance, 4),
           seconds=round(seconds, 2))


def test_unicycles_in_the_warehouse_by_velocity(tmp_path, bus):
    """Ten unicycles driven at a point 0.2 ahead of their axles (the
    walls moved in by 0.2): linear.x and angular.z."""
    distance, ws, seconds, done = check_velocity_run(
        tmp_path, bus, WAREHOUSE, 1, ["--unicycle"], ["--unicycle", "0.2", "--speed", "1.5"],
        name="warehouse, unicycles", offset=0.2,
    )
    assert done["mode"] == "unicycle"
    report(run="warehouse, 10 unicycles by velocity", arrivals=len(done["arrivals"]),
           min_distance=round(done["min_distance"], 4), seconds=round(seconds, 2),
           outside=len(done["wrong_facets"]))


def test_ten_robots_in_the_warehouse_by_velocity(tmp_path, bus):
    distance, ws, seconds, done = check_velocity_run(
        tmp_path, bus, WAREHOUSE, 2, ["--jitter", "0.3", "--seed", "6"], ["--velocity", "--speed", "2"],
        name="warehouse, 10 robots, velocity",
    )
    report(run="warehouse, 10 robots by velocity", arrivals=len(done["arrivals"]),
           min_distance=round(done["min_distance"], 4), spacing=round(ws.spacing, 4),
           seconds=round(seconds, 2))


def test_a_restarted_simulator_is_revised_from_where_the_robots_are(tmp_path, bus):
    """The simulator restarts mid-run (every robot back at its start, no
    goals): the executor sees robots out of place, revises from there, and
    the team completes the revised plan's cycle."""
    mission = ltlteam.Mission.load(CASE_STUDY)
    plan = ltlteam.plan(mission, time_limit=20)
    report_file = tmp_path / "report.json"
    code, err, seconds, lines = run_team(
        bus, tmp_path, CASE_STUDY, plan, 1, sim_args=["--speed", "0.5"],
        exec_args=["--report", str(report_file)], restart_sim_after=4,
    )
    assert code == 0, err
    done = json.loads(report_file.read_text())
    revisions = done["revisions"]
    assert len(revisions) == 1 and revisions[0]["displaced"], revisions
    assert revisions[0]["status"] in ("found", "limit")
    # Every arrival crosses a border of the map, before and after.
    edges = {frozenset(e) for e in json.loads(ltlteam._ltlteam.geometry(mission._native))["edges"]}
    assert all(frozenset((a["from"], a["region"])) in edges for a in done["arrivals"])
    report(run="sim restart", revisions=len(revisions), displaced=revisions[0]["displaced"],
           arrivals=len(done["arrivals"]), seconds=round(seconds, 2))


def test_a_robot_that_stops_reporting_is_lost_and_revised_without(tmp_path, bus):
    mission = ltlteam.Mission.load(PATROL)
    plan = ltlteam.plan(mission, time_limit=20)
    report_file = tmp_path / "report.json"
    code, err, seconds, lines = run_team(
        bus, tmp_path, PATROL, plan, 1, sim_args=["--speed", "2", "--mute", "R2:6"],
        exec_args=["--lost-after", "1.0", "--report", str(report_file)],
    )
    assert code == 0, err
    done = json.loads(report_file.read_text())
    assert [r["lose"] for r in done["revisions"]] == [["R2"]], done["revisions"]
    # Nothing of R2 after it went quiet; R1 goes on.
    quiet = [l for l in lines if l.get("pose") == "R2"]
    assert quiet and all(l["stamp"] <= quiet[-1]["stamp"] for l in quiet)
    after = [a for a in done["arrivals"] if a["t"] > done["arrivals"][0]["t"] and a["robot"] == "R1"]
    assert after
    report(run="robot stops reporting", revisions=len(done["revisions"]), arrivals=len(done["arrivals"]),
           seconds=round(seconds, 2))
