"""The fixed-pitch propeller several propulsion kinds drive: its ``<engine>``/``<thruster>`` placement
in the ``<propulsion>`` element and its ``Engines/<propeller>.xml`` (``<propeller version="1.1">``
with the CT and CP tables)."""

from __future__ import annotations

from typing import Optional

import numpy as np
from lxml import etree

from ...describe.model import AircraftDescription, Curve, Polynomial, Propeller, Scalar, Table1D
from ...fdm.units import KGM2_PER_SLUGFT2, M_PER_FT
from ..functions import number_text
from ..xmltree import comment, location, sub

__all__ = ["PROPELLER_TABLE_STEP", "JSBSIM_PROP_OMEGA_FLOOR_RAD_S", "thruster_element", "propeller_file"]

#: Advance-ratio spacing of the CT/CP tables sampled from polynomials. Linear interpolation of a
#: quartic then differs from it by at most step^2/8 * max|CT''| (about 6e-8 for the APC 12x6E).
PROPELLER_TABLE_STEP = 0.0005
#: JSBSim's FGPropeller divides engine power by max(omega, 0.01 rad/s) for the reaction torque.
JSBSIM_PROP_OMEGA_FLOOR_RAD_S = 0.01


def thruster_element(propulsion: etree._Element, engine_name: str, propeller: Propeller) -> None:
    """Append the ``<engine>`` with its propeller ``<thruster>`` (placed, unrotated, the sense of
    its reaction torque) to ``propulsion``."""
    engine = sub(propulsion, "engine", file=engine_name)
    thruster = sub(engine, "thruster", file=propeller.name)
    comment(thruster, f"hub: {propeller.location.source} (body {list(propeller.location.body_m)} m)")
    location(thruster, propeller.location.structural_m())
    orient = sub(thruster, "orient", unit="DEG")
    for axis in ("roll", "pitch", "yaw"):
        sub(orient, axis, 0.0)
    comment(thruster, "sense -1 with propeller version 1.1: reaction torque +P/omega about +x and "
                      "gyroscopic H = +Ixx*omega along +x (UMN Propulsion_Lib)")
    sub(thruster, "sense", -propeller.reaction_torque_sign)
    sub(thruster, "p_factor", 0.0)



def _sample(curve: Curve, j_min: float, j_max: float) -> tuple[np.ndarray, np.ndarray]:
    if isinstance(curve, Table1D):
        return np.asarray(curve.breakpoints), np.asarray(curve.values)
    n = int(round((j_max - j_min) / PROPELLER_TABLE_STEP))
    j = j_min + PROPELLER_TABLE_STEP * np.arange(n + 1)
    j[-1] = j_max
    return j, np.polyval(curve.coefficients, j)


def propeller_file(d: AircraftDescription, shaft: Optional[Scalar] = None) -> etree._Element:
    """The propeller file; ``shaft``: the inertia of what turns with it (an engine's), added."""
    p = d.propulsion.propeller
    root = etree.Element("propeller", name=p.name, version="1.1")
    comment(root, f"Ixx = {number_text(p.inertia.value)} kg m^2: {p.inertia.source}")
    inertia = p.inertia.value
    if shaft is not None:
        comment(root, f"+ {number_text(shaft.value)} kg m^2 turning with it: {shaft.source}")
        inertia += shaft.value
    sub(root, "ixx", inertia / KGM2_PER_SLUGFT2, unit="SLUG*FT2")
    comment(root, f"diameter = 2 R = {number_text(p.diameter_m)} m: {p.radius.source}; in ft, converted "
                  "exactly (JSBSim's own m->ft factor has 9 digits)")
    sub(root, "diameter", p.diameter_m / M_PER_FT, unit="FT")
    sub(root, "numblades", 2)
    sub(root, "gearratio", 1)
    j_min, j_max = p.advance_ratio_range
    for table_name, curve in (("C_THRUST", p.thrust_coefficient), ("C_POWER", p.power_coefficient)):
        table = sub(root, "table", name=table_name, type="internal")
        j, c = _sample(curve, j_min, j_max)
        how = (f"sampled every {PROPELLER_TABLE_STEP} in J from the polynomial"
               if isinstance(curve, Polynomial) else "as published")
        comment(table, f"{curve.source}; {how}; JSBSim holds the end values, so J is saturated "
                       f"to [{number_text(j_min)}, {number_text(j_max)}]")
        data = sub(table, "tableData")
        data.text = "\n" + "".join(f"{number_text(a):>10} {number_text(b)}\n" for a, b in zip(j, c))
    return root

