"""The settings a replan takes, read from settings_schema.json beside this file: the one
declaration the C++ side compiles too (gw/settings/settings_schema.hpp). The planner SDK parses a
request's settings with it; graphworld.config takes the weight file's defaults from it.

    from gwscene.settings import SETTINGS, defaults, from_metadata
"""

import json
import pathlib

SCHEMA_PATH = pathlib.Path(__file__).with_name("settings_schema.json")
SCHEMA = json.loads(SCHEMA_PATH.read_text())
SETTINGS = SCHEMA["settings"]
BY_NAME = {s["name"]: s for s in SETTINGS}
# The names a planner lists in its handshake to say which settings it honours.
ACCEPT_NAMES = tuple(dict.fromkeys([s.get("accept", s["name"]) for s in SETTINGS] + ["flow_t"]))


def defaults():
    """{name: default} for every setting (ids as a set)."""
    return {s["name"]: set(s["default"]) if s["type"] == "ids" else s["default"] for s in SETTINGS}


def parse_protocol_value(setting, text):
    """One setting's value from a request's metadata text (docs/planner-protocol.md): numbers in
    %.9g, a bool as 1 or 0, ids comma-separated."""
    kind = setting["type"]
    if kind == "int":
        return int(text)
    if kind == "float":
        return float(text)
    if kind == "bool":
        return text == "1"
    if kind == "enum":
        if text not in setting["values"]:
            raise ValueError(f"{setting['name']}: expected one of {setting['values']}, found {text!r}")
        return text
    return {int(v) for v in text.split(",")} if text else set()


def from_metadata(meta):
    """{name: value} of a request's metadata; a setting an older debugger does not send keeps
    its default."""
    values = defaults()
    for s in SETTINGS:
        if s["name"] in meta:
            values[s["name"]] = parse_protocol_value(s, meta[s["name"]])
    return values


def weights_fields():
    """The settings whose defaults a weight file's config carries, as model_schema.json config
    fields (name, type, default, min, max, values, doc)."""
    keys = ("name", "type", "default", "min", "max", "values", "doc")
    return [{k: s[k] for k in keys if k in s} for s in SETTINGS if s.get("weights")]
