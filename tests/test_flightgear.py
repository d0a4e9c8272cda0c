"""FlightGear: the live view from the Python runner (FGNetFDM over UDP, paced to real time) and the
fgfs command that shows it."""

from __future__ import annotations

import math
import socket
import struct
import threading
import time

import numpy as np
import pytest

import uavtools as ut
from uavtools import cli
from uavtools.simulation import Doublet, simulate

FGNETFDM_VERSION = 24


def _decode(packet: bytes) -> dict:
    """The FGNetFDM v24 fields the test checks (network byte order)."""
    version, = struct.unpack(">I", packet[0:4])
    lon, lat, alt = struct.unpack(">ddd", packet[8:32])
    agl, phi, theta, psi = struct.unpack(">ffff", packet[32:48])
    return {"version": version, "lon": lon, "lat": lat, "alt": alt, "phi": phi, "theta": theta, "psi": psi}


def test_the_flightgear_stream_carries_the_run_in_real_time():
    listener = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    listener.bind(("127.0.0.1", 0))
    listener.settimeout(0.5)
    port = listener.getsockname()[1]
    packets, stop = [], threading.Event()

    def receive():
        while not stop.is_set():
            try:
                packets.append(listener.recvfrom(2048)[0])
            except socket.timeout:
                continue
    thread = threading.Thread(target=receive, daemon=True)
    thread.start()
    plant = ut.open_plant("UltraStick25e")
    result = ut.trim(plant)
    plant.stream_flightgear("127.0.0.1", port, 50.0)
    started = time.perf_counter()
    # frames at the JSBSim rate, so that the log holds every state JSBSim can send
    log = simulate(trim=result, plant=plant, inputs=Doublet("aileron", 0.2, 0.5, math.radians(5)),
                   duration=2.0, sensors=None, pace=1.0, frame_rate=100.0)
    elapsed = time.perf_counter() - started
    plant.stop_output()
    time.sleep(0.3)
    stop.set()
    thread.join(2)
    listener.close()
    assert 1.9 < elapsed < 3.0                                    # paced to the wall clock
    assert 90 <= len(packets) <= 110                              # 50 packets per simulated second
    decoded = [_decode(p) for p in packets]
    assert all(d["version"] == FGNETFDM_VERSION for d in decoded)
    phi = np.array([d["phi"] for d in decoded])
    assert np.ptp(phi) > math.radians(0.5)                        # the doublet rolled it
    # every packet is a state of the run (JSBSim sends one after every other step): the log row of
    # its latitude, to the float precision of the packet's angles
    for d in decoded:
        k = int(np.argmin(np.abs(log["lat"] - d["lat"])))
        assert d["lat"] == pytest.approx(log["lat"][k], abs=1e-12)
        assert d["lon"] == pytest.approx(log["lon"][k], abs=1e-12)
        assert d["alt"] == pytest.approx(log["h"][k], abs=1e-6)
        assert d["phi"] == pytest.approx(log["phi"][k], abs=1e-6)
        assert d["theta"] == pytest.approx(log["theta"][k], abs=1e-6)
        assert math.remainder(d["psi"] - log["psi"][k], 2 * math.pi) == pytest.approx(0.0, abs=1e-6)


def test_the_fgfs_command_matches_the_stream(capsys):
    assert cli.main(["fgfs", "UltraStick25e", "--port", "5601"]) == 0
    command = capsys.readouterr().out.split()
    assert command[0] == "fgfs" and "--fdm=null" in command and "--aircraft=UltraStick25e" in command
    assert "--native-fdm=socket,in,50,127.0.0.1,5601,udp" in command


def test_a_bad_flightgear_address_is_refused(capsys):
    assert cli.main(["simulate", "--flightgear", "localhost:99999"]) == 2
    assert "--flightgear" in capsys.readouterr().err
