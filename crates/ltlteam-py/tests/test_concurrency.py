"""The GIL is released while planning, so threads plan in parallel; Ctrl-C
interrupts a long plan promptly and leaves the interpreter usable."""

import _thread
import signal
import threading
import time

import ltlteam

from conftest import ROOT

LADDER = ROOT / "testdata" / "ladder"
# Two missions that take about six seconds and one second on the reference
# machine (2 cores).
SECOND_LONG = ["grid20x20-4robots-sequence.yaml", "grid16x16-4robots-sequence.yaml"]
# A mission the exact search takes about 20 seconds for.
ENDLESS = "grid16x16-3robots-paper.yaml"


def test_python_runs_while_a_plan_is_searched():
    m = ltlteam.Mission.load(LADDER / SECOND_LONG[1])
    done = threading.Event()
    result = {}

    def work():
        result["plan"] = ltlteam.plan(m)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    # This loop only advances while the planning thread does not hold the GIL.
    spins = 0
    while not done.is_set():
        spins += 1
        time.sleep(0.001)
    t.join()
    assert result["plan"].status == "found"
    assert spins > 50, spins


def test_two_threads_plan_in_parallel():
    missions = [ltlteam.Mission.load(LADDER / name) for name in SECOND_LONG]
    expected = [ltlteam.plan(m).to_dict()["cost"] for m in missions]
    results = [None, None]
    events = []

    def work(i):
        results[i] = ltlteam.plan(missions[i], progress=lambda _: events.append(i)).to_dict()["cost"]

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == expected
    # Progress reports come while a plan runs. Serialised by a held GIL,
    # all of one plan's reports would come before all of the other's;
    # released, they interleave. (An order of events, not a speed: it
    # holds on a loaded machine too.)
    first = [k for k, i in enumerate(events) if i == 0]
    second = [k for k, i in enumerate(events) if i == 1]
    assert first and second, events
    assert first[0] < second[-1] and second[0] < first[-1], events
    assert any(first[0] < k < first[-1] for k in second), events


def _sigint_raises():
    """Python's own SIGINT handler, also where the tests were started in the
    background (which ignores SIGINT, and interrupt_main then does nothing)."""
    signal.signal(signal.SIGINT, signal.default_int_handler)


def test_ctrl_c_interrupts_a_long_plan_within_200_ms():
    _sigint_raises()
    m = ltlteam.Mission.load(LADDER / ENDLESS)
    sent = {}

    def interrupt():
        time.sleep(0.5)
        sent["at"] = time.perf_counter()
        _thread.interrupt_main()

    threading.Thread(target=interrupt).start()
    try:
        ltlteam.plan(m, time_limit=60)
    except KeyboardInterrupt:
        delay = time.perf_counter() - sent["at"]
    else:
        raise AssertionError("the plan finished instead of being interrupted")
    print(f"KeyboardInterrupt {delay * 1000:.1f} ms after the signal")
    assert delay < 0.2, delay
    # The interpreter and the package are still usable.
    p = ltlteam.plan(ltlteam.Mission.load(ROOT / "examples" / "kloetzer-belta-2006.yaml"))
    assert p.status == "found"


def test_ctrl_c_interrupts_plan_many():
    _sigint_raises()
    m = ltlteam.Mission.load(LADDER / ENDLESS)
    sent = {}

    def interrupt():
        time.sleep(0.3)
        sent["at"] = time.perf_counter()
        _thread.interrupt_main()

    threading.Thread(target=interrupt).start()
    try:
        ltlteam.plan_many([m, m, m], workers=2, time_limit=60)
    except KeyboardInterrupt:
        delay = time.perf_counter() - sent["at"]
    else:
        raise AssertionError("the plans finished instead of being interrupted")
    assert delay < 0.2, delay
