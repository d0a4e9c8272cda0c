"""Open a JSBSim FDM on a uavtools (or any) JSBSim root, with the planet and a message log of its own.

This is the thin adapter between the SI numeric core and JSBSim: property names come from
:mod:`uavtools.fdm.properties`, conversions from :mod:`uavtools.fdm.units`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Optional, Union

import jsbsim

from ..earth import Planet
from ..errors import InputError
from ..layout import aircraft_folder, default_root
from . import properties as P
from .aircraft_link import AircraftLink, read_link
from .errors import LoadError
from .messages import MessageLog, activate
from .planets import load_planet, planet_for
from .units import M_PER_FT

__all__ = ["MessageLog", "Session", "open_fdm", "missing_after", "resolve_root", "DEFAULT_DT_S",
           "DEFAULT_INTEGRATORS"]

#: JSBSim integration step uavtools uses by default: 100 Hz, two steps per 50 Hz UMN frame (the UMN
#: sample time 0.02 s is a whole number of steps, unlike JSBSim's default 1/120 s), with
#: second-order Adams-Bashforth for all four integrators (DEFAULT_INTEGRATORS). Measured on a
#: doublet against a 4 kHz solution: within 2.2 % of the response at 100 Hz (0.4 % at 200 Hz), where
#: JSBSim's default integrators (explicit Euler for the rates) are 8.9 % off at 100 Hz and 4 % at
#: 200 Hz. AB2 is stable for |lambda| dt < 1; the fastest Ultra Stick mode (roll, 16/s) has 0.16.
DEFAULT_DT_S = 1.0 / 100.0
#: JSBSim integrator selectors: rate rotational, rate translational, position rotational, position
#: translational; 3 = Adams-Bashforth 2
DEFAULT_INTEGRATORS = {"simulation/integrator/rate/rotational": 3,
                       "simulation/integrator/rate/translational": 3,
                       "simulation/integrator/position/rotational": 3,
                       "simulation/integrator/position/translational": 3}


def resolve_root(root: Union[str, Path, None]) -> Path:
    """``None`` -> the built-in aircraft (:func:`uavtools.layout.default_root`: the project's
    ``aircraft_xml/``, or the copy an installed wheel carries); ``"jsbsim"`` -> the data inside the
    jsbsim wheel."""
    if root is None:
        return default_root()
    from ..validate import file_path
    file_path("root", root)
    if str(root) == "jsbsim":
        return Path(jsbsim.get_default_root_dir())
    path = Path(root)
    if not path.is_dir():
        raise LoadError(f"root: {path} is not a folder (give a JSBSim root holding aircraft/, "
                        "or 'jsbsim' for the data shipped in the jsbsim wheel)")
    return path


@dataclass
class Session:
    """A loaded aircraft: the FGFDMExec, its messages, and how it was opened.

    Attributes
    ----------
    fdm : jsbsim.FGFDMExec
    log : MessageLog
        JSBSim's messages for this session (see :mod:`uavtools.fdm.messages`).
    aircraft : str
    root : pathlib.Path
    planet : str
        ``flat`` or ``wgs84``.
    planet_model : uavtools.earth.Planet
    link : AircraftLink or None
        The aircraft's interface file (inputs, actuators, sensors) for a uavtools aircraft.
    defined : tuple of (str, float)
        Properties the aircraft reads and does not define, given values when it was opened.

    Examples
    --------
    >>> from uavtools.fdm import Plant, open_fdm
    >>> session = open_fdm("UltraStick25e", planet="wgs84")
    >>> session.planet_model.name, Plant(session).input_names[:2]
    ('wgs84', ('throttle', 'elevator'))
    """

    fdm: jsbsim.FGFDMExec
    log: MessageLog
    aircraft: str
    root: Path
    planet: str
    planet_model: Planet
    link: Optional[AircraftLink] = None
    defined: tuple = ()
    #: the aircraft's ``script_start`` initial condition once read (see uavtools.fdm.initial)
    initial: Optional[dict] = field(default=None, repr=False)
    #: the ground's height above sea level, m (the ``fdc`` planet has no ground: None)
    terrain_elevation_m: Optional[float] = 0.0

    def activate(self) -> None:
        """Collect this thread's JSBSim messages in this session's log."""
        activate(self.log)

    @property
    def has_ground(self) -> bool:
        """Whether the planet has a ground the aircraft can touch (``fdc``: none, as in FDC)."""
        return self.terrain_elevation_m is not None

    @property
    def height_property(self) -> str:
        """The JSBSim property of the state ``h``: the height above the ground, or, on a planet
        without ground, above sea level (FDC's H)."""
        return P.H_AGL_FT if self.has_ground else P.H_SL_FT

    @property
    def height_ic_key(self) -> str:
        """The :data:`~uavtools.fdm.properties.IC` key that sets the state ``h``."""
        return "height_agl_ft" if self.has_ground else "height_sl_ft"

    def place_ground(self) -> None:
        """Put JSBSim's ground at :attr:`terrain_elevation_m` (on a planet without ground, far
        below anything an aircraft flies: :data:`NO_GROUND_ELEVATION_M`)."""
        elevation_m = self.terrain_elevation_m if self.has_ground else NO_GROUND_ELEVATION_M
        self.fdm[P.IC["terrain_elevation_ft"]] = elevation_m / M_PER_FT


def open_fdm(aircraft: str, root: Union[str, Path, None] = None, planet: str = "flat",
             dt_s: float = DEFAULT_DT_S, log: Optional[MessageLog] = None,
             define: Optional[Mapping[str, float]] = None,
             terrain_elevation_m: float = 0.0) -> Session:
    """Load ``aircraft`` into a new FGFDMExec.

    Parameters
    ----------
    aircraft : str
        Aircraft name (``<root>/aircraft/<name>/<name>.xml``).
    root : str or pathlib.Path, optional
        JSBSim root; default the built-in aircraft (:func:`uavtools.layout.default_root`); ``"jsbsim"`` for the wheel's data.
    planet : {"flat", "wgs84", "fdc"}
        ``"flat"``: the non-rotating sphere standing in for the UMN flat Earth, with the WGS84 normal
        gravity of the aircraft's origin (:func:`uavtools.earth.flat_planet`); ``"wgs84"``: JSBSim's
        rotating Earth.
    dt_s : float
        Integration step, s (the integrators are set to ``DEFAULT_INTEGRATORS``).
    log : MessageLog, optional
        Receives JSBSim's messages (a fresh one is made otherwise).
    define : mapping of str to float, optional
        Values of properties the aircraft reads but neither it nor JSBSim defines (FlightGear's
        ``/sim/...`` and ``/controls/...``, or systems the file leaves out), set after loading. A
        property the aircraft defines itself is refused (set it through the plant's inputs or
        aero parameters instead).
    terrain_elevation_m : float
        The ground's height above sea level, m (:data:`TERRAIN_ELEVATION_RANGE_M`); the state
        ``h`` is the height above it. The ``fdc`` planet has no ground (FDC's Earth): its ``h`` is
        the height above sea level, and a terrain elevation other than 0 is refused there.

    Returns
    -------
    Session
        The FDM (output disabled, step ``dt_s``) with its message log.

    Raises
    ------
    LoadError
        If the root, planet or aircraft cannot be loaded.

    Examples
    --------
    >>> from uavtools.fdm import open_fdm
    >>> session = open_fdm("UltraStick25e")
    >>> session.aircraft, session.planet, session.link is not None
    ('UltraStick25e', 'flat', True)
    >>> round(session.fdm.get_delta_t(), 4)
    0.01
    >>> open_fdm("NoSuchPlane")
    Traceback (most recent call last):
        ...
    uavtools.fdm.errors.LoadError: aircraft: 'NoSuchPlane' is not in ...
    """
    terrain = ground_elevation(planet, terrain_elevation_m)
    root_path = resolve_root(root)
    if not isinstance(aircraft, str) or not aircraft or "/" in aircraft or aircraft.startswith("."):
        raise LoadError(f"aircraft: must be the name of a folder in {root_path / 'aircraft'}, "
                        f"not {aircraft!r}")
    link = read_link(root_path, aircraft)
    model = planet_for(planet, link.interface.origin_latitude_rad if link else 0.0)
    log = log if log is not None else MessageLog()
    activate(log)
    fdm = jsbsim.FGFDMExec(str(root_path))
    fdm.set_debug_level(0)
    problem = load_planet(fdm, model)
    if problem:
        raise LoadError(problem)
    folder = aircraft_folder(root_path, aircraft)
    if not (folder / f"{aircraft}.xml").is_file():
        known = sorted(p.name for p in (root_path / "aircraft").glob("*") if p.is_dir())
        hint = ""
        built = Path.cwd() / "aircraft_xml"
        if root is None and built != root_path and (aircraft_folder(built, aircraft) / f"{aircraft}.xml").is_file():
            hint = " (./aircraft_xml has it: give that root, --root aircraft_xml)"
        raise LoadError(f"aircraft: {aircraft!r} is not in {root_path / 'aircraft'}; "
                        f"available: {', '.join(known) or '(none)'}{hint}")
    # before the model: JSBSim discretises its FCS filters (the actuators' lags) with the step at
    # load time, so a step set afterwards would make them run at the wrong speed
    fdm.set_dt(dt_s)
    try:
        loaded = fdm.load_model(aircraft)
    except Exception as exc:      # JSBSim's own exceptions (an XML parse error, a bad element)
        reason = " ".join(str(exc).split()) or type(exc).__name__
        raise LoadError(f"aircraft: JSBSim could not load {aircraft!r}: {reason}") from None
    if not loaded:
        details = "; ".join(log.problems()) or "no message from JSBSim"
        raise LoadError(f"aircraft: JSBSim could not load {aircraft!r}: {details}")
    fdm.disable_output()
    fdm.set_dt(dt_s)
    for name, value in DEFAULT_INTEGRATORS.items():
        fdm[name] = value
    defined = _define(fdm, aircraft, define)
    session = Session(fdm, log, aircraft, root_path, planet, model, link, defined, terrain_elevation_m=terrain)
    session.place_ground()
    return session


#: the terrain elevations a plant accepts, m (the Dead Sea shore is at -430 m, Everest at 8849 m)
TERRAIN_ELEVATION_RANGE_M = (-500.0, 9000.0)
#: where a planet without ground puts JSBSim's ground, m above sea level: 100 km down, below
#: anything an aircraft flies, so that no gear ever touches it
NO_GROUND_ELEVATION_M = -100_000.0


def ground_elevation(planet: str, terrain_elevation_m, field: str = "terrain_elevation_m") -> Optional[float]:
    """The height of ``planet``'s ground above sea level: ``terrain_elevation_m`` checked against
    :data:`TERRAIN_ELEVATION_RANGE_M`, or None on the ``fdc`` planet, which has no ground (only 0
    is accepted there); errors name ``field``."""
    from ..validate import real_number
    low, high = TERRAIN_ELEVATION_RANGE_M
    value = real_number(field, terrain_elevation_m, low=low, high=high, unit="m")
    if planet != "fdc":
        return value
    if value != 0.0:
        raise InputError("the fdc planet has no ground (FDC's Earth: h is the height above sea "
                         f"level), so it takes no terrain elevation, not {value:g} m; use the flat or the "
                         "wgs84 planet for flight over terrain", field=field)
    return None


#: a JSBSim property path: names of letters, digits, ``_ - .`` and an index ``[n]``, separated by ``/``
_PROPERTY_PATH = re.compile(r"^/?[A-Za-z_][\w.\-]*(\[\d+\])?(/[A-Za-z_][\w.\-]*(\[\d+\])?)*$")


def _define(fdm, aircraft: str, define: Optional[Mapping[str, float]]) -> tuple:
    """Create and set the properties of ``define`` (see :func:`open_fdm`); the sorted pairs."""
    from ..validate import real_number
    if define is None:
        return ()
    if not isinstance(define, Mapping):
        raise InputError(f"must be a mapping of property name to value, not {type(define).__name__}",
                         field="define")
    pm = fdm.get_property_manager()
    pairs = []
    for name, value in sorted(define.items(), key=lambda item: str(item[0])):
        if not isinstance(name, str) or len(name) > 200 or not _PROPERTY_PATH.match(name):
            raise InputError(f"{name!r:.60} is not a property name (a path such as /controls/flight/"
                             "wing-fold or fcs/flaps-pos-deg)", field="define")
        value = real_number(f"define {name}", value)
        if pm.hasNode(name):
            raise InputError(f"{name} is a property {aircraft} defines itself; define gives values only "
                             "to properties it reads and nobody defines", field="define")
        pm.get_node(name, True).set_double_value(value)
        pairs.append((name, value))
    return tuple(pairs)


def missing_after(session: Session, first: str, most: int = 20) -> tuple:
    """The properties ``session``'s aircraft reads after ``first`` that nobody defines either.

    Found by opening the aircraft again with each property found so far defined (at 0) and running
    its models once, up to ``most`` of them: a few loads, only on the path of that error.

    Parameters
    ----------
    session : Session
        The session that met ``first``.
    first : str
        The missing property JSBSim reported.
    most : int
        How many more to look for at most.

    Returns
    -------
    tuple of str
    """
    from .errors import missing_property
    defined = {**dict(session.defined), first: 0.0}
    found: list = []
    try:
        while len(found) < most:
            probe = open_fdm(session.aircraft, session.root, session.planet, define=defined,
                             terrain_elevation_m=session.terrain_elevation_m or 0.0)
            try:
                probe.fdm.run_ic()
                break
            except jsbsim.BaseError as exc:
                prop = missing_property(exc)
                if prop is None or prop in defined:
                    break
                found.append(prop)
                defined[prop] = 0.0
    finally:
        session.activate()
    return tuple(found)
