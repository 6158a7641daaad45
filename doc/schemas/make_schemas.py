#!/usr/bin/env python3
"""Writes doc/schemas/<kind>.schema.json from genuine diskcert outputs.

Each schema (JSON Schema, draft 2020-12, the subset: type, properties, required,
additionalProperties, items) is the union of the documents of its kind given on the command line:
an object's properties are every key seen, its required keys those present in every document, and
no other key is allowed; an array's items are the union of its elements.  The schemas are then
reviewed and committed; `test_schemas` validates the product's own fresh output against them, so a
renamed, missing or unexpected key is a failing test, not a silent change of the format.

    python3 doc/schemas/make_schemas.py OUTPUT_DIR FILE.json ...
"""
import json
import pathlib
import sys

# The kinds, told apart by the keys the checker uses (src/check: kind_of and the is_*_certificate
# functions), plus the report folder's index.
def kind_of(path, doc):
    if not isinstance(doc, dict):
        return None
    if "claim" in doc:
        return "claim-report"
    if "claims" in doc:
        return "index"
    if doc.get("kind") == "diagram":
        return "diagram"
    if doc.get("certificate") == "dashed":
        return "dashed"
    if doc.get("certificate") == "regions":
        return "regions"
    if "set_exact" in doc and "rectangle" in doc:
        return "plane"  # with its box list (box_list) in a certificate file, without it on standard output
    if "inputs" in doc and "mapping" in doc and "evaluation" in doc:
        return "physical"
    if "mode" in doc and "inputs" in doc and "verdict" in doc:
        return "evaluation"
    if "checks" in doc and "v_samples" in doc:
        return "derivation"
    if "endpoints" in doc:
        return "certify"
    return None


def type_name(v):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "boolean"
    if isinstance(v, int):
        return "integer"
    if isinstance(v, float):
        return "number"
    if isinstance(v, str):
        return "string"
    if isinstance(v, list):
        return "array"
    return "object"


class Shape:
    """The union of the values seen at one place of the documents."""

    def __init__(self):
        self.types = set()
        self.props = {}       # key -> Shape
        self.seen_in = {}     # key -> number of objects that had it
        self.objects = 0
        self.items = None     # Shape of array elements

    def add(self, v):
        t = type_name(v)
        self.types.add(t)
        if t == "object":
            self.objects += 1
            for k, x in v.items():
                self.props.setdefault(k, Shape()).add(x)
                self.seen_in[k] = self.seen_in.get(k, 0) + 1
        elif t == "array":
            if self.items is None:
                self.items = Shape()
            for x in v:
                self.items.add(x)

    def schema(self, key=None):
        types = set(self.types)
        if key == "command_line":
            types |= {"null", "string"}  # provenance: null when the command runs in-process (the tests)
        if "integer" in types and "number" in types:
            types.discard("integer")
        s = {}
        order = ["null", "boolean", "integer", "number", "string", "array", "object"]
        names = [t for t in order if t in types]
        s["type"] = names[0] if len(names) == 1 else names
        if "object" in types:
            s["properties"] = {k: p.schema(k) for k, p in self.props.items()}
            s["required"] = [k for k in self.props if self.seen_in[k] == self.objects]
            s["additionalProperties"] = False
        if "array" in types and self.items is not None and self.items.types:
            s["items"] = self.items.schema()
        return s


def main():
    out = pathlib.Path(sys.argv[1])
    shapes = {}
    for name in sys.argv[2:]:
        path = pathlib.Path(name)
        doc = json.loads(path.read_text())
        kind = kind_of(path, doc)
        if kind is None:
            sys.exit(f"{name}: not a diskcert document this script knows")
        shapes.setdefault(kind, Shape()).add(doc)
    out.mkdir(parents=True, exist_ok=True)
    for kind, shape in sorted(shapes.items()):
        schema = {"$schema": "https://json-schema.org/draft/2020-12/schema",
                  "title": f"diskcert {kind}", **shape.schema()}
        (out / f"{kind}.schema.json").write_text(json.dumps(schema, indent=1) + "\n")
        print(f"{kind}: {shape.objects} document(s)")


if __name__ == "__main__":
    main()
