"""Safe XML reading and schema validation of JSBSim files.

All XML uavtools reads goes through :func:`parse_xml`: lxml with entity resolution, DTD loading and
network access switched off, so a hostile aircraft file cannot read local files or reach the network.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Optional, Union

from lxml import etree

from .errors import InputError

__all__ = ["parse_xml", "SchemaSet", "schema_dir_from_env", "ROOT_SCHEMAS"]

#: which schema validates a file, by its root element. JSBSim publishes no schema for engine,
#: propeller and initial-condition files; uavtools checks those against the small schema below,
#: which reuses JSBSimCommon.xsd's table type.
ROOT_SCHEMAS = {"fdm_config": "JSBSim.xsd", "planet": "JSBSim.xsd", "system": "JSBSimSystem.xsd",
                "runscript": "JSBSimScript.xsd", "electric_engine": "uavtools",
                "propeller": "uavtools", "initialize": "uavtools",
                # FlightGear's property lists (-set.xml, the model file): no schema exists; they
                # are checked for being well-formed only
                "PropertyList": None}

_UAVTOOLS_XSD = """<?xml version="1.0" encoding="UTF-8"?>
<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema">
  <xs:include schemaLocation="{common}"/>
  <xs:complexType name="uavtools-number-with-unit">
    <xs:simpleContent>
      <xs:extension base="xs:double">
        <xs:attribute name="unit" type="xs:string"/>
        <xs:attribute name="type" type="xs:string"/>
      </xs:extension>
    </xs:simpleContent>
  </xs:complexType>
  <xs:element name="electric_engine">
    <xs:complexType>
      <xs:sequence>
        <xs:element name="power" type="uavtools-number-with-unit"/>
      </xs:sequence>
      <xs:attribute name="name" type="xs:string" use="required"/>
    </xs:complexType>
  </xs:element>
  <xs:element name="propeller">
    <xs:complexType>
      <xs:sequence>
        <xs:element name="ixx" type="uavtools-number-with-unit"/>
        <xs:element name="diameter" type="uavtools-number-with-unit"/>
        <xs:element name="numblades" type="xs:positiveInteger"/>
        <xs:element name="gearratio" type="xs:double" minOccurs="0"/>
        <xs:element name="table" type="table" minOccurs="2" maxOccurs="2"/>
      </xs:sequence>
      <xs:attribute name="name" type="xs:string" use="required"/>
      <xs:attribute name="version" type="xs:string" fixed="1.1" use="required"/>
    </xs:complexType>
  </xs:element>
  <xs:element name="initialize">
    <xs:complexType>
      <xs:choice maxOccurs="unbounded">
        <xs:element name="ubody" type="uavtools-number-with-unit"/>
        <xs:element name="vbody" type="uavtools-number-with-unit"/>
        <xs:element name="wbody" type="uavtools-number-with-unit"/>
        <xs:element name="latitude" type="uavtools-number-with-unit"/>
        <xs:element name="longitude" type="uavtools-number-with-unit"/>
        <xs:element name="altitude" type="uavtools-number-with-unit"/>
        <xs:element name="phi" type="uavtools-number-with-unit"/>
        <xs:element name="theta" type="uavtools-number-with-unit"/>
        <xs:element name="psi" type="uavtools-number-with-unit"/>
        <xs:element name="p" type="uavtools-number-with-unit"/>
        <xs:element name="q" type="uavtools-number-with-unit"/>
        <xs:element name="r" type="uavtools-number-with-unit"/>
      </xs:choice>
      <xs:attribute name="name" type="xs:string"/>
    </xs:complexType>
  </xs:element>
</xs:schema>
"""


def _parser() -> etree.XMLParser:
    return etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False,
                           huge_tree=False, remove_blank_text=False)


def parse_xml(source: Union[str, Path, bytes]) -> etree._ElementTree:
    """Parse an XML file (path) or document (bytes) with entities and network access off."""
    if isinstance(source, bytes):
        return etree.ElementTree(etree.fromstring(source, _parser()))
    return etree.parse(str(source), _parser())


def schema_dir_from_env(default: Optional[Path] = None) -> Optional[Path]:
    """``$JSBSIM_SCHEMA_DIR``, else ``default``."""
    env = os.environ.get("JSBSIM_SCHEMA_DIR")
    return Path(env) if env else default


class SchemaSet:
    """The JSBSim schemas of a folder, plus uavtools' schema for the files JSBSim has none for."""

    def __init__(self, schema_dir: Union[str, Path]):
        self.dir = Path(schema_dir)
        missing = [n for n in ("JSBSim.xsd", "JSBSimCommon.xsd", "JSBSimSystem.xsd",
                               "JSBSimScript.xsd") if not (self.dir / n).is_file()]
        if missing:
            raise InputError(f"schema folder {self.dir} lacks {', '.join(missing)} (give --schema-dir "
                             "or $JSBSIM_SCHEMA_DIR a folder with the JSBSim XSDs)")
        self._schemas: dict[str, etree.XMLSchema] = {}

    def _schema(self, key: str) -> etree.XMLSchema:
        if key not in self._schemas:
            if key == "uavtools":
                common = (self.dir / "JSBSimCommon.xsd").resolve().as_uri()
                doc = etree.fromstring(_UAVTOOLS_XSD.format(common=common).encode(), _parser())
                self._schemas[key] = etree.XMLSchema(doc)
            else:
                self._schemas[key] = etree.XMLSchema(parse_xml(self.dir / key))
        return self._schemas[key]

    def errors(self, path: Union[str, Path]) -> list[str]:
        """Validation errors of one file (empty when it is valid)."""
        doc = parse_xml(path)
        tag = doc.getroot().tag
        if tag not in ROOT_SCHEMAS:
            return [f"{path}: root element <{tag}> has no schema; known: {', '.join(ROOT_SCHEMAS)}"]
        if ROOT_SCHEMAS[tag] is None:
            return []
        schema = self._schema(ROOT_SCHEMAS[tag])
        if schema.validate(doc):
            return []
        return [f"{path}:{e.line}: {e.message}" for e in schema.error_log]
