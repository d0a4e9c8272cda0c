"""Flight-control laws in the loop (software-in-the-loop): the UMN baseline, heading and LQR laws in
Python (:mod:`.laws`) and in C (:mod:`.clib`, sources in ``flightcode/``), reference commands
(:mod:`.references`), tracking metrics (:mod:`.metrics`) and the SIL run (:mod:`.sil`)."""

from .cbuild import HEADER, FlightCodeBuildError
from .clib import FlightCode
from .gains import gains_for
from .laws import LAWS, Baseline, Heading, Lqr

__all__ = ["Baseline", "Heading", "Lqr", "LAWS", "FlightCode", "FlightCodeBuildError", "gains_for",
           "HEADER"]
