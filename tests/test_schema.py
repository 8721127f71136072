"""Every JSBSim file of the project against JSBSim's own XML schemas, as JSBSim's CI checks its
own aircraft (``xmllint --noout --schema JSBSim.xsd``).

The schemas are third-party reference files beside the checkout
(``../shared/reference/jsbsim-schema/``); a bare clone lacks them and the test skips. One error
is allowed, by name: ``<planet>`` with only some of its children, where the schema lags the
engine (the schema makes every child mandatory, JSBSim's loader treats each as optional; see
that folder's README). Initial-condition files (``<initialize>``) have no schema and are not
checked.
"""

from __future__ import annotations

from pathlib import Path

import pytest

etree = pytest.importorskip("lxml.etree")

REPO = Path(__file__).resolve().parents[1]
SCHEMAS = REPO.parent / "shared" / "reference" / "jsbsim-schema"
#: Schema of each root element.
SCHEMA_OF_ROOT = {
    "fdm_config": "JSBSim.xsd",
    "system": "JSBSimSystem.xsd",
    "runscript": "JSBSimScript.xsd",
}


def jsbsim_files() -> list[Path]:
    files = sorted(REPO.glob("aircraft/*/*.xml")) + sorted(REPO.glob("aircraft/*/Systems/*.xml"))
    return files + sorted(REPO.glob("scripts/*.xml"))


def is_allowed(error) -> bool:
    """The one known lag of the schema behind the engine: a partial <planet>."""
    return error.message.startswith("Element 'planet': Missing child element(s).")


def schema_errors(path: Path) -> list[str] | None:
    """The schema errors of one file that are not the allowed one (None: no schema applies)."""
    document = etree.parse(str(path))
    name = SCHEMA_OF_ROOT.get(document.getroot().tag)
    if name is None:
        return None
    schema = etree.XMLSchema(etree.parse(str(SCHEMAS / name)))
    schema.validate(document)
    return [
        f"{path.relative_to(REPO)}:{e.line}: {e.message}"
        for e in schema.error_log
        if not is_allowed(e)
    ]


@pytest.mark.skipif(not SCHEMAS.is_dir(), reason="JSBSim's schemas are not beside this checkout")
@pytest.mark.parametrize("path", jsbsim_files(), ids=lambda p: str(p.relative_to(REPO)))
def test_file_follows_jsbsims_schema(path):
    errors = schema_errors(path)
    if errors is None:
        pytest.skip(f"{path.name}: no JSBSim schema for <{etree.parse(str(path)).getroot().tag}>")
    assert errors == []


@pytest.mark.skipif(not SCHEMAS.is_dir(), reason="JSBSim's schemas are not beside this checkout")
def test_every_kind_of_file_is_checked_and_the_check_can_fail(tmp_path):
    roots = {etree.parse(str(p)).getroot().tag for p in jsbsim_files()}
    assert set(SCHEMA_OF_ROOT) <= roots
    # a <function> after an <axis>, the defect this test was written for, is caught
    aircraft = next(p for p in jsbsim_files() if p.name == "plasma_wing.xml")
    document = etree.parse(str(aircraft))
    aero = document.getroot().find("aerodynamics")
    aero.append(aero.find("function"))  # moved after the last axis
    moved = tmp_path / "aircraft" / "moved.xml"
    moved.parent.mkdir()
    document.write(str(moved))
    schema = etree.XMLSchema(etree.parse(str(SCHEMAS / "JSBSim.xsd")))
    assert not schema.validate(etree.parse(str(moved)))
    assert any(
        "'function': This element is not expected" in e.message
        for e in schema.error_log
        if not is_allowed(e)
    )
