"""Processor in the loop: packets, links, lock-step and paced runs, failsafe, MAVLink, serial."""

import json
import os
import random
import socket
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from uavtools.cli import main
from uavtools.control.sil import run_sil
from uavtools.environment import Environment, Turbulence
from uavtools.pil import packets as pk
from uavtools.pil import run_pil
from uavtools.pil.links import parse_link

SIGNALS = ("phi", "theta", "psi", "V_s", "h", "p", "q", "r", "elevator_pos", "throttle_pos")


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _flightcode(port: int, controller: str = "baseline") -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "uavtools", "flightcode", "--link", f"udp:127.0.0.1:{port}",
                             "--controller", controller, "--idle-timeout", "20", "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _wait_until_configured(fc: subprocess.Popen, timeout_s: float = 120.0) -> None:
    """Until the flight code says the simulation configured it (its start takes seconds on a
    loaded machine)."""
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        line = fc.stderr.readline()
        if "configured by the simulation" in line:
            return
        if not line and fc.poll() is not None:
            break
    raise AssertionError("the flight code was not configured")


# --- packets ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("kind, values, text", [
    (pk.SENSORS, tuple(np.linspace(-3, 3, 31)), ""), (pk.COMMANDS, (0.1, -0.2, 0.0, 1e-9, -1e3, 0.5, 2.0), ""),
    (pk.HELLO, (), ""), (pk.BYE, (), ""), (pk.CONFIG, (), '{"a": [1, 2.5, "x"]}')])
def test_packets_round_trip_every_field(kind, values, text):
    data = pk.encode(kind, 123456789, 12.345, values, ack=4242, text=text)
    p = pk.decode(data)
    assert (p.kind, p.sequence, p.ack, p.time_s, p.values, p.text) == (kind, 123456789, 4242, 12.345, values, text)
    assert len(data) == pk.HEADER_BYTES + (len(text.encode()) if kind == pk.CONFIG else 8 * len(values)) + 2


def test_the_crc_is_ccitt_false():
    assert pk.crc16(b"123456789") == 0x29B1        # the CRC-16/CCITT-FALSE check value


def test_fuzzed_packets_are_rejected_with_a_reason():
    rng = random.Random(7)
    good = pk.encode(pk.COMMANDS, 5, 1.0, [0.1] * 7, ack=5)
    cases = [bytes(rng.randrange(256) for _ in range(rng.randrange(0, 200))) for _ in range(2000)]
    cases += [good[:n] for n in range(len(good))] + [good + b"\0"]
    for _ in range(2000):
        flipped = bytearray(good)
        i = rng.randrange(len(flipped))
        flipped[i] ^= 1 << rng.randrange(8)
        cases.append(bytes(flipped))
    wrong_version = bytearray(good)
    wrong_version[2] = 9
    cases.append(bytes(wrong_version))
    reasons = {}
    for data in cases:
        with pytest.raises(pk.PacketError) as info:
            pk.decode(data, expected_count=7)
        reasons[info.value.reason] = reasons.get(info.value.reason, 0) + 1
    assert {"short", "long", "magic", "version", "crc"} <= set(reasons)


def test_the_stream_framer_recovers_every_good_frame_from_garbage():
    rng = random.Random(3)
    frames = [pk.encode(pk.COMMANDS, k, k * 0.02, [k * 0.1] * 7, ack=k) for k in range(1, 200)]
    stream = bytearray()
    for f in frames:
        stream += bytes(rng.randrange(256) for _ in range(rng.randrange(0, 40)))
        stream += f
    framer = pk.StreamFramer(expected_count=7)
    got = []
    for start in range(0, len(stream), 37):            # fed in pieces that split frames
        got += framer.feed(bytes(stream[start:start + 37]))
    assert [p.sequence for p in got] == list(range(1, 200))


# --- lock-step and paced runs -----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def sil_reference():
    env = Environment(turbulence=Turbulence(2.0))
    return env, run_sil("UltraStick25e", "baseline", duration=6.0, env=env, seed=4)


def test_lockstep_pil_is_the_sil_run(sil_reference):
    env, sil = sil_reference
    port = _free_port()
    fc = _flightcode(port)
    try:
        pil = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", duration=6.0, env=env, seed=4, paced=False)
    except BaseException:
        fc.kill()
        raise
    finally:
        out, err = fc.communicate(timeout=30)
    assert fc.returncode == 0, err
    assert pil.link["commands_lost"] == 0 and pil.link["commands_answered"] == len(pil.log)
    for k in SIGNALS:
        assert np.max(np.abs(pil.log[k] - sil.log[k])) <= 1e-9 * max(1.0, np.max(np.abs(sil.log[k]))), k


def test_paced_pil_runs_in_real_time_and_matches_where_every_answer_was_in_time(sil_reference):
    env, sil = sil_reference
    port = _free_port()
    fc = _flightcode(port)
    try:
        started = time.perf_counter()
        pil = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", duration=6.0, env=env, seed=4, paced=True,
                      answer_wait_s=0.015)
        wall = time.perf_counter() - started
    except BaseException:
        fc.kill()
        raise
    finally:
        fc.communicate(timeout=30)
    assert wall > 5.9                                   # paced to the wall clock
    link = pil.link
    assert link["sensor_packets"] == len(pil.log) and link["commands_answered"] >= 0.9 * len(pil.log)
    assert 0 < link["latency_s"]["median"] < 0.015
    states = pil.log["link_state"]
    late_frames = np.flatnonzero(states != 0)
    if link["commands_late"] == 0 and late_frames.size == 0:
        # every frame had its own answer in time: the paced run is the SIL run
        for k in SIGNALS:
            assert np.max(np.abs(pil.log[k] - sil.log[k])) <= 1e-9 * max(1.0, np.max(np.abs(sil.log[k]))), k
    else:
        # an answer came a frame late: the runs agree until then
        first = late_frames[0] if late_frames.size else len(states)
        for k in SIGNALS:       # the frame whose command was late still flew the same state
            np.testing.assert_allclose(pil.log[k][:first + 1], sil.log[k][:first + 1], rtol=1e-9, atol=1e-9)


def _serve_in_thread(port: int, max_packets=None) -> threading.Thread:
    from uavtools.control.sil import controller_from
    from uavtools.pil.flightcode import serve_flightcode
    thread = threading.Thread(target=serve_flightcode, args=(parse_link(f"udp:127.0.0.1:{port}"),
                                                             controller_from("baseline")),
                              kwargs={"idle_timeout_s": 20.0, "max_packets": max_packets}, daemon=True)
    thread.start()
    return thread


def _restarted_flight_code(port: int, first: threading.Thread, duration: float, gap_s: float,
                           allow_reconnect: bool):
    """A paced run (failsafe after 0.5 s, throttle 0.3) whose flight code ``first`` stops; a new one
    (another port) starts ``gap_s`` after it ended; the run's result."""
    result = {}

    def run():
        result["pil"] = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", duration=duration, paced=True,
                                failsafe_after_s=0.5, failsafe_throttle=0.3, answer_wait_s=0.01,
                                allow_reconnect=allow_reconnect)
    runner = threading.Thread(target=run)
    runner.start()
    first.join(timeout=60)
    time.sleep(gap_s)
    second = _serve_in_thread(port)
    runner.join(timeout=60)
    second.join(timeout=30)
    return result["pil"]


def test_a_silent_flight_code_holds_then_fails_safe_and_a_restart_resumes():
    """The flight code stops answering after 150 sensor packets (its last command answers frame
    149) and a new one starts 2 s later: deterministic in simulated time."""
    port = _free_port()
    first = _serve_in_thread(port, max_packets=150)
    pil = _restarted_flight_code(port, first, 10.0, 2.0, allow_reconnect=True)
    states, dt = pil.log["link_state"], 1.0 / 50.0
    k_last = 149                                             # the last frame with a new command
    assert states[k_last] == 0 or pil.link["commands_late"] > 0
    k_f = np.flatnonzero(states == 2)[0]
    assert np.all(states[k_last + 1:k_f] == 1)               # held from the first frame without one
    assert (k_f - k_last) * dt == pytest.approx(0.5, abs=1e-9)
    events = [(e["t"], e["event"]) for e in pil.link["events"]]
    hold = next(t for t, e in events if e.startswith("no new command:"))
    assert hold == pytest.approx(pil.log.time[k_last + 3], abs=1e-9)    # reported after 3 frames
    # in the failsafe: surfaces at trim, throttle at 0.3, until the new flight code took over
    k_back = k_f + np.flatnonzero(states[k_f:] == 0)[0]
    span = slice(k_f + 1, k_back)
    assert np.all(states[span] == 2)
    assert np.allclose(pil.log["cmd_elevator"][span], pil.trim.inputs["elevator"], atol=1e-12)
    assert np.allclose(pil.log["cmd_throttle"][span], 0.3, atol=1e-12)
    assert any("said hello" in e for _, e in events)
    assert any("the session moves to it" in e for _, e in events)
    assert pil.log.status == "completed"


def test_without_allow_reconnect_a_restarted_flight_code_is_refused():
    """The session stays bound to its first peer: the new flight code (another port) is refused and
    the run stays in the failsafe to its end."""
    port = _free_port()
    first = _serve_in_thread(port, max_packets=100)
    pil = _restarted_flight_code(port, first, 6.0, 1.0, allow_reconnect=False)
    states = pil.log["link_state"]
    k_f = np.flatnonzero(states == 2)[0]
    assert np.all(states[k_f:] == 2)
    assert pil.link["packets_rejected"]["foreign"] >= 1
    assert any(e["event"].startswith("refused packets from") for e in pil.link["events"])


def _command_names():
    from uavtools.fdm import open_plant
    from uavtools.simulation.controller import command_names
    return list(command_names(open_plant("UltraStick25e").registry))


def _forger(port: int, stop: threading.Event, start: threading.Event, packets) -> threading.Thread:
    """Another process's socket on the machine: from ``start`` until ``stop`` it sends
    ``packets(k)`` to the simulation every millisecond."""
    def forge():
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.bind(("127.0.0.1", 0))
        start.wait(timeout=60)
        k = 0
        while not stop.is_set():
            for data in packets(k):
                s.sendto(data, ("127.0.0.1", port))
            k += 1
            time.sleep(0.001)
        s.close()
    thread = threading.Thread(target=forge, daemon=True)
    thread.start()
    return thread


def test_a_forged_peer_on_the_umn_wire_never_commands_the_run():
    """Lock-step: the flight code answers every sensor packet with elevator +0.01; a forger on
    another port sends hellos and commands of +0.35 rad elevator (and 1e300) with every
    acknowledgement a run of this length can have, for the whole run: none is applied, each is
    counted, the refusal is an event."""
    port = _free_port()
    names = _command_names()
    ours, forged = [0.0] * len(names), [0.0] * len(names)
    ours[names.index("elevator")], forged[names.index("elevator")] = 0.01, 0.35
    stop, first_sensors = threading.Event(), threading.Event()

    def answer(send, p):
        first_sensors.set()
        send(pk.encode(pk.COMMANDS, p.sequence, p.time_s, ours, ack=p.sequence))

    def forge(k):
        ack = 1 + k % 400
        return [pk.encode(pk.HELLO, 0), pk.encode(pk.COMMANDS, 10_000 + k, 0.0, forged, ack=ack),
                pk.encode(pk.COMMANDS, 20_000 + k, 0.0, [1e300] * len(names), ack=ack)]
    _fake_flight_code(port, stop, answer)
    _forger(port, stop, first_sensors, forge)
    try:
        pil = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", duration=10.0, paced=False)
    finally:
        stop.set()
    trim = pil.trim.inputs["elevator"]
    assert np.all(pil.log["cmd_elevator"] == trim + 0.01)                 # every frame: ours
    assert np.all(pil.log["link_state"] == 0)
    assert pil.link["packets_rejected"]["foreign"] >= 1
    refused = [e["event"] for e in pil.link["events"] if e["event"].startswith("refused packets from")]
    assert len(refused) == 1, pil.link["events"]                          # one event per sender


def test_killing_the_flight_code_process_fails_safe(tmp_path):
    port = _free_port()
    fc = _flightcode(port)
    result = {}

    def run():
        result["pil"] = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", duration=8.0, paced=True,
                                failsafe_after_s=0.5, failsafe_throttle=0.3)
    thread = threading.Thread(target=run)
    thread.start()
    _wait_until_configured(fc)
    time.sleep(2.0)
    fc.kill()
    fc.wait()
    thread.join(timeout=60)
    pil = result["pil"]
    states = pil.log["link_state"]
    assert states[-1] == 2 and pil.log.status == "completed"
    # whenever the kill landed, the failsafe came 0.5 s after the last new command
    k_f = np.flatnonzero(states == 2)[0]
    assert np.all(states[k_f:] == 2)
    assert np.allclose(pil.log["cmd_throttle"][k_f + 1:], 0.3, atol=1e-12)


def _fake_flight_code(port: int, stop: threading.Event, on_sensors=None) -> threading.Thread:
    """A flight code in a thread speaking the packet by hand: hello until configured, the config
    acknowledged, then every sensor packet handed to ``on_sensors(send, packet)`` (None: it never
    answers), until ``stop``."""
    def serve():
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.bind(("127.0.0.1", 0))
        s.settimeout(0.05)

        def send(data: bytes) -> None:
            s.sendto(data, ("127.0.0.1", port))
        configured = False
        while not stop.is_set():
            if not configured:
                send(pk.encode(pk.HELLO, 0))
            try:
                data, _ = s.recvfrom(65536)
            except socket.timeout:
                continue
            p = pk.decode(data)
            if p.kind == pk.CONFIG:
                send(pk.encode(pk.HELLO, 0, ack=p.sequence))
                configured = True
            elif p.kind == pk.SENSORS and on_sensors is not None:
                on_sensors(send, p)
        s.close()
    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    return thread


def test_a_flight_code_that_is_always_a_frame_late_never_trips_the_failsafe():
    port = _free_port()
    stop = threading.Event()
    late = {"pending": None, "seq": 1}

    def answer_the_previous(send, p):
        pending = late["pending"]
        if pending is not None:        # answer the previous packet only now: a frame late
            late["seq"] += 1
            send(pk.encode(pk.COMMANDS, late["seq"], pending.time_s, [0.0, 0.01, 0, 0, 0, 0, 0],
                           ack=pending.sequence))
        late["pending"] = p
    _fake_flight_code(port, stop, answer_the_previous)
    try:
        pil = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", duration=3.0, paced=True, answer_wait_s=0.002)
    finally:
        stop.set()
    assert not np.any(pil.log["link_state"] == 2), pil.link["events"]
    assert pil.link["commands_late"] >= 0.9 * len(pil.log)
    assert np.allclose(pil.log["cmd_elevator"][10:], pil.trim.inputs["elevator"] + 0.01)


def test_a_flight_code_that_never_answers_fails_safe_after_the_timeout_from_the_start():
    port = _free_port()
    stop = threading.Event()
    _fake_flight_code(port, stop)
    try:
        pil = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", duration=1.5, paced=True,
                      failsafe_after_s=0.5, failsafe_throttle=0.0)
    finally:
        stop.set()
    states = pil.log["link_state"]
    k_f = np.flatnonzero(states == 2)[0]
    assert pil.log.time[k_f] == pytest.approx(0.5, abs=1e-9)
    assert np.all(pil.log["cmd_throttle"][k_f + 1:] == 0.0)


def test_corrupt_packets_never_move_a_surface():
    port = _free_port()
    stop = threading.Event()
    rng = random.Random(1)

    def corrupt(send, p):
        """Answers with corrupt packets only."""
        good = bytearray(pk.encode(pk.COMMANDS, p.sequence, p.time_s, [0.5] * 7, ack=p.sequence))
        choice = rng.randrange(4)
        if choice == 0:
            good[rng.randrange(len(good))] ^= 0xFF           # corrupt: bad CRC (or header)
        elif choice == 1:
            good = good[:rng.randrange(len(good))]           # truncated
        elif choice == 2:
            good[2] = 7                                      # wrong version
        else:
            good = bytearray(rng.randrange(256) for _ in range(rng.randrange(1, 120)))
        send(bytes(good))
    _fake_flight_code(port, stop, corrupt)
    try:
        pil = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", duration=2.0, paced=True, failsafe_after_s=100.0)
    finally:
        stop.set()
    assert pil.log.status == "completed"
    assert pil.link["commands_answered"] == 0 and sum(pil.link["packets_rejected"].values()) >= 90
    for name in ("elevator", "throttle", "rudder"):
        assert np.all(pil.log[f"cmd_{name}"] == pil.trim.inputs[name]), name


# --- MAVLink ------------------------------------------------------------------------------------------------
def test_mavlink_hil_sensor_at_the_frame_rate_and_actuator_controls_move_the_surfaces():
    port = _free_port()
    stop = threading.Event()
    thread, messages = _mavlink_peer(port, stop, threading.Event(),
                                     elevator=lambda msg: 0.5 if msg.time_usec >= 1_000_000 else 0.0)  # from 1 s
    try:
        pil = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", wire="mavlink", duration=3.0, answer_wait_s=0.01)
    finally:
        stop.set()
        thread.join(timeout=5)
    received = [(msg.time_usec, msg.xgyro, msg.abs_pressure, msg.diff_pressure, msg.zacc) for msg in messages]
    log = pil.log
    assert len(received) == len(log)                       # one HIL_SENSOR a frame
    times = np.array([r[0] for r in received]) * 1e-6
    np.testing.assert_allclose(times, log.time, atol=1e-6)
    # the sensors pass the SIL delay line (2 frames) before the link; MAVLink floats are float32
    d = 2
    got = np.array([r[1:] for r in received])[d:]
    np.testing.assert_allclose(got[:, 0], log["sensor_p"][:-d], rtol=1e-6, atol=1e-7)
    np.testing.assert_allclose(got[:, 1], log["sensor_Ps"][:-d] * 10.0, rtol=1e-6)     # kPa -> hPa
    np.testing.assert_allclose(got[:, 2], log["sensor_Pd"][:-d] * 10.0, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(got[:, 3], log["sensor_az"][:-d], rtol=1e-6)
    # the controls: elevator 0.5 of its largest deflection from 1 s, throttle 0.6
    from uavtools.fdm import open_plant
    elevator = open_plant("UltraStick25e").inputs["elevator"]
    deflection = 0.5 * max(abs(elevator.minimum), abs(elevator.maximum))
    late = log.time > 2.0
    np.testing.assert_allclose(log["cmd_elevator"][late], deflection, atol=1e-9)
    np.testing.assert_allclose(log["cmd_throttle"][late], 0.6, atol=1e-9)
    assert abs(log["elevator_pos"][-1] - deflection) < 0.02 * abs(deflection)   # the servo got there


def _mavlink_peer(port: int, stop: threading.Event, started: threading.Event, elevator,
                  junk: bool = False):
    """A MAVLink flight stack: heartbeats, and HIL_ACTUATOR_CONTROLS answering every HIL_SENSOR
    (elevator channel at ``elevator``, a number or a function of the HIL_SENSOR message; throttle
    0.6), each after a junk datagram if ``junk``; returns (thread, the HIL_SENSOR messages it
    answered)."""
    mavutil = pytest.importorskip("pymavlink.mavutil")
    answered = []

    def peer():
        m = mavutil.mavlink_connection(f"udpout:127.0.0.1:{port}", source_system=2, dialect="common")
        rng = random.Random(3)
        last = 0.0
        while True:
            if time.time() - last > 0.2:
                m.mav.heartbeat_send(1, 0, 0, 0, 4)
                last = time.time()
            msg = m.recv_match(blocking=True, timeout=0.05)
            if msg is None and stop.is_set():
                break                               # the run is over and everything sent was read
            if msg is None or msg.get_type() != "HIL_SENSOR":
                continue
            started.set()
            controls = [0.0] * 16
            controls[1] = elevator(msg) if callable(elevator) else elevator
            controls[3] = 0.6
            if junk:     # a partial frame: the MAVLink 2 magic, a length, then garbage
                m.write(bytes([0xFD, 40]) + bytes(rng.randrange(256) for _ in range(rng.randrange(3, 30))))
            m.mav.hil_actuator_controls_send(msg.time_usec, controls, 0, 0)
            answered.append(msg)
        m.close()
    thread = threading.Thread(target=peer, daemon=True)
    thread.start()
    return thread, answered


def test_a_forged_peer_on_the_mavlink_wire_never_commands_the_run():
    """A second socket sends heartbeats and full-down elevator controls for the whole run: the
    session stays with its first peer, whose elevator 0.1 is the only one applied."""
    from pymavlink.dialects.v20 import common
    port = _free_port()
    stop, started = threading.Event(), threading.Event()
    thread, _ = _mavlink_peer(port, stop, started, elevator=0.1)
    mav = common.MAVLink(None, srcSystem=9, srcComponent=1)
    full_down = [0.0] * 16
    full_down[1], full_down[3] = -1.0, 1.0

    def forge(k):
        return [mav.heartbeat_encode(1, 0, 0, 0, 4).pack(mav),
                mav.hil_actuator_controls_encode(k, full_down, 0, 0).pack(mav)]
    _forger(port, stop, started, forge)
    try:
        pil = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", wire="mavlink", duration=3.0, answer_wait_s=0.01)
    finally:
        stop.set()
        thread.join(timeout=5)
    from uavtools.fdm import open_plant
    elevator = open_plant("UltraStick25e").inputs["elevator"]
    ours = 0.1 * max(abs(elevator.minimum), abs(elevator.maximum))
    commanded = pil.log["cmd_elevator"]
    ours_applied = np.abs(commanded - ours) < 1e-8                        # MAVLink floats are float32
    assert np.all((commanded == pil.trim.inputs["elevator"]) | ours_applied)
    assert np.sum(ours_applied) > 0.9 * len(commanded)
    assert pil.link["packets_rejected"]["foreign"] >= 100
    assert any(e["event"].startswith("refused packets from") for e in pil.link["events"])


def test_junk_datagrams_do_not_cost_the_valid_controls_after_them():
    """Each datagram is parsed on its own: a partial frame in one does not swallow the next."""
    port = _free_port()
    stop, started = threading.Event(), threading.Event()
    thread, sent = _mavlink_peer(port, stop, started, elevator=0.2, junk=True)     # sent: the answers
    try:
        pil = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", wire="mavlink", duration=3.0, answer_wait_s=0.01)
    finally:
        stop.set()
        thread.join(timeout=5)
    assert pil.link["commands_answered"] >= len(sent) - 2       # the last may come after the run
    assert pil.link["packets_rejected"].get("mavlink", 0) >= 0.9 * len(sent)


# --- serial ---------------------------------------------------------------------------------------------------
def test_a_serial_link_on_a_pseudo_terminal_pair():
    pytest.importorskip("serial")
    import termios
    import tty
    master, slave = os.openpty()
    tty.setraw(master)
    tty.setraw(slave)
    path = os.ttyname(slave)
    stop = threading.Event()

    def board():
        framer = pk.StreamFramer()
        seq = 0
        while not stop.is_set():
            os.write(master, pk.encode(pk.HELLO, 0)) if seq == 0 else None
            try:
                import select
                ready, _, _ = select.select([master], [], [], 0.05)
                if not ready:
                    continue
                data = os.read(master, 4096)
            except OSError:
                return
            for p in framer.feed(data):
                if p.kind == pk.CONFIG:
                    os.write(master, pk.encode(pk.HELLO, 0, ack=p.sequence))
                    seq = 1
                elif p.kind == pk.SENSORS:
                    seq += 1
                    os.write(master, pk.encode(pk.COMMANDS, seq, p.time_s, [0.0, 0.01, 0, 0, 0, 0, 0],
                                               ack=p.sequence))
    thread = threading.Thread(target=board, daemon=True)
    thread.start()
    try:
        pil = run_pil("UltraStick25e", f"serial:{path}:115200", duration=2.0, paced=False)
    finally:
        stop.set()
        thread.join(timeout=5)
        os.close(master)
        os.close(slave)
    assert pil.link["commands_answered"] == len(pil.log)
    assert np.allclose(pil.log["cmd_elevator"][1:], pil.trim.inputs["elevator"] + 0.01)
    del termios


# --- command line -------------------------------------------------------------------------------------------
@pytest.mark.parametrize("link, message", [("udp:example.com:5", "not an IP address"),
                                           ("udp:127.0.0.1:99999", "port must be"),
                                           ("tcp:1", "udp:HOST:PORT or serial")])
def test_a_bad_link_is_one_line_and_exit_2(link, message, capsys):
    assert main(["pil", "--link", link, "--time", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]


def test_no_flight_software_is_a_clear_error(capsys):
    port = _free_port()
    assert main(["pil", "--link", f"udp:127.0.0.1:{port}", "--time", "1", "--connect-timeout", "0.3",
                 "--json"]) == 2
    assert "no flight software answered" in capsys.readouterr().err


def test_parse_link_defaults_to_the_loopback():
    assert parse_link("udp:5600").host == "127.0.0.1"
    assert parse_link("udp:localhost:5600").host == "127.0.0.1"


def test_a_serial_line_too_slow_for_the_frame_rate_is_refused():
    with pytest.raises(Exception, match="carries 42 sensor packets"):
        run_pil("UltraStick25e", "serial:/dev/null:115200", duration=1.0, paced=True)


# --- the C law as a standalone board program ---------------------------------------------------------
def test_the_c_board_program_flies_the_sil_run(tmp_path, sil_reference):
    from uavtools.control.cbuild import board_program, find_compiler
    if find_compiler() is None:
        pytest.skip("no C compiler ($CC, cc, gcc or clang): the board program cannot be built")
    env, _ = sil_reference
    sil = run_sil("UltraStick25e", "baseline-c", duration=6.0, env=env, seed=4)
    program, parameters = board_program("baseline", tmp_path, "UltraStick25e")
    port = _free_port()
    board = subprocess.Popen([str(program), "127.0.0.1", str(port), str(parameters)], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    try:
        pil = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", duration=6.0, env=env, seed=4, paced=False,
                      connect_timeout_s=20)
    finally:
        out, err = board.communicate(timeout=30)
    assert board.returncode == 0, err
    assert '"answered": 300' in out
    for k in SIGNALS:
        assert np.max(np.abs(pil.log[k] - sil.log[k])) <= 1e-9 * max(1.0, np.max(np.abs(sil.log[k]))), k


def test_the_board_program_drops_corrupt_packets(tmp_path):
    from uavtools.control.cbuild import board_program, find_compiler
    if find_compiler() is None:
        pytest.skip("no C compiler ($CC, cc, gcc or clang): the board program cannot be built")
    program, parameters = board_program("baseline", tmp_path, "UltraStick25e")
    sim = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sim.bind(("127.0.0.1", 0))
    sim.settimeout(5)
    board = subprocess.Popen([str(program), "127.0.0.1", str(sim.getsockname()[1]), str(parameters)],
                             stdout=subprocess.PIPE, text=True)
    try:
        data, peer = sim.recvfrom(65536)
        assert pk.decode(data).kind == pk.HELLO
        rng = random.Random(5)
        for k in range(300):                          # garbage before any configuration
            sim.sendto(bytes(rng.randrange(256) for _ in range(rng.randrange(1, 300))), peer)
            if k % 10 == 9:
                time.sleep(0.002)                     # paced: the board's socket buffer is not the test
        good = bytearray(pk.encode(pk.SENSORS, 1, 0.0, [0.0] * 31))
        good[30] ^= 0x10                              # a bad CRC
        sim.sendto(bytes(good), peer)
        time.sleep(0.05)
        sim.sendto(pk.encode(pk.BYE, 1), peer)
        out, _ = board.communicate(timeout=30)
    finally:
        sim.close()
    assert board.returncode == 0 and '"answered": 0' in out
    assert int(out.split('"rejected": ')[1].split("}")[0]) >= 290


def test_the_flight_code_refuses_other_senders_and_a_config_that_does_not_decode():
    """The flight-software side listens to the simulation's address only; a CONFIG whose JSON does
    not decode (valid CRC) is dropped and counted, never a traceback; a good one then configures."""
    from uavtools.pil.bridge import config_to_json
    from uavtools.pil.flightcode import serve_flightcode
    from uavtools.sensors import SIL_SENSORS
    from uavtools.simulation.controller import ControllerConfig

    class Zero:
        def reset(self, config):
            self.n = len(config.command_names)

        def step_vector(self, t, sensors, references):
            return [0.0] * self.n
    simulation = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    simulation.bind(("127.0.0.1", 0))
    simulation.settimeout(5.0)
    port = simulation.getsockname()[1]
    report = {}
    thread = threading.Thread(target=lambda: report.update(serve_flightcode(
        parse_link(f"udp:127.0.0.1:{port}"), Zero(), idle_timeout_s=5.0)), daemon=True)
    thread.start()
    _, flight_code = simulation.recvfrom(65536)                  # its first hello
    forger = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    forger.bind(("127.0.0.1", 0))
    good = config_to_json(ControllerConfig("X", 0.02, ("elevator",), tuple(SIL_SENSORS),
                                           command_names=("elevator",)))
    forger.sendto(pk.encode(pk.CONFIG, 1, text=good), flight_code)
    simulation.sendto(pk.encode(pk.CONFIG, 2, text="{not json"), flight_code)
    simulation.sendto(pk.encode(pk.CONFIG, 3, text='{"aircraft": "X"}'), flight_code)
    broken = json.loads(good)
    broken["input_ranges"] = []
    simulation.sendto(pk.encode(pk.CONFIG, 5, text=json.dumps(broken)), flight_code)
    simulation.sendto(pk.encode(pk.CONFIG, 6, text="[" * 30000), flight_code)
    simulation.sendto(pk.encode(pk.CONFIG, 4, text=good), flight_code)
    acks = set()
    while 4 not in acks:
        packet = pk.decode(simulation.recvfrom(65536)[0])
        if packet.kind == pk.HELLO:
            acks.add(packet.ack)
    simulation.sendto(pk.encode(pk.BYE, 7), flight_code)
    thread.join(timeout=10)
    forger.close()
    simulation.close()
    assert acks - {0} == {4}                              # only the good config from the simulation
    assert report["configs"] == 1 and report["reason"] == "the simulation said bye"
    assert report["rejected"] == {"foreign": 1, "config": 4}


@pytest.mark.skipif(not socket.has_ipv6, reason="no IPv6 on this machine")
def test_lockstep_pil_over_ipv6_loopback():
    """The flight-code side compares addresses as addresses: an IPv6 sender has four fields."""
    try:
        with socket.socket(socket.AF_INET6, socket.SOCK_DGRAM) as s:
            s.bind(("::1", 0))
            port = s.getsockname()[1]
    except OSError:
        pytest.skip("no IPv6 loopback here")
    from uavtools.control.sil import controller_from
    from uavtools.pil.flightcode import serve_flightcode
    thread = threading.Thread(target=serve_flightcode, args=(parse_link(f"udp:::1:{port}"),
                                                             controller_from("baseline")),
                              kwargs={"idle_timeout_s": 10.0}, daemon=True)
    thread.start()
    pil = run_pil("UltraStick25e", f"udp:::1:{port}", duration=1.0, paced=False, connect_timeout_s=20)
    thread.join(timeout=30)
    assert pil.link["commands_answered"] == len(pil.log) and "foreign" not in pil.link["packets_rejected"]
