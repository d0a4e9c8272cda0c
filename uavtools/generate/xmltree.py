"""Small helpers to build JSBSim XML with lxml, deterministically."""

from __future__ import annotations

from typing import Iterable, Optional

from lxml import etree

from .functions import number_text

__all__ = ["sub", "comment", "comment_element", "location", "serialize"]


def sub(parent: etree._Element, tag: str, text: object = None, **attributes: str) -> etree._Element:
    """Append a child element; numbers are written in shortest round-trip form."""
    el = etree.SubElement(parent, tag, {k: str(v) for k, v in attributes.items()})
    if text is not None:
        el.text = number_text(text) if isinstance(text, (int, float)) else str(text)
    return el


def comment_element(text: str) -> etree._Comment:
    """An XML comment; "--", which may not appear inside one, is written "- -"."""
    while "--" in text:
        text = text.replace("--", "- -")
    return etree.Comment(" " + text + " ")


def comment(parent: etree._Element, text: str) -> None:
    """Append an XML comment (see :func:`comment_element`)."""
    parent.append(comment_element(text))


def location(parent: etree._Element, xyz: Iterable[float], unit: str = "M",
             tag: str = "location", name: Optional[str] = None) -> etree._Element:
    attributes = {"unit": unit}
    if name:
        attributes = {"name": name, "unit": unit}
    el = sub(parent, tag, **attributes)
    for axis, value in zip("xyz", xyz):
        sub(el, axis, float(value) + 0.0)  # + 0.0 turns -0.0 into 0.0
    return el


def serialize(root: etree._Element) -> bytes:
    """The file content: XML declaration, two-space indentation, UTF-8, trailing newline."""
    etree.indent(root, space="  ")
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8", pretty_print=True)
