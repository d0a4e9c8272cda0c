"""The FlightGear package of a generated aircraft: the aircraft folder is also a FlightGear aircraft.

Files, relative to the aircraft folder::

    <name>-set.xml          flight model jsb, aero <name>, description, authors, status, the model,
                            views (cockpit, chase), the start in the air at the cruise of the
                            aircraft's initial condition
    Models/<name>.xml       the model: the AC3D file, the surfaces rotating about their hinge lines
                            from /surface-positions/*-pos-norm, the propeller spinning from
                            /engines/engine/rpm
    Models/<name>.ac        an AC3D model from the description's geometry: wing (span, mean chord,
                            at the aerodynamic reference point), fuselage, horizontal and vertical
                            tail, the control surfaces as separate objects, the propeller disc
    thumbnail.jpg           171 x 128, rendered from the same geometry

The wing is the description's (span b, mean chord S/b, its quarter chord at the AERORP). The
description holds no fuselage or tail dimensions, so those are estimated from the wing with the
proportions of :data:`VISUAL_PROPORTIONS` (a conventional high-wing airplane); they only shape the
picture, never the flight model. Coordinates: the model's origin is the visual reference point (the
CG), x aft, y right, z up, metres (FlightGear's model frame, that of the animations in
``Models/<name>.xml``). The AC3D file is written in AC3D's own axes, x aft, y up, z left: FlightGear
turns every ``.ac`` it loads from those into its model frame (SimGear's AC3D policy), as the stock
aircraft are drawn (the c172p's span runs along the file's z, its fin along y).

Views (``<name>-set.xml``): FlightGear's view offsets are in the view's axes, x right, y up, z aft.
The cockpit view sits just above the front of the fuselage; the helicopter and the chase views (1,
2 and 5 of FlightGear's defaults) look at the model from :data:`CHASE_SPANS` spans behind and
:data:`CHASE_HEIGHT` of that above (FlightGear's own 5 m above would look almost straight down on
a small airplane).
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass

import numpy as np
from lxml import etree

from ..describe.model import AircraftDescription, propeller_of
from .xmltree import comment, serialize, sub

__all__ = ["flightgear_files", "VISUAL_PROPORTIONS", "visual_parts", "SURFACE_PROPERTIES", "CHASE_SPANS",
           "CHASE_MIN_M", "CHASE_HEIGHT", "CHASE_VIEWS"]

#: the chase distance (``/sim/chase-distance-m``) in spans, at least :data:`CHASE_MIN_M` m
CHASE_SPANS = 3.0
CHASE_MIN_M = 3.0
#: the chase views' eye above the aircraft, as a fraction of the chase distance (about 17 deg down)
CHASE_HEIGHT = 0.3
#: FlightGear 2020.3's default views that look at the model from the chase distance: helicopter,
#: chase, chase without yaw
CHASE_VIEWS = (1, 2, 5)

#: fuselage and tail dimensions as fractions of the span b or the mean chord c (visual only)
VISUAL_PROPORTIONS = {
    "fuselage_length_b": 0.9, "fuselage_nose_b": 0.3, "fuselage_width_c": 0.45,
    "fuselage_height_c": 0.55, "wing_thickness_c": 0.12, "wing_height_c": 0.25,
    "htail_span_b": 0.36, "htail_chord_c": 0.65, "vtail_height_b": 0.15, "vtail_chord_c": 0.8,
    "control_chord": 0.3, "aileron_span": (0.55, 0.95), "flap_span": (0.1, 0.5),
    "propeller_disc_thickness_m": 0.005,
}
#: surface -> (FlightGear property of its normalised position, hinge axis): what FlightGear's JSBSim
#: interface (and the native-FDM packet) fills, by the names the generator gives the surfaces
SURFACE_PROPERTIES = {"elevator": "/surface-positions/elevator-pos-norm",
                      "rudder": "/surface-positions/rudder-pos-norm",
                      "l_aileron": "/surface-positions/left-aileron-pos-norm",
                      "r_aileron": "/surface-positions/right-aileron-pos-norm",
                      "l_flap": "/surface-positions/flap-pos-norm",
                      "r_flap": "/surface-positions/flap-pos-norm",
                      "flap": "/surface-positions/flap-pos-norm"}


@dataclass(frozen=True)
class Part:
    """A box of the model: name, centre (x aft, y right, z up, m), half sizes, colour index, and for
    a control surface its hinge (a point and an axis) and largest deflection."""

    name: str
    centre: tuple
    half: tuple
    material: int
    hinge: tuple = ()
    axis: tuple = ()
    max_deg: float = 0.0


def _model_xyz(d: AircraftDescription, body_xyz) -> np.ndarray:
    """Body coordinates (x fwd, z down) -> the model's (x aft, z up), about the CG."""
    cg = np.array(d.mass_properties.cg.body_m)
    x, y, z = np.array(body_xyz) - cg
    return np.array([-x, y, -z])


def visual_parts(d: AircraftDescription) -> list[Part]:
    """The boxes of the model (see the module notes)."""
    k = VISUAL_PROPORTIONS
    b, S = d.geometry.span.value, d.geometry.area.value
    c = S / b
    ref = _model_xyz(d, d.aerodynamics.reference_point.body_m)
    wing_z = ref[2] + k["wing_height_c"] * c
    wing_le = ref[0] - 0.25 * c                           # quarter chord at the AERORP
    cc = k["control_chord"]
    parts = []
    surfaces = set(d.actuators)

    def surface_limit(name: str) -> float:
        a = d.actuators[name]
        return math.degrees(max(a.position_max_rad, -a.position_min_rad))

    fuselage_length = k["fuselage_length_b"] * b
    nose = wing_le - k["fuselage_nose_b"] * b * 0.5
    parts.append(Part("fuselage", (nose + fuselage_length / 2, 0.0, ref[2]),
                      (fuselage_length / 2, k["fuselage_width_c"] * c / 2, k["fuselage_height_c"] * c / 2), 0))
    # wing: the fixed part, then ailerons and flaps on the trailing edge
    t = k["wing_thickness_c"] * c / 2
    fixed_chord = c * (1 - cc) if surfaces & {"l_aileron", "r_aileron", "aileron", "l_flap", "r_flap", "flap"} else c
    parts.append(Part("wing", (wing_le + fixed_chord / 2, 0.0, wing_z), (fixed_chord / 2, b / 2, t), 1))
    hinge_x = wing_le + fixed_chord
    for name, (lo, hi), side in (("l_aileron", k["aileron_span"], -1), ("r_aileron", k["aileron_span"], 1),
                                 ("l_flap", k["flap_span"], -1), ("r_flap", k["flap_span"], 1)):
        actuator = name if name in surfaces else (name[2:] if name[2:] in surfaces else None)
        if actuator is None:
            continue
        y = side * (lo + hi) / 2 * b / 2
        parts.append(Part(name, (hinge_x + cc * c / 2, y, wing_z), (cc * c / 2, (hi - lo) * b / 4, t * 0.8), 2,
                          (hinge_x, y, wing_z), (0.0, 1.0, 0.0), surface_limit(actuator)))
    # tail
    tail_x = nose + fuselage_length - k["htail_chord_c"] * c
    hc, hs = k["htail_chord_c"] * c, k["htail_span_b"] * b
    fixed = hc * (1 - cc) if "elevator" in surfaces else hc
    parts.append(Part("horizontal_tail", (tail_x + fixed / 2, 0.0, ref[2]), (fixed / 2, hs / 2, t * 0.6), 1))
    if "elevator" in surfaces:
        parts.append(Part("elevator", (tail_x + fixed + cc * hc / 2, 0.0, ref[2]), (cc * hc / 2, hs / 2, t * 0.5), 2,
                          (tail_x + fixed, 0.0, ref[2]), (0.0, 1.0, 0.0), surface_limit("elevator")))
    vc, vh = k["vtail_chord_c"] * c, k["vtail_height_b"] * b
    vfixed = vc * (1 - cc) if "rudder" in surfaces else vc
    top = ref[2] + k["fuselage_height_c"] * c / 2
    parts.append(Part("vertical_tail", (tail_x + vfixed / 2, 0.0, top + vh / 2), (vfixed / 2, t * 0.6, vh / 2), 1))
    if "rudder" in surfaces:
        parts.append(Part("rudder", (tail_x + vfixed + cc * vc / 2, 0.0, top + vh / 2), (cc * vc / 2, t * 0.5, vh / 2), 2,
                          (tail_x + vfixed, 0.0, top), (0.0, 0.0, 1.0), -surface_limit("rudder")))
    if propeller_of(d.propulsion) is not None:
        hub = _model_xyz(d, d.propulsion.propeller.location.body_m)
        R = d.propulsion.propeller.radius.value
        parts.append(Part("propeller", tuple(hub), (k["propeller_disc_thickness_m"], R, R), 3, tuple(hub), (1.0, 0.0, 0.0)))
    return parts


_MATERIALS = (("fuselage", (0.85, 0.85, 0.9)), ("wing", (0.95, 0.95, 0.95)),
              ("surface", (0.9, 0.35, 0.1)), ("propeller", (0.2, 0.2, 0.2)))


def _box(part: Part) -> tuple[list, list]:
    (cx, cy, cz), (hx, hy, hz) = part.centre, part.half
    vertices = [(cx + sx * hx, cy + sy * hy, cz + sz * hz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return vertices, faces


def _disc(part: Part, sides: int = 24) -> tuple[list, list]:
    (cx, cy, cz), (hx, r, _) = part.centre, part.half
    ring = [(cy + r * math.cos(2 * math.pi * i / sides), cz + r * math.sin(2 * math.pi * i / sides))
            for i in range(sides)]
    vertices = [(cx - hx, y, z) for y, z in ring] + [(cx + hx, y, z) for y, z in ring]
    faces = [tuple(range(sides - 1, -1, -1)), tuple(range(sides, 2 * sides))]
    faces += [(i, (i + 1) % sides, sides + (i + 1) % sides, sides + i) for i in range(sides)]
    return vertices, faces


def _geometry(part: Part):
    return _disc(part) if part.name == "propeller" else _box(part)


def _num(x: float) -> str:
    return f"{x + 0.0:.5f}"


def ac3d(d: AircraftDescription) -> bytes:
    """The AC3D (``AC3Db``) model."""
    parts = visual_parts(d)
    lines = ["AC3Db"]
    for name, (r, g, b) in _MATERIALS:
        lines.append(f'MATERIAL "{name}" rgb {r:.3f} {g:.3f} {b:.3f}  amb 0.3 0.3 0.3  emis 0 0 0  '
                     "spec 0.1 0.1 0.1  shi 16  trans 0")
    lines += ["OBJECT world", f"kids {len(parts)}"]
    for part in parts:
        vertices, faces = _geometry(part)
        lines += ["OBJECT poly", f'name "{part.name}"', f"numvert {len(vertices)}"]
        # the model's (x aft, y right, z up) in AC3D's axes (x aft, y up, z left): a rotation, so
        # the faces keep their outward winding
        lines += [" ".join(_num(v) for v in (x, z, -y)) for x, y, z in vertices]
        lines.append(f"numsurf {len(faces)}")
        for face in faces:
            lines += ["SURF 0x10", f"mat {part.material}", f"refs {len(face)}"]
            lines += [f"{i} 0 0" for i in face]
        lines.append("kids 0")
    return ("\n".join(lines) + "\n").encode("ascii")


def model_xml(d: AircraftDescription) -> etree._Element:
    """``Models/<name>.xml``: the AC3D file and its animations."""
    root = etree.Element("PropertyList")
    sub(root, "path", f"{d.name}.ac")
    comment(root, "generated by uavtools build from the description: the surfaces rotate about their "
                  "hinge lines (normalised position x largest deflection), the propeller spins")
    for part in visual_parts(d):
        if part.name == "propeller":
            a = sub(root, "animation")
            sub(a, "type", "spin")
            sub(a, "object-name", "propeller")
            sub(a, "property", "/engines/engine/rpm")
            sub(a, "factor", 1)
            centre = sub(a, "center")
            for axis, value in zip(("x-m", "y-m", "z-m"), part.hinge):
                sub(centre, axis, _num(value))
            ax = sub(a, "axis")
            for axis, value in zip("xyz", (-1.0, 0.0, 0.0)):
                sub(ax, axis, _num(value))
            continue
        if not part.hinge:
            continue
        a = sub(root, "animation")
        sub(a, "type", "rotate")
        sub(a, "object-name", part.name)
        sub(a, "property", SURFACE_PROPERTIES[part.name])
        sub(a, "factor", _num(part.max_deg))
        centre = sub(a, "center")
        for axis, value in zip(("x-m", "y-m", "z-m"), part.hinge):
            sub(centre, axis, _num(value))
        ax = sub(a, "axis")
        for axis, value in zip("xyz", part.axis):
            sub(ax, axis, _num(value))
    return root


def set_xml(d: AircraftDescription) -> etree._Element:
    """``<name>-set.xml``."""
    parts = {p.name: p for p in visual_parts(d)}
    root = etree.Element("PropertyList")
    sim = sub(root, "sim")
    sub(sim, "description", d.title)
    sub(sim, "long-description", d.description)
    sub(sim, "author", "uavtools (generated from the aircraft description)")
    authors = sub(sim, "authors")
    author = sub(authors, "author")
    sub(author, "name", "uavtools")
    sub(author, "description", "generated by 'uavtools build': flight model, systems and this package")
    sub(sim, "status", "development")
    sub(sim, "flight-model", "jsb")
    from .jsbsim2020 import needs_variant, variant_name
    if needs_variant(d):
        comment(sim, "the FlightGear 2020.3 variant of the flight model (uavtools.generate.jsbsim2020): "
                     "it cancels the extra gyroscopic moment of that JSBSim's propeller-inertia floor")
    sub(sim, "aero", variant_name(d) if needs_variant(d) else d.name)
    sub(sim, "minimum-fg-version", "2020.3")
    model = sub(sim, "model")
    sub(model, "path", f"Aircraft/{d.name}/Models/{d.name}.xml")
    comment(sim, "views (offsets in the view's axes: x right, y up, z aft): the cockpit just above the "
                 "front of the fuselage; the helicopter and chase views behind and above the model")
    view = sub(sim, "view", n="0")
    config = sub(view, "config")
    fuselage = parts["fuselage"]
    sub(config, "x-offset-m", "0.00000", type="double")
    sub(config, "y-offset-m", _num(fuselage.centre[2] + 1.2 * fuselage.half[2]), type="double")
    sub(config, "z-offset-m", _num(fuselage.centre[0] - 0.6 * fuselage.half[0]), type="double")
    sub(config, "pitch-offset-deg", "-5", type="double")
    chase_m = max(CHASE_SPANS * d.geometry.span.value, CHASE_MIN_M)
    for n in CHASE_VIEWS:
        sub(sub(sub(sim, "view", n=str(n)), "config"), "y-offset-m", _num(CHASE_HEIGHT * chase_m), type="double")
    sub(sim, "chase-distance-m", _num(-chase_m), type="double")
    ic = d.initial_condition.values
    presets = sub(sim, "presets")
    comment(presets, "the start in the air at the cruise of the aircraft's initial condition "
                     "(FlightGear's own trim finishes it; --in-air on the command line as well)")
    sub(presets, "onground", "false", type="bool")
    sub(presets, "airspeed-kt", _num(ic["u"].value * 3600.0 / 1852.0), type="double")
    sub(presets, "altitude-ft", _num(max(ic["altitude"].value, 30.0) / 0.3048), type="double")
    sub(presets, "trim", "true", type="bool")
    return root


def thumbnail_jpg(d: AircraftDescription, size=(171, 128)) -> bytes:
    """A view of the model from front left above, flat shaded, rasterised here (no renderer)."""
    from PIL import Image
    width, height = size
    parts = visual_parts(d)
    azimuth, elevation = math.radians(215), math.radians(25)
    view = np.array([math.cos(elevation) * math.cos(azimuth), math.cos(elevation) * math.sin(azimuth),
                     math.sin(elevation)])
    right = np.cross([0.0, 0.0, 1.0], view)
    right /= np.linalg.norm(right)
    up = np.cross(view, right)
    light = view + 0.3 * up
    light /= np.linalg.norm(light)
    polygons = []
    for part in parts:
        vertices, faces = _geometry(part)
        vertices = np.array(vertices)
        colour = np.array(_MATERIALS[part.material][1])
        for face in faces:
            p = vertices[list(face)]
            normal = np.cross(p[1] - p[0], p[2] - p[0])
            n = np.linalg.norm(normal)
            if n == 0:
                continue
            normal /= n
            shade = 0.35 + 0.65 * abs(float(normal @ light))
            polygons.append((float(p.mean(axis=0) @ view), p, colour * shade))
    every = np.vstack([p for _, p, _ in polygons])
    xy = np.column_stack([every @ right, every @ up])
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    scale = 0.9 * min(width / (hi[0] - lo[0]), height / (hi[1] - lo[1]))
    centre = (lo + hi) / 2
    image = np.ones((height, width, 3)) * np.array([0.55, 0.7, 0.9])
    ys, xs = np.mgrid[0:height, 0:width]
    for _, p, colour in sorted(polygons, key=lambda item: item[0]):     # far first (painter's)
        q = np.column_stack([(p @ right - centre[0]) * scale + width / 2,
                             height / 2 - (p @ up - centre[1]) * scale])
        inside = np.ones((height, width), dtype=bool)
        sign = None
        for i in range(len(q)):
            a, b = q[i], q[(i + 1) % len(q)]
            cross = (b[0] - a[0]) * (ys + 0.5 - a[1]) - (b[1] - a[1]) * (xs + 0.5 - a[0])
            if sign is None:
                area = sum((q[j][0] * q[(j + 1) % len(q)][1] - q[(j + 1) % len(q)][0] * q[j][1])
                           for j in range(len(q)))
                sign = 1.0 if area > 0 else -1.0
            inside &= sign * cross >= 0
        image[inside] = colour
    buffer = io.BytesIO()
    Image.fromarray((np.clip(image, 0, 1) * 255).astype(np.uint8)).save(buffer, format="JPEG", quality=90)
    return buffer.getvalue()


def flightgear_files(d: AircraftDescription) -> dict[str, bytes]:
    """The FlightGear files of ``d``, relative to its aircraft folder."""
    return {f"{d.name}-set.xml": serialize(set_xml(d)),
            f"Models/{d.name}.xml": serialize(model_xml(d)),
            f"Models/{d.name}.ac": ac3d(d),
            "thumbnail.jpg": thumbnail_jpg(d)}
