"""JSBSim's own outputs of a plant: the FlightGear native-FDM stream (a live view of a run)."""

from __future__ import annotations

import os
import tempfile

from lxml import etree

from ..files import temporary_name
from .errors import PlantError

__all__ = ["stream_flightgear"]


def stream_flightgear(fdm, host: str, port: int, rate_hz: float) -> None:
    """Direct ``fdm``'s FlightGear native-FDM (FGNetFDM, UDP) output to ``host:port`` at ``rate_hz``
    of simulated time, through an ``<output>`` directive file written for the purpose and removed.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
    host : str
        Where FlightGear listens (``--native-fdm=socket,in,RATE,,PORT,udp``).
    port : int
        Its UDP port.
    rate_hz : float
        Packets per second of simulated time.
    """
    root = etree.Element("output", name=host, type="FLIGHTGEAR", protocol="UDP", port=str(int(port)),
                         rate=repr(float(rate_hz)))
    etree.SubElement(root, "time", type="simulation", resolution="1e-6")
    path = os.path.join(tempfile.gettempdir(), temporary_name("uavtools-fgnetfdm", False, ".xml"))
    with open(path, "wb") as f:
        f.write(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
    try:
        if not fdm.set_output_directive(path):
            raise PlantError(f"flightgear: JSBSim refused the FlightGear output to {host}:{port}")
    finally:
        os.unlink(path)
    fdm.enable_output()
