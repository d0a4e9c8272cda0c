"""The FlightGear 2020.3 variant of an aircraft with a small propeller (``NAME-jsb2020.xml``).

FlightGear 2020.3 bundles an older JSBSim that floors a propeller's inertia at 1e-3 slug ft^2
(``JSBSIM_2020_PROPELLER_IXX_FLOOR``; the 1.3.3 wheel: 1e-6). For the Ultra Stick (9.58e-5) that is
10.4 times the angular momentum, and the extra gyroscopic *pitching* moment ``dH r`` makes its
spiral unstable: the bank doubles every 7 s, as flown in FlightGear (spiral +0.058 1/s against a
neutral -0.0004 in the wheel, measured by identification from JSBSim 2020.3's own responses; the
extra yaw term ``-dH q`` changes the Dutch roll). The variant cancels that extra moment with two pure
couples in the pitch and yaw axes of the aerodynamics, ``-dH r`` and ``+dH q`` with ``dH = active
(sense x multiplier) (1e-3 - Ixx) omega``, which the FCS computes from the rpm the propeller uses.

``active`` tells the versions apart: JSBSim 1.1.6 and later tie ``propulsion/engine/propeller-sense``
to the thruster's sense (+-1) before the systems load, so the file's declaration of it (value 0)
changes nothing and ``active = 1 - |sense| = 0``: the variant computes exactly what the generated
aircraft does (1.3.3, 1.2.0, 1.1.14: bit for bit). JSBSim 2020.3 has no such property, the
declaration creates it with 0, and ``active = 1``. Only FlightGear loads the variant (its
``NAME-set.xml`` names it as ``sim/aero``): a newer JSBSim prints "already defined" for the
declaration, which is why it is not in ``NAME.xml`` itself. With it, FlightGear 2020.3's Dutch roll,
roll mode and spiral equal the wheel's within 0.1 % (the spiral neutral in both). Left as they are:
2020.3's slower propeller spin-up (the floored inertia in the rotor dynamics) and the phugoid damping
that comes with it.
"""

from __future__ import annotations

import copy
import math

from lxml import etree

from ..describe.model import AircraftDescription, propeller_of, shaft_inertia_kgm2
from ..fdm.units import KGM2_PER_SLUGFT2
from .xmltree import comment, sub

__all__ = ["needs_variant", "variant_name", "variant_aircraft", "variant_system",
           "JSBSIM_2020_PROPELLER_IXX_FLOOR", "SYSTEM_NAME"]

#: JSBSim 2020.3 FGPropeller: ``if (Ixx < 1e-3) Ixx = 1e-3`` (slug ft^2)
JSBSIM_2020_PROPELLER_IXX_FLOOR = 1e-3
SYSTEM_NAME = "jsbsim2020-propeller"
_SENSE = "propulsion/engine/propeller-sense"
_ACTIVE = "fcs/jsbsim2020/active"
_DELTA_H = "fcs/jsbsim2020/gyro-dH-slugft2_sec"


def needs_variant(d: AircraftDescription) -> bool:
    """An aircraft whose propeller JSBSim 2020.3 would make heavier."""
    return (propeller_of(d.propulsion) is not None
            and shaft_inertia_kgm2(d.propulsion) / KGM2_PER_SLUGFT2 < JSBSIM_2020_PROPELLER_IXX_FLOOR)


def variant_name(d: AircraftDescription) -> str:
    return f"{d.name}-jsb2020"


def variant_system(d: AircraftDescription) -> etree._Element:
    """``Systems/jsbsim2020-propeller.xml``: the version flag and dH."""
    prop = d.propulsion.propeller
    ixx = shaft_inertia_kgm2(d.propulsion) / KGM2_PER_SLUGFT2
    sense = -prop.reaction_torque_sign                       # the thruster's <sense>
    multiplier = -1.0                                        # JSBSim's for propeller version 1.1
    factor = sense * multiplier * (JSBSIM_2020_PROPELLER_IXX_FLOOR - ixx) * math.pi / 30.0
    root = etree.Element("system", name=f"{d.name} JSBSim 2020.3 propeller compensation")
    sub(root, "documentation",
        "FlightGear 2020.3's JSBSim floors the propeller inertia at 1e-3 slug ft^2; this computes the "
        "extra angular momentum dH that the aerodynamics cancels (uavtools.generate.jsbsim2020). "
        "active = 0 in JSBSim 1.1.6 and later, where the sense property exists.")
    comment(root, "exists (tied to the thruster sense, -1 or +1) in JSBSim >= 1.1.6: then kept, active = 0; "
                  "absent in JSBSim 2020.3: created with 0, active = 1")
    sub(root, "property", _SENSE, value="0")
    channel = sub(root, "channel", name="jsbsim2020-propeller")
    f = sub(channel, "fcs_function", name=_ACTIVE)
    fn = sub(f, "function")
    difference = sub(fn, "difference")
    sub(difference, "value", 1)
    absolute = sub(difference, "abs")
    sub(absolute, "property", _SENSE)
    clip = sub(f, "clipto")
    sub(clip, "min", 0)
    sub(clip, "max", 1)
    f = sub(channel, "fcs_function", name=_DELTA_H)
    comment(f, f"active x sense x multiplier x (1e-3 - ixx {ixx!r}) slug ft^2 x omega (rpm x pi/30)")
    fn = sub(f, "function")
    product = sub(fn, "product")
    sub(product, "property", _ACTIVE)
    sub(product, "value", factor)
    sub(product, "property", "propulsion/engine/propeller-rpm")
    return root


def variant_aircraft(d: AircraftDescription, aircraft: etree._Element) -> etree._Element:
    """The variant of the aircraft element: renamed, with the compensation system and the two
    couples in the aerodynamics' pitch and yaw axes."""
    root = copy.deepcopy(aircraft)
    root.set("name", variant_name(d))
    systems = root.findall("system")
    system = etree.Element("system", file=SYSTEM_NAME)
    systems[0].addprevious(system)
    aero = root.find("aerodynamics")
    for axis, rate, sign in (("PITCH", "velocities/ri-rad_sec", -1), ("YAW", "velocities/qi-rad_sec", 1)):
        element = next(a for a in aero.findall("axis") if a.get("name") == axis)
        comment(element, f"JSBSim 2020.3 only (0 elsewhere): cancels the extra gyroscopic moment of its "
                         f"propeller-inertia floor, {'-' if sign < 0 else '+'}dH x {rate.split('/')[1][:2]}")
        f = sub(element, "function", name=f"aero/moment/jsbsim2020-gyro-{axis.lower()}-lbsft")
        product = sub(f, "product")
        if sign < 0:
            sub(product, "value", -1)
        sub(product, "property", _DELTA_H)
        sub(product, "property", rate)
    return root
